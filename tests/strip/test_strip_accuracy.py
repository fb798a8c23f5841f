"""Accuracy against the independent mpmath reference (lasmp.strip.reference: energy stationarity, 30 digits).

Points: the defaults, and corners of the issue's box — σ0 ∈ [0, 1e6] 1/m, T ∈ [1, 1e6] s,
λ̄ ∈ [1.01, 3], μ2/μ1 ∈ [1e-2, 1e2], H ∈ [1e-4, 1e-2] m (σ0 = 0 is the flat strip's closed form,
tests/strip/test_strip_limits.py):

* every corner at σ0 = 1e6 1/m: thin boundary layers, σ0 H/λ̄ from 33 to 1e4 (near-flat where
  μ2 is small);
* every corner at σ0 = 1 1/m and T = 1 s: near-flat, σ0 H/λ̄ from 3e-5 to 1e-2;
* a strip curled hard (λ at the back face a tenth of the front's: the pole of 1/s close by)
  and interior points.

Both curvature and mid-surface stretch within 1e-10 relative, and the solver's error estimate
bounds the actual error.  At σ0 = 1 1/m and T = 1e6 s (α saturated and nearly uniform) the
curvature rests on α's variation ~ (σ0 H/λ̄)/(A I0 T) ≈ 1e-9 of α itself, below what α's
rounding leaves: there the error is what rounding allows (~1e-16 × A I0 T λ̄/(σ0 H)), and the
test asks that the error estimate says so.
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
