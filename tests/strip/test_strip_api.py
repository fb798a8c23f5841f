"""The strip's public API: broadcasting, bad input, the scene's options, the plug-in registrations."""

import inspect

import numpy as np
import pytest

from lasmp.geometries import GEOMETRIES
from lasmp.params.vocabulary import parameters
from lasmp.strip import STATUS, temporary_shape, temporary_shape_result

#: the face source's integration test is test_scene_option below (tests/test_scene.py collects it)
SCENE_OPTION_TESTS = {"light_source": ("face",)}


def test_scene_option():
    """``light_source: face`` is the strip's ``central``; it fits the strip only; ``none`` leaves it flat."""
    face = temporary_shape_result(scene={"light_source": "face"})
    assert face.status == 0 and face.curvature > 0
    assert face.curvature == temporary_shape_result(scene={"light_source": "central"}).curvature
    assert temporary_shape_result(scene={"light_source": "none"}).curvature == 0.0
    from lasmp.inflation import temporary_radius

    with pytest.raises(ValueError, match="'face' does not fit geometry 'cylinder'"):
        temporary_radius("cylinder", scene={"light_source": "face"})
    with pytest.raises(ValueError, match="'line' does not fit geometry 'strip'"):
        temporary_shape_result(scene={"light_source": "line"})


def test_signature_shows_the_vocabulary_defaults():
    sig = inspect.signature(temporary_shape)
    defaults = {n: p.default for n, p in sig.parameters.items()}
    expected = {"stretch": 1.5, "H": 1e-3, "I0": 1000.0, "sigma0": 5000.0, "A": 2e-5, "T": 600.0, "mu1": 1e6,
                "mu2": 5e6, "mode": "plane_strain", "rtol": 1e-10, "scene": None}
    assert {n: defaults[n] for n in expected} == expected


def test_registered_as_a_geometry_with_its_vocabulary():
    strip = GEOMETRIES["strip"]
    assert strip.family == "strip" and strip.central_source == "face"
    names = parameters("strip")
    assert {"stretch", "H", "I0", "mu1", "mu2", "sigma0", "A", "T", "B"} <= set(names)
    assert "Ri" not in names and "power" not in names
    assert names["H"].units == "m" and names["I0"].units == "W m-2"


def test_broadcasting_and_shapes():
    T = np.array([60.0, 600.0, 6000.0])[:, None]
    H = np.array([5e-4, 1e-3])
    res = temporary_shape_result(T=T, H=H)
    for field in ("curvature", "angle_per_length", "stretch_mid", "stretch_front", "stretch_back", "thickness",
                  "status", "error", "stretch_error", "nit", "neval"):
        assert getattr(res, field).shape == (3, 2), field
    assert np.all(res.status == 0)
    one = temporary_shape_result(T=6000.0, H=5e-4)
    assert res.curvature[2, 0] == pytest.approx(float(one.curvature), rel=1e-13, abs=0)
    shape = temporary_shape(T=T, H=H)
    assert np.array_equal(shape.curvature, res.curvature) and np.array_equal(shape.thickness, res.thickness)
    assert temporary_shape().curvature.shape == ()


def test_curvature_scales_with_thickness():
    """At fixed σ0 H, the shape is the same up to the scale H: curvature · H is a function of σ0 H alone."""
    H = np.array([1e-4, 1e-3, 1e-2])
    res = temporary_shape_result(H=H, sigma0=5.0 / H)
    assert np.allclose(res.curvature * H, res.curvature[1] * H[1], rtol=1e-12, atol=0)
    assert np.allclose(res.stretch_mid, res.stretch_mid[1], rtol=1e-14, atol=0)


def test_kinetics_with_its_default_schedule_is_the_closed_form():
    a = temporary_shape_result(scene={"photochemistry": "kinetics"})
    b = temporary_shape_result()
    assert float(a.curvature) == pytest.approx(float(b.curvature), rel=1e-10, abs=0)


def test_cleavage_during_irradiation_lowers_the_curvature():
    a = temporary_shape_result(scene={"photochemistry": "kinetics"}, B=1e-6,
                               schedule=[{"duration": 600.0, "regime": "both"}])
    b = temporary_shape_result()
    assert a.status == 0 and 0 < a.curvature < b.curvature


@pytest.mark.parametrize("bad, words", [
    ({"H": 0.0}, ["'H' = 0 m", "must be >= 1e-09 m and <= 1e+09 m"]),
    ({"H": -1e-3}, ["'H' = -0.001 m", "must be >= 1e-09 m"]),
    ({"stretch": 0.0}, ["'stretch' = 0", "must be >= 1e-06 and <= 1e+06"]),
    ({"stretch": -1.5}, ["'stretch' = -1.5", "must be >= 1e-06 and <= 1e+06"]),
    ({"I0": -1.0}, ["'I0' = -1 W/m^2", ">= 0"]),
    ({"sigma0": -1.0}, ["'sigma0' = -1 1/m", ">= 0"]),
    ({"mu1": 0.0}, ["'mu1' = 0 Pa", "> 0"]),
    ({"mu2": -1.0}, ["'mu2' = -1 Pa", ">= 0"]),
    ({"T": [1.0, -5.0]}, ["'T' = -5 s (at index (1,))", ">= 0"]),
    ({"A": np.nan}, ["'A' = nan"]),
    ({"mode": "plane_stress"}, ["mode 'plane_stress' is not allowed", "'plane_strain', 'uniaxial'"]),
    ({"mode": "uniaxial"}, ["mode 'uniaxial' is not allowed with a graded extent", "0.923077 at the irradiated face",
                            "sigma0 = 5000 1/m", "allowed: mode 'plane_strain'"]),
    ({"Ri": 0.03}, ["unknown parameter 'Ri'", "known parameters of the strip"]),
    ({"stretchh": 2.0}, ["did you mean 'stretch'"]),
    ({"rtol": 0.5}, ["'rtol' = 0.5", "<= 0.1"]),
    ({"rtol": [1e-5]}, ["'rtol' = [1e-05]", "one number"]),
    ({"maxiter": 0}, ["'maxiter' = 0", "integer >= 1"]),
    ({"scene": {"light_source": "point"}}, ["does not fit geometry 'strip'"]),
    ({"T": [1.0, 2.0], "H": [1e-3, 2e-3, 3e-3]}, ["do not broadcast"]),
])
def test_bad_input_names_parameter_value_and_what_is_allowed(bad, words):
    with pytest.raises(ValueError) as err:
        temporary_shape_result(**bad)
    for w in words:
        assert w in str(err.value), str(err.value)


def test_status_codes_and_nan_on_failure():
    assert set(STATUS) == {0, -2, -3, -5}
    with pytest.warns(RuntimeWarning, match="did not converge"):
        out = temporary_shape(T=[600.0, 6000.0], maxiter=1)
    assert np.all(np.isnan(out.curvature))
    res = temporary_shape_result(T=[600.0, 6000.0], maxiter=1)
    assert np.all(res.status == -2) and not np.any(res.success)


def test_a_named_scene_by_model_as_the_hollow_bodies_take_it():
    from lasmp.strip import recovered_shape_result, temporary_shape_result

    simple = temporary_shape_result(model="simple")  # (α uniform through the thickness: no curl)
    assert simple.stretch_mid == temporary_shape_result(scene="simple").stretch_mid != temporary_shape_result().stretch_mid
    assert temporary_shape_result(model="general").curvature == temporary_shape_result().curvature != 0.0
    assert (recovered_shape_result(T_recovery=600.0, model="simple").stretch_mid
            == recovered_shape_result(T_recovery=600.0, scene="simple").stretch_mid)
    with pytest.raises(ValueError, match="give either model= .* or scene=, not both"):
        temporary_shape_result(model="simple", scene="general")


def test_a_misspelt_recovery_keyword_gets_the_recovery_name_suggested():
    from lasmp.strip import recovered_shape_result

    with pytest.raises(ValueError, match=r"unknown parameter 'sigma0_recovry' \(did you mean 'sigma0_recovery'\?\).*"
                                         r"for recovered_shape_result, T_recovery, sigma0_recovery, I0_recovery"):
        recovered_shape_result(T_recovery=1.0, sigma0_recovry=1.0)
    with pytest.raises(ValueError, match=r"parameter 'sigma0_recovery' is the recovery light's: a temporary shape "
                                         r"does not read it \(recovered_shape_result does\)"):
        temporary_shape_result(sigma0_recovery=1.0)


def test_the_uniaxial_refusal_names_only_the_light_there_is():
    from lasmp.strip import recovered_shape_result

    # saturated programming has no light to name, only the cleaving light: no '(; ' left over
    with pytest.raises(ValueError, match=r"back face \(cleaving light I0_recovery = 1000 W/m\^2, "):
        recovered_shape_result(T_recovery=600.0, mode="uniaxial", model="simple")


def test_a_date_or_a_flag_in_a_list_is_no_number():
    # numpy read a duration as its count and True in a list as 1.0: solved for as a time and a stretch
    with pytest.raises(ValueError, match=r"parameter 'T' = .* is not a number or an array of numbers"):
        temporary_shape_result(T=np.timedelta64(600, "s"))
    with pytest.raises(ValueError, match=r"parameter 'stretch' = \[1.5, True\] is not a number or an array of numbers"):
        temporary_shape_result(stretch=[1.5, True])


def test_maxiter_as_no_number_and_model_as_a_mapping_are_refused():
    with pytest.raises(ValueError, match=r"parameter 'maxiter' = 'three' is out of range: must be an integer >= 1"):
        temporary_shape_result(maxiter="three")
    with pytest.raises(ValueError, match=r"parameter 'maxiter' = b'3' is out of range: must be an integer >= 1"):
        temporary_shape_result(maxiter=b"3")
    with pytest.raises(ValueError, match=r"model \{'photochemistry': 'saturated'\} is not allowed"):
        temporary_shape_result(model={"photochemistry": "saturated"})
