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


def test_the_ball_at_the_far_corner_is_flagged_not_passed():
    # R̄i/Ri = Ro/Ri = 1e18 with the light: the quadrature cannot resolve the layer against the wall, and
    # the point is flagged −5 (the 80-digit reference: 3.3 m is 100 % off), never given status 0
    res = temporary_radius_result("ball", Ri=LO, Ro=HI, Rbar_i=HI)
    assert res.status == -5
