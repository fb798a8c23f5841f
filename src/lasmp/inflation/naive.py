"""The naive baseline: a per-point loop of scipy.integrate.quad + scipy.optimize.brentq.

This is how one would first solve (2.28, 2.52) — and how the thesis's
Mathematica solution is usually transcribed: integrate the r-form integrands
(2.20, 2.26, 2.44, 2.50) with ``quad`` inside a ``brentq`` search on [Ri, R̄i],
one point at a time.  It is kept as the benchmark baseline
(``quadrature="quad"``); it is not the recommended path: for a thin boundary
layer (σ0 × wall thickness ≳ 1e4) ``quad`` no longer sees the light-made
network and the loop silently returns ri ≈ Ri.

α at each of quad's nodes comes from the scene's own effect objects — the light source,
the attenuation and the photochemistry law that the vectorised solver uses
(:meth:`lasmp.inflation.problem.Problem.alpha`) — called on one radius at a time, so every
registered law works here (kinetics too) and none can be skipped silently.  The NumPy
overhead of those calls on scalars (about 5 µs per α) is part of the honest cost of a
point-by-point loop over the library's functions.  The r-form integrands themselves are
written out on Python floats, as transcribed (``math``-speed, cancellation and all).
"""

from __future__ import annotations

import numpy as np

from lasmp import light
from lasmp.inflation.result import TemporaryRadiusResult


def _point_pressure(prob, i, quad_kw):
    """ΔP(ri) for point i as a Python function, with a counter of integrand evaluations."""
    from scipy.integrate import quad  # (here: importing lasmp.inflation needs no scipy.integrate)

    p, k = prob.p, prob.k
    Ri, Rbi, W = float(p["Ri"][i]), float(p["Rbar_i"][i]), float(p["W"][i])
    mu1, mu2 = float(p["mu1"][i]), float(p["mu2"][i])
    q = prob.gather(i)  # the parameters this point's effects read
    source, attenuation, law = prob.fx.source, prob.fx.attenuation, prob.fx.photochemistry
    counter = [0]

    def alpha(Rbar):  # the scene's light (2.22, 2.46) and photochemistry (2.23, 2.47; 1.22 …)
        return float(law.extent(light.intensity(source, attenuation, Rbar, Rbi, q), q))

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
    from scipy.optimize import brentq

    N = prob.size
    quad_kw = {} if rtol is None else {"epsrel": rtol, "epsabs": 0.0}
    x = np.empty(N)
    status = np.zeros(N, dtype=int)
    nfev = np.zeros(N, dtype=int)
    neval = np.zeros(N, dtype=int)
    error = np.zeros(N)
    for i in range(N):
        dP, counter, Ri, Rbi = _point_pressure(prob, i, quad_kw)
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
