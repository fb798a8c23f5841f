"""Shapes that pass through themselves: panel–panel intersections of a bar-and-hinge model.

Neither MERLIN2 nor lasmp has contact: nothing stops a panel from passing through another.
:class:`IntersectionCheck` finds where it happened, on the panels' triangulation
(``Structure.triangles``, each triangle knowing its panel):

* **Triangles that do not share an edge** — every pair of a small structure, or the pairs a
  k-d tree on the triangles' centroids finds (:class:`scipy.spatial.cKDTree`, radius twice
  the largest triangle's) in a large one, kept if their axis-aligned bounding boxes
  overlap (the prefilter), then tested exactly by the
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
#: up to this many triangles every pair is tried against the bounding boxes (no k-d tree)
ALL_PAIRS = 600


def _unit(v):
    norm = np.sqrt((v * v).sum(axis=-1))
    return v / np.where(norm > 0, norm, 1.0)[..., None], norm


def _cross(a, b):
    """a × b over the last axis (broadcast; faster than numpy.cross for many short vectors)."""
    return np.stack([a[..., 1] * b[..., 2] - a[..., 2] * b[..., 1], a[..., 2] * b[..., 0] - a[..., 0] * b[..., 2],
                     a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]], axis=-1)


def _separated(axes, usable, a, b, slack):
    """Whether some usable axis separates the triangles' projections (by more than −slack)."""
    pa = axes @ a.transpose(0, 2, 1)  # (P, k, 3): every vertex on every axis
    pb = axes @ b.transpose(0, 2, 1)
    lo_a, hi_a = np.minimum(np.minimum(pa[..., 0], pa[..., 1]), pa[..., 2]), np.maximum(np.maximum(pa[..., 0], pa[..., 1]), pa[..., 2])
    lo_b, hi_b = np.minimum(np.minimum(pb[..., 0], pb[..., 1]), pb[..., 2]), np.maximum(np.maximum(pb[..., 0], pb[..., 1]), pb[..., 2])
    gap = np.maximum(lo_b - hi_a, lo_a - hi_b)
    return (usable & (gap >= -slack[:, None])).any(axis=1)


def _geometry(v):
    """Per triangle (vertices ``v``, shape (n, 3, 3)): unit edges, longest edge, unit normal, non-degenerate."""
    edges = v[:, [1, 2, 0]] - v
    unit, length = _unit(edges)
    normal, area2 = _unit(_cross(edges[:, 0], edges[:, 1]))
    return unit, length.max(axis=1), normal, area2 > 0


def _intersect(a, b, geo_a, geo_b, tolerance):
    """:func:`triangles_intersect` with each triangle's :func:`_geometry` given."""
    ua, la, na, oka = geo_a
    ub, lb, nb, okb = geo_b
    slack = tolerance * np.maximum(la, lb)
    out = ~_separated(np.stack([na, nb], axis=1), np.stack([oka, okb], axis=1), a, b, slack)
    rest = np.flatnonzero(out)
    if rest.size:
        ua, ub, na, nb = ua[rest], ub[rest], na[rest], nb[rest]
        axes = np.concatenate([
            _cross(ua[:, :, None, :], ub[:, None, :, :]).reshape(-1, 9, 3),  # edge × edge
            _cross(na[:, None, :], ua), _cross(nb[:, None, :], ub),  # in-plane edge normals
        ], axis=1)
        axes, length = _unit(axes)
        out[rest] = ~_separated(axes, length > MIN_AXIS, a[rest], b[rest], slack[rest])
    return out


def triangles_intersect(a, b, tolerance: float = TOLERANCE) -> np.ndarray:
    """Whether triangles ``a[p]`` and ``b[p]`` intersect (more than touch), vectorised.

    The two face normals are tried first (Möller's plane rejection, which settles most
    pairs), the 15 other axes only on the pairs they leave.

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
    return _intersect(a, b, _geometry(a), _geometry(b), tolerance)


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
        # triangles that share an edge (the hinges' pairs) are left to the hinges' angles
        n = len(self.triangles)
        ends = np.sort(np.column_stack([first, second]), axis=1) if len(hinges) else np.zeros((0, 2), np.int64)
        self._edge_keys = np.sort(ends[:, 0] * n + ends[:, 1])
        self._pairs = None
        if n <= ALL_PAIRS:
            t, u = np.triu_indices(n, 1)
            keep = ~np.isin(t * n + u, self._edge_keys)
            self._pairs = np.column_stack([t[keep], u[keep]])

    def candidates(self, x) -> np.ndarray:
        """Pairs of triangles (t, u), t < u, that share no edge and whose bounding boxes overlap.

        Up to :data:`ALL_PAIRS` triangles every pair is tried against the boxes; above, the
        pairs come from a k-d tree on the centroids (radius twice the largest triangle's).
        """
        corners = x[self.triangles]  # (n, 3, 3)
        lo, hi = corners.min(axis=1), corners.max(axis=1)
        if self._pairs is not None:
            pairs = self._pairs
        else:
            from scipy.spatial import cKDTree

            centre = corners.mean(axis=1)
            radius = np.sqrt(((corners - centre[:, None]) ** 2).sum(axis=2)).max(axis=1)
            pairs = cKDTree(centre).query_pairs(2.0 * radius.max() * (1 + 1e-12), output_type="ndarray")
            pairs = pairs[~np.isin(pairs[:, 0] * len(self.triangles) + pairs[:, 1], self._edge_keys)]
        t, u = pairs[:, 0], pairs[:, 1]
        slack = self.tolerance * np.maximum((hi - lo).max(axis=1)[t], (hi - lo).max(axis=1)[u])[:, None]
        overlap = np.all((lo[t] <= hi[u] + slack) & (lo[u] <= hi[t] + slack), axis=1)
        return pairs[overlap]

    def pairs(self, x, angles=None, poles=(0.0, 2.0 * np.pi)) -> np.ndarray:
        """The intersecting panel pairs (p, q), p ≤ q, at node coordinates ``x`` (m).

        ``angles``: the hinges' unwrapped angles (rad, in ``structure.hinges`` order), whose
        leaving (``poles``) means that a hinge's two panels passed through each other.
        """
        x = np.asarray(x, dtype=float)
        found = [np.zeros((0, 2), dtype=np.int64)]
        cand = self.candidates(x)
        if len(cand):
            v = x[self.triangles]
            geo = _geometry(v)  # once per triangle, then gathered for the pairs
            t, u = cand[:, 0], cand[:, 1]
            hit = _intersect(v[t], v[u], tuple(g[t] for g in geo), tuple(g[u] for g in geo), self.tolerance)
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
