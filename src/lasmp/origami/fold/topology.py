"""Topology of a FOLD pattern: faces from a planar edge graph, face and edge checks, cuts, and
rigid folding of a flat crease pattern to its fold angles.

All functions take vertex coordinates as an (n, 3) array and index lists as lists of lists;
they raise ``ValueError`` naming the FOLD field and index at fault (see :mod:`.spec`).
"""

from __future__ import annotations

import numpy as np

from lasmp.origami.fold.hinges import angle_distance
from lasmp.origami.fold.spec import fold_error


def _orient(a, b, c):
    """2·signed area of triangles (a, b, c) in the xy-plane (broadcasting)."""
    return (b[..., 0] - a[..., 0]) * (c[..., 1] - a[..., 1]) - (b[..., 1] - a[..., 1]) * (c[..., 0] - a[..., 0])


def _size(x) -> float:
    return float(np.max(np.ptp(x, axis=0))) or 1.0


def check_planar_graph(x, edges, frame=0) -> None:
    """No two edges of the 2D graph cross, and no vertex lies inside an edge (the faces of the
    embedding are then well defined)."""
    e = np.asarray(edges, dtype=np.int64).reshape(-1, 2)
    tol = 1e-12 * _size(x) ** 2
    p, q = x[e[:, 0]], x[e[:, 1]]
    for a in range(len(e)):  # one edge against all: O(E²) in vectorised rows
        o1, o2 = _orient(p[a], q[a], p), _orient(p[a], q[a], q)
        o3, o4 = _orient(p, q, p[a]), _orient(p, q, q[a])
        shared = np.isin(e, e[a]).any(axis=1)
        cross = (o1 * o2 < -tol**2) & (o3 * o4 < -tol**2) & ~shared
        if cross.any():
            b = int(np.flatnonzero(cross)[0])
            raise fold_error("edges_vertices", a, frame,
                             f"edge {e[a].tolist()} crosses edge {b} {e[b].tolist()}; a 2D crease pattern must be "
                             "a planar graph (split crossing edges at a vertex)")
        d = q[a] - p[a]
        t = ((x - p[a]) @ d) / (d @ d)
        on = (np.abs(_orient(p[a], q[a], x)) <= tol) & (t > 1e-9) & (t < 1 - 1e-9)
        on[e[a]] = False
        if on.any():
            v = int(np.flatnonzero(on)[0])
            raise fold_error("edges_vertices", a, frame, f"vertex {v} lies inside edge {e[a].tolist()}; "
                                                         "split the edge at the vertex")


def rebuild_faces(x, edges, frame=0) -> list:
    """The bounded faces of a planar (2D) edge graph, counter-clockwise.

    Neighbours of each vertex are sorted by angle; each half-edge u→v is followed by v→w with w
    the neighbour of v next clockwise from u, which traces every face with its interior on the
    left.  The outer face of each connected piece comes out clockwise (negative area) and is
    dropped.

    Raises
    ------
    ValueError
        Crossing edges, a vertex inside an edge, an edge in no face (dangling, or a bridge
        between pieces), or a piece lying inside a face of another (a face with a hole).
    """
    check_planar_graph(x, edges, frame)
    nbrs: dict[int, list[int]] = {}
    for u, v in edges:
        nbrs.setdefault(u, []).append(v)
        nbrs.setdefault(v, []).append(u)
    pos = {}
    for v, ws in nbrs.items():
        ws.sort(key=lambda w: np.arctan2(x[w, 1] - x[v, 1], x[w, 0] - x[v, 0]))
        pos.update({(v, w): i for i, w in enumerate(ws)})
    seen, faces = set(), []
    for start in pos:  # half-edges (v, w)
        if start in seen:
            continue
        face, halves, (u, v) = [], set(), start
        while (u, v) not in seen:
            seen.add((u, v))
            halves.add((u, v))
            face.append(u)
            ws = nbrs[v]
            u, v = v, ws[(pos[(v, u)] - 1) % len(ws)]
        both = [e for e, (a, b) in enumerate(edges) if (a, b) in halves and (b, a) in halves]
        if both:  # the face runs an edge both ways: the edge has this face on both sides
            e = both[0]
            raise fold_error("edges_vertices", e, frame, f"edge {list(edges[e])} is in no face: the same face lies on "
                                                         "both its sides (a dangling edge or a bridge)")
        ring = x[face]
        area = 0.5 * float(np.sum(_orient(np.zeros(3), ring, np.roll(ring, -1, axis=0))))
        if area > 1e-12 * _size(x) ** 2:
            faces.append(face)
    _check_no_holes(x, edges, faces, frame)
    return faces


def _components(n, edges):
    parent = list(range(n))

    def find(a):
        while parent[a] != a:
            parent[a] = parent[parent[a]]
            a = parent[a]
        return a

    for u, v in edges:
        parent[find(u)] = find(v)
    return [find(a) for a in range(n)]


def _inside(point, ring) -> bool:
    """Point strictly inside the 2D polygon ``ring`` (ray casting)."""
    a, b = ring, np.roll(ring, -1, axis=0)
    straddle = (a[:, 1] > point[1]) != (b[:, 1] > point[1])
    with np.errstate(divide="ignore", invalid="ignore"):
        xc = a[:, 0] + (point[1] - a[:, 1]) * (b[:, 0] - a[:, 0]) / (b[:, 1] - a[:, 1])
    return bool(np.count_nonzero(straddle & (xc > point[0])) % 2)


def _check_no_holes(x, edges, faces, frame):
    comp = _components(len(x), edges)
    firsts = {}
    for v in np.unique(np.asarray(edges).ravel()):
        firsts.setdefault(comp[v], int(v))
    if len(firsts) < 2:
        return
    for f, face in enumerate(faces):
        for c, v in firsts.items():
            if c != comp[face[0]] and _inside(x[v], x[face]):
                raise fold_error("edges_vertices", frame=frame,
                                 message=f"the piece with vertex {v} lies inside the face {face} of another piece "
                                         "(a face with a hole); join them with edges (assignment 'J')")


def check_face(x, face, f, frame=0) -> bool:
    """Raise unless face ``f`` is a simple polygon of non-zero area (in projection on its mean
    plane); return whether it is convex."""
    ring = x[face]
    n = len(face)
    normal = np.zeros(3)
    for a in range(n):  # Newell's normal
        normal += np.cross(ring[a], ring[(a + 1) % n])
    size = float(np.max(np.linalg.norm(ring - ring.mean(axis=0), axis=1)))
    area = 0.5 * np.linalg.norm(normal)
    # a bent (non-planar) face is judged in projection on its best-fitting plane
    nz = np.linalg.svd(ring - ring.mean(axis=0))[2][-1]
    nz = -nz if nz @ normal < 0 else nz
    e1 = np.cross(nz, [1.0, 0, 0] if abs(nz[0]) < 0.9 else [0, 1.0, 0])
    e1 /= np.linalg.norm(e1)
    uv = np.column_stack([ring @ e1, ring @ np.cross(nz, e1), np.zeros(n)])  # CCW about nz
    p, q = uv, np.roll(uv, -1, axis=0)
    tol = 1e-12 * size**2
    for a in range(n):
        o1, o2 = _orient(p[a], q[a], p), _orient(p[a], q[a], q)
        o3, o4 = _orient(p, q, p[a]), _orient(p, q, q[a])
        near = np.zeros(n, dtype=bool)
        near[[(a - 1) % n, a, (a + 1) % n]] = True
        hit = (o1 * o2 <= tol**2) & (o3 * o4 <= tol**2) & ~near
        if hit.any():
            b = int(np.flatnonzero(hit)[0])
            raise fold_error("faces_vertices", f, frame,
                             f"{face} is not a simple polygon: its sides ({face[a]}, {face[(a + 1) % n]}) and "
                             f"({face[b]}, {face[(b + 1) % n]}) cross or touch")
    if size == 0 or area <= 1e-12 * size**2:
        raise fold_error("faces_vertices", f, frame, f"{face} has zero area (its vertices are collinear or coincide); "
                                                     "expected a simple polygon")
    turns = _orient(np.roll(uv, 1, axis=0), uv, np.roll(uv, -1, axis=0))
    return bool(np.all(turns > tol))


def edge_faces(faces, edges, frame=0, assignment=None) -> list:
    """For each edge, its faces as ``(face, forward)`` pairs (``forward``: the face runs u→v).

    Raises
    ------
    ValueError
        A face side not in ``edges``, an edge in more than two faces (non-manifold), an edge in
        no face, or two faces running an edge the same way (not consistently oriented).
    """
    index = {(min(u, v), max(u, v)): e for e, (u, v) in enumerate(edges)}
    uses = [[] for _ in edges]
    for f, face in enumerate(faces):
        for a in range(len(face)):
            u, v = face[a], face[(a + 1) % len(face)]
            e = index.get((min(u, v), max(u, v)))
            if e is None:
                raise fold_error("faces_vertices", f, frame, f"its side ({u}, {v}) is not an edge of edges_vertices; "
                                                             "expected every face side to be an edge")
            uses[e].append((f, edges[e][0] == u))
    for e, use in enumerate(uses):
        if not use:
            raise fold_error("edges_vertices", e, frame, f"edge {edges[e]} is in no face; expected every edge to be a "
                                                         "side of one face (boundary) or two (crease)")
        if len(use) > 2:
            raise fold_error("edges_vertices", e, frame,
                             f"edge {edges[e]} is a side of {len(use)} faces {[f for f, _ in use]} (non-manifold); "
                             "expected at most two")
        if len(use) == 2 and use[0][1] == use[1][1] and (assignment is None or assignment[e] != "C"):
            raise fold_error("faces_vertices", use[1][0], frame,
                             f"faces {use[0][0]} and {use[1][0]} both run edge {edges[e]} the same way; expected "
                             "consistently oriented (counter-clockwise) faces")
    return uses


def split_cuts(faces, uses, edges, assignment, n_vertices):
    """Cut along the ``"C"`` edges: every vertex gets one copy per fan of faces that meet there
    without a cut between them (union–find over the faces' corners across the uncut edges).

    Returns
    -------
    faces : list of list of int
        The faces on the new vertices (the first fan of a vertex keeps its index, others are
        numbered from ``n_vertices`` on).
    origin : list of int
        The original vertex of every new vertex (``origin[v] == v`` for the kept ones).
    """
    corner = {(f, v): i for i, (f, v) in enumerate((f, v) for f, face in enumerate(faces) for v in face)}
    keys = list(corner)
    parent = list(range(len(keys)))

    def find(a):
        while parent[a] != a:
            parent[a] = parent[parent[a]]
            a = parent[a]
        return a

    for e, use in enumerate(uses):
        if len(use) == 2 and assignment[e] != "C":
            (f, _), (g, _) = use
            for v in edges[e]:
                parent[find(corner[(f, v)])] = find(corner[(g, v)])
    new_index, origin, count = {}, list(range(n_vertices)), n_vertices
    taken = set()
    for i, (f, v) in enumerate(keys):
        root = find(i)
        if root in new_index:
            continue
        if v not in taken:
            new_index[root], taken = v, taken | {v}
        else:
            new_index[root] = count
            origin.append(v)
            count += 1
    out = [[new_index[find(corner[(f, v)])] for v in face] for f, face in enumerate(faces)]
    return out, origin


def _rotation(axis, angle):
    k = axis / np.linalg.norm(axis)
    K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + np.sin(angle) * K + (1 - np.cos(angle)) * K @ K


def _check_crease_angles(x, uses, edges, rho, placed, via, frame, rtol) -> None:
    """Every crease between two placed faces is folded by its own angle, not only those faces were placed across.

    Placing g across a→b of f makes R_g = R_f Q(a→b, ρ); a crease left out of the placing tree
    must satisfy the same, R_fᵀ R_g = Q(a→b, ρ_e), or its two faces meet at another angle than
    the file gives it (the vertices may still agree: two creases on one line given opposite angles).
    The angle between the faces is θ from R_fᵀ R_g = M: sin θ = k·vee(M − Mᵀ)/2, cos θ = (tr M − 1)/2,
    k the unit crease direction; the tolerance is the vertex check's, rtol × size / crease length.
    """
    tree = {e for e in via if e is not None}
    size = _size(x)
    for e, use in enumerate(uses):
        if len(use) != 2 or e in tree:
            continue
        (f, _), (g, _) = use
        a, b = edges[e] if dict(use)[g] else edges[e][::-1]  # g runs a→b
        axis = x[b] - x[a]
        M = placed[f][0].T @ placed[g][0]
        k = axis / np.linalg.norm(axis)
        vee = np.array([M[2, 1] - M[1, 2], M[0, 2] - M[2, 0], M[1, 0] - M[0, 1]]) / 2
        folded = float(np.arctan2(k @ vee, (np.trace(M) - 1) / 2))
        off = angle_distance(folded, rho[e], period=2 * np.pi)
        if off > rtol * size / np.linalg.norm(axis):
            raise fold_error("edges_foldAngle", e, frame,
                             f"the fold angles do not fold the pattern rigidly: this crease is given "
                             f"{np.degrees(rho[e]):.6g}°, but the others fold its faces {f} and {g} to "
                             f"{np.degrees(folded):.6g}°; give consistent angles, a 3D file, or fold_angles='rest'")


def fold_rigidly(x, faces, uses, edges, fold_angle, frame=0, rtol=1e-6) -> np.ndarray:
    """Coordinates of a flat crease pattern folded rigidly to ``fold_angle`` (rad, FOLD sign:
    valley > 0; NaN = 0).

    Faces are placed one by one across the creases, from face 0 of each piece (which stays):
    a face g across an edge it runs a→b is turned by its fold angle ρ about the directed line
    a→b of its placed neighbour (a valley turns g towards the side its normal points to).

    Raises
    ------
    ValueError
        If the fold angles are not rigidly compatible: a crease not used to place a face has
        its two faces folded by another angle than its own (:func:`_check_crease_angles`), or
        the faces round a vertex place it at points more than ``rtol`` times the pattern's size
        apart (naming the first edge whose angles do not close).
    """
    rho = np.nan_to_num(np.asarray(fold_angle, dtype=float))
    adjacent = [[] for _ in faces]
    for e, use in enumerate(uses):
        if len(use) == 2:
            (f, _), (g, _) = use
            adjacent[f].append((g, e))
            adjacent[g].append((f, e))
    placed = [None] * len(faces)
    via = [None] * len(faces)
    for root in range(len(faces)):
        if placed[root] is not None:
            continue
        placed[root] = (np.eye(3), np.zeros(3))
        queue = [root]
        while queue:
            f = queue.pop(0)
            R, t = placed[f]
            for g, e in adjacent[f]:
                if placed[g] is not None:
                    continue
                a, b = edges[e] if dict(uses[e])[g] else edges[e][::-1]  # g runs a→b
                Q = _rotation(x[b] - x[a], rho[e])
                placed[g] = (R @ Q, R @ (x[a] - Q @ x[a]) + t)
                via[g] = e
                queue.append(g)
    _check_crease_angles(x, uses, edges, rho, placed, via, frame, rtol)
    points: dict[int, list] = {}
    for f, face in enumerate(faces):
        R, t = placed[f]
        for v in face:
            points.setdefault(v, []).append((x[v] @ R.T + t, f))
    out = x.copy()
    tol = rtol * _size(x)
    for v, pts in points.items():
        p = np.array([q for q, _ in pts])
        spread = np.linalg.norm(p - p[0], axis=1)
        if spread.max() > tol:
            f = pts[int(np.argmax(spread))][1]
            raise fold_error("edges_foldAngle", via[f], frame,
                             f"the fold angles do not fold the pattern rigidly: vertex {v} lands {spread.max():.3g} "
                             f"units apart from the faces round it (checked across face {f}); give consistent angles, "
                             "a 3D file, or fold_angles='rest'")
        out[v] = p.mean(axis=0)
    return out
