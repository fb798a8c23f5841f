"""Path controls as strategy objects, the equilibrium result object and the cycle's scene.

The reference numbers were written by the path follower before the controls became
strategy objects (its ``if control == …`` chains, commit c377ff4): each control must
repeat them — increments, Newton iterations and the end state.
"""

import numpy as np
import pytest

from lasmp import status
from lasmp.origami import STATUS_MESSAGES, NodalLoad, build_structure, follow_path, patterns, shape_memory_cycle
from lasmp.origami.assembly import Model
from lasmp.origami.controls import CONTROLS, MGDCM, DisplacementControl, LoadControl, PathControl
from lasmp.origami.equilibrium import EquilibriumResult, equilibrate
from lasmp.scene import Scene

A_HALF, H, MU, AREA = 1.0, 0.2, 1e6, 1e-4  # the von Mises truss of test_mgdcm


def truss(F=5.0):
    nodes = [[-A_HALF, 0, 0], [A_HALF, 0, 0], [0, 0, H]]
    s = build_structure(nodes, [], [(0, 1, 1, 1), (1, 1, 1, 1), (2, 1, 1, 0)], mu=MU, area=AREA,
                        extra_bars=[(0, 2), (1, 2)])
    return Model(s, [NodalLoad([2], [0, 0, -F])])


def test_the_registry_holds_the_three_controls():
    assert tuple(CONTROLS) == ("mgdcm", "load", "displacement")
    assert CONTROLS["mgdcm"] is MGDCM and CONTROLS["load"] is LoadControl
    assert CONTROLS["displacement"] is DisplacementControl
    assert CONTROLS.select(lambda c: c.ends_on_load_factor) == ("mgdcm", "load")
    with pytest.raises(ValueError, match=r"control 'mgdmc' is not allowed \(did you mean 'mgdcm'\?\)"):
        follow_path(truss(), control="mgdmc")


# F = 5 N is ~9 times the truss's limit load (~0.58 N): ε = 1 lies beyond the snap-through
OLD_TRUSS = {
    "mgdcm": (dict(target=1.0, initial_step=0.05), 0, 32, 67, 1.0, -0.5425655866368347),
    "load": (dict(target=1.0, control="load", initial_step=0.05), 1, 9, 400, 0.11614074707031251,
             -0.08449186018311669),
    "displacement": (dict(target=-0.5, control="displacement", control_dof=8, initial_step=0.02), 0, 26, 51,
                     0.56587555127248, -0.5),
}


@pytest.mark.parametrize("control", OLD_TRUSS)
def test_each_control_repeats_the_old_path_through_the_snap(control):
    kw, st, n, its, lam, z = OLD_TRUSS[control]
    r = follow_path(truss(), **kw)
    assert (r.status, len(r.load_factor), int(r.iterations.sum())) == (st, n, its)
    assert r.load_factor[-1] == pytest.approx(lam, rel=1e-12, abs=0)
    # the end state to the path's Newton tolerance (rtol_displacement = 1e-9): load control ends 0.4 % below the
    # limit load, where the tangent is nearly singular and the host's last digits (numpy's SIMD loops, OpenBLAS's
    # kernel, chosen for the CPU) move z by 1.6e-11 of itself (an AMD EPYC host against the one that wrote it)
    assert r.u[-1][8] == pytest.approx(z, rel=1e-9, abs=0)
    if control == "mgdcm":  # through the limit point: ε falls on the way
        assert np.any(np.diff(r.load_factor) < 0)
    if control == "load":  # load control cannot pass the limit load (ε ≈ 0.12)
        assert "failed" in r.message and r.failed_increment == 9


OLD_CYCLES = {  # (pattern, control): increments, iterations, Σ|x_loaded|, Σ|x_temporary| (m)
    ("bird", "mgdcm"): (20, 113, 0.21899494936611666, 0.19000000000000003),
    ("bird", "load"): (20, 152, 0.21899494936611666, 0.19000000000000003),
    ("beelze", "mgdcm"): (34, 190, 0.24693891043025384, 0.24318857730166957),
    ("beelze", "load"): (20, 174, 0.24693891043025384, 0.24318857730166962),
    ("kresling", "mgdcm"): (38, 193, 3.840873407707771, 4.205669545753243),
    ("kresling", "load"): (20, 110, 3.8408734077077713, 4.205669545753244),
}


@pytest.mark.parametrize("pattern, control", OLD_CYCLES)
def test_each_control_repeats_the_old_cycles(pattern, control):
    n, its, loaded, temporary = OLD_CYCLES[pattern, control]
    r = shape_memory_cycle(getattr(patterns, pattern)(), control=control)
    assert r.ok and (r.n_increments, r.n_iterations) == (n, its)
    assert np.abs(r.nodes_loaded).sum() == pytest.approx(loaded, rel=1e-13, abs=0)
    assert np.abs(r.nodes_temporary).sum() == pytest.approx(temporary, rel=1e-13, abs=0)


def test_a_new_control_is_one_registered_class():
    class HalfLoad(LoadControl):
        """Load control with half the step (a user's strategy)."""

        name = "half_load"

        def predictor(self, dup, dur, h, distance):
            return super().predictor(dup, dur, 0.5 * h, distance)

    CONTROLS.register(HalfLoad)
    try:
        model = truss(F=0.25)  # below the limit load (~0.58 N)
        half = follow_path(model, control="half_load", initial_step=0.2)
        full = follow_path(model, control="load", initial_step=0.1)
        assert half.ok and np.allclose(half.load_factor, full.load_factor, atol=1e-15)
        np.testing.assert_allclose(half.u[-1], full.u[-1], rtol=1e-12)
    finally:
        del CONTROLS._members["half_load"]
    assert isinstance(CONTROLS["mgdcm"](model), PathControl)


def test_displacement_control_needs_a_free_dof():
    with pytest.raises(ValueError, match=r"control_dof 6 must be a free DOF"):
        DisplacementControl(truss(), control_dof=6)


@pytest.mark.parametrize("dof, message", [
    (2.7, r"parameter 'control_dof' = 2.7 is out of range: must be an integer >= 0"),  # (was truncated to 2)
    (True, r"parameter 'control_dof' = True is out of range: must be an integer >= 0"),  # (was DOF 1)
    ([2], r"parameter 'control_dof' = \[2\] is out of range: must be an integer >= 0"),  # (was a TypeError)
])
def test_the_controlled_dof_is_an_integer(dof, message):
    with pytest.raises(ValueError, match=message):
        follow_path(truss(), control="displacement", control_dof=dof, target=-0.01, initial_step=0.005)


def test_a_controlled_dof_needs_displacement_control():
    """control_dof beside a load-factor control was ignored without a word (the path was MGDCM's)."""
    with pytest.raises(ValueError, match=r"control_dof = 8 is given but control = 'mgdcm' follows the load factor"):
        follow_path(truss(), control_dof=8)


@pytest.mark.parametrize("kwargs, message", [
    ({"target": [0.5, 1.0]}, r"parameter 'target' = \[0.5, 1.0\] is not allowed: must be one number"),
    ({"load_factor0": [0.0]}, r"parameter 'load_factor0' = \[0.0\] is not allowed: must be one number"),
])
def test_the_path_ends_are_one_number_each(kwargs, message):
    with pytest.raises(ValueError, match=message):  # (a TypeError in the control's comparison before)
        follow_path(truss(), **kwargs)


def test_counts_given_as_text_are_used_as_checked():
    """"3" passed check_count and reached range() as text (a TypeError); a problem's options keep the checked values."""
    path = follow_path(truss(), max_increments="3", max_iterations="25")
    assert path.status == status.code("origami", "max_increments") and len(path.load_factor) == 4
    assert patterns.bird(max_increments="3").solver_options["max_increments"] == 3


def test_a_problem_is_not_a_model():
    with pytest.raises(ValueError, match=r"model is a OrigamiProblem, not a Model \(an OrigamiProblem: pass "
                                         r"problem.model\(\)\)"):
        follow_path(patterns.bird())
    with pytest.raises(ValueError, match=r"model is a str, not a Model"):
        equilibrate("bird", None, 0.0)


def test_status_codes_come_from_the_project_table():
    assert STATUS_MESSAGES == status.messages("origami")
    assert set(STATUS_MESSAGES) == {0, 1, 2, 3, 4}
    assert status.code("origami", "max_increments") == 3


def test_equilibrate_returns_a_result_object():
    p = patterns.bird()
    model = p.model()
    path = follow_path(model, target=1.0, initial_step=0.25)
    u = path.u[-1]
    at_rest = equilibrate(model, u, 1.0, reference_angles=path.angles[-1])
    assert isinstance(at_rest, EquilibriumResult) and at_rest.ok and at_rest.status == 0
    assert at_rest.iterations == 0 and at_rest.initial_residual <= 1e-9
    np.testing.assert_array_equal(at_rest.u, u)
    # out of balance: from the flat state under the full load
    r = equilibrate(model, np.zeros(model.n_dofs), 1.0)
    assert r.ok and r.iterations > 2 and r.initial_residual == pytest.approx(p.parameters["force"], rel=1e-12, abs=0)
    np.testing.assert_allclose(r.angles, path.angles[-1], atol=1e-9)
    np.testing.assert_allclose(r.u, u, atol=1e-9)
    few = equilibrate(model, np.zeros(model.n_dofs), 1.0, max_iterations=1)
    assert few.status == 1 and not few.ok and few.message == STATUS_MESSAGES[1]


def test_the_cycle_validates_its_scene():
    p = patterns.bird()
    with pytest.raises(ValueError, match=r"unknown scene option 'colour'"):
        shape_memory_cycle(p, scene={"colour": "red"})
    with pytest.raises(ValueError, match=r"unknown scene option 'light_reactiv' \(did you mean 'light_reactive'\?\)"):
        shape_memory_cycle(p, scene={"light_reactiv": "bars"})
    with pytest.raises(ValueError, match=r"unknown scene 'generl'"):
        shape_memory_cycle(p, scene="generl")
    with pytest.raises(ValueError, match=r"light_reactive 'bend' is not allowed \(did you mean 'bending'\?\)"):
        shape_memory_cycle(p, scene={"light_reactive": ["folds", "bend"]})
    # a scene with inflation options is a valid scene: origami reads light_reactive only
    default = shape_memory_cycle(p)
    for scene in (None, "simple", Scene({"attenuation": "none"}), {"light_reactive": "folds"}):
        r = shape_memory_cycle(p, scene=scene)
        assert r.ok and r.light_reactive == ("folds",)
        np.testing.assert_array_equal(r.nodes_temporary, default.nodes_temporary)
    assert default.scene == Scene()


@pytest.mark.parametrize("name", ["rtol_force", "rtol_displacement"])
@pytest.mark.parametrize("value", [1.0, 0.5, 1e-16, np.nan])
def test_newton_tolerances_are_bounded_like_every_solver_rtol(name, value):
    """A tolerance of 1 "converged" a Kresling cycle to a loaded shape 4 % off its path (status 0):
    rtol_force and rtol_displacement lie in [1e-15, 0.1] wherever they are accepted."""
    message = rf"parameter '{name}' = {value:g} is out of range: must be >= 1e-15 and <= 0.1"
    model = truss()
    calls = {
        "follow_path": lambda: follow_path(model, **{name: value}),
        "equilibrate": lambda: equilibrate(model, np.zeros(model.n_dofs), 0.5, **{name: value}),
        "shape_memory_cycle": lambda: shape_memory_cycle(patterns.bird(), **{name: value}),
        "pattern": lambda: patterns.kresling(**{name: value}),
    }
    for call in calls.values():
        with pytest.raises(ValueError, match=message):
            call()


def test_newton_tolerances_at_the_bounds_are_accepted():
    model = truss(0.5 * 0.58)
    assert follow_path(model, target=0.2, rtol_force=0.1, rtol_displacement=1e-15, initial_step=0.1).ok
    assert equilibrate(model, np.zeros(model.n_dofs), 0.0, rtol_force=0.1, rtol_displacement=0.1).ok


@pytest.mark.parametrize("value", [5.0, 1.5, 0.0, -0.1])
def test_the_initial_step_has_one_range_in_the_cycle_the_patterns_and_the_path(value):
    """shape_memory_cycle took initial_step=5 while patterns.bird(initial_step=5) refused it (<= 1):
    Δε0 of a load-factor control lies in (0, 1] wherever it is given."""
    message = rf"parameter 'initial_step' = {value:g} is out of range: must be > 0 and <= 1"
    for call in (lambda: shape_memory_cycle(patterns.bird(), initial_step=value),
                 lambda: patterns.bird(initial_step=value),
                 lambda: follow_path(truss(), initial_step=value),
                 lambda: follow_path(truss(), control="load", initial_step=value)):
        with pytest.raises(ValueError, match=message):
            call()


def test_a_displacement_step_is_a_length_not_a_load_factor():
    one = follow_path(truss(), target=-0.5, control="displacement", control_dof=8, initial_step=1.5)
    assert one.ok and len(one.load_factor) == 2 and one.u[-1][8] == -0.5  # one step of 1.5 m, capped at the target
    with pytest.raises(ValueError, match=r"parameter 'initial_step' = -0.02 m is out of range: must be > 0 m"):
        follow_path(truss(), target=-0.5, control="displacement", control_dof=8, initial_step=-0.02)
