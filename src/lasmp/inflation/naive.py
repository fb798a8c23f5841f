"""The naive baseline: a per-point loop of scipy.integrate.quad + scipy.optimize.brentq.

This is how one would first solve (2.28, 2.52) — and how the thesis's
Mathematica solution is usually transcribed: integrate the r-form integrands
(2.20, 2.26, 2.44, 2.50) with ``quad`` inside a ``brentq`` search on [Ri, R̄i],
one point at a time.  It is kept as the benchmark baseline
(``quadrature="quad"``); it is not the recommended path: for a thin boundary
layer (σ0 × wall thickness ≳ 1e4) ``quad`` no longer sees the light-made
network and the loop silently returns ri ≈ Ri.

Written with ``math`` on Python floats (not the vectorised effects) so the
baseline is not slowed by per-call NumPy overhead; it supports the scenes of
the thesis's two models (closed-form or saturated α, central or no source,
Beer–Lambert or no attenuation).
"""

from __future__ import annotations

import math

import numpy as np
from scipy.integrate import quad
from scipy.optimize import brentq

from lasmp.inflation.result import TemporaryRadiusResult
from lasmp.light import sphere_area


def _point_pressure(k, prob, i, quad_kw):
    """ΔP(ri) for point i as a Python function, with a counter of integrand evaluations."""
    p = prob.p
    Ri, Rbi, W = float(p["Ri"][i]), float(p["Rbar_i"][i]), float(p["W"][i])
    mu1, mu2 = float(p["mu1"][i]), float(p["mu2"][i])
    chem = prob.fx.photochemistry.name
    if chem == "kinetics":
        raise ValueError("quadrature 'quad' (the naive baseline) supports photochemistry 'closed_form' and "
                         "'saturated' only")
    lit = prob.fx.source.name != "none"
    power = float(p["power"][i]) if lit else 0.0
    sigma0 = float(p["sigma0"][i]) if prob.fx.attenuation.name == "beer_lambert" else 0.0
    AT = float(p["A"][i] * p["T"][i]) if chem == "closed_form" else 0.0
    omega = sphere_area(k)
    counter = [0]

    def alpha(Rbar):
        if chem == "saturated":
            return 1.0
        dose = AT * power / (omega * Rbar ** (k - 1)) * math.exp(-sigma0 * (Rbar - Rbi))  # (2.22, 2.46)
        return dose / (1.0 + dose)  # (2.23, 2.47)

    def dP(ri):
        ro = (ri**k + W) ** (1.0 / k)

        def f1(r):  # (2.20, 2.44)
            R = (r**k - ri**k + Ri**k) ** (1.0 / k)
            return (R ** (2 * k) - r ** (2 * k)) / (r ** (2 * k - 1) * R**2)

        def f2(r):  # (2.26, 2.50)
            Rb = (r**k - ri**k + Rbi**k) ** (1.0 / k)
            return alpha(Rb) * (Rb ** (2 * k) - r ** (2 * k)) / (r ** (2 * k - 1) * Rb**2)

        I1 = quad(f1, ri, ro, full_output=1, **quad_kw)
        I2 = quad(f2, ri, ro, full_output=1, **quad_kw)
        counter[0] += I1[2]["neval"] + I2[2]["neval"]
        return -(k - 1) * (mu1 * I1[0] + mu2 * I2[0])

    return dP, counter, Ri, Rbi


def solve(prob, rtol, maxiter=None):
    """Per-point quad + brentq; ``rtol=None`` uses both routines' default tolerances.

    ``maxiter`` is not used (brentq's own iteration limit applies).
    """
    k, N = prob.k, prob.size
    quad_kw = {} if rtol is None else {"epsrel": rtol, "epsabs": 0.0}
    x = np.empty(N)
    status = np.zeros(N, dtype=int)
    nfev = np.zeros(N, dtype=int)
    neval = np.zeros(N, dtype=int)
    error = np.zeros(N)
    for i in range(N):
        dP, counter, Ri, Rbi = _point_pressure(k, prob, i, quad_kw)
        xtol = 2e-12 if rtol is None else rtol * Ri
        root_rtol = 8.881784197001252e-16 if rtol is None else max(rtol, 4 * np.finfo(float).eps)
        if Rbi == Ri:
            x[i] = Ri
            continue
        try:
            x[i], info = brentq(dP, Ri, Rbi, xtol=xtol, rtol=root_rtol, full_output=True)
            nfev[i] = info.function_calls
            status[i] = 0 if info.converged else -2
        except ValueError:  # no sign change (e.g. ΔP2 underflows to 0 at ri = Ri)
            f_left = dP(Ri)
            x[i], status[i] = (Ri, 0) if f_left == 0.0 else (np.nan, -1)
        neval[i] = counter[0]
        error[i] = xtol + root_rtol * abs(x[i])
    return TemporaryRadiusResult.from_flat(prob.shape, prob.scene, x=x, displacement=x - prob.p["Ri"], status=status,
                                           error=error, nfev=nfev, neval=neval, nit=nfev)
