"""Shapes that pass through themselves: the triangle test, neighbours, and the patterns' paths."""

import numpy as np
import pytest

from lasmp.origami import build_structure, patterns, shape_memory_cycle
from lasmp.origami.intersections import IntersectionCheck, first_step, triangles_intersect

T = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])

PAIRS = {  # the second triangle of each pair with T, and whether they intersect
    "crossing": ([[0.2, 0.2, -1.0], [0.2, 0.2, 1.0], [1.5, 1.5, 0.0]], True),
    "piercing an edge's middle": ([[0.5, -0.5, 0.5], [0.5, 0.5, 0.5], [0.5, 0.0, -0.5]], True),
    "touching at an edge (a hinge)": ([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.5, 0.0, 1.0]], False),
    "touching at a vertex": ([[0.0, 0.0, 0.0], [-1.0, 0.0, 0.3], [0.0, -1.0, 0.5]], False),
    "sharing a vertex, crossing beyond it": ([[0.0, 0.0, 0.0], [0.5, 0.5, 0.5], [0.5, 0.5, -0.5]], True),
    "an edge lying on the face": ([[0.2, 0.2, 0.0], [0.4, 0.2, 0.0], [0.3, 0.2, 1.0]], False),
    "parallel, 1 mm above": ([[0.0, 0.0, 1e-3], [1.0, 0.0, 1e-3], [0.0, 1.0, 1e-3]], False),
    "coplanar, overlapping (folded flat onto it)": ([[0.1, 0.1, 0.0], [0.9, 0.1, 0.0], [0.1, 0.9, 0.0]], False),
    "far apart": ([[5.0, 5.0, 5.0], [6.0, 5.0, 5.0], [5.0, 6.0, 5.0]], False),
    "nearly coplanar, crossing at a small angle": ([[0.1, 0.1, -1e-3], [0.9, 0.1, 1e-3], [0.1, 0.6, 1e-3]], True),
}


def test_the_triangle_test_on_hand_built_pairs():
    names = list(PAIRS)
    b = np.array([PAIRS[n][0] for n in names])
    found = triangles_intersect(np.broadcast_to(T, b.shape), b)
    assert dict(zip(names, found.tolist())) == {n: PAIRS[n][1] for n in names}
    # symmetric, and invariant under a rigid motion and a change of units
    np.testing.assert_array_equal(triangles_intersect(b, np.broadcast_to(T, b.shape)), found)
    R = np.linalg.qr(np.random.default_rng(0).normal(size=(3, 3)))[0]
    moved = lambda x: 1e-3 * x @ R.T + [0.3, -2.0, 7.0]  # noqa: E731
    np.testing.assert_array_equal(triangles_intersect(moved(np.broadcast_to(T, b.shape)), moved(b)), found)


def sheet(second):
    """Two triangular panels (no shared node) as a structure: T and ``second``."""
    nodes = np.vstack([T, second])
    supports = [(k, 1, 1, 1) for k in range(6)]
    return build_structure(nodes, [(0, 1, 2), (3, 4, 5)], supports, mu=1e9)


def test_a_structure_of_two_crossing_panels_has_one_intersecting_pair():
    crossing = sheet(PAIRS["crossing"][0])
    check = IntersectionCheck(crossing)
    assert check.count(crossing.nodes) == 1 and check.pairs(crossing.nodes).tolist() == [[0, 1]]
    apart = sheet(PAIRS["far apart"][0])
    assert IntersectionCheck(apart).count(apart.nodes) == 0


def test_neighbours_sharing_an_edge_are_no_intersection_until_their_hinge_passes_closed():
    s = patterns.bird().structure
    check = IntersectionCheck(s)
    assert check.hinge_panels.tolist() == [[0, 1]]
    assert check.candidates(s.nodes).size == 0  # the one pair shares an edge: no static test
    assert check.count(s.nodes, np.array([np.pi])) == 0
    assert check.count(s.nodes, np.array([1e-9])) == 0
    assert check.count(s.nodes, np.array([-1e-9])) == 1 and check.count(s.nodes, np.array([2 * np.pi + 0.1])) == 1
    assert first_step([0, 0, 2, 1]) == 2 and first_step([0, 0]) is None


@pytest.mark.parametrize("offset", [200.0, 300.0])
def test_a_bird_folded_past_closed_is_flagged_where_it_passes(offset):
    # linear folds (θ1 = 0°: no pole at θ = 0) under a force that folds a linear spring past
    # 180°: the wing passes through the fixed one where θ crosses 0
    p = patterns.bird(offset=offset, theta1=0.0)
    r = shape_memory_cycle(p)
    assert r.ok, r.message
    theta = r.history.fold_angle.values[:, 0]
    passed = np.flatnonzero(theta < 0)
    assert passed.size and theta[passed[0] - 1] > 0
    assert r.first_intersection_step == passed[0] == r.history.attrs["first_intersection_step"]
    np.testing.assert_array_equal(r.history.intersecting_pairs.values, (theta < 0).astype(int))
    assert "panels pass through each other from step" in r.message
    # in the final shape too when the temporary fold stays past closed (θ̄ < 0)
    assert (r.history.intersecting_pairs.values[-1] == 1) == (theta[-1] < 0)


@pytest.mark.parametrize("name", ["bird", "beelze", "beelze_n", "kresling", "miura"])
def test_the_patterns_at_their_loads_do_not_pass_through_themselves(name):
    r = shape_memory_cycle(getattr(patterns, name)())
    assert r.ok and r.first_intersection_step is None
    assert np.all(r.history.intersecting_pairs.values == 0)


def test_intersections_can_be_left_unchecked():
    r = shape_memory_cycle(patterns.bird(offset=200.0, theta1=0.0), check_intersections=False)
    assert r.first_intersection_step is None and np.all(r.history.intersecting_pairs.values == 0)
