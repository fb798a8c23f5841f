"""Photo-doses that overflow are refused, and a non-finite network never passes for no network.

Before: T = 1e306 made the dose A·T·I = inf, α = inf/inf = NaN, and the root search took the NaN
network for none — ri = Ri, status 0, error 0 (the saturated answer is 0.0721 m).  The coupled
extinction stalled in solve_ivp on such a dose, the current recovery light raised RuntimeError.
"""

import numpy as np
import pytest

from lasmp.inflation import (
    alpha_profile,
    pressure_difference,
    recovered_radius_result,
    temporary_radius_result,
)
from lasmp.inflation.blocks import BLOCK
from lasmp.photochem import MAX_DOSE, check_doses, closed_form


@pytest.mark.parametrize("geometry", ["cylinder", "ball"])
def test_overflowing_dose_is_refused_naming_the_parameters(geometry):
    with pytest.raises(ValueError, match=r"photo-dose .* closed_form law is inf .*A = 1000, T = 1e\+306.*"
                                         r"at most 1e\+100 is allowed"):
        temporary_radius_result(geometry, T=1e306, A=1e3)


def test_the_point_is_named_with_its_index_in_a_blocked_call():
    T = np.full(BLOCK + 10, 600.0)
    T[BLOCK + 3] = 1e306  # in the second block: refused before the first is solved
    with pytest.raises(ValueError, match=rf"at index \({BLOCK + 3},\)"):
        temporary_radius_result("cylinder", T=T)


@pytest.mark.parametrize("call", [
    lambda: temporary_radius_result("cylinder", scene={"attenuation": "coupled"}, A=1e305),  # (stalled)
    lambda: temporary_radius_result("ball", A=1e305, quadrature="tanhsinh"),
    lambda: temporary_radius_result("cylinder", scene={"photochemistry": "kinetics"}, A=1e305),
    lambda: alpha_profile("cylinder", [0.0, 0.5, 1.0], A=1e305),  # (was [nan, 1, 1])
    lambda: pressure_difference("ball", 0.05, A=1e305),  # (was nan)
])
def test_every_solver_refuses_it(call):
    with pytest.raises(ValueError, match="photo-dose"):
        call()


def test_a_programme_stage_is_named():
    with pytest.raises(ValueError, match=r"program stage 2: the photo-dose .* T = 1e\+306"):
        temporary_radius_result("cylinder", program=[{"Rbar_i": 0.09, "T": 600.0}, {"Rbar_i": 0.06, "T": 1e306}])


@pytest.mark.parametrize("light", [{"B": 1e305}, {"power_recovery": 1e306}])
def test_the_recovery_light_dose_is_refused(light):
    # (the current light's integration raised RuntimeError: overflow in solve_ivp's first step)
    with pytest.raises(ValueError, match=r"photo-dose .* recovery light .*exp\(−dose\)"):
        recovered_radius_result("cylinder", scene={"recovery_light": "current"}, T_recovery=600.0, **light)


def test_a_huge_but_allowed_dose_is_the_saturated_answer():
    # α = d/(1 + d) is 1 in double precision for d ≥ 1e17: the general solution is then the simple one
    general = temporary_radius_result("cylinder", T=1e90, A=1.0, sigma0=0.0)
    simple = temporary_radius_result("cylinder", model="simple")
    assert general.status == 0
    assert general.x == pytest.approx(simple.x, rel=1e-9, abs=0)


def test_only_points_whose_own_dose_overflows_are_refused():
    # the largest exposure and the largest intensity overflow together, but they are not one point's
    exposure, intensity = np.array([1e95, 1e-3]), np.array([1e-3, 1e95])
    check_doses("a test", [exposure], intensity, {})  # zipped: 1e92 each, allowed
    A = np.array([1e-3, 1e90])
    T = np.array([1e90, 1e-3])
    with pytest.raises(ValueError, match=r"is 1e\+181 at index \(1, 0\) \(A = 1e\+90, T = 1e\+90\)"):
        check_doses("a test", [A[:, None] * T[None, :]], np.array([[10.0]]), {"A": A[:, None], "T": T[None, :]})
    assert MAX_DOSE == 1e100


@pytest.mark.parametrize("quadrature", ["gauss_legendre", "tanhsinh"])
def test_a_nan_network_fails_with_status_minus_3(quadrature, monkeypatch):
    # a law (a plug-in) that returns NaN: the point fails, it does not become ri = Ri with status 0
    monkeypatch.setattr(closed_form.ClosedForm, "extent", lambda self, intensity, params: np.full(np.shape(intensity), np.nan))
    res = temporary_radius_result("cylinder", T=[1.0, 600.0], quadrature=quadrature)
    assert np.all(res.status == -3)
    assert np.all(np.isnan(res.x))
