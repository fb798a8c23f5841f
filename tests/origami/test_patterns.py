"""The pattern registry and the pattern builder."""

import numpy as np
import pytest

from lasmp.origami import OrigamiProblem, PanelFollowerLoad, build_structure, patterns, shape_memory_cycle
from lasmp.origami.builder import Materials, PatternBuilder
from lasmp.origami.patterns import PATTERNS, Pattern, pattern
from lasmp.origami.problem import FoldAngleOffset
from lasmp.params.origami import TABLE_4_1
from lasmp.params.vocabulary import QUANTITIES


def test_the_registry_lists_the_patterns_and_their_defaults():
    assert tuple(PATTERNS)[:4] == ("bird", "beelze", "beelze_n", "kresling")
    for name in ("bird", "beelze", "beelze_n", "kresling"):
        entry = PATTERNS[name]
        assert isinstance(entry, Pattern) and entry.name == name
        assert getattr(patterns, name) is entry.build and callable(entry.build)
        m = entry.materials
        assert (m.mu, m.KF, m.Kstar) == TABLE_4_1[name]
        assert (m.area, m.theta1, m.theta2) == (1e-6, np.radians(15.0), np.radians(345.0))
        # the vocabulary's defaults are the patterns' own
        assert QUANTITIES["Kstar"].default_for(name) == m.Kstar and QUANTITIES["KF"].default_for(name) == m.KF
        assert entry().name == name  # calling the entry builds the problem
    with pytest.raises(ValueError, match=r"pattern 'brid' is not allowed \(did you mean 'bird'\?\)"):
        PATTERNS["brid"]


def test_a_new_pattern_registers_itself_with_the_decorator():
    @pattern(Materials(mu=1e9, KF=0.5, Kstar=1.5), name="test_only_wing")
    def wing(**options):
        return patterns.bird(**options)

    try:
        assert PATTERNS["test_only_wing"].materials.KF == 0.5 and PATTERNS["test_only_wing"].build is wing
        assert QUANTITIES["Kstar"].default_for("test_only_wing") == 1.5
    finally:
        del PATTERNS._members["test_only_wing"]


def wing_geometry(R=0.07, L=0.05):
    nodes = np.array([[R, 0.0, 0.0], [0.0, L / 2, 0.0], [-R, 0.0, 0.0], [0.0, -L / 2, 0.0]])
    return nodes, [(0, 1, 3), (1, 2, 3)], [(1, 1, 1, 1), (2, 1, 1, 1), (3, 1, 1, 1)]


def test_a_user_pattern_through_the_builder_equals_a_hand_built_problem():
    nodes, panels, supports = wing_geometry()
    f = 1.3
    # through the builder, with two materials overridden by keyword (θ1 in degrees)
    b = PatternBuilder("wing", Materials(mu=2e9, KF=0.8, Kstar=1.6), initial_step=0.2, KF=0.9, theta1=20.0,
                       max_increments=300)
    s = b.structure(nodes, panels, supports)
    load = PanelFollowerLoad([0], [(0, 1, 3)], [f], nodes, [0.0, 0.0, 1.0])
    built = b.problem(s, loads=(load,), response=FoldAngleOffset(0, -1.0), parameters={"force": f})
    # by hand
    t1, t2 = np.radians(20.0), np.radians(345.0)
    s0 = build_structure(nodes, panels, supports, mu=2e9, area=1e-6, KF=0.9, theta1=t1, theta2=t2)
    hand = OrigamiProblem("wing", s0, (load,), 0.9, 1.6, FoldAngleOffset(0, -1.0),
                          {"initial_step": 0.2, "max_increments": 300},
                          {"force": f, "mu": 2e9, "KF": 0.9, "Kstar": 1.6, "area": 1e-6, "theta1": t1, "theta2": t2})
    for field in ("name", "KF", "Kstar", "response", "solver_options", "parameters"):
        assert getattr(built, field) == getattr(hand, field), field
    assert built.loads == hand.loads
    for field in ("nodes", "triangles", "bars", "bar_length", "bar_area", "bar_mu", "hinges", "hinge_length",
                  "hinge_modulus", "hinge_rest_angle", "theta1", "theta2", "fixed"):
        np.testing.assert_array_equal(getattr(built.structure, field), getattr(hand.structure, field))
    a, c = shape_memory_cycle(built), shape_memory_cycle(hand)
    assert a.ok and (a.n_increments, a.n_iterations) == (c.n_increments, c.n_iterations)
    np.testing.assert_array_equal(a.nodes_temporary, c.nodes_temporary)
    assert a.history.attrs["parameters"] == c.history.attrs["parameters"]


def test_the_builder_checks_the_keywords():
    with pytest.raises(ValueError, match=r"unknown option 'Kstr' \(did you mean 'Kstar'\?\)"):
        patterns.bird(Kstr=1.0)
    with pytest.raises(ValueError, match=r"parameter 'Kstar' = -1 N is out of range"):
        patterns.kresling(Kstar=-1.0)
    with pytest.raises(ValueError, match=r"parameter 'initial_step' = 2 is out of range"):
        PatternBuilder("x", Materials(1e9, 1.0, 1.0), initial_step=2.0)


@pytest.mark.parametrize("name, kwargs, words", [
    ("bird", {"force": np.nan}, ["'force' = nan"]),
    ("bird", {"offset": -10.0}, ["'offset' = -10 deg", ">= 0 deg"]),
    ("bird", {"theta1": -5.0}, ["'theta1' = -5 deg", "< 180 deg"]),
    ("beelze", {"theta2": 400.0}, ["'theta2' = 400 deg", "<= 360 deg"]),
    ("beelze", {"force": np.inf}, ["'force' = inf"]),
    ("beelze_n", {"moment": np.nan}, ["'moment' = nan"]),
    ("beelze_n", {"force": -1.0}, ["'force' = -1 N"]),
    ("kresling", {"force": np.nan}, ["'force' = nan"]),
    ("kresling", {"layers": np.nan}, ["'layers' = nan", "integer >= 2"]),
    ("beelze_n", {"N": 3.5}, ["'N' = 3.5", "integer >= 3"]),
])
def test_a_bad_load_or_angle_is_named_in_the_users_units(name, kwargs, words):
    """A pattern's load (force, offset, moment), counts and linear-zone angles are checked as given, in
    the units given (degrees), not later as a follower load's 'magnitude' or in radians."""
    with pytest.raises(ValueError) as info:
        PATTERNS[name](**kwargs)
    for w in words:
        assert w in str(info.value)


@pytest.mark.parametrize("name, key", [
    ("bird", "R"), ("bird", "L"), ("bird", "force"), ("beelze", "R3"), ("beelze", "alpha"), ("beelze_n", "R2"),
    ("beelze_n", "moment"), ("kresling", "D"), ("kresling", "force"), ("miura", "a"), ("miura", "force"),
    ("miura", "bending_ratio"), ("miura", "sector_angle"), ("miura", "KF"), ("bird", "Kstar"), ("bird", "theta1"),
])
def test_a_pattern_parameter_is_one_number(name, key):
    """A list where a pattern takes one number is refused by name (it was a TypeError from the pattern's
    arithmetic, or for Kstar one from the cycle)."""
    with pytest.raises(ValueError, match=rf"parameter '{key}' = \[1.0, 2.0\] is not allowed: must be one number"):
        PATTERNS[name](**{key: [1.0, 2.0]})
    if key == "KF":  # (miura multiplied the text by its bending ratio)
        with pytest.raises(ValueError, match=r"parameter 'KF' = 'x' is not a number"):
            PATTERNS[name](KF="x")


def test_path_options_are_checked_where_the_problem_is_built():
    """A pattern's (or a FOLD entry's) path options are checked when the problem is made — a study refuses
    them at planning — and the cycle's own options by the same check."""
    with pytest.raises(ValueError, match=r"'max_increments' = -1 is out of range: must be an integer >= 1"):
        patterns.bird(max_increments=-1)
    with pytest.raises(ValueError, match=r"linear_solver 'lu' is not allowed"):
        patterns.kresling(linear_solver="lu")
    with pytest.raises(ValueError, match=r"'rtol_force' = 0 is out of range"):
        shape_memory_cycle(patterns.bird(), rtol_force=0.0)
    with pytest.raises(ValueError, match=r"'Kstar' = \[1.0, 2.0\]: must be one number \(N\) per cycle"):
        shape_memory_cycle(patterns.bird(), Kstar=[1.0, 2.0])


def test_pattern_materials_by_keyword():
    p = patterns.beelze(mu=1e9, KF=2.0, Kstar=3.0, theta2=350.0)
    assert (p.KF, p.Kstar) == (2.0, 3.0)
    assert np.all(p.structure.bar_mu == 1e9) and np.all(p.structure.hinge_modulus == 2.0)
    assert np.all(p.structure.theta2 == np.radians(350.0)) and p.parameters["theta2"] == np.radians(350.0)
