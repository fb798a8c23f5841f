"""High-precision reference for the inflation problem, with mpmath (≥ 30 digits).

Written independently of the fast path in :mod:`lasmp.inflation`: it integrates
the thesis's original r-form integrands (2.20, 2.26 for the cylinder, 2.44, 2.50
for the ball; one formula with k) with ``mpmath.quad`` and finds the root of
ΔP(ri) = 0 (2.28, 2.52) by a bracketed secant iteration at high precision
(hand-written: mpmath.findroot's bracketing solvers stall once the bracket's
far end stops moving, so it is not used).  It shares no code with the
fast path (no closed form, no change of variables, its own light and α), so the
two can disagree.

The integration interval in r is split at the images of the boundary-layer
points R̄ = R̄i + x/σ0 (x around the depth where A T I ≈ 1) and geometrically
towards the outer radius, so tanh–sinh sees smooth pieces.  The unknown is the
displacement ratio u = ri/Ri − 1, so tiny displacements keep their digits.

Only the closed-form (2.5) and saturated (α = 1) photochemistry of the thesis,
with the central source and Beer–Lambert attenuation, are covered.  Slow
(about a second per point): tests use a few hard points.
"""

from __future__ import annotations

import mpmath as mp

DEFAULT_DPS = 34


def _alpha_fn(k, Rbar_i, sigma0, A, power, T, model):
    omega = 2 * mp.pi if k == 2 else 4 * mp.pi

    def alpha(Rbar):
        if model == "simple":
            return mp.mpf(1)
        I = power / (omega * Rbar ** (k - 1)) * mp.exp(-sigma0 * (Rbar - Rbar_i))  # (2.22, 2.46)
        return A * T * I / (1 + A * T * I)  # (2.23, 2.47)

    return alpha


def _splits(k, ri, ro, Rbar_i, sigma0, A, power, T, model):
    """Points in r where to split the integral: boundary layer and geometric grading."""
    pts = {ri, ro}
    cbar = Rbar_i**k - ri**k  # R̄^k = r^k + cbar
    if model == "general" and sigma0 > 0:
        omega = 2 * mp.pi if k == 2 else 4 * mp.pi
        I0 = power / (omega * Rbar_i ** (k - 1))
        x0 = max(mp.mpf(0), mp.log(A * T * I0)) if A * T * I0 > 0 else mp.mpf(0)
        for dx in (-20, -5, -1, 0, 1, 3, 8, 16, 28, 45, 70):
            x = x0 + dx
            if x <= 0:
                continue
            Rbar = Rbar_i + x / sigma0
            r = (Rbar**k - cbar) ** (mp.mpf(1) / k)
            if ri < r < ro:
                pts.add(r)
    h = (ro - ri) / 2**6  # geometric grading from the inner surface
    while ri + h < ro:
        pts.add(ri + h)
        h *= 2
    return sorted(pts)


def pressure_difference(geometry, ri, *, network="total", model="general", dps=DEFAULT_DPS,
                        Ri, Ro, Rbar_i, mu1, mu2, sigma0=0, A=0, power=0, T=0):
    """ΔP [Pa] at inner radius ``ri`` (mpf or str), by mpmath quadrature of the r-form integrands."""
    with mp.workdps(dps):
        return _pressure(geometry, mp.mpf(ri), network, model, **_mpf_params(
            Ri=Ri, Ro=Ro, Rbar_i=Rbar_i, mu1=mu1, mu2=mu2, sigma0=sigma0, A=A, power=power, T=T))


def _mpf_params(**p):
    return {n: mp.mpf(v) for n, v in p.items()}


def _pressure(geometry, ri, network, model, *, Ri, Ro, Rbar_i, mu1, mu2, sigma0, A, power, T):
    k = {"cylinder": 2, "ball": 3}[geometry]
    ro = (ri**k + Ro**k - Ri**k) ** (mp.mpf(1) / k)
    alpha = _alpha_fn(k, Rbar_i, sigma0, A, power, T, model)
    pts = _splits(k, ri, ro, Rbar_i, sigma0, A, power, T, model)
    total = mp.mpf(0)
    if network in ("total", "original"):
        def f1(r):  # (2.20, 2.44)
            R = (r**k - ri**k + Ri**k) ** (mp.mpf(1) / k)
            return (R ** (2 * k) - r ** (2 * k)) / (r ** (2 * k - 1) * R**2)
        total += -(k - 1) * mu1 * mp.quad(f1, pts)
    if network in ("total", "second"):
        def f2(r):  # (2.26, 2.50)
            Rb = (r**k - ri**k + Rbar_i**k) ** (mp.mpf(1) / k)
            return alpha(Rb) * (Rb ** (2 * k) - r ** (2 * k)) / (r ** (2 * k - 1) * Rb**2)
        total += -(k - 1) * mu2 * mp.quad(f2, pts)
    return total


def temporary_radius(geometry, *, model="general", dps=DEFAULT_DPS, guess=None, **params):
    """(ri, ri − Ri) as mpf: the root of ΔP(ri) = 0 in [Ri, R̄i], to about ``dps − 5`` digits.

    Parameters are floats (or strings) in SI units: ``Ri, Ro, Rbar_i, mu1, mu2,
    sigma0, A, power, T``; no defaults (the tests pass them explicitly).

    ``guess`` (a displacement ri − Ri, e.g. from the fast solver) only speeds the
    search up (and adds the digits that the integrands' cancellation ~ u costs): it is used if this module's own ΔP changes sign on
    guess·(1 ± 1e-8); otherwise the full bracket [Ri, R̄i] is searched.  The
    answer therefore never depends on the guess's correctness.
    """
    digits = dps - 5  # wanted in the root
    if guess is not None and guess > 0:
        # the r-form integrands cancel to about u = ri/Ri − 1 relative: carry those digits too
        dps += max(0, int(-mp.log10(mp.mpf(guess) / mp.mpf(params["Ri"]))) + 2)
    with mp.workdps(dps):
        p = _mpf_params(**params)
        Ri, Rbar_i = p["Ri"], p["Rbar_i"]
        if Rbar_i == Ri:
            return +Ri, mp.mpf(0)

        def f(u):
            return _pressure(geometry, Ri * (1 + u), "total", model, **p) / p["mu1"]

        u = solve_displacement(f, (Rbar_i - Ri) / Ri, None if guess is None else mp.mpf(guess) / Ri, digits)
        return Ri * (1 + u), Ri * u


def solve_displacement(f, ubar, guess, digits):
    """The root u ∈ [0, ū] of an increasing f with f(0) ≤ 0 < f(ū), to ``digits`` digits (mpf).

    ``guess`` (a u, or None) is used only if f changes sign on guess·(1 ± 1e-8).
    """
    f0 = f(mp.mpf(0))
    if f0 == 0:
        return mp.mpf(0)
    lo, hi, flo, fhi = mp.mpf(0), ubar, f0, f(ubar)
    if guess is not None and guess > 0:
        a, b = guess * (1 - mp.mpf("1e-8")), min(guess * (1 + mp.mpf("1e-8")), ubar)
        fa, fb = f(a), f(b)
        if a > 0 and fa < 0 < fb:
            lo, hi, flo, fhi = a, b, fa, fb
    # Bisection in log u down to a bracket of relative width 1e-3 ...
    while hi - lo > hi * mp.mpf("1e-3"):
        mid = mp.sqrt(lo * hi) if lo > 0 else hi * mp.mpf("1e-4")
        if hi * mp.mpf("1e-4") < ubar * mp.mpf("1e-40"):
            mid = (lo + hi) / 2
        fm = f(mid)
        if fm < 0:
            lo, flo = mid, fm
        else:
            hi, fhi = mid, fm
    # ... then the secant method between the latest two iterates (order 1.6), kept
    # inside the bracket (a step that would leave it is replaced by bisection); it stops
    # when the correction is below the wanted digits.
    tol = mp.mpf(10) ** (-digits)
    x0, f0_, x1, f1 = lo, flo, hi, fhi
    for _ in range(200):
        x = x1 - f1 * (x1 - x0) / (f1 - f0_) if f1 != f0_ else (lo + hi) / 2
        if not lo <= x <= hi:
            x = (lo + hi) / 2
        if abs(x - x1) < tol * abs(x) or hi - lo < tol * hi:
            break
        fx = f(x)
        if fx == 0:
            break
        if fx < 0:
            lo, flo = x, fx
        else:
            hi, fhi = x, fx
        x0, f0_, x1, f1 = x1, f1, x, fx
    return x
