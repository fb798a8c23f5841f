"""Shapes that pass through themselves: panel–panel intersections of a bar-and-hinge model.

Neither MERLIN2 nor lasmp has contact: nothing stops a panel from passing through another.
:class:`IntersectionCheck` finds where it happened, on the panels' triangulation
(``Structure.triangles``, each triangle knowing its panel):

* **Triangles that do not share an edge** — pairs found by a k-d tree on the triangles'
  centroids (:class:`scipy.spatial.cKDTree`, radius twice the largest triangle's), kept if
  their axis-aligned bounding boxes overlap (the prefilter), then tested exactly by the
  separating-axis theorem, vectorised over the pairs: two triangles are disjoint iff their
  projections on one of 17 axes are disjoint — the two normals, the 9 cross products of an
  edge of each, and the 6 in-plane edge normals n × e (which settle nearly coplanar
  pairs).  These are the facet normals of the triangles' Minkowski difference, so the test
  is exact.  Projections that only touch (overlap ≤ ``tolerance`` × the pair's longest
  edge) count as disjoint: triangles that share a vertex, or touch along a line, or lie in
  one plane (panels folded flat onto each other: contact of zero thickness), do not
  intersect.  Triangles that share a vertex but cross beyond it do.
* **Triangles that share an edge** (a hinge) can meet beyond that edge only when they are
  coplanar and on the same side — the fold closed, θ = 0 or 2π — and have swapped sides
  after: the static test cannot see it.  They have passed through each other exactly when
  the hinge's unwrapped angle has left (0, 2π), which the enhanced-linear law's poles
  forbid (θ1 > 0, θ2 < 2π) and a linear spring (θ1 = 0 or θ2 = 2π) allows.

The count is of *panel* pairs: two panels intersect if any of their triangles do (a pair
(p, p): a panel through itself, e.g. across a bending hinge).
"""

from __future__ import annotations

import numpy as np

#: projections overlapping by less than this fraction of a pair's longest edge only touch
TOLERANCE = 1e-9
#: cross products of unit vectors shorter than this are not used as axes (parallel edges)
MIN_AXIS = 1e-9


def _unit(v):
    norm = np.linalg.norm(v, axis=-1, keepdims=True)
    return v / np.where(norm > 0, norm, 1.0), norm[..., 0]


def triangles_intersect(a, b, tolerance: float = TOLERANCE) -> np.ndarray:
    """Whether triangles ``a[p]`` and ``b[p]`` intersect (more than touch), vectorised.

    Parameters
    ----------
    a, b : ndarray, shape (P, 3, 3)
        Vertex coordinates of P pairs of triangles (m).
    tolerance : float
        Projections overlapping by at most ``tolerance`` × the pair's longest edge count as
        touching, not intersecting.

    Returns
    -------
    ndarray of bool, shape (P,)
    """
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    ea, eb = np.roll(a, -1, axis=1) - a, np.roll(b, -1, axis=1) - b  # edges (P, 3, 3)
    ua, la = _unit(ea)
    ub, lb = _unit(eb)
    na, _ = _unit(np.cross(ea[:, 0], ea[:, 1]))
    nb, _ = _unit(np.cross(eb[:, 0], eb[:, 1]))
    axes = np.concatenate([
        na[:, None], nb[:, None],
        np.cross(ua[:, :, None, :], ub[:, None, :, :]).reshape(-1, 9, 3),  # edge × edge
        np.cross(na[:, None, :], ua), np.cross(nb[:, None, :], ub),  # in-plane edge normals
    ], axis=1)
    axes, length = _unit(axes)
    usable = length > MIN_AXIS
    pa = np.einsum("pkd,pvd->pkv", axes, a)
    pb = np.einsum("pkd,pvd->pkv", axes, b)
    gap = np.maximum(pb.min(axis=2) - pa.max(axis=2), pa.min(axis=2) - pb.max(axis=2))
    scale = np.maximum(la.max(axis=1), lb.max(axis=1))
    separated = usable & (gap >= -tolerance * scale[:, None])
    return ~separated.any(axis=1)


class IntersectionCheck:
    """Panel–panel intersections of one structure along a path (see the module docstring).

    Parameters
    ----------
    structure : lasmp.origami.structure.Structure
    tolerance : float
        See :func:`triangles_intersect`.
    """

    def __init__(self, structure, tolerance: float = TOLERANCE):
        self.tolerance = tolerance
        self.triangles = np.asarray(structure.triangles, dtype=np.int64)
        self.panel = np.asarray(structure.triangle_panel, dtype=np.int64)
        # the two triangles of each hinge (i, j, k, l): {i, j, k} and {j, k, l}
        index = {tuple(sorted(t)): n for n, t in enumerate(self.triangles.tolist())}
        hinges = np.asarray(structure.hinges, dtype=np.int64).reshape(-1, 4)
        first = [index[tuple(sorted(h[:3]))] for h in hinges.tolist()]
        second = [index[tuple(sorted(h[1:]))] for h in hinges.tolist()]
        self.hinge_panels = np.sort(np.column_stack([self.panel[first], self.panel[second]]), axis=1) \
            if len(hinges) else np.zeros((0, 2), dtype=np.int64)

    def candidates(self, x) -> np.ndarray:
        """Pairs of triangles (t, u), t < u, that share no edge and whose bounding boxes overlap."""
        from scipy.spatial import cKDTree

        corners = x[self.triangles]  # (n, 3, 3)
        centre = corners.mean(axis=1)
        radius = np.linalg.norm(corners - centre[:, None], axis=2).max(axis=1)
        if len(self.triangles) < 2:
            return np.zeros((0, 2), dtype=np.int64)
        pairs = cKDTree(centre).query_pairs(2.0 * radius.max() * (1 + 1e-12), output_type="ndarray")
        if not len(pairs):
            return pairs.reshape(0, 2)
        t, u = pairs[:, 0], pairs[:, 1]
        lo, hi = corners.min(axis=1), corners.max(axis=1)
        slack = self.tolerance * 2.0 * np.maximum(radius[t], radius[u])[:, None]
        overlap = np.all((lo[t] <= hi[u] + slack) & (lo[u] <= hi[t] + slack), axis=1)
        shared = (self.triangles[t][:, :, None] == self.triangles[u][:, None, :]).sum(axis=(1, 2))
        keep = overlap & (shared < 2)  # triangles sharing an edge: the hinges' angles
        return pairs[keep]

    def pairs(self, x, angles=None, poles=(0.0, 2.0 * np.pi)) -> np.ndarray:
        """The intersecting panel pairs (p, q), p ≤ q, at node coordinates ``x`` (m).

        ``angles``: the hinges' unwrapped angles (rad, in ``structure.hinges`` order), whose
        leaving (``poles``) means that a hinge's two panels passed through each other.
        """
        x = np.asarray(x, dtype=float)
        found = [np.zeros((0, 2), dtype=np.int64)]
        cand = self.candidates(x)
        if len(cand):
            hit = triangles_intersect(x[self.triangles[cand[:, 0]]], x[self.triangles[cand[:, 1]]], self.tolerance)
            found.append(np.sort(self.panel[cand[hit]], axis=1))
        if angles is not None and len(self.hinge_panels):
            angles = np.asarray(angles, dtype=float)
            found.append(self.hinge_panels[(angles <= poles[0]) | (angles >= poles[1])])
        out = np.concatenate(found)
        return np.unique(out, axis=0) if len(out) else out

    def count(self, x, angles=None) -> int:
        """The number of intersecting panel pairs (see :meth:`pairs`)."""
        return int(len(self.pairs(x, angles)))

    def along(self, coordinates, angles) -> np.ndarray:
        """The count at each state of a path: ``coordinates`` (n_steps, n_nodes, 3), ``angles``
        (n_steps, n_hinges)."""
        return np.array([self.count(x, th) for x, th in zip(coordinates, angles)], dtype=np.int64)


def first_step(counts) -> int | None:
    """The first step with an intersection, or None."""
    hits = np.flatnonzero(np.asarray(counts) > 0)
    return int(hits[0]) if hits.size else None
