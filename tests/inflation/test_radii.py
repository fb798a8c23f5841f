"""The radii a hollow body may have (LENGTH_RANGE), checked at the corners of the box.

Inside [1e-9 m, 1e9 m] every ratio R̄i/Ri and Ro/Ri up to 1e18 is allowed; the temporary radius
there is checked against references that could disagree: the simple model (α = 1) against a
60-digit bisection of its closed form, the general model against the mpmath reference
(lasmp.reference, its own quadrature and root search).  Outside the box results with status 0
were wrong (ri = Ri at R̄i = 1e120 m, the ball 100 % off at R̄i/Ri = Ro/Ri = 1e24), so it is refused
(tests/inflation/test_api.py).
"""

import numpy as np
import pytest

from lasmp import reference
from lasmp.inflation import temporary_radius_result
from lasmp.params.inflation import defaults
from lasmp.inflation.quadrature import GEOMETRIC_RATIO
from lasmp.params.vocabulary import LENGTH_RANGE

LO, HI = LENGTH_RANGE
K = {"cylinder": 2, "ball": 3}

#: (Ri, Ro, R̄i): thin and thick walls, irradiated at Ri and far out, at both ends of the box
CORNERS = [
    (LO, 2 * LO, 3 * LO), (LO, 2 * LO, HI), (LO, HI, 3 * LO), (LO, HI, HI), (LO, LO * (1 + 1e-9), HI),
    (HI / 4, HI / 2, 3 * HI / 4), (HI / 4, HI, HI),
]


def test_the_box_is_what_the_vocabulary_declares():
    assert LENGTH_RANGE == (1e-9, 1e9)
    for geometry in K:
        with pytest.raises(ValueError, match=r"parameter 'Ri' = 1e-10 m is out of range: must be >= 1e-09 m"):
            temporary_radius_result(geometry, Ri=1e-10, Ro=1e-9, Rbar_i=2e-9)


@pytest.mark.parametrize("geometry", K)
@pytest.mark.parametrize("Ri, Ro, Rbar_i", CORNERS)
def test_the_simple_model_at_the_corners_against_its_closed_form(geometry, Ri, Ro, Rbar_i, uniform_root):
    res = temporary_radius_result(geometry, model="simple", Ri=Ri, Ro=Ro, Rbar_i=Rbar_i)
    ref = uniform_root(K[geometry], Ri, Ro, Rbar_i, 1e6, 5e6)
    actual = abs(float(res.x) - ref)
    assert res.status == 0
    assert actual <= 1e-10 * ref  # the call's rtol
    # and the estimate is honest, up to the rounding of ri it does not count (16 ε at the thinnest wall)
    assert actual <= float(res.error) + 32 * np.finfo(float).eps * ref


@pytest.mark.parametrize("geometry, Ri, Ro, Rbar_i, dps", [
    ("cylinder", LO, 2 * LO, HI, 40), ("cylinder", LO, HI, HI, 30),
    ("ball", LO, 2 * LO, HI, 40), ("ball", LO, HI, 3 * LO, 40),
])
def test_the_general_model_at_the_corners_against_the_reference(geometry, Ri, Ro, Rbar_i, dps):
    radii = dict(Ri=Ri, Ro=Ro, Rbar_i=Rbar_i)
    res = temporary_radius_result(geometry, **radii)
    p = {k: v for k, v in defaults(geometry).items() if k in ("mu1", "mu2", "sigma0", "A", "power", "T")}
    ref = float(reference.temporary_radius(geometry, dps=dps, guess=float(res.x) - Ri, **p, **radii)[0])
    assert res.status == 0
    assert abs(float(res.x) - ref) <= 1e-10 * ref


@pytest.mark.parametrize("geometry", ["cylinder", "ball"])
def test_the_far_corner_against_the_reference(geometry):
    # R̄i/Ri = Ro/Ri = 1e18 with the light.  The kernel's grading was capped at 80 panels, which stopped 5e-32 m
    # below R̄i: one panel spanned the kernel's structure and the ball came out 3.3 m (status −5, estimate 0.09 m)
    # against the reference's 11736.3 m.  Now the grading reaches the end (MAX_KERNEL_PANELS)
    from lasmp.inflation.quadrature import MAX_KERNEL_PANELS, depth_breakpoints
    from lasmp.inflation.kinematics import singularity_distance

    radii = dict(Ri=LO, Ro=HI, Rbar_i=HI)
    res = temporary_radius_result(geometry, **radii)
    p = {k: v for k, v in defaults(geometry).items() if k in ("mu1", "mu2", "sigma0", "A", "power", "T")}
    ref = float(reference.temporary_radius(geometry, dps=34, guess=float(res.x) - LO, **p, **radii)[0])
    assert res.status == 0
    assert abs(float(res.x) - ref) <= min(float(res.error), 1e-10 * ref)
    # the grading's last panel ends at the wall: the cap is not what stops it anywhere in LENGTH_RANGE
    k = 3 if geometry == "ball" else 2
    delta = float(singularity_distance(k, LO, HI))
    wall = (HI**k + HI**k - LO**k) ** (1 / k) - HI
    assert delta * GEOMETRIC_RATIO ** MAX_KERNEL_PANELS > wall
    breaks = depth_breakpoints(k, np.array([LO]), np.array([HI]), np.array([wall]), 0.0, [])
    assert np.max(np.diff(breaks[0]) / (delta + breaks[0][:-1])) <= GEOMETRIC_RATIO - 1 + 1e-12


@pytest.mark.parametrize("k", [2, 3])
def test_the_singularity_distance_against_mpmath_near_and_far_from_rbar_i_equal_ri(k):
    """δ = R̄i − (R̄i^k − Ri^k)^(1/k), the panels' grading length, to 1e-15 across LENGTH_RANGE: from q = (Ri/R̄i)^k
    alone, R̄i = Ri(1 + 1e-15) gave δ 2e-7 of itself off (1 − q formed from a rounded q); R̄i/Ri = 1e18 needs q
    itself (the difference Ri − R̄i has lost Ri there)."""
    import mpmath

    from lasmp.inflation.kinematics import singularity_distance

    Ri = np.repeat([LO, 0.03, 1.0], 9)
    Rbar_i = Ri * np.tile([1 + 1e-15, 1 + 1e-12, 1 + 1e-6, 1.001, 1.5, 2.0, 1e3, 1e9, 1e18], 3)
    keep = Rbar_i <= HI
    Ri, Rbar_i = Ri[keep], Rbar_i[keep]
    got = singularity_distance(k, Ri, Rbar_i)
    with mpmath.workdps(150):  # R̄i^k − Ri^k at R̄i/Ri = 1e18 needs 54 digits for Ri's part
        exact = [float(mpmath.mpf(b) - (mpmath.mpf(b) ** k - mpmath.mpf(r) ** k) ** (mpmath.mpf(1) / k))
                 for r, b in zip(Ri, Rbar_i)]
    np.testing.assert_allclose(got, exact, rtol=2e-15, atol=0)
    assert singularity_distance(k, 0.03, 0.03) == 0.03  # R̄i = Ri: the branch point at the centre, δ = R̄i
