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


def test_flag_inaccurate_on_each_side_of_the_tolerance():
    """flag_inaccurate's contract on numbers exact in binary: rtol = 2⁻¹⁰, so 10 rtol = 10/1024 and, on a
    stretch of 2, 10 rtol λ = 5/256 = 0.01953125 (no rounding in either the test or the code).  A value *at*
    10 rtol is within it ("exceeds"); either estimate alone makes −5; a curvature zero within its
    estimate, |κ| = error, is flat; a negative κ is judged on |κ|; a point that did not converge keeps its status."""
    from lasmp.strip.result import flag_inaccurate

    rtol = 2.0**-10
    #                  status, curvature, error,    stretch, stretch_error, expected
    cases = np.array([(0, 1.0, 0.0, 2.0, 0.01953125, 0),  # stretch's estimate at 10 rtol λ
                      (0, 1.0, 0.0, 2.0, 0.02, -5),  # ... above it, the curvature's fine
                      (0, 1.0, 0.0, 2.0, 0.01, 0),  # ... below it (0.01 > 10 rtol/λ = 0.0049: on λ, not 1/λ)
                      (0, -1.0, 10.0 / 1024, 2.0, 0.0, 0),  # curvature's estimate at 10 rtol |κ|
                      (0, -1.0, 0.01, 2.0, 0.0, -5),  # ... above it, κ < 0
                      (0, rtol, rtol, 2.0, 0.0, 0),  # |κ| = error: zero within its estimate, flat
                      (-2, 1.0, 0.01, 2.0, 0.02, -2),  # not converged: not a −5
                      (-3, 1.0, 0.0, 2.0, 0.0, -3)])
    status = cases[:, 0].astype(int)
    flag_inaccurate(status, *cases[:, 1:5].T, rtol)
    assert status.tolist() == cases[:, 5].astype(int).tolist()
    # a recovered curvature is judged on the temporary one's size |κ_T| (here κ_T = −105 1/m), not its own
    small = dict(curvature=np.array([2.0**-30]), error=np.array([2.0**-31]), stretch=np.array([2.0]),
                 stretch_error=np.array([0.0]), rtol=rtol)
    on_own, on_temporary = np.array([0]), np.array([0])
    flag_inaccurate(on_own, **small)  # error 2⁻³¹ > 10 rtol 2⁻³⁰ ≈ 9.1e-12
    flag_inaccurate(on_temporary, **small, scale=np.array([-105.0]))  # 2⁻³¹ < 10 rtol · 105 ≈ 1.03
    assert on_own.tolist() == [-5] and on_temporary.tolist() == [0]


def test_the_strips_codes_are_the_projects():
    """The strip's codes are the status table's (0, −2, −3, −5: lasmp.strip.result), −2 and −3 with its messages;
    ``success`` is status 0."""
    from lasmp import status
    from lasmp.strip.result import STATUS

    assert set(STATUS) == {0, -2, -3, -5}
    assert STATUS[-2] == status.describe(-2) and STATUS[-3] == status.describe(-3)
    res = temporary_shape_result(**dict(DEFAULT_STRIP, T=[600.0, 1200.0]))
    assert res.status.tolist() == [0, 0] and res.success.tolist() == [True, True]
    failed = temporary_shape_result(**DEFAULT_STRIP, maxiter=1)
    assert failed.status == -2 and not failed.success
