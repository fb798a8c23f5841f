"""FOLD import: hand-written files of the spec (tests/data/fold), conventions, frames, units,
assignments, rebuilt faces, rigid folding to edges_foldAngle, and an independent Miura-ori."""

import json
from pathlib import Path

import numpy as np
import pytest
from fold_helpers import fold_angles_of, miura_fold
from scipy.spatial.transform import Rotation

from lasmp.origami import fold, patterns, shape_memory_cycle
from lasmp.origami.dihedral import dihedral_angle

DATA = Path(__file__).parents[1] / "data" / "fold"
MATERIALS = {"mu": 0.25e9, "KF": 1.0, "Kstar": 1.0}


def test_a_valley_folds_the_faces_towards_their_normals_and_maps_to_theta_pi_minus_rho():
    flat, folded = fold.read(DATA / "two_triangles_2d.fold"), fold.read(DATA / "two_triangles_3d.fold")
    assert flat.flat and not folded.flat and flat.scale == folded.scale == 0.01  # frame_unit "cm"
    # the 2D crease pattern folded rigidly to its 90° valley is the 3D file's geometry
    np.testing.assert_allclose(flat.nodes, folded.nodes, atol=1e-17)
    np.testing.assert_allclose(folded.nodes[3], [0.05, 0.0, 0.05])
    # the geometry's fold angle (by face normals, independently) is the file's, and lasmp's θ = π − ρ
    raw = json.loads((DATA / "two_triangles_3d.fold").read_text())
    assert fold_angles_of(np.array(raw["vertices_coords"], float), raw["faces_vertices"], raw["edges_vertices"])[0] \
        == pytest.approx(90.0)
    q = folded.problem(supports=[(0, 1, 1, 1), (1, 1, 1, 1), (2, 1, 1, 1)], loads=[], materials=MATERIALS)
    s = q.structure
    assert s.n_folds == 1 and dihedral_angle(s.nodes[s.folds])[0] == pytest.approx(np.pi / 2)
    assert s.hinge_rest_angle[0] == pytest.approx(np.pi - np.radians(90.0))
    assert folded.fold_angle[0] == pytest.approx(90.0)


def test_a_3d_file_whose_fold_angles_contradict_its_geometry_is_refused_unless_they_are_rest_angles():
    raw = json.loads((DATA / "two_triangles_3d.fold").read_text())
    raw["edges_foldAngle"][0], raw["edges_assignment"][0] = -60, "M"
    with pytest.raises(ValueError, match=r"edges_foldAngle\[0\].*-60.*geometry folds the edge to 90"):
        fold.read(raw)
    rest = fold.read(raw, fold_angles="rest")
    q = rest.problem(supports=[(0, 1, 1, 1), (1, 1, 1, 1), (2, 1, 1, 1)], loads=[], materials=MATERIALS)
    assert q.structure.hinge_rest_angle[0] == pytest.approx(np.radians(180 + 60))  # θ0 = π − ρ0
    ignored = fold.read(raw, fold_angles="ignore").problem(supports=[(0, 1, 1, 1), (1, 1, 1, 1), (2, 1, 1, 1)],
                                                           loads=[], materials=MATERIALS)
    assert ignored.structure.hinge_rest_angle[0] == pytest.approx(np.pi / 2)


def test_every_assignment_quads_a_pentagon_and_a_cut():
    p = fold.read(DATA / "sampler_2d.fold")
    assert p.scale == 1e-3 and p.flat and len(p.faces) == 6 and len(p.faces[4]) == 5
    # the cut 6-10 runs from the boundary to vertex 6: vertex 10 gets a copy (node 13), 6 does not
    assert p.n_nodes == 14 and p.vertex_origin[13] == 10 and list(p.vertex_origin[:13]) == list(range(13))
    assert sum(a == "C" for a in p.assignment) == 2
    kinds = dict(zip(map(tuple, p.edges.tolist()), p.kind))
    assert kinds[(1, 5)] == kinds[(2, 6)] == kinds[(5, 9)] == kinds[(6, 7)] == "fold"  # V, M, U, V
    assert kinds[(4, 5)] == kinds[(5, 6)] == "bend"  # F (flat_folds="bending"), J
    assert kinds[(0, 1)] == "boundary" and np.all(np.isnan(p.fold_angle[p.edges_of("boundary")]))
    assert fold.read(DATA / "sampler_2d.fold", flat_folds="fold").kind[13] == "fold"
    q = p.problem(supports=[{"nodes": {"y": "min"}, "fix": "xyz"}, {"nodes": {"nearest": [0, 1e-3, 0]}, "fix": "z"}],
                  loads=[{"nodes": {"y": "max"}, "force": [0.0, 0.0, 0.02]}], materials=MATERIALS, scheme="N5B8")
    s = q.structure
    # N5B8: a centre node per quadrilateral and pentagon; four folds; the F and J edges, the
    # panels' inner edges are bends; the cut has no hinge
    assert s.n_nodes == 14 + 6 and s.n_folds == 4 and len(s.bends) == 2 + 4 * 5 + 5
    hinge_edges = {frozenset(h[1:3]) for h in s.hinges.tolist()}
    assert frozenset((6, 10)) not in hinge_edges and frozenset((6, 13)) not in hinge_edges
    assert {frozenset(h[1:3]) for h in s.bends.tolist()} >= {frozenset((4, 5)), frozenset((5, 6))}
    assert fold.fold_indices(q, [p.select_edges({"assignment": "M"})[0]])[0] >= 0
    r = shape_memory_cycle(q)
    assert r.ok
    # the sheet folds at the slit: the two copies of vertex 10 part
    moved = np.abs(r.nodes_loaded - q.nodes).max()
    assert moved > 1e-5 and np.linalg.norm(r.nodes_loaded[10] - r.nodes_loaded[13]) > 0.05 * moved


def test_faces_are_rebuilt_from_the_planar_edge_graph():
    given, rebuilt = fold.read(DATA / "sampler_2d.fold"), fold.read(DATA / "sampler_edges_only_2d.fold")

    def canonical(p):  # the faces on the file's vertices, each up to its starting vertex
        out = []
        for face in p.faces:
            face = [int(p.vertex_origin[v]) for v in face]
            k = face.index(min(face))
            out.append(tuple(face[k:] + face[:k]))
        return sorted(out)

    assert canonical(given) == canonical(rebuilt)
    for face in rebuilt.faces:  # counter-clockwise
        x = rebuilt.nodes[list(face)]
        assert np.sum(x[:, 0] * np.roll(x[:, 1], -1) - np.roll(x[:, 0], -1) * x[:, 1]) > 0
    assert sorted(rebuilt.assignment) == sorted(given.assignment)  # lower case read as upper case
    assert rebuilt.n_nodes == 14


def test_frames_inherit_from_their_parents_and_the_key_frame_is_the_default():
    key = fold.read(DATA / "frames_inherit.fold")
    assert key.frame == 0 and key.flat and key.scale == 0.0254
    one = fold.read(DATA / "frames_inherit.fold", frame=1)
    assert one.frame == 1 and not one.flat and one.faces == key.faces and one.assignment == key.assignment
    assert one.fold_angle[4] == pytest.approx(-90.0)  # the frame's geometry: a 90° mountain
    np.testing.assert_allclose(one.nodes[3], 0.0254 * np.array([0.5, 0.5, -np.sqrt(0.5)]))
    two = fold.read(DATA / "frames_inherit.fold", frame=2)  # inherits frame 1, its own unit
    np.testing.assert_allclose(two.nodes, one.nodes / 25.4, rtol=1e-15)
    with pytest.raises(ValueError, match=r"FOLD vertices_coords \(frame 3\): missing"):  # (no inherit, no geometry)
        fold.read(DATA / "frames_inherit.fold", frame=3)
    with pytest.raises(ValueError, match="frame = 4 is out of range"):
        fold.read(DATA / "frames_inherit.fold", frame=4)


@pytest.mark.parametrize("frame", [-1, -4, -5, 4, 1.5, True, None, [1]])
def test_a_frame_outside_the_file_is_named_with_the_frames_it_has(frame):
    """frame=-1 read the last frame and -4 the key frame (Python's count from the end), while node, element
    and selector indices refuse a negative one; the message named 0 … 3 all along."""
    with pytest.raises(ValueError, match=r"^frame = .* is out of range: the file has 4 frame\(s\), 0 \(key frame\) … 3"):
        fold.read(DATA / "frames_inherit.fold", frame=frame)
    if isinstance(frame, int) and frame < 0:
        with pytest.raises(ValueError, match=r"\(the last is 3: a negative frame is not counted from the end\)$"):
            fold.read(DATA / "frames_inherit.fold", frame=frame)


def test_a_frame_is_one_integer_in_any_of_numpys_forms():
    one = fold.read(DATA / "frames_inherit.fold", frame=1)
    for frame in (np.int64(1), np.array(1), 1.0):
        again = fold.read(DATA / "frames_inherit.fold", frame=frame)
        assert again.frame == 1 and (again.nodes == one.nodes).all()


def test_units_scale_and_a_dict_in_memory():
    raw = json.loads((DATA / "two_triangles_2d.fold").read_text())
    raw["frame_unit"] = "unit"
    with pytest.raises(ValueError, match=r"frame_unit: is 'unit'.*give scale="):
        fold.read(raw)
    del raw["frame_unit"]
    with pytest.raises(ValueError, match=r"frame_unit: is missing.*give scale="):
        fold.read(raw)
    p = fold.read(raw, scale=0.5)
    assert p.scale == 0.5 and p.nodes[1, 0] == 5.0 and p.name == "fold"
    raw["vertices_coords"] = np.array(raw["vertices_coords"], dtype=float)  # NumPy arrays in memory
    assert fold.read({**raw, "frame_unit": "um"}).nodes[1, 0] == pytest.approx(1e-5)
    assert {u: fold.UNITS[u] for u in ("m", "cm", "mm", "um", "nm", "in", "pt")}["pt"] == pytest.approx(0.0254 / 72)
    old = json.loads((DATA / "two_triangles_2d.fold").read_text())  # spec 1.0 named it edges_foldAngles
    old["edges_foldAngles"] = old.pop("edges_foldAngle")
    np.testing.assert_array_equal(fold.read(old).nodes, fold.read(DATA / "two_triangles_2d.fold").nodes)


@pytest.fixture(scope="module")
def miura_3d():
    al = np.radians(60.0)
    V = 20.0 / np.sqrt(1 + np.cos(np.radians(30.0)) ** 2 * np.tan(al) ** 2)  # panels at 30° to the xy-plane
    return miura_fold(3, 3, 20.0, 20.0, 60.0, V), miura_fold(3, 3, 20.0, 20.0, 60.0, V, flat=True)


def test_an_independent_miura_crease_pattern_folds_rigidly_to_its_3d_state(miura_3d):
    folded3d, cp = miura_3d
    a, b = fold.read(folded3d), fold.read(cp)
    assert b.flat and not a.flat
    # same shape up to a rigid motion (face 0 stays in the flat frame)
    rot, _ = Rotation.align_vectors(a.nodes - a.nodes.mean(0), b.nodes - b.nodes.mean(0))
    assert np.abs(rot.apply(b.nodes - b.nodes.mean(0)) - (a.nodes - a.nodes.mean(0))).max() < 1e-14
    np.testing.assert_allclose(a.fold_angle, b.fold_angle, atol=1e-9, equal_nan=True)
    bad = {**cp, "edges_foldAngle": [r * 1.1 for r in cp["edges_foldAngle"]]}
    with pytest.raises(ValueError, match="do not fold the pattern rigidly"):
        fold.read(bad)


def test_two_creases_on_one_line_given_opposite_angles_are_refused():
    """A 2 × 2 grid folded along its middle line: the creases 1–4 (M, −20°) and 4–7 (V, +20°) cannot both
    hold — the faces follow whichever crease places them, and the vertices still agree, so only a check of
    every crease's own angle finds it (this file was read, and exported with edge 9 at −20° marked V)."""
    grid = {"frame_unit": "cm", "vertices_coords": [[x, y] for y in range(3) for x in range(3)],
            "faces_vertices": [[0, 1, 4, 3], [1, 2, 5, 4], [3, 4, 7, 6], [4, 5, 8, 7]],
            "edges_vertices": [[0, 1], [1, 2], [2, 5], [5, 8], [8, 7], [7, 6], [6, 3], [3, 0], [1, 4], [4, 7], [3, 4],
                               [4, 5]],
            "edges_assignment": ["B"] * 8 + ["M", "V", "U", "F"], "edges_foldAngle": [0] * 8 + [-20, 20, 0, 0]}
    with pytest.raises(ValueError, match=r"edges_foldAngle\[9\]: the fold angles do not fold the pattern rigidly: "
                                         r"this crease is given 20°, but the others fold its faces 2 and 3 to -20°"):
        fold.read(grid)
    consistent = {**grid, "edges_assignment": ["B"] * 8 + ["M", "M", "U", "F"],
                  "edges_foldAngle": [0] * 8 + [-20, -20, 0, 0]}
    np.testing.assert_allclose(fold.read(consistent).fold_angle[[8, 9]], [-20.0, -20.0], atol=1e-12)  # (degrees)


def test_an_independent_miura_runs_the_cycle_with_selected_supports_and_loads_as_the_builtin_one(miura_3d):
    folded3d, _ = miura_3d
    p = fold.read(folded3d)
    supports = [{"nodes": {"z": "min"}, "fix": "z"}, {"nodes": {"nearest": [0, 0, 0]}, "fix": "xyz"},
                {"nodes": {"x": "max", "y": "min"}, "fix": "yz"}]
    loads = [{"nodes": {"x": "min"}, "force": [3.0, 0.0, 0.0]}, {"nodes": {"x": "max"}, "force": [-3.0, 0.0, 0.0]}]
    q = p.problem(supports=supports, loads=loads, materials=MATERIALS, scheme="N4B5", KB=10.0)
    r = shape_memory_cycle(q)
    builtin = patterns.miura()
    np.testing.assert_allclose(q.nodes, builtin.nodes, atol=1e-15)
    np.testing.assert_array_equal(q.structure.fixed, builtin.structure.fixed)
    r0 = shape_memory_cycle(builtin)
    assert r.ok and r0.ok
    np.testing.assert_allclose(r.nodes_temporary, r0.nodes_temporary, atol=1e-9)
    assert np.abs(r.nodes_temporary - q.nodes).max() > 1e-4  # it did deform


def test_a_3d_file_is_checked_to_angle_tol():
    """The 3D file folds its valley to 90° (by construction): a stated 90.2° is 4 × the default angle_tol
    (0.05°) off and refused, 90.02° is within it, and angle_tol = 0.5° accepts 90.2°."""
    raw = json.loads((DATA / "two_triangles_3d.fold").read_text())
    raw["edges_foldAngle"][0] = 90.2
    with pytest.raises(ValueError, match=r"edges_foldAngle\[0\].*90.2.*geometry folds the edge to 90"):
        fold.read(raw)
    assert fold.read(raw, angle_tol=0.5).fold_angle[0] == pytest.approx(90.0, abs=1e-9)
    raw["edges_foldAngle"][0] = 90.02
    assert fold.read(raw).fold_angle[0] == pytest.approx(90.0, abs=1e-9)


def test_a_hinge_folded_flat_is_a_full_valley_or_mountain():
    """ρ = σ (π − θ) in [−180°, 180°]: θ = 0 (closed on the normals' side) is the valley 180° for σ = +1 and
    the mountain −180° for σ = −1; θ = 2π the reverse; θ = π is flat (0°)."""
    from lasmp.origami.fold.hinges import to_fold_angle

    np.testing.assert_array_equal(to_fold_angle([0.0, np.pi, 2 * np.pi], 1.0), [180.0, 0.0, -180.0])
    np.testing.assert_array_equal(to_fold_angle([0.0, 2 * np.pi], -1.0), [-180.0, 180.0])



def test_an_unassigned_crease_of_angle_0_in_a_3d_file_is_not_checked():
    """'U' with fold angle 0 is a crease whose angle the file does not know: a 3D file may fold it as its
    geometry says without contradicting it, while the file's other angles are checked; the same crease
    given as a valley or mountain of 0° contradicts the geometry (an independent Miura-ori, folded)."""
    V = 10.0 / np.sqrt(1 + np.cos(np.radians(30.0)) ** 2 * np.tan(np.radians(60.0)) ** 2)  # panels at 30°
    raw = miura_fold(1, 1, 10.0, 10.0, 60.0, V)
    e = next(i for i, a in enumerate(raw["edges_assignment"]) if a in "MV")
    folded = raw["edges_foldAngle"][e]
    assert abs(folded) > 1.0
    raw["edges_foldAngle"][e], raw["edges_assignment"][e] = 0.0, "U"
    assert fold.read(raw).fold_angle[e] == pytest.approx(folded, abs=1e-6)
    raw["edges_assignment"][e] = "V" if folded > 0 else "M"
    with pytest.raises(ValueError, match=rf"edges_foldAngle\[{e}\].*geometry folds the edge to"):
        fold.read(raw)


def bent_sheet(h):
    """Two unit squares joined along 1–4, the first bent: its corner 3 lifted by ``h`` (m) off the plane of
    the other three."""
    x = [[0, 0, 0], [1, 0, 0], [2, 0, 0], [0, 1, h], [1, 1, 0], [2, 1, 0]]
    return {"frame_unit": "m", "vertices_coords": x, "faces_vertices": [[0, 1, 4, 3], [1, 2, 5, 4]]}


BENT_SUPPORTS = [(0, 1, 1, 1), (1, 1, 1, 1), (4, 1, 1, 1), (2, 0, 0, 1)]
BENT_MATERIALS = {"mu": 1e9, "KF": 1.0, "Kstar": 1.0}


@pytest.mark.parametrize("scheme", ["N5B8", "N4B5"])
def test_a_bent_face_is_discretised_as_given_and_stress_free(scheme):
    """A non-planar face is a panel like any other: its corners stay where the file puts them, N5B8's added
    node is the midpoint of the diagonals' common perpendicular (N4B5 cuts the shorter diagonal), and the
    bending hinges inside it are stress-free in the bent shape."""
    from lasmp.origami.assembly import Model

    data = bent_sheet(0.5)
    problem = fold.read(data).problem(supports=BENT_SUPPORTS, loads=[], materials=BENT_MATERIALS, scheme=scheme)
    s = problem.structure
    np.testing.assert_array_equal(s.nodes[: s.n_input_nodes], np.array(data["vertices_coords"], dtype=float))
    if scheme == "N5B8":  # the diagonals s (1, 1, 0) and (1, 0, 0) + t (-1, 1, h) come nearest at s = 1/2,
        h, t = 0.5, 1.0 / (2.0 + 0.5**2)  # t = 1/(2 + h²): the added node is the midpoint between them
        centre = 0.5 * (np.array([0.5, 0.5, 0.0]) + np.array([1.0 - t, t, h * t]))
        np.testing.assert_allclose(s.nodes[s.n_input_nodes], centre, rtol=1e-12)
    else:
        bars = {tuple(sorted(b)) for b in s.bars.tolist()}  # the bent face cut along 0–4 (√2 against √2.25)
        assert s.n_nodes == s.n_input_nodes and (0, 4) in bars and (1, 3) not in bars
    force = Model(s).internal_force(np.zeros(s.n_dofs))
    assert np.max(np.abs(force)) < 1e-9 * problem.KF  # (the bent shape is the stress-free one)


@pytest.mark.parametrize("scheme", ["N5B8", "N4B5"])
@pytest.mark.parametrize("h", [1e-3, 0.1, 1.0])
def test_a_bent_face_written_by_lasmp_reads_back(tmp_path, scheme, h):
    """lasmp writes the fold angle of the triangle its discretisation puts at the edge; the check of a 3-D
    file's fold angles tried the faces' vertices only, not N5B8's added node, and refused lasmp's own file
    ("2.85528° but the geometry folds the edge to 5.71059°" for h = 0.1, 21.8° against 45° for h = 1)."""
    problem = fold.read(bent_sheet(h)).problem(supports=BENT_SUPPORTS, loads=[], materials=BENT_MATERIALS,
                                               scheme=scheme)
    again = fold.read(fold.write(tmp_path / "bent.fold", problem)).problem()
    for name in ("nodes", "hinges", "hinge_rest_angle"):
        np.testing.assert_array_equal(getattr(again.structure, name), getattr(problem.structure, name))


def bent_crease_file(h, rho):
    """``bent_sheet(h)`` with its crease 1–4 stated as folded to ``rho`` (deg) and edge ``crease`` its index."""
    data = bent_sheet(h)
    p = fold.read(data)
    crease = int(p.edges_of("fold")[0])
    angles = [0.0] * len(p.edges)
    angles[crease] = rho
    return {**data, "edges_vertices": p.edges.tolist(), "edges_foldAngle": angles,
            "edges_assignment": ["U" if k == "fold" else "B" for k in p.kind]}, crease


def bent_crease_angle(h, scheme):
    """The fold angle (deg, valley > 0) of the crease 1–4 of ``bent_sheet(h)`` on the model's triangles, by hand:
    the flat face 1-2-5-4 against the triangle of the bent face at the edge, whose far point c is N5B8's centre
    (``test_a_bent_face_is_discretised_as_given_and_stress_free``) or, for N4B5 (diagonal 0–4), corner 0 of
    the flat triangle 0-1-4.  Seen along the edge (x = 1, z = 0), c lies at (1 − c_x) outward and c_z up."""
    if scheme == "N4B5":
        return 0.0
    t = 1.0 / (2.0 + h**2)
    c = 0.5 * (np.array([0.5, 0.5, 0.0]) + np.array([1.0 - t, t, h * t]))
    return float(np.degrees(np.arctan2(c[2], 1.0 - c[0])))


@pytest.mark.parametrize("scheme", ["N5B8", "N4B5"])
@pytest.mark.parametrize("h", [0.1, 1.0])
@pytest.mark.parametrize("reading", ["corner", "model"])
def test_rest_angles_beside_a_bent_face_leave_the_read_in_geometry_in_equilibrium(scheme, h, reading):
    """fold_angles='rest' with the angle the geometry gives: the file's crease is 'corner' the angle to the bent
    face's lifted corner 3, atan(h) (45° for h = 1, what another tool, or lasmp before, reads), or 'model' the
    model's own.  Either is the geometry's, so θ0 is the model's angle on its own triangles (21.8° N5B8, 0°
    N4B5 for h = 1; the file's 45° was θ0 before, a residual of 0.84 N, 0.79 N) and the read-in geometry is in
    equilibrium: the residual below 1e-9 KF (N; the crease is 1 m long), the crease's energy stationary by
    central differences (1e-6 m), and θ0 the hand-computed angle."""
    from lasmp.origami.assembly import Model
    from lasmp.origami.fold.hinges import hinge_signs, to_fold_angle

    expected = bent_crease_angle(h, scheme)
    rho = float(np.degrees(np.arctan(h))) if reading == "corner" else expected
    data, crease = bent_crease_file(h, rho)
    p = fold.read(data, fold_angles="rest")
    assert np.isnan(p.rest_angle[crease])  # the geometry's: stress-free
    assert p.model_fold_angle(scheme)[crease] == pytest.approx(expected, rel=1e-12, abs=1e-12)
    assert p.fold_angle[crease] == pytest.approx(bent_crease_angle(h, "N5B8"), rel=1e-12)  # the default scheme
    problem = p.problem(supports=BENT_SUPPORTS, loads=[], materials=BENT_MATERIALS, scheme=scheme)
    s = problem.structure
    assert s.n_folds == 1
    theta0 = s.hinge_rest_angle[0]
    assert float(to_fold_angle(theta0, hinge_signs(s, p.flip)[0])) == pytest.approx(expected, rel=1e-12, abs=1e-12)
    force = Model(s).internal_force(np.zeros(s.n_dofs))
    assert np.max(np.abs(force[s.free_dofs])) < 1e-9 * problem.KF
    folds = next(f for f in s.families() if f.name == "folds")  # the crease's energy L K (θ − θ0)²/2 alone
    rng, delta = np.random.default_rng(0), 1e-6

    def energy(x):
        return folds.evaluate(x[folds.connectivity]).energy.sum()

    for _ in range(3):
        v = rng.standard_normal(s.nodes.shape)
        slope = (energy(s.nodes + delta * v) - energy(s.nodes - delta * v)) / (2 * delta)
        assert abs(slope) < 1e-9 * problem.KF * np.linalg.norm(v)  # (the file's 45° gave 0.1–0.8 N · |v|)


def test_a_rest_angle_off_every_reading_of_a_bent_face_is_the_files_with_a_warning():
    """30° beside the bent face of h = 1, whose triangles at the crease read 0°, 21.8° or 45°: a rest angle
    the geometry does not have, kept (θ0 = π − ρ, pre-stressed as fold_angles='rest' says) and warned about,
    naming the edge and the model's angle; 'fold' refuses it, naming both."""
    from lasmp.origami.fold.hinges import hinge_signs, to_fold_angle

    data, crease = bent_crease_file(1.0, 30.0)
    with pytest.warns(UserWarning, match=rf"edges_foldAngle\[{crease}\]: 30° as a rest angle beside a bent .*"
                                         r"0° … 45° \(N5B8's: 21\.8014°\).*pre-stressed"):
        p = fold.read(data, fold_angles="rest")
    assert p.rest_angle[crease] == 30.0
    s = p.problem(supports=BENT_SUPPORTS, loads=[], materials=BENT_MATERIALS).structure
    assert float(to_fold_angle(s.hinge_rest_angle[0], hinge_signs(s, p.flip)[0])) == pytest.approx(30.0, rel=1e-12)
    with pytest.raises(ValueError, match=rf"edges_foldAngle\[{crease}\].*30° but the geometry folds the edge to "
                                         r"21.8014° \(N5B8's triangles; any triangle at the edge or the faces' "
                                         r"normals: 0° … 45°\)"):
        fold.read(data)


def test_rest_angles_beside_planar_faces_are_the_files_to_1e_9_degrees():
    """Planar faces keep their behaviour: a rest angle 0.02° off the geometry's 90° (inside angle_tol) is the
    file's, exactly, without a warning; the geometry's own 90° leaves θ0 the model's dihedral, bit for bit."""
    import warnings

    from lasmp.origami.fold.hinges import hinge_signs, to_theta

    raw = json.loads((DATA / "two_triangles_3d.fold").read_text())
    supports = [(0, 1, 1, 1), (1, 1, 1, 1), (2, 1, 1, 1)]
    for rho in (90.02, 90.0):
        raw["edges_foldAngle"][0] = rho
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            p = fold.read(raw, fold_angles="rest")
        s = p.problem(supports=supports, loads=[], materials=MATERIALS).structure
        geometry = dihedral_angle(s.nodes[s.folds])[0]
        expected = to_theta(rho, hinge_signs(s, p.flip)[0]) if rho != 90.0 else geometry
        assert s.hinge_rest_angle[0] == expected
        assert p.fold_angle[0] == pytest.approx(90.0, abs=1e-12)


@pytest.mark.parametrize("scheme", ["N5B8", "N4B5"])
@pytest.mark.parametrize("h", [1e-3, 1.0])
def test_a_bent_face_written_by_lasmp_reads_back_its_fold_angles(tmp_path, scheme, h):
    """lasmp writes the crease's angle on its own triangles, and reads it back as the pattern's fold angle
    (the file's scheme); read as rest angles the same file rebuilds the same stress-free structure."""
    from lasmp.origami.assembly import Model

    problem = fold.read(bent_sheet(h)).problem(supports=BENT_SUPPORTS, loads=[], materials=BENT_MATERIALS,
                                               scheme=scheme)
    path = fold.write(tmp_path / "bent.fold", problem)
    written = np.array(json.loads(path.read_text())["edges_foldAngle"], dtype=float)
    again = fold.read(path)
    folds = again.edges_of("fold")
    assert again.scheme == scheme
    np.testing.assert_allclose(again.fold_angle[folds], written[folds], rtol=0, atol=1e-12)
    assert written[folds[0]] == pytest.approx(bent_crease_angle(h, scheme), rel=1e-12, abs=1e-12)
    rest = fold.read(path, fold_angles="rest").problem()
    for name in ("nodes", "hinges", "hinge_rest_angle"):
        np.testing.assert_array_equal(getattr(rest.structure, name), getattr(problem.structure, name))
    s = rest.structure
    assert np.max(np.abs(Model(s).internal_force(np.zeros(s.n_dofs))[s.free_dofs])) < 1e-9 * rest.KF


def test_angle_distance_is_taken_round_the_180_degree_seam():
    """179.9° and −179.9° are 0.2° apart (not 359.8°), ±180° and 0°/360° are the same angle; radians too."""
    from lasmp.origami.fold.hinges import angle_distance

    np.testing.assert_allclose(angle_distance([179.9, -180.0, 10.0, 0.0, 350.0, 90.0],
                                              [-179.9, 180.0, -10.0, 360.0, -350.0, -90.0]),
                               [0.2, 0.0, 20.0, 0.0, 20.0, 180.0], rtol=0, atol=1e-12)
    assert angle_distance(np.pi - 0.1, 0.1 - np.pi, period=2 * np.pi) == pytest.approx(0.2, rel=1e-12)
    assert np.isnan(angle_distance(np.nan, 0.0))


def closed_triangles(rho):
    """Two triangles on the edge 0 → 1 (along x), the second, 1-0-3, folded about it by ``rho`` (deg) towards
    the first's normal +z: vertex 3 at (1/2, −cos ρ, sin ρ); ρ past 180° is a fold closed past shut, which the
    geometry reads as the mountain ρ − 360°."""
    c, s = np.cos(np.radians(rho)), np.sin(np.radians(rho))
    return {"frame_unit": "m", "vertices_coords": [[0, 0, 0], [1, 0, 0], [0.5, 1, 0], [0.5, -c, s]],
            "faces_vertices": [[0, 1, 2], [1, 0, 3]], "edges_vertices": [[0, 1], [1, 2], [2, 0], [0, 3], [3, 1]],
            "edges_assignment": ["V", "B", "B", "B", "B"], "edges_foldAngle": [0.0] * 5}


def test_the_fold_check_of_a_3d_file_wraps_at_180_degrees():
    """A valley stated 179.98° whose faces the geometry folds 0.04° past shut (−179.98°, by the faces' normals
    independently) is within angle_tol (0.05°) round the seam, and the pattern's angle is the geometry's; it was
    refused, 359.96° off.  179.9° is 0.12° off and still refused."""
    data = closed_triangles(180.02)
    x = np.array(data["vertices_coords"], dtype=float)
    assert fold_angles_of(x, data["faces_vertices"], data["edges_vertices"])[0] == pytest.approx(-179.98, abs=1e-9)
    data["edges_foldAngle"][0] = 179.98
    assert fold.read(data).fold_angle[0] == pytest.approx(-179.98, abs=1e-9)
    data["edges_foldAngle"][0] = 179.9
    with pytest.raises(ValueError, match=r"edges_foldAngle\[0\]: 179.9° but the geometry folds the edge to -179.98°"):
        fold.read(data)


def test_a_rest_angle_at_the_seam_of_a_planar_hinge_is_the_geometrys():
    """A hinge folded shut reads θ = 0, the valley 180°; the file's rest angle −180° is the same angle round the
    seam, so θ0 stays the geometry's 0 (it was replaced by to_theta(−180°) = 2π: the hinge 2π off its rest
    angle, a moment of 2π KF L); −179.99° is another angle and is kept."""
    from lasmp.origami.fold.hinges import hinge_signs, to_theta

    supports = [(0, 1, 1, 1), (1, 1, 1, 1), (2, 1, 1, 1)]
    data = closed_triangles(180.0)
    data["vertices_coords"][3] = [0.5, 1.0, 0.0]  # exactly shut: vertex 3 on vertex 2
    data["edges_assignment"][0] = "M"
    for rho in (-180.0, -179.99):
        data["edges_foldAngle"][0] = rho
        p = fold.read(data, fold_angles="rest")
        with pytest.warns(UserWarning, match="rest outside their linear zone"):  # shut is the law's pole
            s = p.problem(supports=supports, loads=[], materials=MATERIALS).structure
        geometry = dihedral_angle(s.nodes[s.folds])[0]
        assert geometry == 0.0 and p.fold_angle[0] == 180.0
        expected = geometry if rho == -180.0 else to_theta(rho, hinge_signs(s, p.flip)[0])
        assert s.hinge_rest_angle[0] == expected


def folded_bent_sheet(phi):
    """``bent_sheet(1)`` with its flat face turned about the crease 1–4 (the line x = 1, z = 0) by ``phi`` (deg)
    towards +z: every reading of the crease (a triangle's or the normals about the edge) is the unfolded one
    + ``phi``, the model's N5B8 angle ``phi`` + 21.8014°, N4B5's ``phi``."""
    c, s = np.cos(np.radians(phi)), np.sin(np.radians(phi))
    data = bent_sheet(1.0)
    data["vertices_coords"] = [[0, 0, 0], [1, 0, 0], [1 + c, 0, s], [0, 1, 1.0], [1, 1, 0], [1 + c, 1, s]]
    p = fold.read(data)
    crease = int(p.edges_of("fold")[0])
    return {**data, "edges_vertices": p.edges.tolist(), "edges_foldAngle": [0.0] * len(p.edges),
            "edges_assignment": ["U" if k == "fold" else "B" for k in p.kind]}, crease


@pytest.mark.parametrize("scheme", ["N5B8", "N4B5"])
def test_rest_angles_beside_a_bent_face_are_compared_round_the_seam(scheme):
    """The bent sheet folded by 160°: its crease reads 160° … 205°, i.e. 160° … −155° in FOLD's range, N5B8's
    181.8014° = −178.1986°.  A rest angle of the model's own reading, written in [−180, 180], is the geometry's:
    no warning, the read-in geometry in equilibrium (before, −178.2° was 360° from 181.8°: a warning and θ0 off
    by 360°); 'fold' accepts it; 120° is off every reading and the warning names the arc 160° … −155°."""
    import warnings

    from lasmp.origami.assembly import Model
    from lasmp.origami.fold.hinges import wrap_fold_angle

    data, crease = folded_bent_sheet(160.0)
    expected = float(wrap_fold_angle(160.0 + bent_crease_angle(1.0, scheme)))
    assert fold.read(data).model_fold_angle(scheme)[crease] == pytest.approx(expected, abs=1e-9)
    data["edges_foldAngle"][crease] = round(float(wrap_fold_angle(160.0 + bent_crease_angle(1.0, "N5B8"))), 4)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        p = fold.read(data, fold_angles="rest")
    assert np.isnan(p.rest_angle[crease])
    linear = {**BENT_MATERIALS, "theta1": 0.0, "theta2": 360.0}  # (θ = 358.2° is past the default θ2 = 345°)
    problem = p.problem(supports=BENT_SUPPORTS, loads=[], materials=linear, scheme=scheme)
    s = problem.structure
    assert np.max(np.abs(Model(s).internal_force(np.zeros(s.n_dofs))[s.free_dofs])) < 1e-9 * problem.KF
    assert fold.read(data).fold_angle[crease] == pytest.approx(-178.1986, abs=1e-4)
    data["edges_foldAngle"][crease] = 120.0
    with pytest.warns(UserWarning, match=r"120° as a rest angle .* fold it to 160° … -155°"):
        fold.read(data, fold_angles="rest")


@pytest.mark.parametrize("h", [0.5, 1.0])
@pytest.mark.parametrize("reading", ["about the edge", "between the normals"])
def test_a_face_normal_reading_of_a_bent_face_is_the_geometrys(h, reading):
    """A tool that writes the fold angle from the faces' (Newell) normals.  By hand: the bent face 0-1-4-3 of
    ``bent_sheet(h)`` has the Newell normal Σ x_k × x_{k+1} = (0, 0, 1) + (h, −h, 1) = (h, −h, 2), the flat
    face (0, 0, 1), the crease runs t = (0, 1, 0) in face 0.  About the edge (the normals' parts normal to t):
    ρ = atan2(h, 2) (26.57° for h = 1); between the normals in full (Rabbit Ear's reading):
    ρ = atan2(|n_f × n_g|, n_f·n_g) = atan2(√2 h, 2) (35.26°), a valley (the flat face's centre (3/2, 1/2, 0)
    lies on the bent face's normal side: n_f·(1, 0, −h/4) = h/2 > 0).  Neither is any triangle's reading
    (0°, atan h, N5B8's), and either was refused by 'fold' and warned about by 'rest'; now the file reads
    as given ('fold') and stress-free ('rest')."""
    import warnings

    from lasmp.origami.assembly import Model

    rho = float(np.degrees(np.arctan2(h, 2.0) if reading == "about the edge" else np.arctan2(np.sqrt(2.0) * h, 2.0)))
    triangles = [0.0, float(np.degrees(np.arctan(h))), bent_crease_angle(h, "N5B8")]
    assert min(abs(rho - t) for t in triangles) > 0.5  # (10 × angle_tol: 0.8° from N5B8 for h = 0.5)
    data, crease = bent_crease_file(h, rho)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert fold.read(data).fold_angle[crease] == pytest.approx(bent_crease_angle(h, "N5B8"), rel=1e-12)
        p = fold.read(data, fold_angles="rest")
    assert np.isnan(p.rest_angle[crease])
    problem = p.problem(supports=BENT_SUPPORTS, loads=[], materials=BENT_MATERIALS)
    s = problem.structure
    assert np.max(np.abs(Model(s).internal_force(np.zeros(s.n_dofs))[s.free_dofs])) < 1e-9 * problem.KF


@pytest.mark.parametrize("written, scheme", [("N5B8", "N4B5"), ("N4B5", "N5B8")])
@pytest.mark.parametrize("offset", [0.0, -5.0])
def test_lasmps_rest_angles_beside_a_bent_face_keep_their_offset_under_another_scheme(tmp_path, written, scheme,
                                                                                     offset):
    """edges_lasmp:restAngle is θ0 on the triangles of the scheme lasmp wrote the file with (its
    file_lasmp:structure): beside the bent face of ``bent_sheet(1)`` N5B8 reads the crease 21.8014°, N4B5 0°
    (``bent_crease_angle``, by hand).  Read with the other scheme, the hinge keeps its offset from the geometry:
    ρ0 = ρ_s + (ρ0_w − ρ_w), so θ − θ0 and the hinge's moment are the written ones, and a stress-free sheet
    (offset 0) stays in equilibrium.  Before, the written ρ0 was put on the other scheme's triangle: residuals
    of 0.38 N (N5B8 → N4B5) and 0.79 N (N4B5 → N5B8) at the read-in geometry."""
    import dataclasses

    from lasmp.origami.assembly import Model
    from lasmp.origami.fold.hinges import hinge_signs, to_fold_angle, to_theta

    p0 = fold.read(bent_sheet(1.0))
    problem = p0.problem(supports=BENT_SUPPORTS, loads=[], materials=BENT_MATERIALS, scheme=written)
    s = problem.structure
    rest = s.hinge_rest_angle.copy()
    rest[0] = to_theta(bent_crease_angle(1.0, written) + offset, hinge_signs(s, p0.flip)[0])
    problem = dataclasses.replace(problem, structure=dataclasses.replace(s, hinge_rest_angle=rest))
    path = fold.write(tmp_path / "bent.fold", problem)
    assert json.loads(path.read_text())["file_lasmp:structure"]["scheme"] == written
    p = fold.read(path)
    crease = int(p.edges_of("fold")[0])
    assert p.rest_scheme[crease] == written and p.scheme == written
    for name in (written, scheme):
        t = p.problem(scheme=name).structure
        assert t.scheme == name and t.n_folds == 1
        rho0 = float(to_fold_angle(t.hinge_rest_angle[0], hinge_signs(t, p.flip)[0]))
        assert rho0 == pytest.approx(bent_crease_angle(1.0, name) + offset, rel=0, abs=1e-12)
        gap = dihedral_angle(t.nodes[t.folds])[0] - t.hinge_rest_angle[0]
        assert gap == pytest.approx(dihedral_angle(s.nodes[s.folds])[0] - rest[0], rel=0, abs=1e-12)
        if offset == 0.0:
            assert t.hinge_rest_angle[0] == dihedral_angle(t.nodes[t.folds])[0]  # exactly the geometry's
            assert np.max(np.abs(Model(t).internal_force(np.zeros(t.n_dofs))[t.free_dofs])) < 1e-9 * problem.KF


def test_a_rest_angle_of_the_files_own_edges_fold_angle_is_not_tied_to_a_scheme():
    """fold_angles='rest' of another tool's file has no scheme: its rest angle (off every reading of the bent
    face) is put on the problem's own triangles, whichever scheme it is (as before)."""
    from lasmp.origami.fold.hinges import hinge_signs, to_fold_angle

    data, crease = bent_crease_file(1.0, 30.0)
    with pytest.warns(UserWarning, match="pre-stressed"):
        p = fold.read(data, fold_angles="rest")
    assert p.rest_scheme[crease] is None
    for scheme in ("N5B8", "N4B5"):
        t = p.problem(supports=BENT_SUPPORTS, loads=[], materials=BENT_MATERIALS, scheme=scheme).structure
        assert float(to_fold_angle(t.hinge_rest_angle[0], hinge_signs(t, p.flip)[0])) == pytest.approx(30.0, rel=1e-12)


def test_a_pattern_is_discretised_once_and_each_problem_gets_its_own_supports_and_materials(monkeypatch):
    """read() discretises the panels (to measure the fold angles, and to refuse what the model cannot
    discretise) and every problem() equips that one discretisation: one build for the read and two problems of
    the sampler (bends, a pentagon, a cut), and each problem's structure is build_structure's for its supports
    and materials, array for array, the first unchanged by the second."""
    import dataclasses

    from lasmp.origami.fold import pattern as fold_pattern
    from lasmp.origami.structure import build_structure

    calls = []
    real = fold_pattern.discretise
    monkeypatch.setattr(fold_pattern, "discretise", lambda *a, **k: calls.append(k["scheme"]) or real(*a, **k))
    p = fold.read(DATA / "sampler_2d.fold")
    supports = ([(0, 1, 1, 1), (1, 1, 1, 1), (4, 1, 1, 1)], [(2, 1, 1, 1), (6, 1, 1, 1), (0, 0, 0, 1)])
    materials = ({**MATERIALS, "area": 1e-6, "theta1": 15.0, "theta2": 345.0},
                 {"mu": 2e9, "KF": 3.0, "Kstar": 1.0, "area": 2e-6, "theta1": 10.0, "theta2": 350.0})
    first = p.problem(supports=supports[0], loads=[], materials=materials[0]).structure
    kept = {f.name: getattr(first, f.name).copy() for f in dataclasses.fields(first)
            if isinstance(getattr(first, f.name), np.ndarray)}
    second = p.problem(supports=supports[1], loads=[], materials=materials[1], KB=0.25).structure
    assert calls == ["N5B8"]
    bends = [tuple(p.edges[e]) for e in p.edges_of("bend")]
    for s, rows, m, KB in ((first, supports[0], materials[0], None), (second, supports[1], materials[1], 0.25)):
        fresh = build_structure(p.nodes, p.panels, rows, mu=m["mu"], KF=m["KF"], KB=KB, area=m["area"],
                                theta1=np.radians(m["theta1"]), theta2=np.radians(m["theta2"]), bend_edges=bends)
        for f in dataclasses.fields(fresh):
            if isinstance(getattr(fresh, f.name), np.ndarray):
                np.testing.assert_array_equal(getattr(s, f.name), getattr(fresh, f.name), err_msg=f.name)
            elif f.name != "info":
                assert getattr(s, f.name) == getattr(fresh, f.name), f.name
    for name, value in kept.items():
        np.testing.assert_array_equal(getattr(first, name), value, err_msg=name)


def test_read_refuses_panels_its_scheme_cannot_discretise():
    """The file's scheme is N4B5, which cuts quadrilaterals only: its pentagon is refused by read(), with
    build_structure's message, as before the discretisation was kept for the problems."""
    raw = json.loads((DATA / "sampler_2d.fold").read_text())
    raw["file_lasmp:structure"] = {"scheme": "N4B5"}
    with pytest.raises(ValueError, match=r"panel 4 has 5 nodes; scheme 'N4B5' discretises triangles and "
                                         r"quadrilaterals only"):
        fold.read(raw)


def test_a_later_frames_rest_angles_are_carried_over_on_the_key_frames_geometry(tmp_path):
    """lasmp writes θ0 once, in the key frame, measured there; frame 1 (inheriting it) has the bent corner at
    h = 0.6 instead of 1.  Read at frame 1 with N4B5 instead of the file's N5B8, the stress-free crease keeps
    the offset it had on the key frame's geometry, 0°: ρ0 = 0° (N4B5's reading of the key frame, by hand), not
    frame 1's N4B5 reading plus the N5B8 offset there (0° + (21.8014° − 15.3885°)); with N5B8 it is the
    written 21.8014°."""
    from lasmp.origami.fold.hinges import hinge_signs, to_fold_angle

    problem = fold.read(bent_sheet(1.0)).problem(supports=BENT_SUPPORTS, loads=[], materials=BENT_MATERIALS)
    data = json.loads(fold.write(tmp_path / "bent.fold", problem).read_text())
    moved = [list(v) for v in data["vertices_coords"]]
    moved[3][2] = 0.6
    data["file_frames"] = [{"frame_parent": 0, "frame_inherit": True, "vertices_coords": moved,
                            "edges_foldAngle": [0.0] * len(data["edges_vertices"])}]
    p = fold.read(data, frame=1, fold_angles="ignore")
    crease = int(p.edges_of("fold")[0])
    assert p.rest_scheme[crease] == "N5B8"
    np.testing.assert_array_equal(p.rest_nodes, np.array(data["vertices_coords"], dtype=float))
    assert p.fold_angle[crease] == pytest.approx(bent_crease_angle(0.6, "N5B8"), rel=1e-12)
    for scheme, expected in (("N4B5", 0.0), ("N5B8", bent_crease_angle(1.0, "N5B8"))):
        s = p.problem(scheme=scheme).structure
        rho0 = float(to_fold_angle(s.hinge_rest_angle[0], hinge_signs(s, p.flip)[0]))
        assert rho0 == pytest.approx(expected, rel=0, abs=1e-12)


@pytest.mark.parametrize("rho", [180.0, 179.99, 180.02, -179.99])
@pytest.mark.parametrize("reverse", [False, True])
def test_fold_angles_at_180_degrees_round_trip_through_a_file(tmp_path, rho, reverse):
    """A crease folded shut (ρ = 180°: θ = 0 or 2π), just short of it or 0.02° past it, with the faces
    oriented either way (reversed faces: the valley a mountain), stress-free and pre-stressed by 5° towards the open side (θ0 in [0, 2π],
    the range build_structure allows): written, edges_foldAngle and edges_lasmp:restAngle are in [−180, 180]
    and the file rebuilds θ0 to 2 ulp (a rest angle within 1e-9° of the geometry's exactly) — no 2π jump at
    the seam."""
    import dataclasses

    from lasmp.origami.fold.hinges import angle_distance

    data = closed_triangles(rho)
    if reverse:
        data["faces_vertices"] = [f[::-1] for f in data["faces_vertices"]]
    del data["edges_vertices"], data["edges_assignment"], data["edges_foldAngle"]
    supports = [(0, 1, 1, 1), (1, 1, 1, 1), (2, 1, 1, 1)]
    linear = {**MATERIALS, "theta1": 0.0, "theta2": 360.0}
    problem = fold.read(data).problem(supports=supports, loads=[], materials=linear)
    s = problem.structure
    theta = s.hinge_rest_angle[0]
    for shift in (0.0, np.radians(5.0) if theta < np.pi else -np.radians(5.0)):
        rest = s.hinge_rest_angle.copy()
        rest[0] += shift
        given = dataclasses.replace(problem, structure=dataclasses.replace(s, hinge_rest_angle=rest))
        written = json.loads(fold.write(tmp_path / "shut.fold", given).read_text())
        e = int(np.flatnonzero([r is not None for r in written["edges_lasmp:restAngle"]])[0])
        assert -180.0 <= written["edges_foldAngle"][e] <= 180.0 and -180.0 <= written["edges_lasmp:restAngle"][e] <= 180
        assert angle_distance(written["edges_foldAngle"][e], -rho if reverse else rho) < 1e-9  # (reversed: M ↔ V)
        back = fold.read(tmp_path / "shut.fold").problem().structure
        assert back.hinge_rest_angle[0] == pytest.approx(rest[0], rel=0, abs=4.5e-16)
        if shift == 0.0:
            assert back.hinge_rest_angle[0] == theta
