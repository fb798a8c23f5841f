"""Quadrature through the strip's thickness: panels placed where the integrands have structure.

The integrands of (F3) (:mod:`lasmp.strip.flexure`) in ξ = X/H ∈ [0, 1] have two kinds of
structure, both known before a node is placed:

* the light's boundary layer of each irradiation: α is a logistic function of the scaled
  depth x = rate · ξ (rate = σ0 H/λ̄ per unit ξ) about x0 = ln(exposure · I0), with poles at
  x0 ± iπ; panels are graded about x0 as for the hollow bodies
  (:data:`lasmp.inflation.quadrature.LAYER_OFFSETS`, no slivers narrower than
  ``MIN_LAYER_PANEL``/rate at either face) — :func:`layer_breakpoints`;
* the pole of 1/s at ξ* = s0/(2k), outside [0, 1] but close to a face when the strip is
  curled hard (λ at one face several times that at the other): panels at distances
  d (q^j − 1) from the face nearer to it, d that face's distance to the pole, q = 1.5, keep
  every panel half as wide as its distance to the pole (:data:`GEOMETRIC_RATIO`) —
  :func:`pole_breakpoints`.  The pole moves with the solution, so the solver places these
  panels from a first solution and solves again on them (:mod:`lasmp.strip.newton`); where
  the first rule loses the pole, at :data:`MIN_POLE_DISTANCE` first (:func:`graded_breakpoints`).

Gauss–Legendre nodes per panel come from the requested tolerance
(:func:`lasmp.inflation.quadrature.nodes_for_rtol`), the rule from the panel ends by one
matrix product (:func:`lasmp.inflation.quadrature.gauss_legendre`): the same numerics as the
hollow bodies' second network, which the strip reuses rather than repeats.
"""

from __future__ import annotations

import numpy as np

from lasmp.inflation.quadrature import (
    GEOMETRIC_RATIO,
    LAYER_OFFSETS,
    MIN_LAYER_PANEL,
    centre_depth,
    gauss_legendre,
    layer_cutoff,
    nodes_for_rtol,
    tail_fraction,
)

__all__ = ["GEOMETRIC_RATIO", "MAX_POLE_PANELS", "MIN_POLE_DISTANCE", "STIFF_COVERED", "centre_depth", "gauss_legendre",
           "graded_breakpoints", "layer_breakpoints", "nodes_for_rtol", "layer_cutoff", "pole_breakpoints",
           "pole_distance", "rule", "stiff_margin", "tail_fraction"]

#: most panels graded towards the pole (d (q^J − 1) ≥ 1 for d ≥ 1e-9 at J = 52)
MAX_POLE_PANELS = 52

#: the least pole distance (in ξ) the graded panels reach, all of them (:data:`MAX_POLE_PANELS`)
MIN_POLE_DISTANCE = 1e-9


#: μ2/μ1 up to which a light-made network counts as no stiffer than the original one (the issue's box,
#: μ2/μ1 ≤ 1e2, against the mpmath reference): beyond, its strains are formed from e
#: (:meth:`lasmp.strip.flexure.Networks.strains`) and its layers' cut-offs move on (:func:`stiff_margin`)
STIFF_COVERED = 100.0


def stiff_margin(mu2, mu1=1.0) -> np.ndarray:
    """How much further (in units of 1/σ0) a layer's cut-off goes for a network μ2 against the original's μ1.

    The cut-off bounds what α past it adds by e^{−L} of ∫ α (:func:`tail_fraction`), assuming the
    rest of the integrand no larger there than in the layer.  A network far stiffer than the
    original one is held near its rest in the layer, its share per unit α there ~μ1/μ2 of what it
    is at the strain of the strip beyond: at μ2/μ1 = 1e7 the tail moved the curvature by 1e-11
    relative at rtol = 1e-10, against an estimate of 2e-12.  So ln(max(1, (μ2/μ1)/STIFF_COVERED)),
    formed from the logarithms (μ2/μ1 itself overflows beyond 1.8e308; μ2 = 0: no margin).
    """
    mu2, mu1 = np.asarray(mu2, dtype=float), np.asarray(mu1, dtype=float)
    with np.errstate(divide="ignore"):
        log_ratio = np.log(np.where(mu2 > 0, mu2, 1.0)) - np.log(mu1)
    return np.where(mu2 > 0, np.maximum(0.0, log_ratio - np.log(STIFF_COVERED)), 0.0)


def layer_breakpoints(rate, centres, face: int = 0, rtol: float = 1e-10, margin=0.0) -> np.ndarray:
    """Panel ends ξ ∈ [0, 1] about each boundary-layer centre, one row per point.

    Besides ``LAYER_OFFSETS``, a panel ends at x0 + ln(100/rtol) + ``margin``
    (:func:`lasmp.inflation.quadrature.layer_cutoff`, :func:`stiff_margin`): beyond it
    α ≤ e^{x0 − x} is below rtol/60 e^{−margin} of the layer's integral (:func:`tail_fraction`),
    and the one panel on to the far face integrates it with an error no larger than that.

    Parameters
    ----------
    rate : ndarray, shape (N,)
        Attenuation rate per unit ξ (σ0 H/λ̄); 0: no boundary layer (no breakpoints).
    centres : list of ndarray, shape (N,)
        Layer centres x0 in units of 1/rate (−inf: no layer; below 0 taken as 0).
    face : {0, 1}
        The irradiated face: the light enters at ξ = 0 (or ξ = 1: the breakpoints mirrored).
    rtol : float
        Relative tolerance the cut-off panel is placed for.
    margin : float or ndarray, shape (N,)
        Added to the cut-off (:func:`stiff_margin`).
    """
    rate = np.asarray(rate, dtype=float)
    if not centres:
        return np.zeros((rate.size, 0))
    safe = np.where(rate > 0, rate, 1.0)[:, None]  # ξ = 1 in units of 1/rate
    cutoff = layer_cutoff(rtol) + np.broadcast_to(np.asarray(margin, dtype=float), rate.shape)
    offsets = np.asarray(LAYER_OFFSETS, dtype=float)
    offsets = np.concatenate([np.broadcast_to(offsets, rate.shape + offsets.shape), cutoff[:, None]], axis=1)
    cols = []
    for x0 in centres:
        x = centre_depth(x0)[:, None] + offsets
        xi = np.where(x < MIN_LAYER_PANEL, 0.0, np.where(x > safe - MIN_LAYER_PANEL, 1.0, x / safe))
        cols.append(np.where(rate[:, None] > 0, np.clip(xi, 0.0, 1.0), 0.0))
    xi = np.concatenate(cols, axis=1)
    return xi if face == 0 else 1.0 - xi


def pole_distance(e, k):
    """Distance in ξ from the nearer face to the pole of 1/s (s = 1 + e − 2kξ), and which face (0 or 1).

    k > 0: the pole lies beyond ξ = 1, at s_H/(2k); k < 0: before ξ = 0, at s0/(2|k|); k = 0: none (inf).
    """
    e, k = np.asarray(e, dtype=float), np.asarray(k, dtype=float)
    with np.errstate(divide="ignore", invalid="ignore"):
        d = np.where(k > 0, (1.0 + e - 2.0 * k) / (2.0 * k), np.where(k < 0, (1.0 + e) / (-2.0 * k), np.inf))
    return d, np.where(k > 0, 1, 0)


def pole_breakpoints(e, k) -> np.ndarray:
    """Panel ends graded geometrically towards the face nearer to the pole of 1/s, one row per point.

    At distances d (q^j − 1), j = 1, 2, … from that face (d its distance to the pole, q =
    GEOMETRIC_RATIO) while inside the strip; nothing where the pole is farther than d (q − 1) ≥ 1.
    """
    return graded_breakpoints(*pole_distance(e, k))


def graded_breakpoints(d, face) -> np.ndarray:
    """Panel ends graded geometrically towards ``face`` (0 or 1), the pole ``d`` beyond it, one row per point.

    As :func:`pole_breakpoints`, for a distance and face given (the solver grades a point whose pole
    the layer panels lose at the least distance the panels reach, :data:`MIN_POLE_DISTANCE`).
    """
    d = np.maximum(np.asarray(d, dtype=float), 1e-300)
    J = int(np.clip(np.ceil(np.log1p(1.0 / d.min(initial=np.inf)) / np.log(GEOMETRIC_RATIO)), 0, MAX_POLE_PANELS)) \
        if d.size and np.isfinite(d.min()) else 0
    if J == 0:
        return np.zeros((d.size, 0))
    gap = np.minimum(d[:, None] * (GEOMETRIC_RATIO ** np.arange(1, J + 1) - 1.0), 1.0)
    return np.where(face[:, None] == 1, 1.0 - gap, gap)


def rule(breaks, n: int, complement: bool = False):
    """Nodes ξ and weights of the n-point Gauss–Legendre rule on the panels of each row of ``breaks``.

    ``breaks`` (N, m): panel ends in [0, 1] in any order (the faces 0 and 1 are added); repeated
    ends are moved to ξ = 1 (a zero-width panel there, weight 0) and the columns that every row
    leaves empty are dropped.

    ``complement``: also η = 1 − ξ of every node to a few ε of *itself*, from the mirrored panels
    (node i of [a, b] is a + h x_i, its complement (1 − b) + h x_{n−1−i}: the unit rule is
    symmetric, x_{n−1−i} = 1 − x_i).  1 − fl(ξ) keeps only ε/4 absolute of η near ξ = 1, and the
    light of a stage or cleavage through the back face, e^{−rate·η}, is then off by rate·ε/4
    relative, far beyond what its error bound knows of (ε x/2) for a thin back layer:
    rate = 5.8e9 put the mirror images of one strip 5–28 times their estimates apart.

    Returns
    -------
    xi, w : ndarray, shape (N, (M − 1) n)
    eta : ndarray, shape (N, (M − 1) n)
        Only with ``complement``.
    """
    N = breaks.shape[0]
    s = np.sort(np.concatenate([np.zeros((N, 1)), np.ones((N, 1)), np.clip(breaks, 0.0, 1.0)], axis=1), axis=1)
    repeat = np.zeros(s.shape, dtype=bool)
    repeat[:, 1:] = np.diff(s, axis=1) <= 0.0
    s = np.sort(np.where(repeat, 1.0, s), axis=1)
    M = int((~repeat).sum(axis=1).max(initial=2))
    s = np.ascontiguousarray(s[:, :M])
    xi, w = gauss_legendre(s, n)
    if not complement:
        return xi, w
    mirrored = gauss_legendre(np.ascontiguousarray(1.0 - s[:, ::-1]), n)[0]  # 1 − s exact for s ≥ 1/2 (Sterbenz)
    return xi, w, np.ascontiguousarray(mirrored[:, ::-1])
