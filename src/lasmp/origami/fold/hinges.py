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
    rho = np.degrees(sigma * (np.pi - np.asarray(theta, dtype=float)))
    return np.where(np.abs(rho) > 180.0, (rho + 180.0) % 360.0 - 180.0, rho)


def to_theta(rho, sigma) -> np.ndarray:
    """lasmp angle θ (rad, in [0, 2π]) of FOLD fold angles ρ (deg)."""
    return np.pi - sigma * np.radians(np.asarray(rho, dtype=float))


#: two fold angles (deg) within this are the same angle: a rest angle this close to the geometry's
#: leaves the hinge stress-free, and a face whose readings spread wider than this is bent
SAME_ANGLE = 1e-9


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


def edge_fold_readings(x, edges, uses, faces) -> np.ndarray:
    """Every reading of the fold angle ρ (deg) of each edge from the geometry ``x`` (m) that a
    discretisation may give, shape (n_edges, 9) (NaN on boundary edges and in unused columns).

    θ of the hinge (i, u, v, l) with the face running u → v first, i and l each one of the two
    face neighbours of the edge's ends or the face's N5B8 centre (:func:`~lasmp.origami.structure.
    panel_centre`, faces of 4 or more vertices) — the triangles a discretisation of a bent
    (non-planar) face may put at the edge: N4B5's (a neighbour) or N5B8's (the centre).  On a
    planar face they all give the same angle (to rounding, well within :data:`SAME_ANGLE`); beside
    a bent face they spread, and which one the model measures depends on the scheme
    (:func:`model_fold_angles`)."""
    from lasmp.origami.structure import panel_centre

    out = np.full((len(edges), 9), np.nan)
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

        def candidates(face):  # the far points of the triangles a discretisation may put at the edge
            centre = [panel_centre(x[list(face)])] if len(face) >= 4 else []
            return [x[p] for p in beside(face)] + centre

        quads = [[i, x[u], x[v], l] for i in candidates(faces[f]) for l in candidates(faces[g])]
        out[e, : len(quads)] = to_fold_angle(dihedral_angle(np.array(quads)), 1.0)
    return out
