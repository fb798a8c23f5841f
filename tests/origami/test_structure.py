"""Discretisation counts and bad input."""

import numpy as np
import pytest

from lasmp.origami import build_structure, check_supports, patterns, shape_memory_cycle
from lasmp.origami.assembly import Model
from lasmp.origami.mgdcm import check_tangent

QUAD = np.array([[0.0, 0.0, 0.0], [0.1, 0.0, 0.0], [0.12, 0.07, 0.0], [0.0, 0.05, 0.0]])
FIX_ALL = [(0, 1, 1, 1), (1, 1, 1, 1), (3, 1, 1, 1)]


def test_n4b5_on_a_quad():
    s = build_structure(QUAD, [(0, 1, 2, 3)], FIX_ALL, scheme="N4B5", mu=1e9)
    assert s.n_nodes == 4 and len(s.bars) == 5 and len(s.triangles) == 2
    assert s.n_folds == 0 and len(s.bends) == 1
    # the bending hinge lies on the shorter diagonal (1–3 here: 0.112 m < 0.139 m)
    assert set(s.bends[0][1:3].tolist()) == {1, 3}


def test_n5b8_on_a_quad():
    s = build_structure(QUAD, [(0, 1, 2, 3)], FIX_ALL, scheme="N5B8", mu=1e9)
    assert s.n_nodes == 5 and len(s.bars) == 8 and len(s.triangles) == 4
    assert s.n_folds == 0 and len(s.bends) == 4
    # the added node is the intersection of the diagonals 0–2 and 1–3
    c = s.nodes[4]
    for a, b in ((0, 2), (1, 3)):
        d = QUAD[b] - QUAD[a]
        assert np.linalg.norm(np.cross(c - QUAD[a], d)) <= 1e-15
    # bends are stress-free in the given state, folds default to it too
    assert np.allclose(s.hinge_rest_angle, np.pi)


def test_two_quads_share_one_fold_and_the_moduli_differ():
    nodes = np.vstack([QUAD, [[0.12, -0.05, 0.0], [0.2, 0.03, 0.0]]])
    s = build_structure(nodes, [(0, 1, 2, 3), (1, 4, 5, 2)], FIX_ALL, scheme="N4B5", mu=1e9, KF=1.0, KB=7.0)
    assert s.n_folds == 1 and len(s.bends) == 2
    assert set(s.folds[0][1:3].tolist()) == {1, 2}
    assert s.hinge_modulus[0] == 1.0 and np.all(s.hinge_modulus[1:] == 7.0)
    assert np.allclose(s.hinge_length[0], np.linalg.norm(QUAD[2] - QUAD[1]))


@pytest.mark.parametrize(
    "panels, supports, kwargs, match",
    [
        ([(0, 1, 7)], FIX_ALL, {}, r"panel 0 \(0, 1, 7\) refers to node 7, which is out of range"),
        ([(0, 1, 2)], [(9, 1, 1, 1)], {}, r"support row 0 .* node 9, which is out of range"),
        ([(0, 1, 1)], FIX_ALL, {}, r"panel 0 .* repeats a node"),
        ([(0, 1, 2, 3)], FIX_ALL, {"scheme": "N4B6"}, r"scheme 'N4B6' is not allowed \(did you mean 'N4B5'\?\)"),
        ([(0, 2, 1, 3)], FIX_ALL, {}, r"panel 0 \(0, 2, 1, 3\) is not convex"),
        ([(0, 1)], FIX_ALL, {}, r"panel 0 \(0, 1\) has fewer than 3 nodes"),
        ([(0, 1, 2, 3)], FIX_ALL, {"mu": -1.0}, r"parameter 'mu' = -1 Pa is out of range"),
    ],
)
def test_bad_input_names_the_culprit(panels, supports, kwargs, match):
    with pytest.raises(ValueError, match=match):
        build_structure(QUAD, panels, supports, **{"mu": 1e9, **kwargs})


@pytest.mark.parametrize(
    "panels, supports, kwargs, match",
    [  # each was taken, truncated or wrapped (panel (1, 3.7, 2) built (1, 3, 2); row (1.9, ...) fixed node 1)
        ([(0, 3.7, 2)], FIX_ALL, {}, r"panel 0 \(0, 3.7, 2\) refers to node 3.7, which is not a node index: "
                                      r"nodes are numbered 0 … 3"),
        ([(0, -1, 2)], FIX_ALL, {}, r"panel 0 \(0, -1, 2\) refers to node -1, which is out of range: "
                                     r"nodes are numbered 0 … 3"),
        ([(0, True, 2)], FIX_ALL, {}, r"panel 0 \(0, True, 2\) refers to node True, which is not a node index"),
        ([(0, "1", 2)], FIX_ALL, {}, r"panel 0 \(0, '1', 2\) refers to node '1', which is not a node index"),
        ([(0, 1, 2)], [(0, 1, 1, 1), (1.9, 1, 1, 1), (3, 1, 1, 1)], {},
         r"support row 1 \(1.9, 1, 1, 1\) refers to node 1.9, which is not a node index"),
        ([(0, 1, 2)], [(0, 1, 1, 1), (-1, 1, 1, 1)], {}, r"support row 1 \(-1, 1, 1, 1\) refers to node -1, "
                                                          r"which is out of range"),
        ([(0, 1, 2)], [(0, 1, 1, 1), (1, 0.5, 1, 1)], {},
         r"support row 1 \(1, 0.5, 1, 1\): fix_x = 0.5 is not allowed: a support flag is 0 or 1 \(False or True\)"),
        ([(0, 1, 2)], [(0, 1, 1, 1), (1, 1, "no", 1)], {},
         r"support row 1 \(1, 1, 'no', 1\): fix_y = 'no' is not allowed: a support flag is 0 or 1"),
        ([(0, 1, 2)], FIX_ALL, {"extra_bars": [(0, 2.5)]}, r"extra bar 0 \(0, 2.5\) refers to node 2.5, which is not"),
        ([(0, 1, 2)], FIX_ALL, {"mu": [1e9, 1e9]}, r"parameter 'mu' = \[1000000000.0, 1000000000.0\] is not "
                                                   r"allowed: must be one number \(Pa\)"),
        ([(0, 1, 2)], FIX_ALL, {"mu": np.inf}, r"parameter 'mu' = inf Pa is out of range: must be > 0 Pa and <= 1e\+15 Pa"),
        ([(0, 1, 2)], FIX_ALL, {"KF": np.array([1.0, 2.0])}, r"parameter 'KF' = .* must be one number \(N\)"),
        ([(0, 1, 2), (0, 2, 3)], FIX_ALL, {"fold_rest_angle": [1.0, 2.0]},
         r"parameter 'fold_rest_angle' has shape \(2,\): must be one angle \(rad\) or one per fold, shape \(1,\)"),
    ],
)
def test_indices_flags_and_moduli_are_checked_not_truncated(panels, supports, kwargs, match):
    with pytest.raises(ValueError, match=match):
        build_structure(QUAD, panels, supports, **{"mu": 1e9, **kwargs})


@pytest.mark.parametrize("nodes, panels, supports, kwargs, match", [
    # each was a TypeError, unpacking's ValueError or numpy's conversion message, naming nothing of the input
    ([["a", 0, 0]] * 4, [(0, 1, 2)], FIX_ALL, {}, r"parameter 'nodes' = .* is not a number or an array of numbers"),
    ([[0, 0, 0], [1, 0]], [(0, 1, 2)], FIX_ALL, {}, r"parameter 'nodes' = .* is not a number"),
    (QUAD, None, FIX_ALL, {}, r"panels = None is not allowed: give a list of rows"),
    (QUAD, [(0, 1, 2)], None, {}, r"supports = None is not allowed: give a list of rows"),
    (QUAD, [(0, 1, 2)], [5], {}, r"supports row 0 = 5 is not allowed: give a sequence"),
    (QUAD, [(0, 1, 2)], FIX_ALL, {"extra_bars": [(0, 1, 2)]}, r"extra_bars row 0 = \(0, 1, 2\) is not allowed: "
                                                               r"give 2 entries"),
    (QUAD, [(0, 1, 2)], FIX_ALL, {"bend_edges": None}, r"bend_edges = None is not allowed: give a list of rows"),
    # (the same panel twice made three folds between coincident triangles)
    (QUAD, [(0, 1, 2), (2, 0, 1)], FIX_ALL, {}, r"panel 1 \(2, 0, 1\) has the nodes of panel 0 \(0, 1, 2\): "
                                               r"give each panel once"),
])
def test_malformed_nodes_panels_supports_and_edge_lists_are_named(nodes, panels, supports, kwargs, match):
    with pytest.raises(ValueError, match=match):
        build_structure(nodes, panels, supports, **{"mu": 1e9, **kwargs})


def test_integral_floats_and_bool_flags_are_indices_and_flags():
    a = build_structure(QUAD, [(0, 1, 2), (0, 2, 3)], [(0, 1, 1, 1), (1, True, False, 1), (3, 1, 1, 1)], mu=1e9)
    b = build_structure(QUAD, np.array([[0.0, 1.0, 2.0], [0.0, 2.0, 3.0]]),
                        np.array([[0, 1, 1, 1], [1.0, 1.0, 0.0, 1.0], [3, 1, 1, 1]]), mu=1e9, fold_rest_angle=3.0)
    assert a.panels == b.panels == ((0, 1, 2), (0, 2, 3))
    np.testing.assert_array_equal(a.fixed, b.fixed)
    assert a.fixed[1].tolist() == [True, False, True] and b.hinge_rest_angle[0] == 3.0


def test_degenerate_panel():
    nodes = np.array([[0.0, 0, 0], [1.0, 0, 0], [2.0, 0, 0], [0, 1.0, 0]])
    with pytest.raises(ValueError, match=r"panel 1 \(0, 1, 2\) is degenerate"):
        build_structure(nodes, [(0, 1, 3), (0, 1, 2)], [(0, 1, 1, 1)], mu=1e9)


def test_edge_shared_by_three_panels():
    nodes = np.array([[0.0, 0, 0], [1.0, 0, 0], [0.5, 1, 0], [0.5, -1, 0], [0.5, 0, 1]])
    with pytest.raises(ValueError, match=r"edge \(0, 1\) is shared by 3 triangles"):
        build_structure(nodes, [(0, 1, 2), (1, 0, 3), (0, 1, 4)], [(0, 1, 1, 1)], mu=1e9)


def test_supports_leaving_a_rigid_body_mode():
    # bird with only nodes 1 and 3 (the hinge) fixed: rotation about the hinge is free
    p = patterns.bird()
    s = build_structure(p.nodes, p.panels, [(1, 1, 1, 1), (3, 1, 1, 1)], mu=1e9)
    with pytest.raises(ValueError, match=r"rigid-body mode .*rotation about y.*nodes that move: \[0, 2\]"):
        check_supports(s)
    with pytest.raises(ValueError, match=r"no degree of freedom is fixed"):
        check_supports(build_structure(p.nodes, p.panels, [], mu=1e9))


def test_singular_tangent_names_the_free_dofs():
    # supports remove the rigid-body modes, but a dangling node with a single bar
    # has no stiffness normal to the bar: a mechanism the rank test must catch
    nodes = np.array([[0.0, 0, 0], [1.0, 0, 0], [0, 1.0, 0], [0, 0, 1.0], [2.0, 0, 0]])
    s = build_structure(nodes, [(0, 1, 2)], [(0, 1, 1, 1), (1, 1, 1, 1), (2, 1, 1, 1), (3, 1, 1, 1)],
                        mu=1e9, extra_bars=[(1, 4)])
    with pytest.raises(ValueError, match=r"tangent stiffness is singular; the zero-stiffness mode moves node 4"):
        check_tangent(Model(s))


def test_a_mechanism_whose_dofs_each_have_stiffness_is_singular():
    # free nodes 3 and 4 on four bars: six DOFs, four bars, every DOF with a stiffness of its own (the
    # diagonal is 200–3800 N/m) — the LU of the tangent scaled to a unit diagonal still finds the two zero modes
    nodes = np.array([[0.0, 0, 0], [1.0, 0, 0], [0, 1.0, 0], [0.3, 0.3, 1.0], [0.8, 0.2, 1.1]])
    s = build_structure(nodes, [(0, 1, 2)], [(0, 1, 1, 1), (1, 1, 1, 1), (2, 1, 1, 1)], mu=1e9,
                        extra_bars=[(0, 3), (1, 4), (3, 4), (2, 3)])
    assert np.all(np.abs(Model(s).state(np.zeros(s.n_dofs), 0.0).tangent.diagonal()) > 100.0)
    with pytest.raises(ValueError, match=r"tangent stiffness is singular; the zero-stiffness mode moves node [34]"):
        check_tangent(Model(s))


@pytest.mark.parametrize("KF", [1e-7, 1e-8, 1e-10])
def test_soft_folds_beside_stiff_bars_are_not_singular(KF):
    # the Bird's 25 GPa bars and folds of K = 1e-7 … 1e-10 N: the unscaled tangent's pivots lie 1e-13 … 1e-16
    # apart, and check_tangent refused the problem as singular ("add supports") although its path is exact:
    # 135° loaded and 90° temporary (4.3) to 1.4e-10° (9e-14° for K ≥ 1e-8 N).  (At K = 1e-12 N the fold's
    # own stiffness is below eps of the bars' and it is refused; the path would fail there, status 2.)
    p = patterns.bird(mu=25e9, KF=KF, Kstar=2 * KF)
    check_tangent(p.model())
    r = shape_memory_cycle(p)
    assert r.ok, r.message
    h = r.history
    assert h.response.values[h.phase.values == 0][-1] == pytest.approx(135.0, abs=1e-9)
    assert h.response.values[-1] == pytest.approx(90.0, abs=1e-9)
    with pytest.raises(ValueError, match=r"tangent stiffness is singular; the zero-stiffness mode moves node 0 z"):
        check_tangent(patterns.bird(mu=25e9, KF=1e-12).model())


def test_cycle_options_are_checked():
    p = patterns.bird()
    with pytest.raises(ValueError, match=r"unknown option 'initial_stp' \(did you mean 'initial_step'\?\)"):
        shape_memory_cycle(p, initial_stp=0.1)
    with pytest.raises(ValueError, match=r"light_reactive 'bar' is not allowed \(did you mean 'bars'\?\)"):
        shape_memory_cycle(p, scene={"light_reactive": "bar"})
    with pytest.raises(ValueError, match=r"light_reactive 'fold' is not allowed \(did you mean 'folds'\?\)"):
        shape_memory_cycle(p, scene={"light_reactive": "fold"})
    with pytest.raises(ValueError, match=r"parameter 'Kstar' = -1 N is out of range"):
        shape_memory_cycle(p, Kstar=-1.0)
    with pytest.raises(ValueError, match=r"control 'arc' is not allowed"):
        shape_memory_cycle(p, control="arc")
    with pytest.raises(ValueError, match=r"control 'displacement' is not allowed"):
        shape_memory_cycle(p, control="displacement")
    with pytest.raises(ValueError, match=r"parameter 'R' = 0 m is out of range"):
        patterns.bird(R=0.0)
    with pytest.raises(ValueError, match=r"parameter 'N' = 2 is out of range"):
        patterns.beelze_n(N=2)
    with pytest.raises(ValueError, match=r"unknown option 'rtol_forces' \(did you mean 'rtol_force'\?\)"):
        patterns.kresling(rtol_forces=1e-8)


def test_n5b8_on_a_convex_pentagon_and_n4b5_refuses_it():
    phi = 2 * np.pi * np.arange(5) / 5
    nodes = np.column_stack([np.cos(phi), np.sin(phi), np.zeros(5)]) * 0.05
    s = build_structure(nodes, [tuple(range(5))], [(0, 1, 1, 1), (1, 1, 1, 1), (2, 1, 1, 1)], mu=1e9)
    assert s.n_nodes == 6 and len(s.bars) == 10 and len(s.triangles) == 5 and len(s.bends) == 5
    assert np.allclose(s.nodes[5], 0.0, atol=1e-17)
    with pytest.raises(ValueError, match=r"panel 0 has 5 nodes; scheme 'N4B5' discretises triangles and quadrilaterals"):
        build_structure(nodes, [tuple(range(5))], [(0, 1, 1, 1)], mu=1e9, scheme="N4B5")


@pytest.mark.parametrize("N", [5, 23])
def test_beelze_n_counts_as_in_the_thesis(N):
    # §4.4: 3N + 1 nodes, 4N panels, 7N bars, 5N folding hinges
    s = patterns.beelze_n(N=N).structure
    assert (s.n_nodes, len(s.panels), len(s.bars), s.n_folds, len(s.bends)) == (3 * N + 1, 4 * N, 7 * N, 5 * N, 0)


def test_kresling_and_beelze_counts():
    s = patterns.kresling().structure  # 4 rings of 12
    assert (s.n_nodes, len(s.triangles)) == (48, 3 * 24)
    assert len(s.bars) == 4 * 12 + 3 * 24  # ring edges + two diagonals per node and gap
    assert s.n_folds == 3 * 24 + 2 * 12  # diagonals of each gap + the inner rings
    b = patterns.beelze().structure
    assert (b.n_nodes, len(b.bars), b.n_folds) == (5, 8, 4)
    assert sorted(tuple(sorted(f[1:3])) for f in b.folds.tolist()) == [(0, 1), (0, 2), (0, 3), (0, 4)]


def _two_triangles(rho_deg):
    """Two unit triangles on the edge 0 → 1, the second folded by ``rho_deg`` from flat: the fold's θ = π − ρ."""
    c, s = np.cos(np.radians(rho_deg)), np.sin(np.radians(rho_deg))
    return np.array([[0, 0, 0], [1, 0, 0], [0.5, 1, 0], [0.5, -c, s]], float), [(0, 1, 2), (1, 0, 3)]


@pytest.mark.parametrize("rho", [170.0, -172.0])
def test_a_fold_resting_in_a_tan_zone_warns_with_its_moment(rho):
    """θ0 = π − ρ (10°, or 352°) lies outside the default linear zone [15°, 345°]: the law (3.15) is not
    moment-free there.  The warning's moment is the closed form L K [(θb − θ0) + (2w/π) tan(π(θ0 − θb)/(2w))]
    (θb the zone's end, w = 15°), written out here; the assembled model's force at the rest state is not zero."""
    from lasmp.origami.problem import OrigamiProblem

    nodes, panels = _two_triangles(rho)
    s = build_structure(nodes, panels, [(0, 1, 1, 1), (1, 1, 1, 1), (2, 1, 1, 1)], mu=1e6, KF=2.0)
    theta0 = s.hinge_rest_angle[0]
    w = np.radians(15.0)
    edge = np.radians(15.0) if theta0 < np.pi else np.radians(345.0)
    moment = 1.0 * 2.0 * ((edge - theta0) + 2 * w / np.pi * np.tan(np.pi * (theta0 - edge) / (2 * w)))
    with pytest.warns(UserWarning, match=r"1 hinge\(s\) rest outside their linear zone") as record:
        problem = OrigamiProblem("two", s, (), 2.0, 1.0, response=None)
    text = str(record[0].message)
    assert f"rests at {np.degrees(theta0):.6g}°" in text and f"moment of {moment:.3g} N·m" in text
    assert abs(moment) > 1e-3
    assert np.abs(problem.model().state(np.zeros(s.n_nodes * 3), 0.0).internal_force).max() > 1e-4


@pytest.mark.parametrize("rho, zones", [(160.0, {}), (170.0, {"theta1": np.radians(5.0)}), (170.0, {"theta1": 0.0})])
def test_a_fold_resting_in_its_linear_zone_does_not_warn(rho, zones):
    """θ0 = 20° inside [15°, 345°]; 10° inside [5°, 345°]; with the lower zone switched off (θ1 = 0) there is
    no tan zone below: no warning, and the rest state carries no force."""
    import warnings

    from lasmp.origami.problem import OrigamiProblem

    nodes, panels = _two_triangles(rho)
    s = build_structure(nodes, panels, [(0, 1, 1, 1), (1, 1, 1, 1), (2, 1, 1, 1)], mu=1e6, KF=2.0, **zones)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        problem = OrigamiProblem("two", s, (), 2.0, 1.0, response=None)
    assert np.abs(problem.model().state(np.zeros(s.n_nodes * 3), 0.0).internal_force).max() < 1e-12
