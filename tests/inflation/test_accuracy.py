"""Accuracy against the independent mpmath reference (lasmp.reference, 34 digits).

Points: the thesis defaults and corners of the box of the issue — σ0 ∈ [0, 1e7] 1/m,
T ∈ [1e-3, 1e8] s, R̄i/Ri ∈ [1, 10] (cylinder) / [1, 5] (ball), Ro/Ri ∈ [1.001, 5],
μ2/μ1 ∈ [1e-3, 1e3] — all 32 corners per geometry (the reference costs about a
second per point, so the corners are the points: the hardest ones).
The bottom of R̄i/Ri is taken as 1.0001 (R̄i = Ri itself is exact, see test_limits).
"""

import functools
import itertools

import numpy as np
import pytest

from lasmp import reference
from lasmp.inflation import temporary_radius_result
from lasmp.params.inflation import defaults

RI = 0.03
POWER = {"cylinder": 1000.0, "ball": 20.0}
RBAR_MAX = {"cylinder": 10.0, "ball": 5.0}

# (sigma0, T, Rbar_i/Ri, Ro/Ri, mu2/mu1): every corner of the box, levels "lo"/"hi"
DESIGN = list(itertools.product(("lo", "hi"), repeat=5))


def corner(geometry, levels):
    s0, T, rb, ro, m = levels
    return dict(
        Ri=RI, Ro=(1.001 if ro == "lo" else 5.0) * RI, Rbar_i=(1.0001 if rb == "lo" else RBAR_MAX[geometry]) * RI,
        mu1=1e6, mu2=(1e-3 if m == "lo" else 1e3) * 1e6, sigma0=0.0 if s0 == "lo" else 1e7,
        A=2e-5, power=POWER[geometry], T=1e-3 if T == "lo" else 1e8,
    )


def default_point(geometry):
    d = defaults(geometry)
    return {k: d[k] for k in ("Ri", "Ro", "Rbar_i", "mu1", "mu2", "sigma0", "A", "power", "T")}


CASES = [(g, "defaults") for g in ("cylinder", "ball")] + [
    (g, levels) for g in ("cylinder", "ball") for levels in DESIGN
]


@functools.lru_cache(maxsize=None)
def solved(geometry, levels):
    p = default_point(geometry) if levels == "defaults" else corner(geometry, levels)
    fast = temporary_radius_result(geometry, **p)  # default rtol = 1e-10
    ri, disp = reference.temporary_radius(geometry, guess=float(fast.displacement), **p)
    return p, fast, ri, disp


@pytest.mark.parametrize("geometry, levels", CASES, ids=lambda v: v if isinstance(v, str) else "-".join(v))
def test_temporary_radius_matches_reference(geometry, levels):
    p, fast, ri, disp = solved(geometry, levels)
    assert fast.status == 0
    assert abs(float((fast.x - ri) / ri)) <= 1e-10
    assert abs(float((fast.displacement - disp) / disp)) <= 1e-8
    # the error estimate is an honest bound on the actual error, within a factor of 100
    assert abs(float(fast.x - ri)) <= 100 * fast.error + 1e-15 * fast.x


@pytest.mark.parametrize("quadrature", ["tanhsinh", "quad"])
@pytest.mark.parametrize("geometry", ["cylinder", "ball"])
def test_other_quadratures_at_defaults(geometry, quadrature):
    """The adaptive library routine meets rtol too; the naive loop is accurate here (thick boundary layer)."""
    p, fast, ri, disp = solved(geometry, "defaults")
    res = temporary_radius_result(geometry, quadrature=quadrature, rtol=1e-10, **p)
    assert res.status == 0
    assert abs(float((res.x - ri) / ri)) <= 1e-10


def test_tanhsinh_at_a_thin_boundary_layer():
    """σ0 = 1e6: tanhsinh on the constructed panels agrees with the reference."""
    p = default_point("cylinder") | {"sigma0": 1e6}
    res = temporary_radius_result("cylinder", quadrature="tanhsinh", **p)
    fast = temporary_radius_result("cylinder", **p)
    ri, disp = reference.temporary_radius("cylinder", guess=float(fast.displacement), **p)
    assert res.status == 0 and fast.status == 0
    assert abs(float((res.displacement - disp) / disp)) <= 1e-8
    assert abs(float((fast.displacement - disp) / disp)) <= 1e-8


@pytest.mark.parametrize("geometry, change", [
    ("cylinder", {"T": 11.4, "sigma0": 19931.65, "Rbar_i": 0.0971}),
    ("cylinder", {"T": 89.9, "sigma0": 16746.5, "Rbar_i": 0.03784}),
    ("ball", {"sigma0": 3e4}),
])
def test_tanhsinh_estimate_bounds_its_error_where_the_panels_stop_at_the_layer_cut_off(geometry, change):
    """The panels end where the light's tail is below rtol/60 of the integral; tanhsinh's estimate left that
    tail out and was 50–515× below the actual error of ri at rtol 1e-6 at these points (worst of 300 random
    ones), while the Gauss–Legendre rule on the same panels counted it."""
    p = default_point(geometry) | change
    res = temporary_radius_result(geometry, quadrature="tanhsinh", rtol=1e-6, **p)
    ri, _ = reference.temporary_radius(geometry, guess=float(res.displacement), **p)
    assert res.status == 0
    assert abs(float(res.x) - float(ri)) <= float(res.error) <= 10 * 1e-6 * float(ri)


def test_naive_loop_fails_silently_at_a_thin_boundary_layer():
    """The baseline's known failure (why the panels are placed by construction):
    at σ0 (Ro − Ri) ≈ 1e5 quad misses the layer and returns ri ≈ Ri with status 0."""
    p = default_point("cylinder") | {"sigma0": 1e7}
    naive = temporary_radius_result("cylinder", quadrature="quad", rtol=None, **p)
    fast = temporary_radius_result("cylinder", **p)
    ri, disp = reference.temporary_radius("cylinder", guess=float(fast.displacement), **p)
    assert abs(float((fast.displacement - disp) / disp)) <= 1e-8
    assert naive.status == 0 and abs(float((naive.displacement - disp) / disp)) > 0.5


@pytest.mark.parametrize("geometry, sigma0, nodes", [("cylinder", 1e5, 5), ("ball", 1e7, 4)])
def test_too_few_nodes_are_corrected_by_the_finer_rule_and_the_error_bounds_it(geometry, sigma0, nodes):
    """With fewer nodes than rtol asks the n-point rule alone misses rtol; Newton's last step takes the
    finer rule's correction (root_search.newton), so ri still meets it — and the estimate, which is the
    coarser rule's, bounds the actual error (against the 34-digit mpmath solution)."""
    p = default_point(geometry) | {"sigma0": sigma0}
    res = temporary_radius_result(geometry, rtol=1e-10, nodes=nodes, **p)
    ri_ref = float(reference.temporary_radius(geometry, guess=float(res.displacement), **p)[0])
    actual = abs(float(res.x) - ri_ref)
    assert actual <= 1e-10 * ri_ref
    assert actual <= float(res.error)


def test_newton_s_reported_error_bounds_its_error_where_it_dominates():
    """A ball wall of 5e-10 m irradiated far out: every rule gives the same ri (the quadrature is exact to
    rounding), and the error is Newton's last step's, which its prediction C Δv² put 1 % too low (2.41e-12
    against 2.43e-12 relative, against the reference); the reported error has a margin of 2 on it."""
    p = {"Ri": 0.0027210872636895937, "Ro": 0.002721087755122343, "Rbar_i": 0.6099345963156686,
         "sigma0": 2468.6674502600977, "T": 2.7766839313246376, "mu2": 2885348.6436725287, "mu1": 1e6, "A": 2e-5,
         "power": 13526.014522599919}
    res = temporary_radius_result("ball", **p)
    ri, _ = reference.temporary_radius("ball", guess=float(res.displacement), **p)
    assert res.status == 0
    assert 1e-12 * float(ri) < abs(float(res.x) - float(ri)) <= float(res.error) <= 1e-10 * float(ri)
