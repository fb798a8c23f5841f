"""Helpers of the FOLD tests: an independent Miura-ori generator, fold angles from geometry,
and a checker of the FOLD spec's fields (written from the spec, not from lasmp.origami.fold)."""

import math

import numpy as np

STANDARD = {"file_spec", "file_creator", "file_author", "file_title", "file_description", "file_classes",
            "file_frames", "frame_author", "frame_title", "frame_description", "frame_classes",
            "frame_attributes", "frame_unit", "frame_parent", "frame_inherit", "vertices_coords",
            "vertices_vertices", "vertices_edges", "vertices_faces", "edges_vertices", "edges_faces",
            "edges_assignment", "edges_foldAngle", "edges_length", "faces_vertices", "faces_edges", "faces_faces",
            "faceOrders", "edgeOrders"}


def miura_fold(m, n, a, b, alpha_deg, V=None, *, flat=False):
    """A Miura-ori sheet as a FOLD dict (mm), built as the translational surface A_i + B_j of two
    zig-zags, A_i = (i S, [i odd] V, 0) and B_j = (0, j L, [j odd] H) with S² + V² = b²,
    L² + H² = a² and V L = a b cos α (the sector angle); node (i, j) is i (2n + 1) + j.
    ``flat``: the crease pattern (H = 0) with the 3D state's fold angles."""
    al = math.radians(alpha_deg)
    V = b * math.cos(al) if V is None else V
    S, L = math.sqrt(b * b - V * V), a * b * math.cos(al) / V
    H = math.sqrt(max(a * a - L * L, 0.0))
    node = lambda i, j: i * (2 * n + 1) + j  # noqa: E731
    x3 = [[i * S, j * L + V * (i % 2), H * (j % 2)] for i in range(2 * m + 1) for j in range(2 * n + 1)]
    faces = [[node(p, q), node(p + 1, q), node(p + 1, q + 1), node(p, q + 1)] for p in range(2 * m) for q in range(2 * n)]
    edges, seen = [], {}
    for f in faces:
        for k in range(4):
            u, v = f[k], f[(k + 1) % 4]
            if (min(u, v), max(u, v)) not in seen:
                seen[(min(u, v), max(u, v))] = len(edges)
                edges.append([u, v])
    rho = fold_angles_of(np.array(x3), faces, edges)
    assignment = ["B" if np.isnan(r) else "V" if r > 0 else "M" for r in rho]
    coords = x3
    if flat:
        sa, ca = math.sin(al), math.cos(al)
        coords = [[i * b * sa, j * a + b * ca * (i % 2)] for i in range(2 * m + 1) for j in range(2 * n + 1)]
    return {"file_spec": 1.2, "file_creator": "lasmp tests (independent Miura-ori)", "frame_unit": "mm",
            "vertices_coords": coords, "edges_vertices": edges, "edges_assignment": assignment,
            "edges_foldAngle": [0.0 if np.isnan(r) else float(r) for r in rho], "faces_vertices": faces}


def _normal(x, face):
    p = x[face]
    return sum(np.cross(p[k], p[(k + 1) % len(p)]) for k in range(len(p)))


def fold_angles_of(x, faces, edges):
    """FOLD fold angle (deg, valley > 0) of each edge from the faces' normals: with t the unit
    vector u → v of the face f that runs u → v and g the other, ρ = atan2(−(n_f × n_g)·t, n_f·n_g)."""
    out = np.full(len(edges), np.nan)
    for e, (u, v) in enumerate(edges):
        f = [k for k, face in enumerate(faces) if any(face[s] == u and face[(s + 1) % len(face)] == v
                                                      for s in range(len(face)))]
        g = [k for k, face in enumerate(faces) if any(face[s] == v and face[(s + 1) % len(face)] == u
                                                      for s in range(len(face)))]
        if f and g:
            nf, ng = _normal(x, faces[f[0]]), _normal(x, faces[g[0]])
            nf, ng = nf / np.linalg.norm(nf), ng / np.linalg.norm(ng)
            t = (x[v] - x[u]) / np.linalg.norm(x[v] - x[u])
            out[e] = math.degrees(math.atan2(-np.dot(np.cross(nf, ng), t), np.dot(nf, ng)))
    return out


def resolve(data, k):
    """Frame k with what it inherits (the spec's Multiple Frames section)."""
    frames = [{key: v for key, v in data.items() if not key.startswith("file_")}, *data.get("file_frames", [])]
    own = frames[k]
    if k and own.get("frame_inherit") and "frame_parent" in own:
        return {**resolve(data, own["frame_parent"]), **{key: v for key, v in own.items()
                                                         if key not in ("frame_parent", "frame_inherit")}}
    return dict(own)


def _num(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def check_fold_spec(data):
    """Assert that ``data`` keeps the FOLD spec's field types, lengths, index ranges and angle
    range in every frame, that custom fields are namespaced, and return the resolved frames."""
    assert _num(data["file_spec"]) and isinstance(data["file_creator"], str)
    assert all(isinstance(c, str) for c in data.get("file_classes", []))
    frames = data.get("file_frames", [])
    assert isinstance(frames, list) and all(isinstance(f, dict) for f in frames)
    resolved = []
    for k, own in enumerate([data, *frames]):
        for key in own:
            assert key in STANDARD or ":" in key, f"frame {k}: {key} is neither standard nor namespaced"
            if k:
                assert not key.startswith("file_"), f"frame {k} has the file property {key}"
        if k:
            assert isinstance(own.get("frame_inherit", False), bool)
            assert isinstance(own["frame_parent"], int) and 0 <= own["frame_parent"] < k
        fr = resolve(data, k)
        for key in ("frame_classes", "frame_attributes"):
            assert all(isinstance(c, str) for c in fr.get(key, []))
        assert isinstance(fr.get("frame_unit", "unit"), str)
        coords = fr["vertices_coords"]
        assert all(isinstance(c, list) and len(c) in (2, 3) and all(_num(a) for a in c) for c in coords)
        nv = len(coords)
        edges = fr["edges_vertices"]
        assert all(len(e) == 2 and all(isinstance(v, int) and 0 <= v < nv for v in e) and e[0] != e[1] for e in edges)
        ne = len(edges)
        assign = fr.get("edges_assignment", ["U"] * ne)
        assert len(assign) == ne and set(assign) <= set("BMVFUCJ")
        angles = fr.get("edges_foldAngle", [0.0] * ne)
        assert len(angles) == ne and all(_num(r) and -180 <= r <= 180 for r in angles)
        for a, r in zip(assign, angles):
            assert (a != "M" or r <= 0) and (a != "V" or r >= 0) and (a not in "BFCJ" or r == 0)
        sides = {frozenset(e) for e in edges}
        for face in fr["faces_vertices"]:
            assert len(face) >= 3 and all(isinstance(v, int) and 0 <= v < nv for v in face)
            assert all(frozenset((face[s], face[(s + 1) % len(face)])) in sides for s in range(len(face)))
        for key, value in fr.items():  # namespaced per-element fields have one entry per element
            head = key.split(":")[0]
            if ":" in key and head in ("vertices_lasmp", "edges_lasmp", "faces_lasmp"):
                assert len(value) == {"vertices_lasmp": nv, "edges_lasmp": ne,
                                      "faces_lasmp": len(fr["faces_vertices"])}[head], key
        resolved.append(fr)
    return resolved
