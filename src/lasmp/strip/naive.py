"""The naive baseline: a per-point loop of scipy.integrate.quad inside scipy.optimize.fsolve.

How one would first solve (F3) (:mod:`lasmp.strip.flexure`): the two integrals
∫ f/s dξ and ∫ ξ f/s dξ written out on Python floats as derived (s = s0 − 2kξ, the networks'
(F2) divided by s, no offset for s − 1), each by ``quad`` on [0, 1], and ``fsolve`` on them in
(s0, k = κH) from the flat strip at λ = √λ̄, one point at a time.  α at each of quad's nodes
comes from the scene's own effects (:meth:`lasmp.strip.problem.Stage.alpha` on one node), so
every registered law works here.  Kept as the benchmark baseline (benchmarks/bench_strip.py);
``quad`` does not know where the boundary layer is, so a thin one (σ0 H/λ̄ ≳ 10⁴) is missed.
"""

from __future__ import annotations

import numpy as np
from scipy.integrate import quad
from scipy.optimize import fsolve

from lasmp.strip import flexure
from lasmp.strip.result import StripShapeResult


def _equations(prob, i, quad_kw, counter):
    """(s0, k) ↦ (∫ f/s dξ, ∫ ξ f/s dξ)/μ1 of point i, as Python functions."""
    beta = float(prob.p["mu2"][i] / prob.p["mu1"][i])
    stage = prob.stages[0]
    lam2 = float(stage.p["stretch"][i]) ** 2
    one = np.array([i])

    def alpha(xi):
        return float(stage.alpha(np.array([xi]), one)[0])

    def residual(v):
        s0, k = float(v[0]), float(v[1])

        def tau(xi):  # f/(μ1 s) of (F2): original network and the light-made one
            s = s0 - 2.0 * k * xi
            return (1.0 - 1.0 / s**2) + beta * alpha(xi) * (1.0 / lam2 - lam2 / s**2)

        g1 = quad(tau, 0.0, 1.0, full_output=1, **quad_kw)
        g2 = quad(lambda xi: xi * tau(xi), 0.0, 1.0, full_output=1, **quad_kw)
        counter[0] += g1[2]["neval"] + g2[2]["neval"]
        return [g1[0], g2[0]]

    return residual, lam2


def solve(prob, rtol, maxiter=None) -> StripShapeResult:
    """Per-point quad + fsolve; ``rtol=None`` uses both routines' default tolerances (``maxiter`` unused)."""
    N = prob.size
    quad_kw = {} if rtol is None else {"epsrel": rtol, "epsabs": 0.0, "limit": 200}
    xtol = 1.49012e-08 if rtol is None else rtol
    e, k = np.zeros(N), np.zeros(N)
    status, nit, neval = np.zeros(N, dtype=int), np.zeros(N, dtype=int), np.zeros(N, dtype=int)
    for i in range(N):
        counter = [0]
        residual, lam2 = _equations(prob, i, quad_kw, counter)
        root, info, ier, _msg = fsolve(residual, [np.sqrt(lam2), 0.0], full_output=True, xtol=xtol)
        e[i], k[i] = root[0] - 1.0, root[1]
        status[i] = 0 if ier == 1 else -2
        nit[i], neval[i] = info["nfev"], counter[0]
    shape = flexure.shape(e, k, prob.p["H"])
    error = np.abs(shape.curvature) * xtol
    return StripShapeResult.from_flat(prob, shape, status=status, error=error, stretch_error=shape.stretch_mid * xtol,
                                      nit=nit, neval=neval)
