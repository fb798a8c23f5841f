"""Accuracy against the independent mpmath reference (lasmp.strip.reference: energy stationarity, 30 digits).

Points: the defaults, and corners of the issue's box — σ0 ∈ [0, 1e6] 1/m, T ∈ [1, 1e6] s,
λ̄ ∈ [1.01, 3], μ2/μ1 ∈ [1e-2, 1e2], H ∈ [1e-4, 1e-2] m (σ0 = 0 is the flat strip's closed form,
tests/strip/test_strip_limits.py):

* every corner at σ0 = 1e6 1/m: thin boundary layers, σ0 H/λ̄ from 33 to 1e4 (near-flat where
  μ2 is small);
* every corner at σ0 = 1 1/m and T = 1 s: near-flat, σ0 H/λ̄ from 3e-5 to 1e-2;
* a strip curled hard (λ at the back face a tenth of the front's: the pole of 1/s close by),
  one curled harder beyond the box (λ̄ = 5, λ_H ≈ λ_0/13: without the panels graded towards the
  pole, halving the panels does not reach the tolerance) and interior points.

Both curvature and mid-surface stretch within 1e-10 relative, and the solver's error estimate
bounds the actual error.  The strip curled harder and its neighbours (λ̄ 4–6, μ2 and σ0 a decade
up) also at coarser tolerances: there the layer panels alone lose the pole (their discrete
minimum lies at s ≤ 0) and the solver grades towards it a point Newton gave up on.

At σ0 = 1 1/m and T = 1e6 s (α saturated and nearly uniform) the curvature rests on α's
variation ~ (σ0 H/λ̄)/(A I0 T) ≈ 1e-9 of α itself, below what α's rounding leaves: there the
error is what rounding allows (~1e-16 × A I0 T λ̄/(σ0 H)), and the test asks that the error
estimate says so.
"""

import functools
import itertools

import pytest

from lasmp.strip import reference, temporary_shape_result

BASE = dict(stretch=1.5, H=1e-3, I0=1000.0, sigma0=5000.0, A=2e-5, T=600.0, mu1=1e6, mu2=5e6)
LEVELS = {"T": (1.0, 1e6), "stretch": (1.01, 3.0), "mu2": (1e4, 1e8), "H": (1e-4, 1e-2)}


def corner(sigma0, levels, **fixed):
    p = dict(BASE, sigma0=sigma0, **dict(zip(LEVELS, (LEVELS[n][i] for n, i in zip(LEVELS, levels)))))
    return {**p, **fixed}


THIN = [corner(1e6, lv) for lv in itertools.product((0, 1), repeat=4)]
NEAR_FLAT = [corner(1.0, (0, *lv)) for lv in itertools.product((0, 1), repeat=3)]
SATURATED = [corner(1.0, (1, *lv)) for lv in itertools.product((0, 1), repeat=3)]
OTHERS = [
    BASE,
    dict(BASE, stretch=2.718, H=8.58e-4, sigma0=9.54e4, T=1391.0, mu2=6.69e7),  # curled hard: λ_H ≈ λ_0/5
    dict(BASE, stretch=5.0, H=8.58e-4, sigma0=9.54e4, T=1391.0, mu2=6.69e7),  # harder: λ_H ≈ λ_0/13, pole 0.006 H away
    dict(BASE, stretch=3.0, sigma0=3000.0, mu2=1e8, T=1e3),
    dict(BASE, stretch=1.2, sigma0=2e4, H=3e-3, mu2=2e5, T=50.0),
    dict(BASE, stretch=0.8),  # compressed: negative curvature
]


def label(p):
    return "-".join(f"{n}={p[n]:g}" for n in ("sigma0", "T", "stretch", "mu2", "H"))


@functools.lru_cache(maxsize=None)
def solved(items):
    p = dict(items)
    fast = temporary_shape_result(**p)  # default rtol = 1e-10
    curvature, stretch_mid, _, _ = reference.temporary_shape(
        guess=(float(fast.stretch_front), float(fast.angle_per_length)), dps=30, **p)
    return fast, float(curvature), float(stretch_mid)


@pytest.mark.parametrize("p", THIN + NEAR_FLAT + OTHERS, ids=label)
def test_matches_reference(p):
    fast, curvature, stretch_mid = solved(tuple(p.items()))
    assert fast.status == 0
    err = abs(float(fast.curvature) - curvature)
    assert err <= 1e-10 * abs(curvature)
    assert abs(float(fast.stretch_mid) - stretch_mid) <= 1e-10 * stretch_mid
    assert err <= float(fast.error)  # the estimate bounds the error
    assert abs(float(fast.stretch_mid) - stretch_mid) <= float(fast.stretch_error) + 1e-16 * stretch_mid


@pytest.mark.parametrize("p", SATURATED, ids=label)
def test_rounding_limited_corner_is_flagged_by_its_error_estimate(p):
    fast, curvature, stretch_mid = solved(tuple(p.items()))
    assert fast.status in (0, -5)
    assert abs(float(fast.curvature) - curvature) <= float(fast.error)
    assert abs(float(fast.stretch_mid) - stretch_mid) <= 1e-10 * stretch_mid  # the stretch keeps its digits


def test_propagated_bound_is_the_worst_case_of_the_linear_step(default_rule):
    """:meth:`Sums.propagate` is |H⁻¹| |d|: the largest change of the Newton step (linear in (g1, g2))
    over the errors (±d1, ±d2) — the worst of the four corners, componentwise, equals it exactly."""
    import numpy as np

    rule, e = default_rule
    S = rule.sums(e, np.array([0.02]))
    de0, dk0 = S.newton_step()
    d1, d2 = np.array([3e-9]), np.array([7e-9])
    corners = []
    for s1, s2 in itertools.product((-1, 1), repeat=2):
        T = type(S)(S.g1 + s1 * d1, S.g2 + s2 * d2, S.h0, S.h1, S.h2, None, None)
        de, dk = T.newton_step()
        corners.append((abs(float(de[0] - de0[0])), abs(float(dk[0] - dk0[0]))))
    worst_e, worst_k = np.max(corners, axis=0)
    be, bk = S.propagate(d1, d2)
    assert float(be[0]) == pytest.approx(worst_e, rel=1e-6) and float(bk[0]) == pytest.approx(worst_k, rel=1e-6)


def test_shape_error_bounds_are_the_first_order_worst_case():
    """:func:`flexure.shape_errors` bounds the change of curvature k/(H √(1 + e − k)) and of λ_mid = √(1 + e − k)
    from errors (±de, ±dk); for k > 0 both bounds are the first-order worst case, so tight: checked against
    the largest change over the four corners (second order ~1e-7 relative here) by plain evaluation."""
    import numpy as np

    from lasmp.strip import flexure

    H, e, k = 1e-3, 0.2, 0.5  # λ_mid² = 0.7: the bound's k/(2 λ³) term is a third of the curvature's
    de, dk = 1e-7, 2e-7
    curvature = lambda e, k: k / (H * np.sqrt(1 + e - k))  # noqa: E731
    stretch = lambda e, k: np.sqrt(1 + e - k)  # noqa: E731
    worst_c = max(abs(curvature(e + a * de, k + b * dk) - curvature(e, k)) for a in (-1, 1) for b in (-1, 1))
    worst_s = max(abs(stretch(e + a * de, k + b * dk) - stretch(e, k)) for a in (-1, 1) for b in (-1, 1))
    bc, bs = flexure.shape_errors(np.array(e), np.array(k), H, np.array(de), np.array(dk))
    assert float(bc) == pytest.approx(worst_c, rel=1e-6) and float(bs) == pytest.approx(worst_s, rel=1e-6)


def test_light_stress_is_the_integral_of_the_light_made_share():
    """:func:`flexure.sums` (the error estimate's) gives ∫ |τ_light| dξ and ∫ ξ |τ_light| dξ, with
    τ_light = b (s − s_j)(s + s_j)/(s_j s²) (F2): checked against scipy's quad on a curled strip (no sign
    change of s − s_j, a smooth integrand) and, on a flat one, the second moment is half the first
    (∫₀¹ ξ dξ = ½)."""
    import numpy as np
    from scipy.integrate import quad

    from lasmp.strip import flexure, quadrature

    b, r = 3.0, 0.2
    xi, w = quadrature.rule(np.zeros((2, 0)), 20)
    nets = flexure.Networks([np.full(xi.shape, b)], [np.full((2, 1), r)], [np.full((2, 1), 1.0 + r)],
                            np.zeros((2, 1), dtype=bool))
    e, k = np.array([0.5, 0.5]), np.array([0.1, 0.0])
    S = flexure.sums(e, k, xi, w, nets, noise="exact")  # (the error estimate's sums carry the light's share)
    L1, L2 = S.light1, S.light2

    def tau(x, kk):
        s = 1 + 0.5 - 2 * kk * x
        return abs(b * (s - 1 - r) * (s + 1 + r) / ((1 + r) * s * s))

    assert float(L1[0]) == pytest.approx(quad(tau, 0, 1, args=(0.1,), epsabs=0, epsrel=1e-13)[0], rel=1e-12)
    assert float(L2[0]) == pytest.approx(quad(lambda x: x * tau(x, 0.1), 0, 1, epsabs=0, epsrel=1e-13)[0], rel=1e-12)
    assert float(L2[1]) == pytest.approx(0.5 * float(L1[1]), rel=1e-14)


HARD = dict(BASE, stretch=5.0, H=8.58e-4, sigma0=9.54e4, T=1391.0, mu2=6.69e7)  # λ_H ≈ λ_0/13
HARD_CURLS = [  # (changes to HARD, rtol): each gave status −2 with the layer panels alone
    ({}, 1e-4), ({}, 1e-5),
    (dict(stretch=4.0, mu2=6.69e8, sigma0=9.54e5), 1e-4),
    (dict(mu2=6.69e8), 1e-3),
    (dict(stretch=6.0), 1e-5),
    (dict(mu2=6.69e8, sigma0=9.54e5), 1e-10),
]


def hard_label(v):
    return ("-".join(f"{n}={v[n]:g}" for n in v) or "hard") if isinstance(v, dict) else f"rtol={v:g}"


@functools.lru_cache(maxsize=None)
def reference_of(items, guess):
    """(curvature, stretch_mid, stretch_front) of the reference (cached: equal solutions give equal guesses)."""
    curvature, stretch_mid, stretch_front, _ = reference.temporary_shape(guess=guess, dps=30, **dict(items))
    return float(curvature), float(stretch_mid), float(stretch_front)


@pytest.mark.parametrize(("change", "rtol"), HARD_CURLS, ids=hard_label)
def test_hard_curl_matches_reference_at_every_tolerance(change, rtol):
    p = dict(HARD, **change)
    fast = temporary_shape_result(rtol=rtol, **p)
    assert fast.status == 0
    curvature, stretch_mid, stretch_front = reference_of(tuple(p.items()),
                                                         (float(fast.stretch_front), float(fast.angle_per_length)))
    err = abs(float(fast.curvature) - curvature)
    assert err <= float(fast.error) <= 10 * rtol * abs(curvature)
    assert abs(float(fast.stretch_mid) - stretch_mid) <= float(fast.stretch_error) + 1e-16 * stretch_mid
    assert abs(float(fast.stretch_front) - stretch_front) <= 10 * rtol * stretch_front
