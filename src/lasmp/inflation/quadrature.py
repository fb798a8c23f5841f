"""Quadrature of the second network's pressure over the irradiation radius R̄.

The integrand α(R̄) R̄^{k−3} K(R̄^k; c) (see :mod:`lasmp.inflation.pressure`) has
two kinds of structure, both known in advance, so the panels are placed by
construction rather than found adaptively:

* the light's boundary layer: with attenuation rate σ0, α changes where
  exposure · I(R̄i) · e^{−σ0 (R̄ − R̄i)} ≈ 1, i.e. at x0 = ln(exposure · I(R̄i))
  in the scaled depth x = σ0 (R̄ − R̄i); α is then a logistic function of x with
  poles at x0 ± iπ.  Panels are graded geometrically about x0 in x
  (``LAYER_OFFSETS``); the integral stops at x0 + ln(100/rtol) (:func:`layer_cutoff`);
  a layer breakpoint closer than ``MIN_LAYER_PANEL`` to the surface or to the end
  is moved onto it (no slivers: each panel costs the same nodes);
* the geometric kernel's branch point at distance ≥ δ before R̄i
  (:func:`lasmp.inflation.kinematics.singularity_distance`), which matters for
  thick walls: panels at depths δ(q^j − 1), q = 1.5, keep every panel half as
  wide as its distance to the branch point.

All panels are independent of ri, so α is evaluated once per point and reused
by every step of the root search.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from lasmp.inflation.kinematics import singularity_distance

#: breakpoints about the boundary-layer centre, in units of 1/σ0 (the cut-off comes on top).
LAYER_OFFSETS = np.array([-27.0, -9.0, -3.0, -1.0, 0.0, 1.0, 3.0, 7.0, 14.0, 24.0])

#: breakpoints of a cleavage layer (recovery): the fraction left, exp(−e^{x0 − x}), is 0 to
#: round-off for x < x0 − 4 (exp(−e⁴) = 1.8e-24: nothing to resolve there), so the offsets on the
#: light's side of the centre stop at −4; on the far side it tends to 1 like 1 − e^{x0 − x}, as α does.
#: The −4 is needed: from x0 − 4 to x0 − 3 the fraction climbs from 1.8e-24 to exp(−e³) = 1.9e-9,
#: and with −3 the first breakpoint that climb sat at the end of the one panel from the surface
#: (up to x0 wide), where a recovery's few nodes missed it: ∫ exp(−e^{x0 − x}) dx was up to 3 rtol
#: off and 900× its |Q_{n+2} − Q_n| (against the closed form E1(D e^{−X}) − E1(D),
#: tests/inflation/test_quadrature.py), a recovered radius up to 2× its estimate with status 0.
CLEAVAGE_OFFSETS = np.concatenate([[-4.0], LAYER_OFFSETS[LAYER_OFFSETS >= -3.0]])

#: narrowest layer panel next to the surface or the cut-off, in units of 1/σ0.
MIN_LAYER_PANEL = 0.5

#: growth of the panels away from the kernel's branch point: each panel is half as wide as its
#: distance to it (the branch point is a pole of order up to 3k, so 1.5 rather than 2).
GEOMETRIC_RATIO = 1.5

#: most panels graded from the kernel's branch point: enough to reach the end of every wall LENGTH_RANGE allows.
#: δ ≈ Ri^k/(k R̄i^{k−1}) is smallest at Ri = 1e-9 m, R̄i = 1e9 m (3.3e-46 m for the ball, 5e-28 m for the cylinder)
#: and the wall at most ~1.3e9 m, so end/δ ≤ 4e54 and ln(4e54)/ln 1.5 ≤ 311 panels.  (The cap was 80: at that corner the
#: grading stopped 5e-32 m below R̄i, one panel spanned the kernel's whole structure, and the ball came out 3.3 m with
#: status −5 and an estimate of 0.09 m against the reference's 11736.3 m.)
MAX_KERNEL_PANELS = 320

#: Gauss–Legendre nodes per panel against the requested relative tolerance, calibrated against
#: the mpmath reference at all 64 corners of the issue's box (both geometries): with 7 nodes at
#: rtol = 1e-10 the largest errors were 1.1e-11 on ri and 8.4e-11 on ri − Ri (the corners are
#: re-checked in tests/inflation/test_accuracy.py).
NODES_FOR_RTOL = ((1e-5, 5), (1e-7, 6), (1e-10, 7), (1e-11, 10), (1e-12, 12), (0.0, 16))


def nodes_for_rtol(rtol: float) -> int:
    """Gauss–Legendre nodes per panel for relative tolerance ``rtol``."""
    for limit, n in NODES_FOR_RTOL:
        if rtol >= limit:
            return n
    return NODES_FOR_RTOL[-1][1]


#: nodes per panel added for a recovered body, whose α is the product of a formation layer and a
#: cleavage layer, against 16 nodes at rtol = 1e-10: over 2 × 2460 points (T_rec ∈ [1, 1e5] s,
#: σ_rec ∈ [1e3, 1e5] 1/m, T ∈ [60, 1e4] s, σ0 ∈ {5e3, 1e5} 1/m, Ro ∈ {0.04, 0.1} m) the worst error
#: of ri was 5e-10 with 7 nodes (2 % of the points with status −5), 5e-11 with 8 (0.2 %); over the
#: 2 × 10,000 points of benchmarks/bench_cycle.py 1.1e-10 with 8 (1 % with status −5, where the two
#: layers share panels), 1e-11 with 9 (none)
RECOVERY_EXTRA_NODES = 2


def recovery_nodes(rtol: float) -> int:
    """Nodes per panel for a recovered body: :func:`nodes_for_rtol` + ``RECOVERY_EXTRA_NODES``."""
    return nodes_for_rtol(rtol) + RECOVERY_EXTRA_NODES


def layer_cutoff(rtol: float) -> float:
    """Depth beyond the last boundary-layer centre, in units of 1/σ0, where the integral stops.

    Beyond x = x0 + L (x0 ≥ 0 the largest centre) α ≤ exposure · I ≤ e^{x0 − x}
    (α ≤ the dose for (2.5) and for (1.22), whose formation rate is at most A I),
    and the rest of the integrand, g, decreases with depth, so the neglected tail is at most
    g(x0 + L) e^{−L}.  The integral over [0, x0 + L] is at least g(x0 + L) ∫ α dx there; with
    (2.5)'s α = d/(1 + d), d = D e^{−x} (D the dose at the surface, x0 = max(ln D, 0)), that is
    ln((1 + D)/(1 + D e^{−x0−L})) ≥ ln 2 − e^{−L} for D ≥ 1, and ln(1 + D) − D e^{−L} ≥ D ln 2 − D e^{−L}
    for D < 1 (where the tail is at most D e^{−L}).  Either way the tail is below
    e^{−L}/(ln 2 − e^{−L}) < 1.5 e^{−L} of the integral (1/ln 2 = 1.44; L ≥ ln 1000 for rtol ≤ 0.1):
    L = ln(100/rtol) keeps it below rtol/60.

    The other α have constants of their own (:func:`tail_constant`).  From (1 − α)² ≥ 1 − 2α and
    1 + z ≤ e^z, α ≥ d e^{−Λ}, with d the forming dose and Λ = Σ_m w_m d_m a weighted sum of the doses
    acting (w = 2 for the kinetics (1.22)'s own formation and for every earlier stage of a programme,
    1 for its cleavage and for a recovery's).  Beyond the farthest centre x0 each d_m ≤ e^{x0 − x} (all
    processes lit in one configuration; the stages of a programme are lit in their own, whose depths
    differ: x0 is then the farthest of the earlier stages' centres *seen in this stage's depth*, the
    ``reach`` of :func:`depth_breakpoints`; a recovery's cleaving light, lit in the temporary shape, likewise:
    its centre seen in each network's depth, :meth:`lasmp.inflation.program.Body.reach_past`), so over [x0, x0 + L] with c = Σ w_m the tail is at most c e^{−L}/(e^{−c e^{−L}} − e^{−c}) of
    the integral: 3.17 e^{−L} for the kinetics with cleavage (c = 3), measured up to 1.71 e^{−L} over
    3000 random schedules (scipy.integrate.quad); for a programme's stage j ≥ 1 (c = 2j + 1) about
    (2j + 1) e^{−L}, measured up to 1.76 and 1.98 e^{−L} for j = 1, 2; for a recovered (2.5) network
    (c = 2) 2.32 e^{−L}, measured 1.60 (tests/inflation/test_tail_bound.py).  The tail itself stays
    below rtol/100 × the constant.
    """
    return float(np.log(100.0 / rtol))


#: e^{−L} of :func:`layer_cutoff` at the loosest tolerance it is used at (rtol = 0.1): the ε of :func:`tail_constant`
LARGEST_TAIL = 1e-3


def tail_constant(weight: float) -> float:
    """C with tail ≤ C e^{−L} × integral for an α whose doses weigh ``weight`` = c (:func:`layer_cutoff`'s derivation).

    C = c / (e^{−c ε} − e^{−c}), ε = :data:`LARGEST_TAIL`; c = 1 is (2.5)'s α = d/(1 + d) alone, with its
    own sharper 1.5 (1/(ln 2 − ε) = 1.445; the general form would give 1.58).  Kinetics with cleavage
    (c = 3): 3.17; a programme's second stage (c = 3) the same, its third (c = 5) 5.06; a recovered (2.5)
    network (c = 2) 2.32.
    """
    if weight <= 1.0:
        return 1.5
    return float(weight / (np.exp(-weight * LARGEST_TAIL) - np.exp(-weight)))


def tail_fraction(rtol: float, weight: float = 1.0) -> float:
    """Bound C e^{−L} on the neglected tail relative to the integral (C = :func:`tail_constant` of
    ``weight``, L = :func:`layer_cutoff`: 0.015 rtol for (2.5))."""
    return tail_constant(weight) * float(np.exp(-layer_cutoff(rtol)))


def depth_breakpoints(k: int, Ri, Rbar_i, wall, decay, centres, rtol: float = 1e-10, reach=()) -> np.ndarray:
    """Sorted panel ends in depth s = R̄ − R̄i ∈ [0, end] [m], one row per point.

    ``end`` is the wall thickness, or the boundary layer's cut-off (:func:`layer_cutoff`)
    where that comes first.

    Parameters
    ----------
    k : int
        Dimension (2 cylinder, 3 ball).
    Ri, Rbar_i, wall : ndarray, shape (N,)
        Reference and irradiation inner radius, wall thickness R̄o − R̄i [m].
    decay : ndarray, shape (N,) or ()
        Attenuation rate σ0 [1/m]; 0 means no boundary layer.
    centres : list of ndarray, shape (N,)
        Boundary-layer centres x0 in units of 1/decay (may be −inf: no layer).
    rtol : float
        Relative tolerance the cut-off is set for.
    reach : list of ndarray, shape (N,)
        Further depths (units of 1/decay) the cut-off must lie :func:`layer_cutoff` beyond, without
        panels of their own: where an earlier programme stage's layer centre lies in this depth
        (:meth:`lasmp.inflation.program.Body.breakpoints`).
    """
    wall = np.asarray(wall, dtype=float)
    decay = np.broadcast_to(np.asarray(decay, dtype=float), wall.shape)
    safe = np.where(decay > 0, decay, 1.0)
    x0s = [centre_depth(x0) for x0 in centres]
    end = wall.copy()
    far = x0s + [centre_depth(x) for x in reach]
    if far:  # the last layer's cut-off, in x = decay · s
        x_end = np.max(far, axis=0) + layer_cutoff(rtol)
        end = np.where(decay > 0, np.minimum(wall, x_end / safe), wall)
    cols = [np.zeros_like(wall)[:, None], end[:, None]]
    cols += [layer_breakpoints(x0, decay, end) for x0 in x0s]
    delta = singularity_distance(k, Ri, Rbar_i)
    # (a NaN ratio — radii whose powers overflow — is no panel count: those points fail on their NaN nodes)
    ratio = float(np.nan_to_num(np.max(end / delta), nan=0.0)) if end.size else 0.0
    J = int(np.clip(np.ceil(np.log(ratio + 1.0) / np.log(GEOMETRIC_RATIO)), 1, MAX_KERNEL_PANELS))
    cols.append(delta[:, None] * (GEOMETRIC_RATIO ** np.arange(1, J + 1) - 1.0))
    return merge_breakpoints(cols, end)


def centre_depth(x0) -> np.ndarray:
    """A boundary layer's centre x0 (units of 1/decay) as a depth ≥ 0: a centre above the lit
    surface (a dose below 1 there), −∞ (no light) and NaN are taken at the surface, 0."""
    return np.clip(np.nan_to_num(x0, nan=0.0, neginf=0.0), 0.0, None)


def layer_breakpoints(x0, decay, end, offsets=LAYER_OFFSETS) -> np.ndarray:
    """Breakpoints [m] of one boundary layer centred at depth x0/decay, one row per point.

    ``x0`` (N,) is the centre in units of 1/decay, ``decay`` (N,) the attenuation rate [1/m]
    (0: no layer, every breakpoint at ``end``), ``end`` (N,) where the integral stops [m].
    The breakpoints sit at (x0 + ``offsets``)/decay; one closer than ``MIN_LAYER_PANEL``
    to the surface or to ``end`` is moved onto it.
    """
    safe = np.where(decay > 0, decay, 1.0)
    x_stop = (end * decay)[:, None]
    x = x0[:, None] + offsets
    at_end = (decay[:, None] <= 0) | (x > x_stop - MIN_LAYER_PANEL)
    return np.where(at_end, end[:, None], np.where(x < MIN_LAYER_PANEL, 0.0, x / safe[:, None]))


#: a breakpoint added to given panels is dropped if one of theirs lies within this fraction of its
#: own panel width (the distance to its nearest neighbour among the added ones): the given breakpoint
#: then serves both structures, and no sliver panel is cut (every panel costs the same nodes)
ADD_SLACK = 0.2


def add_breakpoints(base, extra, end, slack: float = ADD_SLACK) -> np.ndarray:
    """``base`` (N, M) sorted panel ends with the breakpoints ``extra`` (N, K) added, slivers avoided.

    An extra breakpoint whose nearest base breakpoint is closer than ``slack`` × its distance to
    its nearest extra neighbour is dropped (its panels move by at most that fraction of their
    width); the rest are merged (:func:`merge_breakpoints`).
    """
    N, M = base.shape
    extra = np.sort(np.clip(extra, 0.0, end[:, None]), axis=1)
    gaps = np.diff(extra, axis=1)
    big = np.full((N, 1), np.inf)
    own = np.minimum(np.concatenate([big, gaps], axis=1), np.concatenate([gaps, big], axis=1))
    own = np.where(own > 0, own, np.inf)  # repeats (padding) count as having no neighbour
    # per row, how many base breakpoints lie below each extra one (exact comparisons, row by row: laying the
    # rows end to end for one searchsorted would round them by an offset that depends on the batch)
    i = np.count_nonzero(base[:, None, :] < extra[:, :, None], axis=2)
    above = np.take_along_axis(base, np.clip(i, 0, M - 1), axis=1)
    below = np.take_along_axis(base, np.clip(i - 1, 0, M - 1), axis=1)
    near = np.minimum(np.abs(above - extra), np.abs(extra - below))
    with np.errstate(invalid="ignore"):  # (0 × inf for slack = 0: keep)
        drop = near <= slack * own
    return merge_breakpoints([base, np.where(drop, end[:, None], extra)], end)


def extend_breakpoints(breaks, reach, wall) -> np.ndarray:
    """Panels ``breaks`` (N, M) continued by one panel to ``reach`` (N,) where that is deeper, at most to ``wall`` (N,).

    Rows whose panels already end at or beyond ``reach`` are returned unchanged.
    """
    end = np.minimum(np.maximum(breaks[:, -1], reach), wall)
    if np.array_equal(end, breaks[:, -1]):
        return breaks
    return merge_breakpoints([breaks, end[:, None]], end)


def merge_breakpoints(rows, end) -> np.ndarray:
    """Sorted union of several breakpoint arrays (each (N, M_i)), clipped to [0, end], repeats dropped."""
    s = np.sort(np.clip(np.concatenate(rows, axis=1), 0.0, end[:, None]), axis=1)
    return _drop_repeats(s, end)


def _drop_repeats(s, wall):
    """Remove repeated breakpoints row by row (padding with ``wall``), so no node is spent on empty panels.

    ``s`` is sorted along its rows: each repeat becomes +inf, a second sort moves those to the end,
    and they are padded with ``wall`` (no fancy indexing: about twice as fast on a sweep).
    """
    out = s.copy()
    out[:, 1:][np.diff(s, axis=1) <= 0] = np.inf
    out.sort(axis=1)
    width = int(np.max(np.count_nonzero(np.isfinite(out), axis=1), initial=1))  # (a batch of no points too)
    out = out[:, :width]
    pad = np.isinf(out)
    out[pad] = np.broadcast_to(wall[:, None], out.shape)[pad]
    return out


@lru_cache(maxsize=64)
def unit_rule(n: int):
    """Nodes and weights of the n-point Gauss–Legendre rule on [0, 1] (read-only arrays)."""
    x, w = np.polynomial.legendre.leggauss(n)
    x, w = (x + 1.0) / 2.0, w / 2.0
    x.flags.writeable = w.flags.writeable = False
    return x, w


def gauss_legendre(breaks: np.ndarray, n: int):
    """Nodes and weights of the n-point Gauss–Legendre rule on every panel.

    Parameters
    ----------
    breaks : ndarray, shape (N, M)
        Sorted panel ends (zero-width panels get zero weight).

    Returns
    -------
    nodes, weights : ndarray, shape (N, (M − 1) n)
        Node i of panel j is a_j + h_j x_i with h_j = a_{j+1} − a_j, its weight h_j w_i.

    Elementwise (not a matrix product, which BLAS may round differently with the matrix's
    shape): a node's value depends on its own panel only, whichever points share the call and
    however many panels the widest of them has.
    """
    x, w = unit_rule(n)
    N, M = breaks.shape
    a = breaks[:, :-1, None]
    h = np.diff(breaks, axis=1)[:, :, None]
    shape = (N, (M - 1) * n)  # (explicit: no rows is a shape too)
    return (a + h * x).reshape(shape), (h * w).reshape(shape)


def gauss_legendre_node_major(breaks: np.ndarray, n: int):
    """:func:`gauss_legendre` stored node-major: nodes and weights of shape ((M − 1) n, N).

    Row j n + i holds node i of panel j of every point, the same values as :func:`gauss_legendre`
    (the same elementwise a_j + h_j x_i and h_j w_i), but the points are the contiguous innermost
    axis: every operation then runs over N points at a time instead of over the n nodes of one
    panel (NumPy's inner loops are slow on an axis of 5–16), about 5× faster.
    """
    x, w = unit_rule(n)
    N, M = breaks.shape
    ends = np.ascontiguousarray(breaks.T)  # (M, N)
    a = ends[:-1, None, :]
    h = np.diff(ends, axis=0)[:, None, :]
    shape = ((M - 1) * n, N)
    return (a + h * x[:, None]).reshape(shape), (h * w[:, None]).reshape(shape)
