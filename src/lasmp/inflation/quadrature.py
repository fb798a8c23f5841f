"""Quadrature of the second network's pressure over the irradiation radius R̄.

The integrand α(R̄) R̄^{k−3} K(R̄^k; c) (see :mod:`lasmp.inflation.pressure`) has
two kinds of structure, both known in advance, so the panels are placed by
construction rather than found adaptively:

* the light's boundary layer: with attenuation rate σ0, α changes where
  exposure · I(R̄i) · e^{−σ0 (R̄ − R̄i)} ≈ 1, i.e. at x0 = ln(exposure · I(R̄i))
  in the scaled depth x = σ0 (R̄ − R̄i); α is then a logistic function of x with
  poles at x0 ± iπ.  Panels are graded geometrically about x0 in x
  (``LAYER_OFFSETS``); beyond x0 + 70 α < e^{−70} and the last panel's
  contribution is negligible whatever its width;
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

#: breakpoints about the boundary-layer centre, in units of 1/σ0.
LAYER_OFFSETS = np.array([-27.0, -9.0, -3.0, -1.0, 0.0, 1.0, 3.0, 7.0, 14.0, 24.0, 36.0, 50.0, 70.0])

#: growth of the panels away from the kernel's branch point: each panel is half as wide as its
#: distance to it (the branch point is a pole of order up to 3k, so 1.5 rather than 2).
GEOMETRIC_RATIO = 1.5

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


def depth_breakpoints(k: int, Ri, Rbar_i, wall, decay, centres) -> np.ndarray:
    """Sorted panel ends in depth s = R̄ − R̄i ∈ [0, wall] [m], one row per point.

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
    """
    wall = np.asarray(wall, dtype=float)
    decay = np.broadcast_to(np.asarray(decay, dtype=float), wall.shape)
    cols = [np.zeros_like(wall)[:, None], wall[:, None]]
    safe = np.where(decay > 0, decay, 1.0)[:, None]
    for x0 in centres:
        x = np.clip(np.nan_to_num(x0, nan=0.0, neginf=0.0), 0.0, None)[:, None] + LAYER_OFFSETS
        cols.append(np.where(decay[:, None] > 0, np.clip(x, 0.0, None) / safe, wall[:, None]))
    delta = singularity_distance(k, Ri, Rbar_i)
    ratio = float(np.max(wall / delta)) if wall.size else 0.0
    J = int(np.clip(np.ceil(np.log(ratio + 1.0) / np.log(GEOMETRIC_RATIO)), 1, 80))
    cols.append(delta[:, None] * (GEOMETRIC_RATIO ** np.arange(1, J + 1) - 1.0))
    s = np.sort(np.clip(np.concatenate(cols, axis=1), 0.0, wall[:, None]), axis=1)
    return _drop_repeats(s, wall)


def _drop_repeats(s, wall):
    """Remove repeated breakpoints row by row (padding with ``wall``), so no node is spent on empty panels."""
    keep = np.ones(s.shape, dtype=bool)
    keep[:, 1:] = np.diff(s, axis=1) > 0
    rank = np.cumsum(keep, axis=1) - 1
    out = np.broadcast_to(wall[:, None], (s.shape[0], int(rank[:, -1].max()) + 1)).copy()
    rows = np.broadcast_to(np.arange(s.shape[0])[:, None], s.shape)
    out[rows[keep], rank[keep]] = s[keep]
    return out


@lru_cache(maxsize=32)
def _legendre(n: int):
    x, w = np.polynomial.legendre.leggauss(n)
    return (x + 1.0) / 2.0, w / 2.0


def gauss_legendre(breaks: np.ndarray, n: int):
    """Nodes and weights of the n-point Gauss–Legendre rule on every panel.

    Parameters
    ----------
    breaks : ndarray, shape (N, M)
        Sorted panel ends (zero-width panels get zero weight).

    Returns
    -------
    nodes, weights : ndarray, shape (N, (M − 1) n)
    """
    x, w = _legendre(n)
    a = breaks[:, :-1, None]
    h = np.diff(breaks, axis=1)[:, :, None]
    N = breaks.shape[0]
    return (a + h * x).reshape(N, -1), (h * w).reshape(N, -1)
