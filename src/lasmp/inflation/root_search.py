"""The root search of ΔP1(ri) + ΔP2(ri) = 0 (2.28, 2.52), elementwise over a batch of points.

The root is sought in the displacement ratio u = ri/Ri − 1 ∈ [0, ū = R̄i/Ri − 1] (the bracket
the physics gives), so tiny displacements keep their relative accuracy, and every point gets
its own status.  Like ``scipy.optimize.elementwise`` the search keeps an *active set* of points
and per-point counts; it runs in stages, each taking over the points the one before left:

1. points with no room to move (R̄i = Ri) or no second network (α μ2 = 0) are exact, ri = Ri;
2. where the integrator ``provides_slope``, a safeguarded Newton iteration on
   ln ΔP1 − ln(−ΔP2) in logit(u/ū) with the analytic slopes of both networks (the
   quadrature's nodes do not depend on ri, so the slope of ΔP2 is a second sum at the same
   nodes; 3–4 evaluations per point) — :func:`newton`;
3. every point still active, with the bracket Newton narrowed, goes to
   ``scipy.optimize.elementwise.find_root`` — :func:`bracketed`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from lasmp.inflation.kinematics import stretch_ratio
from lasmp.inflation.result import TemporaryRadiusResult, flag_inaccurate

if TYPE_CHECKING:
    from lasmp.inflation.problem import Problem
    from lasmp.inflation.second_network import SecondNetwork

#: Newton iterations before a point is handed to the bracketing find_root (3–5 suffice over the
#: issue's box; the limit only catches the unexpected).
NEWTON_MAXITER = 12

#: largest previous Newton step |Δv| from which the error after the next one is predicted as
#: C Δv² (C from the two steps); after a larger one the curvature seen is not the root's
#: (predicting from any shrinking pair stopped some points at 1e-8; from 1e-2 … 3e-1 the
#: results agree with find_root at rtol = 1e-13 to the quadrature's error over the box).
QUADRATIC_REGIME = 3e-2


#: factor on Newton's predicted error C Δv² where it is reported: the prediction is asymptotic, not a bound, and
#: against the mpmath reference it was exceeded by up to 1 % (80 random points over LENGTH_RANGE, where Newton's
#: error dominated: a thin ball wall, 2.43e-12 against a prediction of 2.41e-12); the stopping test keeps C Δv²
PREDICTION_MARGIN = 2.0


@dataclass
class Roots:
    """Per-point outcome of one root-search stage (arrays over the points searched)."""

    u: np.ndarray
    status: np.ndarray
    nfev: np.ndarray
    error_u: np.ndarray
    nit: np.ndarray = None
    lo: np.ndarray = None  # bracket in u left for the next stage
    hi: np.ndarray = None


def solve(prob: Problem, rtol: float, maxiter: int | None = None, start=None) -> TemporaryRadiusResult:
    """ri of every point of ``prob``: the stages of the module docstring, with per-point status.

    Parameters
    ----------
    prob : Problem
    rtol : float
        Relative tolerance on the displacement ri − Ri.
    maxiter : int, optional
        Root-search iteration limit: Newton's (at most ``NEWTON_MAXITER``), and what is left
        of it for find_root (default: find_root's own).
    start : ndarray, optional
        Displacement ratios u (N,) to start Newton from (a nearby solution, e.g. the temporary
        shape a recovery starts from); default u = ū/2 (v = 0).
    """
    p, N = prob.p, prob.size
    second = prob.second_network(rtol)
    u, error_u = np.zeros(N), np.zeros(N)
    status, nfev, nit = (np.zeros(N, dtype=int) for _ in range(3))
    # Stage 1: ri = Ri exactly where nothing pulls; everywhere else ΔP < 0 at Ri and ΔP > 0 at
    # R̄i bracket the root.  A non-finite integrand (α NaN) is no "nothing pulls": status −3.
    finite = second.finite()
    u[~finite], status[~finite] = np.nan, -3
    active = np.flatnonzero((p["ubar"] > 0) & second.pulls() & finite)
    lo, hi = np.zeros(active.size), p["ubar"][active]
    # Stage 2: Newton where the integrator has a slope; stage 3 gets what is left of maxiter.
    n_newton = min(NEWTON_MAXITER, NEWTON_MAXITER if maxiter is None else maxiter) if second.provides_slope else 0
    left = None if maxiter is None else maxiter - n_newton
    stages = [(newton, n_newton), (bracketed, left)]
    for stage, limit in stages:
        if not active.size or limit is not None and limit <= 0:
            continue
        res = (stage(prob, second, active, lo, hi, rtol, limit, None if start is None else start[active])
               if stage is newton else stage(prob, second, active, lo, hi, rtol, limit))
        u[active], status[active], error_u[active] = res.u, res.status, res.error_u
        nfev[active] += res.nfev
        nit[active] += res.nit
        keep = res.status != 0
        active, lo, hi = active[keep], res.lo[keep], res.hi[keep]
    # a point left unconverged: the root lies in the bracket its evaluations narrowed, so that bounds its
    # error (Newton's stage alone left it 0); a non-finite value has none
    within = status[active] == -2
    left = active[within]
    error_u[left] = np.maximum(u[left] - lo[within], hi[within] - u[left])
    error_u[status == -3] = np.nan
    ri = p["Ri"] * (1.0 + u)
    error = p["Ri"] * error_u
    flag_inaccurate(status, error, ri, rtol)
    return TemporaryRadiusResult.from_flat(prob.shape, prob.scene, x=ri, displacement=p["Ri"] * u, status=status,
                                           error=error, nfev=nfev, neval=second.neval, nit=nit)


def expit(x):
    """The logistic function 1/(1 + e^(−x)), elementwise (0 at −∞, 1 at +∞).

    scipy.special.expit's formula, bit for bit; written out because importing scipy.special costs
    an inflation job 0.2 s (its array-API layer imports numpy.f2py and numpy.testing), 7 % of a
    job of ``job_seconds`` = 3 s, for two one-line functions.
    """
    with np.errstate(over="ignore"):
        return 1.0 / (1.0 + np.exp(-x))


def logit(p):
    """ln(p/(1 − p)), elementwise: −∞ at 0, +∞ at 1, NaN outside [0, 1] (as scipy.special.logit).

    Near p = 1/2, where p/(1 − p) → 1 and the logarithm cancels, 2 artanh(2p − 1) instead (2p − 1
    is exact there): within 2 ulp of scipy.special.logit, and of mpmath (tests/inflation/test_root_search.py;
    :func:`expit` says why not scipy's).
    """
    p = np.asarray(p, dtype=float)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where((p > 0.3) & (p < 0.65), 2.0 * np.arctanh(2.0 * p - 1.0), np.log(p / (1.0 - p)))


def newton(prob: Problem, second: SecondNetwork, idx, lo, hi, rtol, maxiter, start=None) -> Roots:
    """Safeguarded Newton on H(v) = ln ΔP1 − ln(−ΔP2) = 0 in v = logit(u/ū) (2.28, 2.52).

    ΔP1 ∝ u near u = 0 and −ΔP2 ∝ ū − u near u = ū (the second network is stress-free at
    R̄i), so H = v + (a slowly varying part): nearly linear in v over the whole bracket, and
    Newton from v = 0 (u = ū/2) takes 3–5 steps, tiny displacements included
    (u = ū expit(v) keeps their relative accuracy).  sign H = sign ΔP, so each evaluation
    also narrows a bracket in v; a step that would leave it, or is not finite, is replaced by
    bisection.  Stop when the predicted error after the step, C Δv² with C ≈ |Δv|/|Δv_prev|²
    once the steps shrink quadratically (else |Δv|), is below rtol/10 in u/u.

    The bracket [``lo``, ``hi``] in u is taken to v (the physics' [0, ū] is all of v); the
    one returned is what the evaluations narrowed it to.  ``start`` (u per point) replaces the
    start v = 0 where a nearby solution is known.

    Several networks (:class:`lasmp.inflation.material.Networks`): above the smaller stress-free
    radii ΔP2 may be ≥ 0, where ΔP = ΔP1 + ΔP2 > 0; H is taken as +∞ there (a bisection step).

    Hand-written: scipy.optimize.newton's array form has one absolute tolerance for all
    elements, no bracket and no per-element counts, and scipy.optimize.elementwise has no
    derivative-based root finder.  Points left unconverged go to :func:`bracketed`.
    """
    m = idx.size
    ubar = prob.p["ubar"][idx]
    v = np.zeros(m)
    with np.errstate(divide="ignore"):
        lo, hi = logit(lo / ubar), logit(hi / ubar)  # [0, ū] → [−∞, ∞]
        if start is not None:  # a warm start, kept a little inside the bracket
            v = np.nan_to_num(np.clip(logit(start / ubar), -30.0, 30.0), nan=0.0)
    prev = np.full(m, np.nan)  # previous Newton step |Δv| (nan: none yet, or a bisection)
    out = Roots(u=np.zeros(m), status=np.full(m, -2), nfev=np.zeros(m, dtype=int), error_u=np.zeros(m))
    last_u, last_P2, last_slope = np.zeros(m), np.zeros(m), np.ones(m)
    eps = np.finfo(float).eps
    act = np.arange(m)
    for _ in range(maxiter):
        i = idx[act]
        q = expit(-v[act])  # 1 − u/ū
        ua = ubar[act] * expit(v[act])
        P1, dP1 = prob.original_pressure_slope(ua, i)
        P2, dP2 = second.pressure_slope(ua, i)
        out.nfev[act] += 1
        with np.errstate(all="ignore"):
            # (several networks: ΔP2 ≥ 0 where ri passed the smaller stress-free radii; there ΔP > 0)
            H = np.where(P2 < 0, np.log(P1) - np.log(-P2), np.inf)
            dH = (dP1 / P1 - dP2 / P2) * ua * q  # dH/dv, with du/dv = u q
            step = H / dH
            va = v[act]
            lo[act] = np.where(H < 0, va, lo[act])
            hi[act] = np.where(H > 0, va, hi[act])
            la, ha = lo[act], hi[act]
            new = va - step
            # (a step below the resolution of v leaves v where it is: that is converged, not outside)
            ok = np.isfinite(new) & (dH > 0) & (((new > la) & (new < ha)) | (new == va))
            a = np.abs(step)
            # |error in v| after the step: C a² with C ≈ a/prev² once the iteration is quadratic
            # *locally* (the previous step already small, this one much smaller), else a itself
            local = (prev[act] <= QUADRATIC_REGIME) & (a <= 0.25 * prev[act])
            pred = np.where(local, a**3 / prev[act] ** 2, a)
            qn = expit(-new)
            done = (ok & (pred * qn <= 0.1 * rtol)) | (H == 0)
            new = np.where(H == 0, va, new)
            # bisection in v; a side still open moves out by 8 (a factor e^8 in u)
            bis = np.where(np.isfinite(la) & np.isfinite(ha), 0.5 * (la + ha), np.where(np.isfinite(la), la + 8, ha - 8))
            v[act] = np.where(ok | done, new, bis)
            prev[act] = np.where(ok, a, np.nan)
        d = act[done]
        out.u[d] = ubar[d] * expit(v[d])
        out.status[d] = 0
        # root error: Newton's prediction plus the rounding noise of H (a few ulps of each log's
        # argument: 32 eps, as seen against a root found at rtol = 1e-13), carried to u (du = u q dv).
        # −ΔP2 ∝ c̄ = Ri^k (Ē − E(u)) cancels as u → ū: its few ulps are relative to Ē, not to the
        # gap Ē − E(u) (≥ k (1 + u)^{k−1} ū q, the sharper bound where the difference cancels), so
        # its noise in H is 32 eps Ē/(Ē − E) — where q → 0 (a stiff second network, fixity → 1) about
        # 32 eps u in u, which the estimate missed by up to 3e4× (the simple ball at μ2/μ1 = 1e6
        # against lasmp.reference: an ulp or two of the displacement)
        ud, qd = out.u[d], qn[done]
        Ebar = stretch_ratio(prob.k, ubar[d])
        gap = np.maximum(Ebar - stretch_ratio(prob.k, ud), prob.k * (1 + ud) ** (prob.k - 1) * ubar[d] * qd)
        with np.errstate(all="ignore"):
            cancelled = np.where(gap > 0, Ebar / gap, np.inf)
        out.error_u[d] = ud * qd * (np.where(H[done] == 0, 0.0, PREDICTION_MARGIN * pred[done])
                                    + 32 * eps * (1 + cancelled) / dH[done])
        last_u[d], last_P2[d], last_slope[d] = ua[done], P2[done], dP1[done] + dP2[done]
        act = act[~done]
        if not act.size:
            break
    # Quadrature error of ΔP2 at each point's last iterate (one pass of the finer rule), through
    # the slope dΔP/du.  The finer rule's value moves the root by −(Q_fine − Q)/slope: that step
    # is taken (it costs nothing more), while the error reported stays the coarser rule's.
    d = np.flatnonzero(out.status == 0)
    diff = second.error(last_u[d], idx[d], value=last_P2[d], signed=True)
    with np.errstate(all="ignore"):
        shift = np.where(last_slope[d] > 0, diff / last_slope[d], 0.0)
    out.u[d] = np.clip(out.u[d] - shift, 0.0, ubar[d])
    with np.errstate(all="ignore"):
        tail = np.where(last_slope[d] > 0, second.truncation(idx[d], last_P2[d]) / last_slope[d], np.inf)
    out.error_u[d] += np.abs(shift) + tail
    out.lo, out.hi = ubar * expit(lo), ubar * expit(hi)
    out.u[act] = ubar[act] * expit(v[act])
    out.nit = out.nfev
    return out


def bracketed(prob: Problem, second: SecondNetwork, idx, lo, hi, rtol, maxiter) -> Roots:
    """scipy.optimize.elementwise.find_root on ΔP(u)/μ1 in the bracket [lo, hi] of u."""
    from scipy.optimize.elementwise import find_root

    p = prob.p

    def f(u, idx):
        u, idx = np.broadcast_arrays(u, idx.astype(int))
        shape, u, idx = u.shape, u.reshape(-1), idx.reshape(-1)
        total = prob.original_pressure(u, idx)
        pulled = u < p["ubar"][idx]  # at ri = R̄i the second network is stress-free: no quadrature
        if not getattr(second, "free_at_ubar", True):  # several networks: only the outermost one is
            pulled[:] = True
        total[pulled] += second.pressure(u[pulled], idx[pulled])
        return (total / p["mu1"][idx]).reshape(shape)

    tol = dict(xatol=np.finfo(float).tiny, xrtol=max(rtol, 4 * np.finfo(float).eps), fatol=0.0, frtol=0.0)
    res = find_root(f, (lo, hi), args=(idx.astype(float),), tolerances=tol, maxiter=maxiter)
    xl, xr = res.bracket
    fl, fr = res.f_bracket
    # Error in u: the root's distance from where f vanishes (|f(x)| plus the rounding
    # noise of f, over the slope, capped by the final bracket) plus the quadrature error.
    # The slope is the chord's over the final bracket, not the tangent's at the root, so the
    # linear distance is reported twice over (PREDICTION_MARGIN, as Newton's): taken once, a
    # 4-stage programme whose bracket ended at the root's side came out 1.00001× its estimate
    # (6.0897e-12 against 6.0896e-12 in u, against lasmp.reference.cycle).
    with np.errstate(divide="ignore", invalid="ignore"):
        slope = (fr - fl) / (xr - xl)
        ok = np.isfinite(slope) & (slope > 0)
        slope = np.where(ok, slope, np.inf)
        noise = 8 * np.finfo(float).eps * np.abs(prob.original_pressure(res.x, idx)) / p["mu1"][idx]
        dq = second.error(res.x, idx) / p["mu1"][idx]
        root_err = np.minimum(np.abs(xr - xl), PREDICTION_MARGIN * (np.abs(res.f_x) + noise) / slope)
    u = res.x
    if second.provides_slope:
        # a Gauss–Legendre rule: as after Newton, the root moves by −(Q_{n+2} − Q_n)/slope (the finer
        # rule's root) while the error reported stays the coarser rule's.  Unmoved, the root carried
        # the n-point rule's error, which |Q_{n+2} − Q_n| estimates but does not bound (up to 5× it:
        # GaussLegendre.error)
        diff = second.error(res.x, idx, signed=True) / p["mu1"][idx]
        with np.errstate(all="ignore"):
            u = np.where(ok & (res.status == 0), np.clip(res.x - diff / slope, 0.0, p["ubar"][idx]), res.x)
    return Roots(u=u, status=res.status, nfev=res.nfev, nit=res.nit, error_u=root_err + dq / slope, lo=xl, hi=xr)
