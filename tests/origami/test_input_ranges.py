"""Every real input of an origami pattern has a declared range, refused by name.

At 1e300 the lengths, moduli and forces leaked numpy's overflow warnings; at 1e-300 the
lengths gave "panel degenerate" or "tangent singular", naming no parameter; counts of 1e300 hung or
reached numpy's "Maximum allowed size exceeded".  Each is now a ValueError naming the parameter, its
value and the range; the ends of each range still build.
"""

import inspect
import warnings

import numpy as np
import pytest

from lasmp.origami import NodalLoad, PanelFollowerLoad, build_structure, patterns, shape_memory_cycle
from lasmp.origami.assembly import Model
from lasmp.origami.builder import check_nodes
from lasmp.origami.equilibrium import check_tangent
from lasmp.params.origami import (MAX_COORDINATE, MAX_FORCE, MAX_HINGE_MODULUS, MAX_MODULUS, MAX_PATTERN_NODES,
                                  MIN_EXTENT)
from lasmp.params.vocabulary import LENGTH_RANGE

LENGTHS = r"must be >= 1e-09 m and <= 1e\+09 m"
FORCES = r"must be >= 0 N and <= 1e\+12 N"


@pytest.mark.parametrize("name, kw, match", [
    ("bird", {"R": 1e300}, rf"parameter 'R' = 1e\+300 m is out of range: {LENGTHS}"),
    ("bird", {"L": 1e-300}, rf"parameter 'L' = 1e-300 m is out of range: {LENGTHS}"),
    ("beelze", {"R2": 1e300}, rf"parameter 'R2' = 1e\+300 m is out of range: {LENGTHS}"),
    ("beelze_n", {"R3": 1e-300}, rf"parameter 'R3' = 1e-300 m is out of range: {LENGTHS}"),
    ("kresling", {"D": 1e300}, rf"parameter 'D' = 1e\+300 m is out of range: {LENGTHS}"),
    ("kresling", {"h": 1e-300}, rf"parameter 'h' = 1e-300 m is out of range: {LENGTHS}"),
    ("miura", {"a": 1e300}, rf"parameter 'a' = 1e\+300 m is out of range: {LENGTHS}"),
    ("miura", {"b": 1e-300}, rf"parameter 'b' = 1e-300 m is out of range: {LENGTHS}"),
])
def test_a_length_outside_length_range_is_refused_by_name(name, kw, match):
    with pytest.raises(ValueError, match=match):
        getattr(patterns, name)(**kw)


@pytest.mark.parametrize("kw, match", [
    ({"mu": 1e300}, r"parameter 'mu' = 1e\+300 Pa is out of range: must be > 0 Pa and <= 1e\+15 Pa"),
    ({"area": 1e300}, r"parameter 'area' = 1e\+300 m\^2 is out of range: must be >= 1e-18 m\^2 and <= 1e\+18 m\^2"),
    ({"area": 1e-300}, r"parameter 'area' = 1e-300 m\^2 is out of range: must be >= 1e-18 m\^2"),
    ({"KF": 1e300}, r"parameter 'KF' = 1e\+300 N is out of range: must be >= 0 N and <= 1e\+15 N"),
    ({"Kstar": 1e300}, r"parameter 'Kstar' = 1e\+300 N is out of range: must be >= 0 N and <= 1e\+15 N"),
])
@pytest.mark.parametrize("name", ["bird", "beelze", "beelze_n", "kresling", "miura"])
def test_a_modulus_or_area_beyond_its_bound_is_refused_by_name(name, kw, match):
    with pytest.raises(ValueError, match=match):
        getattr(patterns, name)(**kw)


def test_kstar_beyond_its_bound_is_refused_by_the_cycle_and_the_vocabulary():
    from lasmp.params.vocabulary import check_value

    with pytest.raises(ValueError, match=r"parameter 'Kstar' = 1e\+300 N is out of range: must be >= 0 N and "
                                         r"<= 1e\+15 N"):
        shape_memory_cycle(patterns.bird(), Kstar=1e300)
    for name in ("Kstar", "KF", "K2"):  # (a study's sweep, and the cycle's light= K2)
        with pytest.raises(ValueError, match=rf"parameter '{name}' = 1e\+300 N .*<= 1e\+15 N"):
            check_value(name, 1e300)


@pytest.mark.parametrize("name, kw, match", [
    ("bird", {"force": 1e300}, rf"parameter 'force' = 1e\+300 N is out of range: {FORCES}"),
    ("beelze", {"force": 1e300}, rf"parameter 'force' = 1e\+300 N is out of range: {FORCES}"),
    ("beelze_n", {"force": 1e300}, rf"parameter 'force' = 1e\+300 N is out of range: {FORCES}"),
    ("kresling", {"force": -1e300}, r"parameter 'force' = -1e\+300 N is out of range: must be >= -1e\+12 N and "
                                    r"<= 1e\+12 N"),
    ("miura", {"force": 1e300}, r"parameter 'force' = 1e\+300 N is out of range: must be > 0 N and <= 1e\+12 N"),
    # the offset and the moment set the force: bounded by the force they make (Bird: f = L KF offset / R)
    ("bird", {"offset": 1e300}, r"parameter 'offset' = 1e\+300 deg is out of range: must be >= 0 deg and <= the "
                                r"offset of the largest force, MAX_FORCE R / \(L KF\) \(8.02141e\+13 deg\)"),
    ("beelze_n", {"moment": 1e300}, r"parameter 'moment' = 1e\+300 N m is out of range: must be >= 0 N m and <= "
                                    r"MAX_FORCE R2, the moment of the largest force \(7e\+10 N m\)"),
    ("miura", {"bending_ratio": 1e300}, r"parameter 'bending_ratio' = 1e\+300 is out of range: must be > 0 and <= "
                                        r"MAX_HINGE_MODULUS / KF \(1e\+15\)"),
])
def test_a_load_beyond_max_force_is_refused_by_name(name, kw, match):
    with pytest.raises(ValueError, match=match):
        getattr(patterns, name)(**kw)


def test_the_bird_offset_bound_is_the_force_bound():
    # 8.02141e13 deg above: f = L KF offset / R with L = 0.05 m, R = 0.07 m, KF = 1 N is MAX_FORCE there
    assert np.degrees(MAX_FORCE * 0.07 / 0.05) == pytest.approx(8.02141e13, rel=1e-6)
    top = np.degrees(MAX_FORCE * 0.07 / 0.05)
    assert patterns.bird(offset=top).parameters["force"] == pytest.approx(MAX_FORCE, rel=1e-12)


def test_loads_refuse_a_force_beyond_max_force():
    with pytest.raises(ValueError, match=r"NodalLoad: parameter 'forces' = 1e\+300 N \(at index \(2,\)\) is out of "
                                         r"range: must be >= -1e\+12 N and <= 1e\+12 N"):
        NodalLoad([0], [0.0, 0.0, 1e300])
    nodes = patterns.bird().nodes
    with pytest.raises(ValueError, match=r"parameter 'magnitude' = 1e\+300 N \(at index \(0,\)\) is out of range: "
                                         r"must be >= 0 N and <= 1e\+12 N"):
        PanelFollowerLoad([0], [(0, 1, 3)], [1e300], nodes, [0.0, 0.0, 1.0])
    NodalLoad([0], [0.0, -MAX_FORCE, MAX_FORCE])  # the ends themselves


@pytest.mark.parametrize("name, kw, match", [
    ("kresling", {"layers": 1e300}, r"kresling: layers = 1e\+300, nodes_per_layer = 12 would make 1.2e\+301 nodes: "
                                    r"at most MAX_PATTERN_NODES = 1000000 are allowed"),
    ("kresling", {"nodes_per_layer": 1e300}, r"kresling: layers = 4, nodes_per_layer = 1e\+300 would make 4e\+300 "
                                             r"nodes: at most MAX_PATTERN_NODES = 1000000"),
    ("kresling", {"layers": 1000, "nodes_per_layer": 1001},
     r"kresling: layers = 1000, nodes_per_layer = 1001 would make 1.001e\+06 nodes: at most MAX_PATTERN_NODES"),
    ("beelze_n", {"N": 1e300}, r"beelze_n: N = 1e\+300 would make 3e\+300 nodes: at most MAX_PATTERN_NODES"),
    ("miura", {"n": 1e300}, r"miura: m = 3, n = 1e\+300 would make 1.4e\+301 nodes: at most MAX_PATTERN_NODES"),
    # each count at least its geometric minimum
    ("kresling", {"layers": 1}, r"parameter 'layers' = 1 is out of range: must be an integer >= 2"),
    ("kresling", {"nodes_per_layer": 3}, r"parameter 'nodes_per_layer' = 3 is out of range: must be an integer >= 4"),
    ("beelze_n", {"N": 2}, r"parameter 'N' = 2 is out of range: must be an integer >= 3"),
    ("miura", {"m": 0}, r"parameter 'm' = 0 is out of range: must be an integer >= 1"),
])
def test_counts_that_would_make_too_many_nodes_are_refused_before_building(name, kw, match):
    with pytest.raises(ValueError, match=match):
        getattr(patterns, name)(**kw)


def test_the_node_cap_itself_is_allowed():
    assert MAX_PATTERN_NODES == 10**6
    check_nodes("kresling", MAX_PATTERN_NODES, layers=1000, nodes_per_layer=1000)  # exactly the cap: allowed
    with pytest.raises(ValueError, match="would make 1e\\+06 nodes"):
        check_nodes("kresling", MAX_PATTERN_NODES + 1, layers=1, nodes_per_layer=MAX_PATTERN_NODES + 1)


@pytest.mark.parametrize("name", ["bird", "beelze", "beelze_n", "kresling", "miura"])
def test_the_ends_of_every_range_still_build(name):
    build = getattr(patterns, name)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        build()  # the defaults, without a warning
    lengths = {"bird": ("R", "L"), "beelze": ("R1", "R2", "R3"), "beelze_n": ("R1", "R2", "R3"),
               "kresling": ("D", "h"), "miura": ("a", "b")}[name]
    default = {n: inspect.signature(build).parameters[n].default for n in lengths}
    # the default shape scaled until its smallest length is 1 nm, or its largest 1e9 m (exactly)
    for end, pick in ((LENGTH_RANGE[0], min), (LENGTH_RANGE[1], max)):
        at = pick(default, key=default.get)
        scaled = {n: end if n == at else v * (end / default[at]) for n, v in default.items()}
        assert all(LENGTH_RANGE[0] <= v <= LENGTH_RANGE[1] for v in scaled.values())
        p = build(**scaled)
        assert p.parameters[at] == end
    for kw in ({"KF": 0.0}, {"KF": MAX_HINGE_MODULUS, **({"bending_ratio": 1.0} if name == "miura" else {}),
                             **({"offset": 1e-3} if name == "bird" else {})},
               {"Kstar": 0.0}, {"Kstar": MAX_HINGE_MODULUS}, {"mu": MAX_MODULUS},
               {"area": LENGTH_RANGE[0] ** 2}, {"area": LENGTH_RANGE[1] ** 2}):
        p = build(**kw)
        assert {k: p.parameters[k] for k in kw if k in ("mu", "KF", "Kstar", "area")} == \
               {k: v for k, v in kw.items() if k in ("mu", "KF", "Kstar", "area")}
    force = {"kresling": -MAX_FORCE}.get(name, MAX_FORCE)
    assert build(force=force).parameters["force"] == force


def test_a_free_hinge_still_builds_and_its_mechanism_is_named():
    # KF = 0 stays allowed: the Bird's one fold is then free, and the singular tangent is the honest outcome
    p = patterns.bird(KF=0.0, force=1.0)
    assert p.KF == 0.0
    with pytest.raises(ValueError, match=r"the tangent stiffness is singular; the zero-stiffness mode moves node 0 z .*"
                                         r"check the moduli \(the bars' μ = 2\.5e\+10 Pa, the folds' K = 0 N\)"):
        shape_memory_cycle(p)


def test_bars_of_a_vanishing_modulus_are_named_in_the_singular_tangent():
    # μ = 1e-300 Pa is allowed (μ > 0) and leaves the bars without stiffness beside the 1 N fold: the singular
    # tangent moves the wing tip in the plane (only the bars hold it there) and its message names the moduli
    with pytest.raises(ValueError, match=r"moves node 0 x, node 0 y .*the bars' μ = 1e-300 Pa, the folds' K = 1 N"):
        shape_memory_cycle(patterns.bird(mu=1e-300))


def two_panels(scale):
    """Two triangles folded along (1, 2), three corners held, every coordinate times ``scale`` (m)."""
    nodes = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0.2]]) * scale
    return build_structure(nodes, [(0, 1, 2), (1, 3, 2)], [(0, 1, 1, 1), (1, 1, 1, 1), (2, 1, 1, 1)], mu=1e9)


@pytest.mark.parametrize("scale, words", [
    (1e200, r"node 1 has x = 1e\+200 m: every coordinate at most 1e\+15 m in magnitude"),  # overflowed, warning leaked
    (-1e16, r"node 1 has x = -1e\+16 m"),
    (1e-200, r"the nodes span 1e-200 m at most: .*an extent of at least 1e-15 m"),  # no area: "degenerate"
])
def test_coordinates_beyond_the_doubles_reach_are_refused_naming_them(scale, words):
    with pytest.raises(ValueError, match=words):
        two_panels(scale)


@pytest.mark.parametrize("scale", [MAX_COORDINATE, MIN_EXTENT])
def test_a_structure_at_the_ends_of_the_coordinates_range_builds_and_is_stiff(scale):
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # no overflow or underflow on the way
        s = two_panels(scale)
        check_tangent(Model(s))
    assert np.all(s.bar_length > 0) and np.all(np.isfinite(s.bar_length))
