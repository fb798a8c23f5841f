"""FOLD export: every built-in pattern round trips (the same problem, the same temporary shape),
the frames reproduce the cycle's history, and the file keeps the spec's field types."""

import json
from pathlib import Path

import numpy as np
import pytest
from fold_helpers import check_fold_spec, fold_angles_of

from lasmp.origami import fold, patterns, shape_memory_cycle
from lasmp.origami.fold.hinges import hinge_edges, hinge_signs, to_theta
from lasmp.origami.patterns import PATTERNS

DATA = Path(__file__).parents[1] / "data" / "fold"
ARRAYS = ("nodes", "triangles", "triangle_panel", "bars", "bar_length", "bar_area", "bar_mu", "hinges",
          "hinge_length", "hinge_modulus", "hinge_rest_angle", "theta1", "theta2", "fixed")


@pytest.fixture(scope="module", params=["bird", "beelze", "beelze_n", "kresling", "miura"])
def exported(request, tmp_path_factory):
    problem = PATTERNS[request.param]()
    result = shape_memory_cycle(problem)
    path = fold.write(tmp_path_factory.mktemp("fold") / f"{request.param}.fold", problem, result)
    return problem, result, path


def test_the_builtin_patterns_are_registered_for_the_round_trip():
    assert {"bird", "beelze", "beelze_n", "kresling", "miura"} <= set(PATTERNS)


def test_a_written_pattern_reads_back_as_the_same_problem_and_cycle(exported):
    problem, result, path = exported
    again = fold.read(path).problem()  # supports, loads, response and materials from the lasmp: fields
    s, t = problem.structure, again.structure
    assert t.n_input_nodes == s.n_input_nodes and t.panels == s.panels and t.n_folds == s.n_folds
    assert t.scheme == s.scheme
    for name in ARRAYS:  # node order and discretisation survive, to the bit
        np.testing.assert_array_equal(getattr(t, name), getattr(s, name), err_msg=name)
    assert again.name == problem.name and again.response == problem.response
    assert (again.KF, again.Kstar) == (problem.KF, problem.Kstar)
    assert again.solver_options == problem.solver_options and again.parameters == problem.parameters
    assert [type(a) for a in again.loads] == [type(b) for b in problem.loads]
    for a, b in zip(again.loads, problem.loads):
        np.testing.assert_array_equal(a.force(s.nodes), b.force(s.nodes))
        np.testing.assert_array_equal(a.depends_on, b.depends_on)
    second = shape_memory_cycle(again)
    assert result.ok and second.ok
    np.testing.assert_array_equal(second.nodes_temporary, result.nodes_temporary)


def test_the_frames_reproduce_the_history(exported):
    problem, result, path = exported
    data = json.loads(path.read_text())
    s, h = problem.structure, result.history
    frames = data["file_frames"]
    assert len(frames) == h.sizes["step"] and "animation" in data["file_classes"]
    x = s.nodes[None] + h["displacement"].values
    n = s.n_input_nodes
    edge, sigma = hinge_edges(s, data["edges_vertices"]), hinge_signs(s, data["faces_lasmp:flip"])
    for i, frame in enumerate(frames):
        assert frame["frame_inherit"] is True and frame["frame_parent"] == 0
        np.testing.assert_array_equal(frame["vertices_coords"], x[i, :n])
        if s.n_nodes > n:
            np.testing.assert_array_equal(frame["frame_lasmp:addedNodesCoords"], x[i, n:])
        assert frame["frame_lasmp:loadFactor"] == h["load_factor"].values[i]
        assert frame["frame_lasmp:phase"] == ("loading", "unloading")[int(h["phase"].values[i])]
        assert frame["frame_lasmp:response"] == h["response"].values[i]
        rho = np.array(frame["edges_foldAngle"])[edge[: s.n_folds]]
        theta = h["fold_angle"].values[i]
        back = to_theta(rho, sigma[: s.n_folds])  # the same angle, mod 2π, to round-off
        np.testing.assert_allclose(np.cos(back), np.cos(theta), atol=1e-13)
        np.testing.assert_allclose(np.sin(back), np.sin(theta), atol=1e-13)
    if all(len(p) == 3 for p in s.panels):  # triangles: the face normals give the same angles, independently
        last = frames[-1]
        geo = fold_angles_of(np.array(last["vertices_coords"]), data["faces_vertices"], data["edges_vertices"])
        folds = edge[: s.n_folds]
        np.testing.assert_allclose(geo[folds], np.array(last["edges_foldAngle"])[folds], atol=1e-9)


def test_the_written_file_keeps_the_spec(exported):
    problem, result, path = exported
    data = json.loads(path.read_text())
    assert data["file_spec"] == 1.2 and data["file_creator"].startswith("lasmp ") and data["frame_unit"] == "m"
    frames = check_fold_spec(data)
    key = frames[0]
    for fr in frames[1:]:  # inherited from the key frame
        assert fr["faces_vertices"] == key["faces_vertices"] and fr["edges_vertices"] == key["edges_vertices"]
        assert fr["frame_unit"] == "m" and fr["vertices_lasmp:fixed"] == key["vertices_lasmp:fixed"]
    # faces of the input panels (not the N5B8 triangles), consistently oriented, counter-clockwise if flat
    assert len(key["faces_vertices"]) == len(problem.panels)
    assert [sorted(f) for f in key["faces_vertices"]] == [sorted(p) for p in problem.panels]
    runs = {}
    for face in key["faces_vertices"]:
        for a in range(len(face)):
            runs.setdefault(frozenset((face[a], face[(a + 1) % len(face)])), []).append((face[a], face[(a + 1) % len(face)]))
    assert all(len(r) == 1 or r[0] == r[1][::-1] for r in runs.values())
    if "2D" in key["frame_attributes"]:
        for face in key["faces_vertices"]:
            p = np.array(key["vertices_coords"])[face]
            assert np.sum(p[:, 0] * np.roll(p[:, 1], -1) - np.roll(p[:, 0], -1) * p[:, 1]) > 0
    # the key frame's fold angles are those of its geometry
    pattern = fold.read(path)
    np.testing.assert_allclose(pattern.fold_angle, np.array(key["edges_foldAngle"], dtype=float)
                               + np.where(np.isnan(pattern.fold_angle), np.nan, 0), atol=1e-9, equal_nan=True)
    assert len(data["edges_lasmp:foldAngleIrradiated"]) == len(key["edges_vertices"])
    assert data["file_lasmp:cycle"]["status"] == 0


def test_a_frame_of_the_animation_reads_back_at_its_shape(exported):
    problem, result, path = exported
    last = fold.read(path, frame=len(json.loads(path.read_text())["file_frames"]))  # (the key frame is 0)
    np.testing.assert_array_equal(last.nodes, result.nodes_temporary[: problem.structure.n_input_nodes])


def test_a_file_read_from_fold_writes_back_its_own_edges_and_assignments(tmp_path):
    p = fold.read(DATA / "sampler_2d.fold")
    q = p.problem(supports=[{"nodes": {"y": "min"}, "fix": "xyz"}, {"nodes": {"nearest": [0, 1e-3, 0]}, "fix": "z"}],
                  loads=[{"nodes": {"y": "max"}, "force": [0.0, 0.0, 0.02]}],
                  materials={"mu": 0.25e9, "KF": 1.0, "Kstar": 1.0})
    r = shape_memory_cycle(q)
    path = fold.write(tmp_path / "sampler.fold", q, r)
    data = json.loads(path.read_text())
    check_fold_spec(data)
    assert data["edges_assignment"] == list(p.assignment) and data["edges_vertices"] == p.edges.tolist()
    q2 = fold.read(path).problem()
    for name in ARRAYS:
        np.testing.assert_array_equal(getattr(q2.structure, name), getattr(q.structure, name), err_msg=name)
    np.testing.assert_array_equal(shape_memory_cycle(q2).nodes_temporary, r.nodes_temporary)


def test_write_obj(tmp_path):
    problem = patterns.beelze_n(5)
    path = fold.write_obj(tmp_path / "b.obj", problem.nodes, problem)
    lines = path.read_text().splitlines()
    v = np.array([[float(a) for a in line.split()[1:]] for line in lines if line.startswith("v ")])
    f = [[int(a) - 1 for a in line.split()[1:]] for line in lines if line.startswith("f ")]
    np.testing.assert_array_equal(v, problem.nodes[: problem.structure.n_input_nodes])
    assert [sorted(a) for a in f] == [sorted(b) for b in problem.panels]
    with pytest.raises(ValueError, match="nodes: expected finite coordinates of shape"):
        fold.write_obj(tmp_path / "c.obj", problem.nodes[:3], problem)


def test_a_plain_fold_file_without_lasmp_fields(tmp_path):
    problem = patterns.kresling(2)
    result = shape_memory_cycle(problem)
    data = json.loads(fold.write(tmp_path / "k.fold", problem, result, lasmp=False).read_text())
    assert not [k for k in data if ":" in k] and not [k for f in data["file_frames"] for k in f if ":" in k]
    check_fold_spec(data)
    p = fold.read(tmp_path / "k.fold")  # a foreign file: supports and loads re-attached by selectors
    q = p.problem(supports=[{"nodes": {"z": "min"}, "fix": "xyz"}], loads=[{"nodes": {"z": "max"}, "force": [0, 0, -11.0]}],
                  materials=PATTERNS["kresling"].materials, scheme="N5B8")
    assert q.structure.n_folds == problem.structure.n_folds
    np.testing.assert_allclose(shape_memory_cycle(q).nodes_temporary, result.nodes_temporary, atol=1e-12)


def test_write_refuses_what_is_no_problem_and_a_directory(tmp_path):
    from lasmp.origami import fold, patterns

    with pytest.raises(ValueError, match=r"problem = 'bird' is not an OrigamiProblem \(build it: lasmp.origami.patterns.bird\(\)\)"):
        fold.write(tmp_path / "a.fold", "bird")
    problem = patterns.bird()
    with pytest.raises(ValueError, match=r"problem = .* is not an OrigamiProblem"):
        fold.write_obj(tmp_path / "a.obj", problem.structure.nodes, problem.model())
    with pytest.raises(ValueError, match=r"path '.*' is a directory: give the file to write"):
        fold.write(tmp_path, problem)
    assert fold.write(tmp_path / "b.fold", problem).is_file()


def test_to_dict_and_write_refuse_what_is_no_cycle_of_the_problem(tmp_path):
    """A text or a number as the result was an AttributeError ('str' object has no attribute 'history'), a problem
    given as a text to to_dict another; another pattern's cycle numpy's 'operands could not be broadcast'."""
    bird, miura = patterns.bird(), patterns.miura()
    for bad in ("bird-cycle", 3):
        with pytest.raises(ValueError, match=rf"result = {bad!r} is not a cycle's result: give what "
                                             r"shape_memory_cycle\(problem\) returns"):
            fold.write(tmp_path / "a.fold", bird, bad)
    with pytest.raises(ValueError, match=r"problem = 'bird' is not an OrigamiProblem"):
        fold.to_dict("bird")
    with pytest.raises(ValueError, match=r"result is the cycle of a structure of 4 nodes, problem 'miura' has 49"):
        fold.to_dict(miura, shape_memory_cycle(bird))
    assert not (tmp_path / "a.fold").exists()
