"""A quadrature rule for a batch of points, stored node-major in chunks of points.

The second network's integrators (:class:`lasmp.inflation.second_network.GaussLegendre` and
:class:`lasmp.inflation.material.MaterialGaussLegendre`) evaluate the same fixed nodes at every
step of the root search; their weighted sums are the solver's inner loop.  Two things shape how
the rule is stored:

* **cache**: the points are kept in chunks of ``CHUNK`` (sorted by their number of nodes, so a
  chunk's narrower points waste little padding), and every pass over a chunk stays in the CPU
  cache (a pass over the whole rule is memory-bound, about twice as slow);
* **one point, one result**: a chunk is stored node-major, (nodes, points), and its sums run
  over the nodes in order (:func:`lasmp.inflation.pressure.node_major_sums`), so a point's sum is
  accumulated from its own nodes alone — the same value whichever points share its chunk, its
  call or its block, and however much padding the widest of them needs.  (Row-major sums, as
  before, reduce each row with a pairwise/SIMD scheme whose order depends on the row's padded
  length: the last digits then depended on the batch.)
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from lasmp.inflation.pressure import node_major_sums

#: points per chunk: a chunk's rule and the kernel's temporaries (about 8 arrays of nodes × CHUNK
#: doubles) stay within the L2 cache for the usual 50–150 nodes of a point
CHUNK = 256


def node_major(rows):
    """(z, y, wa) rows (c, m) of a chunk → C-contiguous node-major (z, wa, wa·y), each (m, c)."""
    z, y, wa = rows
    return np.ascontiguousarray(z.T), np.ascontiguousarray(wa.T), np.ascontiguousarray((wa * y).T)


class NodeRule:
    """A rule's nodes for N points, built and stored CHUNK points at a time, node-major.

    Parameters
    ----------
    nodes : callable
        ``nodes(points) -> (z, wa, wy)``, each (m, len(points)), node-major: the rule at the nodes of
        the points ``points`` (z = R̄^k − R̄i^k or Z, wa = weight × α × the Jacobian, wy = wa · R̄^k),
        on as many rows m as the widest of them needs (the others padded with weight 0);
        :func:`node_major` makes them from rows.
    width : ndarray of int, shape (N,)
        Nodes of each point (its panels × nodes per panel), all first in its row.

    Attributes
    ----------
    order : ndarray of int
        Storage position → point (sorted by width, stable).
    slot : ndarray of int
        Point → storage position.
    chunks : list of tuple
        Per chunk of CHUNK storage positions: (z, wa, wy), each (m_chunk, c) node-major.
    positive : ndarray of bool, shape (N,)
        Points with any node of weight > 0.
    finite : ndarray of bool, shape (N,)
        Points whose weights (α among them) are finite at every node.
    """

    def __init__(self, nodes: Callable, width):
        self.width = np.asarray(width)
        N = self.width.size
        self.order = np.argsort(self.width, kind="stable")
        self.slot = np.empty_like(self.order)
        self.slot[self.order] = np.arange(N)
        self.chunks = [nodes(self.order[start:start + CHUNK]) for start in range(0, N, CHUNK)]
        self.positive = np.zeros(N, dtype=bool)
        self.finite = np.ones(N, dtype=bool)
        for start, (_, wa, _) in zip(range(0, N, CHUNK), self.chunks):
            # one pass for both: the weights are ≥ 0 (weight × α × Jacobian), so the sum is > 0 iff one
            # of them is, and NaN or inf iff one of them is
            total = wa.sum(axis=0)
            self.positive[self.order[start:start + CHUNK]] = total > 0
            self.finite[self.order[start:start + CHUNK]] = np.isfinite(total)

    def sums(self, k: int, b, idx, slope: bool = False):
        """S (and S') of :func:`lasmp.inflation.pressure.node_major_sums` for the points ``idx`` at ri^k = ``b``."""
        S = np.empty(idx.size)
        dS = np.empty(idx.size) if slope else None
        slots = self.slot[idx]
        by_slot = np.argsort(slots, kind="stable")
        slots = slots[by_slot]
        bounds = np.searchsorted(slots, np.arange(0, len(self.chunks) + 1) * CHUNK)
        for c, (lo, hi) in enumerate(zip(bounds[:-1], bounds[1:])):
            if hi == lo:
                continue
            where = by_slot[lo:hi]
            z, wa, wy = self.chunks[c]
            m = int(self.width[idx[where]].max())
            cols = slots[lo:hi] - c * CHUNK
            if cols.size == z.shape[1]:  # the whole chunk (in order, as the slots are sorted)
                z, wa, wy = z[:m], wa[:m], wy[:m]
            else:
                z, wa, wy = (a[:m].take(cols, axis=1) for a in (z, wa, wy))
            out = node_major_sums(k, z, wa, wy, b[where], slope)
            if slope:
                S[where], dS[where] = out
            else:
                S[where] = out
        return (S, dS) if slope else S


def rule_sums(k: int, nodes: Callable, width, b, idx):
    """S of a rule built for the points ``idx`` only, CHUNK of them at a time (by width), and not kept.

    ``nodes(points)`` and ``width`` as for :class:`NodeRule` (``width`` of all points); ``b`` (len(idx),).
    """
    S = np.empty(idx.size)
    by_width = np.argsort(width[idx], kind="stable")
    for start in range(0, idx.size, CHUNK):
        part = by_width[start:start + CHUNK]
        S[part] = node_major_sums(k, *nodes(idx[part]), b[part])
    return S
