"""Light-made networks integrated over the material coordinate Z: one rule for any number of them.

A material point keeps its *volume coordinate* Z = R^k − Ri^k ∈ [0, W] in every configuration
(incompressibility, 2.18, 2.42): it sits at radius (a^k + Z)^(1/k) in the configuration whose
inner radius is a — at R̄_j = (R̄i_j^k + Z)^(1/k) when network j was formed, at
r = (ri^k + Z)^(1/k) now.  α of a network, its recovery and the light that makes or cleaves it
are all attached to material points, so they are functions of Z, whatever configuration each
was computed in.  Written in Z (dR̄ = dZ / (k R̄^{k−1})) the second network's pressure of
:mod:`lasmp.inflation.pressure` becomes, for a network formed stress-free at inner radius R̄i_j,

    ΔP_j = −(k − 1) μ2 c̄_j ∫_0^W α_j(Z) (R̄_j^k + r^k) / (k R̄_j² (r^k)^{3−2/k}) dZ,
    c̄_j = R̄i_j^k − ri^k,   r^k = ri^k + Z,   R̄_j^k = R̄i_j^k + Z                    (2.26, 2.50)

— the same kernel (2y − c)/(y − c)^{3−2/k} with z = Z, y = R̄_j^k, and the weight
w α_j / (k R̄_j²) in place of w α R̄^{k−3} (:func:`lasmp.inflation.pressure.second_network_sums`).
The kernel's nearest singularity lies at Z = −ri^k ≤ −Ri^k, so panels graded from Z = 0 at
the rate of :mod:`lasmp.inflation.quadrature` keep their distance from it, as in depth.

:class:`MaterialGaussLegendre` is the Gauss–Legendre integrator of
:mod:`lasmp.inflation.second_network` on panels given in Z, with α from a *field* — a callable
``alpha(n, Z, points)`` that gives α at the nodes of the n-point rule (a closed form evaluated
there, or values tabulated at exactly those nodes by a time or depth integration).  Every
network of a body uses the same panels, so the nodes — the material points — are shared: a
field computes each material point's history once for all networks.  :class:`Networks` sums
several of them behind the same protocol, so the root search of
:mod:`lasmp.inflation.root_search` solves ΔP1 + Σ_j ΔP_j = 0 unchanged.
"""

from __future__ import annotations

from typing import ClassVar

import numpy as np

from lasmp.inflation import kinematics, quadrature
from lasmp.inflation.pressure import root_k
from lasmp.inflation.second_network import GaussLegendre
from lasmp.inflation.rule import node_major


def to_material(k: int, depth, inner):
    """Z = (a + s)^k − a^k of depth ``depth`` = s below the inner surface of radius ``inner`` = a [m^k]."""
    return kinematics.depth_measure(k, depth, inner)


def radius_and_depth(k: int, Z, inner, power=None):
    """Radius ρ = (a^k + Z)^(1/k) [m] of the material point Z where the inner radius is a, and its depth ρ − a.

    The depth without cancellation, Z / Σ_j ρ^{k−1−j} a^j, the sum by Horner's scheme in ρ (in place:
    this runs at every node).  ``power``: ρ^k = a^k + Z if the caller has it.
    """
    inner = np.asarray(inner, dtype=float)
    rho = root_k(k, inner**k + Z if power is None else power)
    den = rho + inner
    for j in range(2, k):
        den *= rho
        den += inner**j
    np.divide(Z, den, out=den)
    return rho, den


def to_depth(k: int, Z, inner):
    """Depth s = (a^k + Z)^(1/k) − a of the material point Z below an inner surface of radius a [m]."""
    return radius_and_depth(k, Z, inner)[1]


def node_positions(breaks, n: int):
    """Z at the nodes of the n-point rule on the panels ``breaks`` (N, M), as the integrators place them."""
    return quadrature.gauss_legendre(breaks, n)[0]


class MaterialGaussLegendre(GaussLegendre):
    """Composite Gauss–Legendre rule of one network on panels in Z, α from a field.

    Parameters
    ----------
    view : Problem
        The body's problem seen by network j: its ``p["Rbar_i"]``, ``p["Ebar"]`` are network
        j's stress-free configuration (:meth:`lasmp.inflation.program.Body.view`).
    n : int
        Nodes per panel.
    rtol : float
        Tolerance the panels' cut-off was set for (the truncation bound follows it).
    breaks : ndarray, shape (N, M)
        Sorted panel ends in Z [m^k] (shared by every network of the body).
    alpha : callable
        ``alpha(n, Z, points, own) -> α`` at the nodes Z (rows ``points``) of the n-point rule, a
        new float array (it is scaled in place); ``own`` = (R̄_j, R̄_j − R̄i_j) there, the nodes'
        radius and depth in the network's own configuration (a closed form needs them; a table
        ignores them).
    tail_weight : float, optional
        c of the bound on what α leaves past the panels' cut-off
        (:func:`lasmp.inflation.quadrature.tail_constant`); default the law's.
    """

    def __init__(self, view, n: int, rtol: float, breaks, alpha, tail_weight: float | None = None):
        self.prob = view
        self.breaks = breaks
        self.alpha_at = alpha
        self._set_up_rule(n, rtol, view.p["W"], tail_weight)

    def _rule_nodes(self, n, points):
        """The rule of :meth:`_rule_rows`, node-major (:class:`lasmp.inflation.rule.NodeRule`)."""
        return node_major(self._rule_rows(n, points))

    def _rule_rows(self, n, points):
        """z = Z, y = R̄_j^k and weight × α_j / (k R̄_j²) at the n-point rule's nodes (module docstring).

        Rows (points, nodes) as the fields take them, but stored node-major: Z and w are the
        transposes of :func:`lasmp.inflation.quadrature.gauss_legendre_node_major`'s arrays, so
        every elementwise pass here and in the field runs along the points (NumPy keeps the
        layout), and :func:`lasmp.inflation.rule.node_major` takes them back without copies —
        the same values as the row-major rule, 6–11 % faster for a recovery (benchmarks/bench_cycle.py).
        """
        k = self.prob.k
        breaks = self.breaks[points, : self.panels[points].max() + 1]
        Z, w = (a.T for a in quadrature.gauss_legendre_node_major(breaks, n))
        Rbar_i = self.prob.p["Rbar_i"][points, None]
        y = Z + Rbar_i**k
        Rbar, depth = radius_and_depth(k, Z, Rbar_i, y)
        wa = self.alpha_at(n, Z, points, (Rbar, depth))  # (a fresh array: scaled in place)
        wa *= w
        wa /= k * (y if k == 2 else Rbar * Rbar)  # k R̄² (= k R̄^k for the cylinder)
        return Z, y, wa


class Networks:
    """Several light-made networks as one second-network integrator: every answer is their sum.

    ``free_at_ubar`` is False: at the bracket's top, ri = max_j R̄i_j, only the outermost network
    is stress-free (:func:`lasmp.inflation.root_search.bracketed` then integrates there too).
    """

    provides_slope: ClassVar[bool] = True
    free_at_ubar: ClassVar[bool] = False

    def __init__(self, members, ubar):
        self.members = list(members)
        self.ubar = ubar  # (N,) per member: ū_j of each network, shape (J, N)
        self._last = None  # (idx, per-member values) of the last error(), for truncation()

    @property
    def neval(self):
        return sum(m.neval for m in self.members)

    def pressure(self, u, idx):
        return sum(m.pressure(u, idx) for m in self.members)

    def pressure_slope(self, u, idx):
        parts = [m.pressure_slope(u, idx) for m in self.members]
        return sum(p for p, _ in parts), sum(d for _, d in parts)

    def error(self, u, idx, value=None, signed=False):
        """Σ_j (Q_{n+2} − Q_n) of every network (with ``signed``), else Σ_j |…| plus the truncation bound."""
        values = [m.pressure(u, idx) for m in self.members]
        self._last = (idx, values)
        diffs = [m.error(u, idx, value=v, signed=True) for m, v in zip(self.members, values)]
        if signed:
            return sum(diffs)
        return sum(np.abs(d) for d in diffs) + self.truncation(idx, sum(values))

    def truncation(self, idx, value):
        """Σ_j of each network's tail bound, from its own ΔP_j of the last :meth:`error` (else from ``value``)."""
        if self._last is not None and np.array_equal(self._last[0], idx):
            return sum(m.truncation(idx, v) for m, v in zip(self.members, self._last[1]))
        return len(self.members) * self.members[0].truncation(idx, np.abs(value))

    def pulls(self):
        """Points where some network with room to pull (ū_j > 0) pulls at ri = Ri."""
        return np.any([m.pulls() & (ub > 0) for m, ub in zip(self.members, self.ubar)], axis=0)

    def finite(self):
        """Points where every network's integrand is finite."""
        return np.all([m.finite() for m in self.members], axis=0)
