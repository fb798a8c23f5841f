"""The strip refuses a photo-dose beyond 1e100, as the hollow bodies do (tests/inflation/test_doses.py).

Before: I0 = 1e308 with T = 1e300 overflowed the dose A·T·I0 at the nodes; α was NaN and the point
failed with status −3 and overflow warnings.  A recovery light of B·T_rec·I0_rec = inf gave the
right answer (all cleaved), also under overflow warnings.
"""

import numpy as np
import pytest

from lasmp.strip import recovered_shape_result, temporary_shape_result


def test_an_overflowing_dose_is_refused_naming_the_parameters():
    with pytest.raises(ValueError, match=r"photo-dose .* closed_form law is inf \(A = 2e-05, T = 1e\+300, "
                                         r"I0 = 1e\+308\): at most 1e\+100 is allowed"):
        temporary_shape_result(I0=1e308, T=1e300)


def test_the_point_is_named_by_its_index_in_the_call():
    # the flat arrays are the call's broadcast (2, 2): the index is the call's, not the flattened one
    with pytest.raises(ValueError, match=r"is 1\.2e\+298 at index \(0, 1\) \(A = 2e-05, T = 600, I0 = 1e\+300\)"):
        temporary_shape_result(I0=[1e3, 1e300], T=[[600.0], [1e-3]])


def test_the_kinetics_law_is_refused_too():
    with pytest.raises(ValueError, match=r"photo-dose .* kinetics law"):
        temporary_shape_result(I0=1e200, T=1e200, scene={"photochemistry": "kinetics"})


def test_a_programme_stage_is_named():
    with pytest.raises(ValueError, match=r"program stage 2: the photo-dose .* T = 1e\+300, I0 = 1e\+10"):
        temporary_shape_result(program=[{"stretch": 1.3, "T": 1e4}, {"stretch": 1.6, "face": "back", "T": 1e300,
                                                                      "I0": 1e10}])


@pytest.mark.parametrize("light", [{"I0_recovery": 1e300}, {"B": 1e200}])
def test_the_recovery_light_dose_is_refused(light):
    with pytest.raises(ValueError, match=r"photo-dose .* recovery light .*exp\(−dose\)"):
        recovered_shape_result(T_recovery=1e300, **light)


def test_no_light_and_a_law_without_light_take_no_dose():
    for scene in ({"light_source": "none"}, {"photochemistry": "saturated"}):
        assert temporary_shape_result(I0=1e300, T=1e300, scene=scene).status == 0


def test_a_huge_but_allowed_dose_is_the_saturated_answer():
    # α = d/(1 + d) is 1 in double precision from d = 1e17 on; without attenuation α is uniform, the
    # strip flat, and its stretch is that of the saturated law (α ≡ 1), a separate code path
    general = temporary_shape_result(T=1e90, A=1.0, I0=1.0, sigma0=0.0)
    saturated = temporary_shape_result(scene={"photochemistry": "saturated"})
    assert general.status == 0 and saturated.status == 0
    assert general.curvature == 0.0
    assert general.stretch_mid == pytest.approx(saturated.stretch_mid, rel=1e-13, abs=0)
    assert np.isfinite(general.error)
