"""Malformed FOLD files are refused with a ValueError naming the field, the index and what was
expected — before anything reaches the solver."""

import copy
import json
from pathlib import Path

import pytest

from lasmp.origami import fold

DATA = Path(__file__).parents[1] / "data" / "fold"
BASE = json.loads((DATA / "two_triangles_2d.fold").read_text())


def variant(**changes):
    data = copy.deepcopy(BASE)
    for key, value in changes.items():
        if value is None:
            data.pop(key, None)
        else:
            data[key] = value
    return data


TRI3 = {"frame_unit": "m", "vertices_coords": [[0, 0], [1, 0], [0.5, 1], [0.5, -1], [0.5, 0.5, 1]],
        "faces_vertices": [[0, 1, 2], [1, 0, 3], [0, 1, 4]]}

CASES = {
    "wrong type": (variant(vertices_coords=[[0, 0], "far", [5, 5], [5, -5]]),
                   r"vertices_coords\[1\]: expected \[x, y\] or \[x, y, z\] \(numbers\), got 'far'"),
    "wrong type (bool)": (variant(edges_vertices=[[0, 1], [1, 2], [2, 0], [0, 3], [3, True]]),
                          r"edges_vertices\[4\]: expected two vertex indices"),
    "not a list": (variant(faces_vertices={"0": [0, 1, 2]}), r"faces_vertices: expected a list, got dict"),
    "index out of range": (variant(edges_vertices=[[0, 1], [1, 2], [2, 0], [0, 3], [3, 9]]),
                           r"edges_vertices\[4\]: vertex 9 is out of range; expected indices 0 … 3"),
    "face index out of range": (variant(faces_vertices=[[0, 1, 2], [1, 0, -1]]),
                                r"faces_vertices\[1\]: vertex -1 is out of range"),
    "non-simple face": ({"frame_unit": "m", "vertices_coords": [[0, 0], [1, 0], [0, 1], [1, 1]],
                         "faces_vertices": [[0, 1, 2, 3]]},
                        r"faces_vertices\[0\]: \[0, 1, 2, 3\] is not a simple polygon: its sides \(1, 2\) and \(3, 0\) cross"),
    "repeated vertex": (variant(faces_vertices=[[0, 1, 2, 1], [1, 0, 3]]),
                        r"faces_vertices\[0\]: \[0, 1, 2, 1\] repeats a vertex: it is not a simple polygon"),
    "degenerate face": ({"frame_unit": "m", "vertices_coords": [[0, 0], [1, 0], [2, 0]], "faces_vertices": [[0, 1, 2]]},
                        r"faces_vertices\[0\]: \[0, 1, 2\] has zero area"),
    "non-convex face": ({"frame_unit": "m", "vertices_coords": [[0, 0], [2, 0], [1, 0.5], [1, 2]],
                         "faces_vertices": [[0, 1, 2, 3]]}, r"faces_vertices\[0\]: \[0, 1, 2, 3\] is not convex"),
    "non-manifold edge": (TRI3, r"edges_vertices\[0\]: edge \[0, 1\] is a side of 3 faces \[0, 1, 2\] \(non-manifold\)"),
    "edge in no face": (variant(edges_vertices=BASE["edges_vertices"] + [[2, 3]],
                                edges_assignment=BASE["edges_assignment"] + ["U"],
                                edges_foldAngle=BASE["edges_foldAngle"] + [0]),
                        r"edges_vertices\[5\]: edge \[2, 3\] is in no face"),
    "face side not an edge": (variant(edges_vertices=[[0, 1], [1, 2], [2, 0], [0, 3], [3, 2]]),
                              r"faces_vertices\[1\]: its side \(0, 3\) is not an edge|faces_vertices\[1\]: its side \(3, 1\)"),
    "unknown assignment": (variant(edges_assignment=["V", "B", "X", "B", "B"]),
                           r"edges_assignment\[2\]: unknown assignment 'X'; expected one of B, M, V, F, U, C, J"),
    "assignment on the wrong edge": (variant(edges_assignment=["B", "B", "B", "B", "B"], edges_foldAngle=None),
                                     r"edges_assignment\[0\]: 'B' \(boundary\) but the edge \[0, 1\] is a side of 2 face"),
    "missing unit and scale": (variant(frame_unit=None), r"frame_unit: is missing; give scale="),
    "custom unit": (variant(frame_unit="furlong"), r"frame_unit: is 'furlong', which has no physical length"),
    "NaN": (variant(vertices_coords=[[0, 0], [10, float("nan")], [5, 5], [5, -5]]),
            r"vertices_coords\[1\]: expected finite numbers"),
    "NaN angle": (variant(edges_foldAngle=[float("nan"), 0, 0, 0, 0]), r"edges_foldAngle\[0\]: expected a finite number"),
    "angle out of range": (variant(edges_foldAngle=[200, 0, 0, 0, 0]),
                           r"edges_foldAngle\[0\]: 200 is out of range; expected degrees in \[-180, 180\]"),
    "rest angle out of range": (variant(**{"edges_lasmp:restAngle": [200, None, None, None, None]}),
                                r"edges_lasmp:restAngle\[0\]: 200 is out of range; expected degrees in \[-180, 180\]"),
    "angle against assignment": (variant(edges_foldAngle=[-30, 0, 0, 0, 0]),
                                 r"edges_foldAngle\[0\]: -30 does not match edges_assignment 'V'; expected >= 0"),
    "mountain given a valley's angle": (variant(edges_assignment=["M", "B", "B", "B", "B"],
                                                edges_foldAngle=[30, 0, 0, 0, 0]),
                                        r"edges_foldAngle\[0\]: 30 does not match edges_assignment 'M'; expected <= 0"),
    "length mismatch": (variant(edges_assignment=["V", "B"]),
                        r"edges_assignment: has 2 entries; expected one per edge of edges_vertices \(5\)"),
    "missing coordinates": (variant(vertices_coords=None), r"vertices_coords: missing; this field is required"),
    "missing faces and edges": (variant(faces_vertices=None, edges_vertices=None, edges_assignment=None,
                                        edges_foldAngle=None), r"faces_vertices: missing, and so is edges_vertices"),
    "3D without faces": (variant(vertices_coords=[[0, 0, 0], [10, 0, 0], [5, 5, 0], [5, 0, 5]], faces_vertices=None),
                         r"faces_vertices: missing; faces can be rebuilt from the edges only for a 2D"),
    "duplicate edge": (variant(edges_vertices=[[0, 1], [1, 2], [2, 0], [0, 3], [1, 0]]),
                       r"edges_vertices\[4\]: edge \[1, 0\] repeats edge 0"),
    "vertex in no face": (variant(vertices_coords=BASE["vertices_coords"] + [[20, 20]]),
                          r"vertices_coords\[4\]: the vertex is in no face"),
    "inconsistent orientation": (variant(faces_vertices=[[0, 1, 2], [0, 1, 3]]),
                                 r"faces_vertices\[1\]: faces 0 and 1 both run edge \[0, 1\] the same way"),
    "crossing edges (faces rebuilt)": ({"frame_unit": "m", "vertices_coords": [[0, 0], [1, 0], [1, 1], [0, 1]],
                                        "edges_vertices": [[0, 1], [1, 2], [2, 3], [3, 0], [0, 2], [1, 3]]},
                                       r"edges_vertices\[4\]: edge \[0, 2\] crosses edge 5 \[1, 3\]"),
    "dangling edge (faces rebuilt)": ({"frame_unit": "m", "vertices_coords": [[0, 0], [1, 0], [0, 1], [0.3, 0.3]],
                                       "edges_vertices": [[0, 1], [1, 2], [2, 0], [0, 3]]},
                                      r"edges_vertices\[3\]: edge \[0, 3\] is in no face"),
    "a piece inside a face (faces rebuilt)": (
        {"frame_unit": "m", "vertices_coords": [[0, 0], [4, 0], [4, 4], [0, 4], [1, 1], [2, 1], [1, 2]],
         "edges_vertices": [[0, 1], [1, 2], [2, 3], [3, 0], [4, 5], [5, 6], [6, 4]]},
        r"the piece with vertex \d lies inside the face \[0, 1, 2, 3\] of another piece"),
    "frame parent out of range": ({**BASE, "file_frames": [{"frame_parent": 5, "frame_inherit": True}]},
                                  r"frame_parent \(frame 1\): expected a frame index 0 … 1, got 5"),
}


@pytest.mark.parametrize("case", CASES)
def test_malformed_file_is_refused_naming_field_and_index(case):
    data, message = CASES[case]
    frame = 1 if "frame parent" in case else 0
    with pytest.raises(ValueError, match=message):
        fold.read(data, frame=frame)


def test_the_same_from_a_file_on_disk_and_bad_json(tmp_path):
    path = tmp_path / "bad.fold"
    path.write_text(json.dumps(CASES["index out of range"][0]))
    with pytest.raises(ValueError, match=r"FOLD edges_vertices\[4\]: vertex 9 is out of range"):
        fold.read(path)
    path.write_text('{"vertices_coords": [[0, 0], [1, NaN], [0, 1]], "faces_vertices": [[0, 1, 2]], "frame_unit": "m"}')
    with pytest.raises(ValueError, match=r"vertices_coords\[1\]: expected finite numbers"):
        fold.read(path)  # Python's json accepts NaN: the reader does not
    path.write_text("{not json")
    with pytest.raises(ValueError, match="not valid JSON"):
        fold.read(path)
    path.write_text("[1, 2]")
    with pytest.raises(ValueError, match="top level must be a JSON object"):
        fold.read(path)


def test_a_file_that_cannot_be_read_and_numbers_beyond_the_floats_are_named(tmp_path):
    """A missing file or a directory were OSErrors from pathlib, bytes that are no UTF-8 a UnicodeDecodeError
    naming no file, and an integer beyond the largest float (JSON allows it) an OverflowError from math.isfinite."""
    with pytest.raises(ValueError, match=r"FOLD file .*nope.fold: cannot be read \(No such file or directory\)"):
        fold.read(tmp_path / "nope.fold")
    with pytest.raises(ValueError, match=r"FOLD file .*: cannot be read \(Is a directory\)"):
        fold.read(tmp_path)
    path = tmp_path / "binary.fold"
    path.write_bytes(b"\xff\xfe{}")
    with pytest.raises(ValueError, match=r"FOLD file .*binary.fold: not UTF-8 text"):
        fold.read(path)
    path.write_text('{"frame_unit": "m", "vertices_coords": [[0, 0], [1, 1' + "0" * 400 + '], [0, 1]], '
                    '"faces_vertices": [[0, 1, 2]]}')
    with pytest.raises(ValueError, match=r"vertices_coords\[1\]: expected finite numbers"):
        fold.read(path)


def test_bad_options_and_problem_inputs():
    with pytest.raises(ValueError, match="fold_angles"):
        fold.read(BASE, fold_angles="maybe")
    with pytest.raises(ValueError, match="flat_folds"):
        fold.read(BASE, flat_folds="soft")
    with pytest.raises(ValueError, match="scale = -1 is out of range"):
        fold.read(BASE, scale=-1)
    p = fold.read(BASE)
    with pytest.raises(ValueError, match="supports: none given and the file has no vertices_lasmp:fixed"):
        p.problem(materials={"mu": 1e9, "KF": 1.0, "Kstar": 1.0}, loads=[])
    with pytest.raises(ValueError, match="materials: none given and the file has no file_lasmp:materials"):
        p.problem(supports=[(0, 1, 1, 1)], loads=[])
    with pytest.raises(ValueError, match=r"missing \['Kstar'\]"):
        p.problem(supports=[(0, 1, 1, 1)], loads=[], materials={"mu": 1e9, "KF": 1.0})
    with pytest.raises(ValueError, match=r"node selector \{'z': 'top'\}: z must be 'min', 'max' or a number"):
        p.problem(supports=[{"nodes": {"z": "top"}, "fix": "xyz"}], loads=[], materials={"mu": 1e9, "KF": 1, "Kstar": 1})
    with pytest.raises(ValueError, match=r"node selector \{'x': 0.5\} selects nothing"):
        p.select_nodes({"x": 0.5})
    with pytest.raises(ValueError, match="unknown key 'colour'"):
        p.select_edges({"colour": "red"})
    with pytest.raises(ValueError, match=r"node selector \{'index': \[-1\]\}: index out of range; expected 0 … 3"):
        p.select_nodes([-1])  # (not Python's last element)
    with pytest.raises(ValueError, match=r"loads\[0\] follower face 2 is out of range: the pattern has 2 faces"):
        p.problem(supports=[(0, 1, 1, 1)], materials={"mu": 1e9, "KF": 1, "Kstar": 1},
                  loads=[{"nodes": [0], "follower": {"face": 2}, "magnitude": 1.0}])


def test_a_follower_load_with_a_sign_that_is_not_one_is_refused(tmp_path):
    """A FOLD file's follower load with sign 0.5 had its force halved without a word (the sign scaled it)."""
    from lasmp.origami import patterns

    bird = patterns.bird()
    data = json.loads(fold.write(tmp_path / "bird.fold", bird).read_text())
    assert data["file_lasmp:loads"][0]["type"] == "PanelFollowerLoad"
    data["file_lasmp:loads"][0]["sign"] = [0.5]
    with pytest.raises(ValueError, match=r"FOLD file_lasmp:loads: cannot rebuild the load .*PanelFollowerLoad: "
                                         r"sign = \[0.5\] is not allowed: must be \+1 or -1"):
        fold.read(data).problem()


def test_one_number_is_taken_in_any_of_numpys_forms():
    """scale=np.array(1e-3) and scale=np.float32(1e-3) were refused while np.float64 was taken; a selector's
    {"x": np.int64(0)} or {"x": np.array(0.0)} was refused while np.float64(0.0) was taken."""
    import numpy as np

    metres = fold.read(BASE, scale=1e-3).nodes
    for scale in (np.array(1e-3), np.float64(1e-3)):
        assert (fold.read(BASE, scale=scale).nodes == metres).all()
    assert fold.read(BASE, scale=np.float32(0.5)).scale == 0.5
    for bad in (True, "1e-3", [1e-3], np.array([1e-3]), np.nan, 0.0):
        with pytest.raises(ValueError, match=r"scale = .* is out of range: must be a finite number > 0"):
            fold.read(BASE, scale=bad)
    p = fold.read(BASE)
    left = p.select_nodes({"x": 0.0}).tolist()
    for x in (0, np.int64(0), np.array(0.0), np.array(0)):
        assert p.select_nodes({"x": x}).tolist() == left, repr(x)
    for bad in (True, [0.0], np.nan):
        with pytest.raises(ValueError, match=r"node selector \{'x': .*\}: x must be 'min', 'max' or a number \(m\)"):
            p.select_nodes({"x": bad})
