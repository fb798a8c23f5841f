"""Scenes: validation, naming, serialisation and one inflation run per option value."""

import ast
import json
from pathlib import Path

import numpy as np
import pytest

from lasmp.inflation import alpha_profile, temporary_radius, temporary_radius_result
from lasmp.params.inflation import defaults
from lasmp.scene import OPTIONS, Scene


def test_misspelt_option_suggests_name():
    with pytest.raises(ValueError, match="did you mean 'attenuation'"):
        Scene({"attenuaton": "none"})


def test_bad_value_lists_allowed():
    with pytest.raises(ValueError) as err:
        Scene({"attenuation": "fog"})
    assert "'beer_lambert'" in str(err.value) and "'none'" in str(err.value)


def test_light_reactive_takes_a_list_stored_in_one_order():
    s = Scene({"light_reactive": ["bars", "folds"]})
    assert s["light_reactive"] == ("folds", "bars") == Scene({"light_reactive": ("folds", "bars")})["light_reactive"]
    assert s == Scene({"light_reactive": ["folds", "bars"]}) and hash(s) == hash(Scene(s.to_dict()))
    assert Scene.from_json(s.to_json()) == s and s.name == "light_reactive=folds+bars"
    assert Scene({"light_reactive": ["folds"]}) == Scene() and Scene({"light_reactive": ["folds"]})["light_reactive"] == "folds"


@pytest.mark.parametrize("value, message", [
    ([], r"'light_reactive' = \[\] is empty; give one or more of 'folds', 'bars', 'bending'"),
    (["folds", "bar"], r"'bar' is not allowed \(did you mean 'bars'\?\); allowed values: 'folds', 'bars', 'bending'"),
    (["folds", "folds"], r"repeats a value"),
    ("fold", r"'fold' is not allowed \(did you mean 'folds'\?\)"),
])
def test_light_reactive_bad_values(value, message):
    with pytest.raises(ValueError, match=message):
        Scene({"light_reactive": value})


def test_named_scenes_and_identity():
    assert Scene.named("general") == Scene({}) == Scene()
    assert Scene.named("simple") == Scene({"photochemistry": "saturated"})
    assert Scene.named("simple").name == "simple"
    assert len({Scene(), Scene.named("general"), Scene.named("simple")}) == 2
    s = Scene({"attenuation": "none", "photochemistry": "kinetics"})
    assert Scene.from_json(s.to_json()) == s and hash(Scene(s.to_dict())) == hash(s)
    assert json.loads(s.to_json())["attenuation"] == "none"
    with pytest.raises(ValueError, match="did you mean 'simple'"):
        Scene.named("simpl")


def test_model_and_scene_agree():
    for model in ("general", "simple"):
        assert temporary_radius("cylinder", model=model) == temporary_radius("cylinder", scene=model)


@pytest.mark.parametrize("geometry, source", [("cylinder", "point"), ("ball", "line")])
def test_source_must_fit_geometry(geometry, source):
    with pytest.raises(ValueError, match="does not fit geometry"):
        temporary_radius(geometry, scene={"light_source": source})


# --- one test per option value (as PyBaMM's integration tests per option) -----------------


@pytest.mark.parametrize(
    "geometry, value",
    [(g, v) for g in ("cylinder", "ball") for v in ("central", "none")] + [("cylinder", "line"), ("ball", "point")],
)
def test_light_source(geometry, value):
    res = temporary_radius_result(geometry, scene={"light_source": value})
    assert res.status == 0
    Ri = defaults(geometry)["Ri"]
    if value == "none":  # no light, no second network: the body springs back exactly
        assert res.x == Ri and res.displacement == 0.0
    else:  # the explicit source equals the geometry's central one
        assert res.x == temporary_radius_result(geometry).x


@pytest.mark.parametrize("value", ["beer_lambert", "none"])
def test_attenuation(value):
    res = temporary_radius_result("cylinder", scene={"attenuation": value})
    assert res.status == 0
    if value == "none":
        # transparent = Beer–Lambert with σ0 = 0, and sigma0 is never required
        assert res.x == pytest.approx(float(temporary_radius("cylinder", sigma0=0.0)), rel=1e-12, abs=0)
        a = alpha_profile("cylinder", np.array([0.0, 1.0]), scene={"attenuation": "none"})
        assert a[1] < a[0] and a[1] > 0.5  # only the 1/R̄ spreading of the line source
    else:
        assert res.x == temporary_radius("cylinder")


@pytest.mark.parametrize("value", ["closed_form", "kinetics", "saturated", "none"])
def test_photochemistry(value):
    res = temporary_radius_result("ball", scene={"photochemistry": value})
    assert res.status == 0
    if value == "none":  # the null law: no second network, the body springs back exactly, nothing evaluated
        assert res.x == defaults("ball")["Ri"] and res.displacement == 0.0 and res.neval == 0 and res.nfev == 0
        assert np.all(alpha_profile("ball", np.linspace(0, 1, 5), scene={"photochemistry": value}) == 0.0)
    elif value == "kinetics":  # default schedule (one formation phase of T) = closed form
        assert res.x == pytest.approx(float(temporary_radius("ball")), rel=1e-11, abs=0)
    elif value == "saturated":
        assert res.x == temporary_radius("ball", model="simple")
    else:
        assert res.x == temporary_radius("ball")


@pytest.mark.parametrize("value", ["folds", "bars", "bending", ("folds", "bars", "bending")])
def test_light_reactive(value):
    """The origami family is accepted by the scene and ignored by inflation."""
    s = Scene({"light_reactive": value})
    assert s["light_reactive"] == value
    assert temporary_radius("cylinder", scene=s) == temporary_radius("cylinder")


def test_inactive_parameters_never_required():
    # simple: no light at all, so even nonsense-free absence of sigma0/A/T/power is fine,
    # and given values are validated but have no effect.
    a = temporary_radius("ball", model="simple")
    b = temporary_radius("ball", model="simple", sigma0=1e6, T=1.0, A=0.0, power=0.0)
    assert a == b
    with pytest.raises(ValueError, match="'sigma0'"):
        temporary_radius("ball", model="simple", sigma0=-1.0)


def option_values_tested_with_their_plugins() -> dict[str, set[str]]:
    """Option values whose integration test lives with their plug-in's own test module.

    Such a module (anywhere under tests/) declares them at top level as
    ``SCENE_OPTION_TESTS = {"option": ("value", ...)}`` and defines ``test_scene_option``, the
    integration test; it is read here as text (ast), not imported.  So a new effect member is
    its module plus its test module, with nothing to edit here.
    """
    out: dict[str, set[str]] = {}
    for path in sorted(Path(__file__).parent.rglob("test_*.py")):
        tree = ast.parse(path.read_text(encoding="utf-8"))
        declared = [node.value for node in tree.body if isinstance(node, ast.Assign)
                    and any(isinstance(t, ast.Name) and t.id == "SCENE_OPTION_TESTS" for t in node.targets)]
        if not declared:
            continue
        functions = {node.name for node in tree.body if isinstance(node, ast.FunctionDef)}
        assert "test_scene_option" in functions, f"{path} declares SCENE_OPTION_TESTS but has no test_scene_option"
        for option, values in ast.literal_eval(declared[0]).items():
            out.setdefault(option, set()).update(values)
    return out


def test_every_option_has_a_test():
    tested = {
        "light_source": {"central", "line", "point", "none"},
        "attenuation": {"beer_lambert", "none"},
        "photochemistry": {"closed_form", "kinetics", "saturated", "none"},
        "light_reactive": {"folds", "bars", "bending"},
    }
    for option, values in option_values_tested_with_their_plugins().items():
        tested.setdefault(option, set()).update(values)
    assert {k: set(v) for k, v in OPTIONS.items()} == tested


def test_kinetics_default_schedule_follows_array_T():
    T = np.array([1.0, 60.0, 600.0, 1e5])
    a = temporary_radius("ball", scene={"photochemistry": "kinetics"}, T=T)
    b = temporary_radius("ball", T=T)
    assert a.shape == (4,) and np.allclose(a, b, rtol=1e-11, atol=0)


def test_a_scene_that_is_not_json_is_named():
    with pytest.raises(ValueError, match=r"scene '\{bad' is not valid JSON"):
        Scene.coerce("{bad")


def test_a_status_that_is_no_code_is_unknown_not_truncated():
    from lasmp.status import describe

    assert describe(2.7) == "unknown status 2.7" and describe(float("nan")) == "unknown status nan"
    assert describe(2.0) == describe(2) != describe(2.7)
