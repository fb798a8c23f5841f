"""Between FOLD edges and lasmp's hinges: which edge each hinge lies on, and the sign that maps
lasmp's dihedral angle θ to FOLD's fold angle ρ.

lasmp's θ of a hinge ``(i, j, k, l)`` is the angle on the side the normal of its first
triangle ``(i, j, k)`` points to (:mod:`lasmp.origami.dihedral`; π = flat).  FOLD's ρ is the
deviation from flat, positive for a valley, which turns the faces' (counter-clockwise) normals
towards each other: the angle on the normals' side is π − ρ.  So ρ = σ (π − θ), σ = +1 when
the FOLD face of the first triangle's panel runs j → k as the triangle does, −1 when that face
is the panel reversed (``faces_lasmp:flip``).
"""

from __future__ import annotations

import numpy as np

from lasmp.origami.dihedral import dihedral_angle


def hinge_edges(structure, edges) -> np.ndarray:
    """FOLD edge index of every hinge of ``structure`` (−1 for a hinge inside a panel)."""
    index = {(min(u, v), max(u, v)): e for e, (u, v) in enumerate(np.asarray(edges).tolist())}
    return np.array([index.get((min(j, k), max(j, k)), -1) for _, j, k, _ in structure.hinges.tolist()],
                    dtype=np.int64)


def hinge_signs(structure, flip) -> np.ndarray:
    """σ = ±1 of every hinge (see module docstring); ``flip[p]``: FOLD face p is panel p reversed."""
    first = {}
    for t, (a, b, c) in enumerate(structure.triangles.tolist()):
        first.update({(a, b, c): t, (b, c, a): t, (c, a, b): t})
    panel = structure.triangle_panel
    return np.array([-1.0 if flip[panel[first[(i, j, k)]]] else 1.0 for i, j, k, _ in structure.hinges.tolist()])


def to_fold_angle(theta, sigma) -> np.ndarray:
    """FOLD fold angle ρ (deg, in [−180, 180]) of lasmp angles θ (rad, any representative)."""
    return wrap_fold_angle(np.degrees(sigma * (np.pi - np.asarray(theta, dtype=float))))


def wrap_fold_angle(rho) -> np.ndarray:
    """Fold angles ρ (deg) into [−180, 180]: ρ ± 360 k, those already in it (±180 too) kept as they are."""
    rho = np.asarray(rho, dtype=float)
    return np.where(np.abs(rho) > 180.0, (rho + 180.0) % 360.0 - 180.0, rho)


def to_theta(rho, sigma) -> np.ndarray:
    """lasmp angle θ (rad, in [0, 2π]) of FOLD fold angles ρ (deg)."""
    return np.pi - sigma * np.radians(np.asarray(rho, dtype=float))


#: two fold angles (deg) within this are the same angle: a rest angle this close to the geometry's
#: leaves the hinge stress-free, and a face whose readings spread wider than this is bent
SAME_ANGLE = 1e-9


def angle_distance(a, b, period=360.0) -> np.ndarray:
    """How far apart the angles ``a`` and ``b`` are round the circle: |a − b| taken modulo
    ``period`` into [0, period/2] (deg by default; ``period=2π`` for rad; NaN stays NaN).

    Fold angles live on a circle cut at ±180°: a stated 179.9° and a measured −179.9° are
    two faces 0.2° apart (one closed a little past the other), not 359.8°.
    """
    d = np.abs(np.asarray(a, dtype=float) - np.asarray(b, dtype=float)) % period
    return np.minimum(d, period - d)


def model_fold_angles(structure, edges, flip) -> np.ndarray:
    """FOLD fold angle ρ (deg, valley > 0) of every edge in ``structure``'s own geometry, as its
    model measures it: θ (rad) of the hinge on the edge by
    :func:`~lasmp.origami.dihedral.dihedral_angle` on the structure's triangles (the panels as
    N4B5 or N5B8 split them), mapped by σ (:func:`hinge_signs`); NaN on an edge without a hinge.

    Parameters
    ----------
    structure : Structure
        The discretised pattern (:func:`~lasmp.origami.structure.build_structure`).
    edges : array_like of int, shape (n_edges, 2)
        The FOLD edges.
    flip : sequence of bool
        Per FOLD face: the panel is the face reversed.

    Returns
    -------
    ndarray, shape (n_edges,)
        ρ (deg).
    """
    out = np.full(len(edges), np.nan)
    edge = hinge_edges(structure, edges)
    on = edge >= 0
    if on.any():
        theta = dihedral_angle(structure.nodes[structure.hinges[on]])
        out[edge[on]] = to_fold_angle(theta, hinge_signs(structure, flip)[on])
    return out


#: columns of :func:`edge_fold_readings`: 9 triangle pairs, then the two face-normal readings
N_READINGS = 11


def newell_normal(x) -> np.ndarray:
    """Newell's normal of the polygon with corners ``x`` (m), shape (n, 3): twice its vector area,
    N = Σ_k (x_k − c) × (x_{k+1} − c) (c the corners' mean; the sum does not depend on c, which
    only keeps the rounding relative to the face's size, not to its distance from the origin).

    Of a planar polygon it is the normal, of length twice the area; of a bent one it is the sum of
    the normals of the triangles (c, x_k, x_{k+1}), the projected areas on the three coordinate
    planes: the normal of the plane the face projects onto with the largest area (its "average
    normal")."""
    y = np.asarray(x, dtype=float) - np.mean(x, axis=0)
    return np.cross(y, np.roll(y, -1, axis=0)).sum(axis=0)


def face_normal_readings(x, edges, uses, faces) -> np.ndarray:
    """The fold angle ρ (deg, valley > 0) of every edge u → v between the face f that runs u → v
    and the other face g from their Newell normals n_f, n_g (:func:`newell_normal`), as a tool
    that reads a face's normal may write it, shape (n_edges, 2) (NaN on boundary edges):

    * column 0, about the edge: with t the unit vector u → v, the angle from n_f to n_g of their
      components normal to t, ρ = atan2(−(n_f × n_g)·t, n_f·n_g − (n_f·t)(n_g·t)) — the angle
      between the faces' mean planes seen along the edge (−(n_f × n_g)·t > 0: the normals turn
      towards each other, a valley); on planar faces n·t = 0 and it is the dihedral fold angle;
    * column 1, between the normals: ρ = s·atan2(|n_f × n_g|, n_f·n_g), s the sign of
      n_f·(c_g − c_f) (c the corners' mean: g's centre on f's normal side is a valley), as Rabbit
      Ear's ``makeEdgesFoldAngleFromFaces`` (which takes arccos of n_f·n_g; atan2 keeps the
      digits near 0° and 180°; NaN where the centres give no side and the normals differ, as a
      face folded flat onto the other).  Beside a bent face the normals need not be normal to
      the edge, and this angle is then the larger.
    """
    out = np.full((len(edges), 2), np.nan)
    pairs = [(e, *(use if use[0][1] else use[::-1])) for e, use in enumerate(uses) if len(use) == 2]
    if not pairs:
        return out
    normal = np.array([newell_normal(x[list(face)]) for face in faces])
    centre = np.array([x[list(face)].mean(axis=0) for face in faces])
    normal /= np.linalg.norm(normal, axis=1, keepdims=True)  # (faces of zero area are refused before)
    e = np.array([p[0] for p in pairs])
    f, g = np.array([p[1][0] for p in pairs]), np.array([p[2][0] for p in pairs])
    ends = np.array([edges[k] for k in e])
    t = x[ends[:, 1]] - x[ends[:, 0]]  # edges_vertices u → v; f runs u → v
    t /= np.linalg.norm(t, axis=1, keepdims=True)
    nf, ng = normal[f], normal[g]
    cross = np.cross(nf, ng)
    dot = np.sum(nf * ng, axis=1)
    out[e, 0] = np.degrees(np.arctan2(-np.sum(cross * t, axis=1),
                                      dot - np.sum(nf * t, axis=1) * np.sum(ng * t, axis=1)))
    side = np.sign(np.sum(nf * (centre[g] - centre[f]), axis=1))
    between = np.degrees(np.arctan2(np.linalg.norm(cross, axis=1), dot))
    out[e, 1] = np.where(side != 0, side * between, np.where(between == 0, 0.0, np.nan))  # (no side: unknown)
    return out


def edge_fold_readings(x, edges, uses, faces) -> np.ndarray:
    """Every reading of the fold angle ρ (deg) of each edge from the geometry ``x`` (m) that a
    discretisation or another tool may give, shape (n_edges, :data:`N_READINGS`) (NaN on boundary
    edges and in unused columns).

    Columns 0–8: θ of the hinge (i, u, v, l) with the face running u → v first, i and l each one
    of the two face neighbours of the edge's ends or the face's N5B8 centre
    (:func:`~lasmp.origami.structure.panel_centre`, faces of 4 or more vertices) — the triangles a
    discretisation of a bent (non-planar) face may put at the edge: N4B5's or a triangulating
    tool's (a neighbour) or N5B8's (the centre).  Columns 9 and 10: the faces' normals
    (:func:`face_normal_readings`: about the edge, and between the normals as Rabbit Ear reads
    them).  On a planar face they all give the same angle (to rounding, well within
    :data:`SAME_ANGLE`); beside a bent face they spread, and which one the model measures depends
    on the scheme (:func:`model_fold_angles`)."""
    from lasmp.origami.structure import panel_centre

    out = np.full((len(edges), N_READINGS), np.nan)
    centres = {}  # face → its N5B8 centre (each face's once: it is beside several edges)
    for e, use in enumerate(uses):
        if len(use) != 2:
            continue
        (f, fwd), (g, _) = use
        u, v = edges[e] if fwd else edges[e][::-1]

        def beside(face):  # the neighbours of the edge's ends in the face (not the edge's ends)
            n, a = len(face), face.index(u)
            b = face.index(v)
            return list(dict.fromkeys(p for p in (face[(a - 1) % n], face[(a + 1) % n], face[(b - 1) % n],
                                                  face[(b + 1) % n]) if p not in (u, v)))[:2]

        def candidates(k):  # the far points of the triangles a discretisation may put at the edge in face k
            face = faces[k]
            if len(face) >= 4 and k not in centres:
                centres[k] = panel_centre(x[list(face)])
            return [x[p] for p in beside(face)] + ([centres[k]] if len(face) >= 4 else [])

        near, far = candidates(f), candidates(g)
        quads = [[i, x[u], x[v], l] for i in near for l in far]
        out[e, : len(quads)] = to_fold_angle(dihedral_angle(np.array(quads)), 1.0)
    out[:, 9:] = face_normal_readings(x, edges, uses, faces)
    return out
