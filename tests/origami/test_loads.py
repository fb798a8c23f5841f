"""Bad loads are refused where they are made or meet the structure, naming the load and the value."""

import numpy as np
import pytest

from lasmp.origami import NodalLoad, build_structure, follow_path, patterns
from lasmp.origami.assembly import Model
from lasmp.origami.builder import Materials, PatternBuilder
from lasmp.origami.loads import ArmFollowerLoad, PanelFollowerLoad
from lasmp.origami.problem import FoldAngleOffset

SQUARE = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 1.0, 0.0], [0.0, 1.0, 0.0]])


@pytest.fixture(scope="module")
def sheet():
    """Two triangles, one fold 0–2; node 2 free."""
    return build_structure(SQUARE, [(0, 1, 2), (0, 2, 3)], [(0, 1, 1, 1), (1, 1, 1, 1), (3, 1, 1, 1)], mu=1e9)


@pytest.mark.parametrize("nodes, forces, match", [
    ([3.7], [0, 0, 1], r"NodalLoad refers to node 3.7, which is not a node index: node indices are integers >= 0"),
    ([-1], [0, 0, 1], r"NodalLoad refers to node -1, which is out of range: node indices are integers >= 0"),
    ([True], [0, 0, 1], r"NodalLoad refers to node True, which is not a node index"),
    ([3], [0, 0], r"NodalLoad: parameter 'forces' has shape \(2,\): must be \(3,\) \(one force for every node\) or "
                  r"\(1, 3\) \(one per node of \[3\]\)"),
    ([2, 3], [[0, 0, 1]] * 3, r"NodalLoad: parameter 'forces' has shape \(3, 3\): must be \(3,\) .* or \(2, 3\)"),
    ([2], [0, 0, np.nan], r"NodalLoad: parameter 'forces' = nan \(at index \(2,\)\) is out of range"),
    ([2], [0, np.inf, 0], r"NodalLoad: parameter 'forces' = inf N \(at index \(1,\)\) is out of range: must be "
                          r">= -1e\+12 N and <= 1e\+12 N"),
    ([2], ["a", 0, 0], r"NodalLoad: parameter 'forces' = \['a', 0, 0\] is not a number"),
])
def test_a_nodal_load_checks_its_nodes_and_forces(nodes, forces, match):
    """3.7 loaded node 3 (truncated), −1 the last node (numpy's wrap), NaN forces gave status 4 at the first
    increment, a force of two components numpy's broadcast message."""
    with pytest.raises(ValueError, match=match):
        NodalLoad(nodes, forces)


def test_a_load_on_a_node_the_structure_has_not_is_refused_by_the_model(sheet):
    """Node 7 of a 4-node sheet was accepted and failed in follow_path as an IndexError."""
    with pytest.raises(ValueError, match=r"load 1 \(NodalLoad\) refers to node 7, which is out of range: "
                                         r"nodes are numbered 0 … 3"):
        Model(sheet, [NodalLoad([2], [0, 0, 1e-3]), NodalLoad([7], [0, 0, 1e-3])])
    b = PatternBuilder("sheet", Materials(mu=1e9, KF=1.0, Kstar=1.0))
    with pytest.raises(ValueError, match=r"load 0 \(NodalLoad\) refers to node 4, which is out of range"):
        b.problem(sheet, loads=[NodalLoad([4], [0, 0, 1.0])], response=FoldAngleOffset(0))


def test_follower_loads_check_their_nodes():
    with pytest.raises(ValueError, match=r"PanelFollowerLoad refers to node 0.5, which is not a node index: "
                                         r"nodes are numbered 0 … 3"):
        PanelFollowerLoad([0.5], [(0, 1, 3)], [1.0], SQUARE, [0, 0, 1])
    with pytest.raises(ValueError, match=r"PanelFollowerLoad panels refers to node -1, which is out of range"):
        PanelFollowerLoad([0], [(0, 1, -1)], [1.0], SQUARE, [0, 0, 1])
    with pytest.raises(ValueError, match=r"ArmFollowerLoad heads refers to node 9, which is out of range"):
        ArmFollowerLoad([0], [9], [0, 0, 1], [1.0], SQUARE, [0, 1, 0])


def test_one_load_is_taken_as_a_list_of_one(sheet):
    """Model(s, NodalLoad(...)) was a TypeError ('NodalLoad' object is not iterable)."""
    load = NodalLoad([2], [0, 0, 1e-3])
    one, listed = Model(sheet, load), Model(sheet, [load])
    assert one.loads == listed.loads == (load,)
    np.testing.assert_array_equal(follow_path(one, target=0.5).u, follow_path(listed, target=0.5).u)
    b = PatternBuilder("sheet", Materials(mu=1e9, KF=1.0, Kstar=1.0))
    assert b.problem(sheet, loads=load, response=FoldAngleOffset(0)).loads == (load,)


@pytest.mark.parametrize("loads, match", [
    ("NodalLoad", r"loads = 'NodalLoad' is not allowed: give a list of load families"),
    (5, r"loads = 5 is not allowed: give a list of load families"),
    ([np.zeros(3)], r"load 0 = array\(\[0., 0., 0.\]\) is not a load family: give NodalLoad"),
])
def test_what_is_not_a_load_is_named(sheet, loads, match):
    with pytest.raises(ValueError, match=match):
        Model(sheet, loads)


def test_the_patterns_loads_pass_the_checks():
    for name in ("bird", "beelze", "beelze_n", "kresling"):
        problem = getattr(patterns, name)()
        assert problem.model().loads == problem.loads


def test_a_path_needs_a_load_on_a_free_degree_of_freedom(sheet):
    """No load, or every force on fixed DOFs, ran to status 0 "target reached" with the sheet unmoved."""
    from lasmp.origami import shape_memory_cycle
    from lasmp.origami.equilibrium import equilibrate

    with pytest.raises(ValueError, match=r"the model has no loads: a path in the load factor needs at least one"):
        follow_path(Model(sheet))
    fixed = Model(sheet, [NodalLoad([0, 1], [0.0, 0.0, 1.0])])
    with pytest.raises(ValueError, match=r"every load acts on fixed degrees of freedom \(node 0 z, node 1 z\): "
                                         r"the supports take it all"):
        follow_path(fixed, control="load")
    b = PatternBuilder("sheet", Materials(mu=1e9, KF=1.0, Kstar=1.0))
    for loads, match in (([], "the model has no loads"), (fixed.loads, "every load acts on fixed")):
        with pytest.raises(ValueError, match=match):
            shape_memory_cycle(b.problem(sheet, loads=loads, response=FoldAngleOffset(0)))
    # a model without loads is still a model: its equilibrium, and a load of zero (the structure stays put)
    assert equilibrate(Model(sheet), np.zeros(sheet.n_dofs), 0.0).ok
    zero = follow_path(Model(sheet, [NodalLoad([2], [0.0, 0.0, 0.0])]))
    assert zero.ok and np.all(zero.u == 0)
    # part of a load on a support is fine (the support takes that part)
    assert follow_path(Model(sheet, [NodalLoad([0, 2], [0.0, 0.0, 1e-3])]), target=0.2).ok


TILTED = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 1.0, 0.0], [0.0, 1.0, 1.0]])


@pytest.mark.parametrize("direction, match", [
    ([0, 0, np.nan], r"PanelFollowerLoad: parameter 'initial_direction' = nan \(at index \(2,\)\) is out of range"),
    ([0, 0, 0], r"PanelFollowerLoad: initial_direction of member 0 is the zero vector"),
    ([1, 0, 0], r"PanelFollowerLoad: initial_direction \[1.0, 0.0, 0.0\] of member 0 is perpendicular to its force's "
                r"line \[0.0, 0.0, 1.0\]: it cannot fix the force's sense"),
    ([0, 1], r"PanelFollowerLoad: parameter 'initial_direction' has shape \(2,\): must be \(3,\)"),
])
def test_a_panel_follower_load_checks_its_initial_direction(direction, match):
    """A NaN, zero or in-plane direction gave the force a sense by round-off (the sign of a dot product 0 or NaN
    was taken as +1); a direction of two components numpy's broadcast message."""
    with pytest.raises(ValueError, match=match):
        PanelFollowerLoad([2], [(0, 1, 2)], [1.0], SQUARE, direction)


def test_a_follower_load_refuses_a_force_line_undefined_at_the_reference():
    """A panel of three collinear nodes has no normal (NaN forces at the first increment before); nor has an arm
    along its plane's normal."""
    line = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [2.0, 0.0, 0.0]])
    with pytest.raises(ValueError, match=r"PanelFollowerLoad: the force's line of member 0 is undefined"):
        PanelFollowerLoad([2], [(0, 1, 2)], [1.0], line, [0, 0, 1])
    with pytest.raises(ValueError, match=r"ArmFollowerLoad: the force's line of member 0 is undefined"):
        ArmFollowerLoad([0], [1], [1, 0, 0], [1.0], SQUARE, [0, 1, 0])


@pytest.mark.parametrize("normal, match", [
    ([0, 0, 0], r"ArmFollowerLoad: plane_normals of member 0 is the zero vector"),
    ([0, np.inf, 1], r"ArmFollowerLoad: parameter 'plane_normals' = inf \(at index \(1,\)\) is out of range"),
    ([[0, 0, 1]] * 2, r"ArmFollowerLoad: parameter 'plane_normals' has shape \(2, 3\): must be \(3,\) .* or \(1, 3\)"),
])
def test_an_arm_follower_load_checks_its_plane_normals(normal, match):
    """A zero or infinite normal gave NaN forces (0/0, inf/inf) at the first increment."""
    with pytest.raises(ValueError, match=match):
        ArmFollowerLoad([0], [1], normal, [1.0], SQUARE, [0, 1, 0])


def test_a_follower_load_takes_its_sense_from_the_direction_or_a_given_sign():
    """The force on node 3 of the tilted triangle (0, 1, 3) is F n̂ with n = e1 × e2 = (1, 0, 0) × (0, 1, 1)
    = (0, −1, 1), by hand; a direction on either side of the panel, or sign = ±1, gives it either sense."""
    n_hat = np.array([0.0, -1.0, 1.0]) / np.sqrt(2.0)
    for direction, sense in (([0, 0, 1], 1.0), ([0, 1, 0], -1.0), ([0, -2, 5], 1.0)):
        by_direction = PanelFollowerLoad([3], [(0, 1, 3)], [2.0], TILTED, direction)
        by_sign = PanelFollowerLoad([3], [(0, 1, 3)], [2.0], TILTED, sign=[sense])
        np.testing.assert_allclose(by_direction.force(TILTED), [2.0 * sense * n_hat], rtol=0, atol=1e-15)
        np.testing.assert_array_equal(by_sign.force(TILTED), by_direction.force(TILTED))
    # the arm 0 → 1 in the plane of normal z: w = z × x = y
    arm = ArmFollowerLoad([0], [1], [0, 0, 1], [3.0], SQUARE, sign=-1)
    np.testing.assert_array_equal(arm.force(SQUARE), [[0.0, -3.0, 0.0]])


@pytest.mark.parametrize("kwargs, match", [
    ({"sign": [0.5]}, r"sign = \[0.5\] is not allowed: must be \+1 or -1"),
    ({"sign": [1, -1]}, r"sign = \[1.0, -1.0\] is not allowed: .* for each of the 1"),
    ({}, r"give exactly one of initial_direction .* and sign"),
    ({"initial_direction": [0, 0, 1], "sign": 1}, r"give exactly one of initial_direction .* and sign"),
])
def test_a_follower_load_wants_one_sense(kwargs, match):
    """A sign of 0.5 (a FOLD file's) halved the force without a word."""
    with pytest.raises(ValueError, match=r"PanelFollowerLoad: " + match):
        PanelFollowerLoad([3], [(0, 1, 3)], [1.0], TILTED, **kwargs)


@pytest.mark.parametrize("make, match", [
    (lambda: PanelFollowerLoad([2], [(0, 1, 2), (0, 2, 3)], [1.0], SQUARE, [0, 0, 1]),
     r"PanelFollowerLoad panels: shape \(2, 3\) does not fit the 1 loaded node\(s\) \(expected shape \(1, 3\)\)"),
    (lambda: PanelFollowerLoad([2, 3], [(0, 1, 2), (0, 2, 3)], [1.0, 2.0, 3.0], SQUARE, [0, 0, 1]),
     r"PanelFollowerLoad magnitude: shape \(3,\) does not fit the 2 loaded node\(s\) \(expected a shape broadcasting to \(2,\)\)"),
    (lambda: PanelFollowerLoad([2], [(0, 1, 2)], [1.0], SQUARE[:, :2], [0, 0, 1]),
     r"PanelFollowerLoad: reference_nodes must be finite node coordinates of shape \(n_nodes, 3\); got shape \(4, 2\)"),
    (lambda: ArmFollowerLoad([0], [2], [0, 0, 1], [1.0], SQUARE[:, :2], [1, -1, 0]),
     r"ArmFollowerLoad: reference_nodes must be finite node coordinates of shape \(n_nodes, 3\); got shape \(4, 2\)"),
    (lambda: ArmFollowerLoad([0], [2], [0, 0, 1], [1.0], np.where(SQUARE == 1.0, np.nan, SQUARE), [1, -1, 0]),
     r"ArmFollowerLoad: reference_nodes must be finite"),
    (lambda: ArmFollowerLoad([0, 1], [2, 3, 3], [0, 0, 1], 1.0, SQUARE, [1, -1, 0]),
     r"ArmFollowerLoad tails: shape \(2,\) does not fit the 3 loaded node\(s\)"),
    (lambda: ArmFollowerLoad([0], [2], None, [1.0, 2.0], SQUARE, [1, -1, 0], plane_nodes=[(0, 1)]),
     r"ArmFollowerLoad magnitude: shape \(2,\) does not fit the 1 loaded node\(s\)"),
    (lambda: ArmFollowerLoad([0], [2], None, [1.0], SQUARE, [1, -1, 0], plane_nodes=[(0, 1), (1, 3)]),
     r"ArmFollowerLoad plane_nodes: shape \(2, 2\) does not fit the 1 loaded node\(s\) \(expected shape \(1, 2\)\)"),
], ids=["panels", "magnitude", "2-D nodes", "arm 2-D nodes", "NaN node", "tails", "arm magnitude", "plane_nodes"])
def test_follower_loads_whose_members_do_not_fit_are_named(make, match):
    # numpy's reshape/broadcast messages named no load and no member; 2-D reference nodes gave an IndexError
    # (PanelFollowerLoad) or were read silently (ArmFollowerLoad)
    with pytest.raises(ValueError, match=match):
        make()
