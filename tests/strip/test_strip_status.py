"""The strip's status contract (lasmp.strip.result.flag_inaccurate), as the hollow bodies' −5.

Status 0 only where the estimate is within 10 rtol of the curvature and of the mid-surface
stretch, save a curvature that is zero within its estimate (a flat or symmetric strip).  Before,
a curvature within 100 times the rounding bound passed as flat: status 0 with a curvature 0.26 %
off at rtol 1e-8 (μ2/μ1 = 2.7e28, the error within its estimate, against lasmp.strip.reference),
and a recovered curvature whose estimate, with the temporary shape's added, was 4 % of it.
"""

import numpy as np
import pytest

from lasmp.strip import recovered_shape_result, temporary_shape, temporary_shape_result

#: the strip of lasmp's defaults (SI units), as tests/strip/conftest.py
DEFAULT_STRIP = dict(stretch=1.5, H=1e-3, I0=1000.0, sigma0=5000.0, A=2e-5, T=600.0, mu1=1e6, mu2=5e6)

#: μ2/μ1 = 2.7e28 in a thin layer: the curvature, 1.81e-24 1/m, rests on rounding to ~2 %
STIFF = dict(stretch=5349.216502651018, H=1.58802405804663e-07, mu1=3.103438886163085e-144,
             mu2=8.512275374435507e-116, I0=50.564500927866796, T=0.41987653616025433, A=289945664.2413581,
             sigma0=42705749.22006554)


def contract_holds(res, rtol):
    c, err = np.abs(float(res.curvature)), float(res.error)
    met = float(res.stretch_error) <= 10 * rtol * float(res.stretch_mid) and (err <= 10 * rtol * c or c <= err)
    return met == (int(res.status) == 0)


@pytest.mark.parametrize("rtol", [1e-8, 1e-10])
def test_a_curvature_resting_on_rounding_is_not_converged_to_the_tolerance(rtol):
    res = temporary_shape_result(**STIFF, rtol=rtol)
    c, err = abs(float(res.curvature)), float(res.error)
    assert 10 * rtol * c < err < c  # not zero within its estimate, and not within the tolerance
    assert res.status == -5 and contract_holds(res, rtol)
    with pytest.warns(RuntimeWarning):  # temporary_shape keeps a −5 value, saying so
        assert float(temporary_shape(**STIFF, rtol=rtol).curvature) == float(res.curvature)


def test_a_recovered_curvature_beside_the_temporary_shapes_error_is_not_converged_to_the_tolerance():
    # a flat temporary strip (α = 1 to the doubles: its curvature known to ~1e-12 1/m, the rounding bound) lit with
    # a cleaving dose of 5e-7 in a layer 1e-4 of the thickness: a curvature of 3.3e-11 1/m, its estimate 4 % of it
    p = dict(DEFAULT_STRIP, T=5e18)
    res = recovered_shape_result(**p, T_recovery=2.5e-8, sigma0_recovery=1e7, face="front", rtol=1e-10)
    assert res.temporary.status == 0 and 1e-9 * abs(float(res.curvature)) < float(res.error) < abs(float(res.curvature))
    assert res.status == -5 and contract_holds(res, 1e-10)


def test_a_symmetric_strip_is_flat_within_its_estimate_and_converged():
    res = temporary_shape_result(**DEFAULT_STRIP, program=[{"face": "front"}, {"face": "back"}], rtol=1e-10)
    assert abs(float(res.curvature)) <= float(res.error)
    assert res.status == 0 and contract_holds(res, 1e-10)


def test_panels_are_halved_until_the_reported_curvature_meets_the_tolerance():
    """The refinement tests what the result reports: at T = 21363 s the default strip's k met the tolerance but its
    curvature's estimate, with e's error in it, was 1.002e-9 of it at rtol 1e-10 — status −5 once the contract was
    on the reported values, until the panels were halved for it too."""
    res = temporary_shape_result(**dict(DEFAULT_STRIP, T=21363.12749758), rtol=1e-10)
    assert res.status == 0 and float(res.error) <= 1e-9 * abs(float(res.curvature))
