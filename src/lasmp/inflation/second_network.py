"""Integrators of the second network's pressure ΔP2(u) (2.26, 2.50): one submodel, three members.

Which one a computation uses is decided in one place, :func:`lasmp.inflation.assemble.effects`:

:class:`Uniform`        α the same at every depth (saturated, no light, a given α0): closed form,
                        no quadrature, no α at any node;
:class:`GaussLegendre`  composite Gauss–Legendre on fixed panels placed at the light's boundary
                        layer (:mod:`lasmp.inflation.quadrature`), α computed once per node;
:class:`TanhSinh`       ``scipy.integrate.tanhsinh`` on the same panels (adaptive, no slope).

Every member answers the same questions (:class:`SecondNetwork`), and says what it can do
(``provides_slope``: whether it has ``pressure_slope``, which Newton's step needs), so the root
search (:mod:`lasmp.inflation.root_search`) never asks which member it holds.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, ClassVar, Protocol

import numpy as np

from lasmp import photochem
from lasmp.inflation import kinematics, quadrature
from lasmp.inflation.pressure import second_network_kernel
from lasmp.inflation.rule import NodeRule, rule_sums

if TYPE_CHECKING:
    from lasmp.inflation.problem import Problem

#: nodes per panel added for the rule that estimates the quadrature error.
ERROR_EXTRA_NODES = 2


class SecondNetwork(Protocol):
    """What the root search asks of the second network's integrator (``u``: displacement ratios of points ``idx``).

    Attributes
    ----------
    provides_slope : bool
        Whether :meth:`pressure_slope` exists (and :meth:`error` takes ``signed=True``).
    neval : ndarray of int, shape (N,)
        Integrand evaluations per point so far.
    """

    provides_slope: ClassVar[bool]
    neval: np.ndarray

    @classmethod
    def build(cls, prob: Problem, rtol: float) -> SecondNetwork:
        """The integrator for the points of ``prob`` at relative tolerance ``rtol``."""

    def pressure(self, u, idx) -> np.ndarray:
        """ΔP2 [Pa]."""

    def pressure_slope(self, u, idx) -> tuple[np.ndarray, np.ndarray]:
        """ΔP2 and dΔP2/du [Pa] (only where ``provides_slope``)."""

    def error(self, u, idx, value=None, signed=False) -> np.ndarray:
        """Estimated quadrature error of ΔP2 [Pa] (``value``: ΔP2 there if known)."""

    def truncation(self, idx, value) -> np.ndarray:
        """Bound [Pa] on what the integral leaves out beyond its end (0 if nothing)."""

    def pulls(self) -> np.ndarray:
        """Points where the second network exerts a pull at ri = Ri (elsewhere ri = Ri exactly)."""

    def finite(self) -> np.ndarray:
        """Points whose integrand is finite (elsewhere the root search fails them with status −3: a NaN
        network must not pass for no network)."""


class Uniform:
    """α uniform through the wall: ΔP2 in closed form (the original network's formula about R̄i), no quadrature."""

    provides_slope: ClassVar[bool] = True

    def __init__(self, prob: Problem):
        self.prob = prob
        every = np.arange(prob.size)
        # α at the inner surface is α at every depth here (the law does not read the light)
        self.mu = prob.alpha(prob.p["Rbar_i"], every) * prob.p["mu2"]  # α μ2 [Pa]
        self.neval = np.zeros(prob.size, dtype=int)  # no integrand evaluations

    @classmethod
    def build(cls, prob: Problem, rtol: float) -> Uniform:
        return cls(prob)

    def pressure(self, u, idx, slope=False):
        """ΔP2 [Pa]: modulus α μ2, stress-free at R̄i (c = ri^k − R̄i^k = −c̄); and dΔP2/du if ``slope``."""
        prob = self.prob
        return prob.uniform_network(self.mu[idx], prob.p["Rbar_i"][idx] ** prob.k, -prob.irradiation_gap(u, idx),
                                    u, idx, slope)

    def pressure_slope(self, u, idx):
        """ΔP2 and dΔP2/du [Pa], closed form."""
        return self.pressure(u, idx, slope=True)

    def error(self, u, idx, value=None, signed=False):
        return np.zeros_like(u)

    def truncation(self, idx, value):
        return np.zeros_like(value)

    def pulls(self):
        return self.mu > 0

    def finite(self):
        return np.isfinite(self.mu)


def layer_centres(prob: Problem):
    """Boundary-layer centres x0 = ln(exposure · I(R̄i)) in units of 1/σ0, one per exposure."""
    p = prob.p
    I0 = prob.fx.source.intensity(p["Rbar_i"], p)
    exposures = [e for e in prob.fx.photochemistry.exposures(p) if np.any(e > 0)]  # B = 0: no cleavage layer
    with np.errstate(divide="ignore"):
        return [np.log(np.broadcast_to(e, I0.shape) * I0) for e in exposures]


class _Panels:
    """Shared set-up of the quadratures: panels in depth placed at the boundary layer."""

    def __init__(self, prob: Problem, rtol: float):
        self.prob = prob
        p, k = prob.p, prob.k
        self.breaks = quadrature.depth_breakpoints(
            k, p["Ri"], p["Rbar_i"], p["wall"], prob.fx.attenuation.decay_rate(p), layer_centres(prob), rtol
        )

    def _set_up_tail(self, rtol: float, full, weight: float | None = None) -> None:
        """The points whose panels stop at the layer's cut-off before ``full`` (where the integral would
        end without it), and the bound :func:`lasmp.inflation.quadrature.tail_fraction` on what they leave
        out, for α whose doses weigh ``weight`` (default: the law's ``tail_weight``)."""
        self.cut = self.breaks[:, -1] < full
        weight = photochem.tail_weight(self.prob.fx.photochemistry) if weight is None else weight
        self.tail = quadrature.tail_fraction(rtol, weight)

    def truncation(self, idx, value):
        """Bound [Pa] on the part of ΔP2 beyond the layer's cut-off (0 where the wall ends first).

        The panels stop where :func:`lasmp.inflation.quadrature.layer_cutoff` puts the tail below
        rtol/60 of the integral, for every rule on them (tanhsinh's estimate without this bound was
        up to 700× smaller than its error at rtol 1e-6).
        """
        return np.where(self.cut[idx], self.tail * np.abs(value), 0.0)


class GaussLegendre(_Panels):
    """Composite Gauss–Legendre rule on fixed panels; α precomputed at the nodes.

    The rule is a :class:`lasmp.inflation.rule.NodeRule`: points sorted by their panel count
    (the breakpoints of a point's layer and of its kernel grading coincide or not), stored
    node-major in cache-sized chunks, each chunk as wide as its widest point; a point's sums
    depend on its own nodes only (not on the batch it is solved in).
    """

    provides_slope: ClassVar[bool] = True

    def __init__(self, prob: Problem, n: int, rtol: float):
        super().__init__(prob, rtol)
        self._set_up_rule(n, rtol, prob.p["wall"])

    def _set_up_rule(self, n: int, rtol: float, full, tail_weight: float | None = None):
        """The n-point rule on ``self.breaks``; ``full``: where the integral would end without a cut-off
        (``tail_weight``: :meth:`_set_up_tail`'s)."""
        self.n = n
        self.panels = np.count_nonzero(np.diff(self.breaks, axis=1) > 0, axis=1)  # zero-width ones are last
        self.rule = NodeRule(lambda points: self._rule_nodes(n, points), self.panels * n)
        self.neval = np.zeros(self.panels.size, dtype=int)  # kernel evaluations (nodes of weight > 0) per point
        self._set_up_tail(rtol, full, tail_weight)

    @classmethod
    def build(cls, prob: Problem, rtol: float) -> GaussLegendre:
        return cls(prob, quadrature.nodes_for_rtol(rtol), rtol)

    def _rule_nodes(self, n, points):
        """z = R̄^k − R̄i^k, weight × α × R̄^{k−3} and that × y = R̄^k at the n-point rule's nodes.

        For the points ``points``, on their first max(panels) panels, node-major ((nodes, points):
        :class:`lasmp.inflation.rule.NodeRule`), built so directly (every pass runs over the points).
        """
        p, k = self.prob.p, self.prob.k
        s, w = quadrature.gauss_legendre_node_major(self.breaks[points, : self.panels[points].max() + 1], n)
        Rbar_i = p["Rbar_i"][points][None, :]
        Rbar = Rbar_i + s
        wa = self.prob.alpha(Rbar, points[None, :], depth=s)  # α (2.22–2.23, 2.46–2.47 or the scene's law)
        wa *= w if k == 3 else w / Rbar if k == 2 else w * Rbar ** (k - 3)
        z = kinematics.depth_measure(k, s, Rbar_i, Rbar)
        wy = z + Rbar_i**k  # y = R̄^k
        wy *= wa
        return z, wa, wy

    def _pressure(self, S, u, idx, dS=None):
        """ΔP2 = −(k − 1) μ2 c̄ S (and dΔP2/du from S' = dS/db) of the points idx at u."""
        m = -(self.prob.k - 1) * self.prob.p["mu2"][idx]
        cbar = self.prob.irradiation_gap(u, idx)
        if dS is None:
            return m * cbar * S
        # ΔP2 = m c̄ S(b), dc̄/db = −1  →  dΔP2/db = m (c̄ S' − S)
        return m * cbar * S, m * (cbar * dS - S) * self.prob.inner_power_slope(u, idx)

    def pressure(self, u, idx):
        self.neval[idx] += self.panels[idx] * self.n
        return self._pressure(self.rule.sums(self.prob.k, self.prob.inner_power(u, idx), idx), u, idx)

    def pressure_slope(self, u, idx):
        """ΔP2 and dΔP2/du [Pa] on the same nodes."""
        self.neval[idx] += self.panels[idx] * self.n
        S, dS = self.rule.sums(self.prob.k, self.prob.inner_power(u, idx), idx, slope=True)
        return self._pressure(S, u, idx, dS)

    def pulls(self):
        return (self.prob.p["mu2"] > 0) & self.rule.positive

    def finite(self):
        return self.rule.finite

    def error(self, u, idx, value=None, signed=False):
        """|Q_{n+2} − Q_n| at u (``value``: Q_n there if known; ``signed``: without |·|).

        Gauss–Legendre converges geometrically here (panels keep singularities at a fixed
        relative distance, ρ ≳ 2.4 in the Bernstein-ellipse bound ρ^{−2n}), so the rule with
        ERROR_EXTRA_NODES = 2 more nodes is ρ^4 ≳ 30 times more accurate and |Q_{n+2} − Q_n|
        estimates the n-point error (measured against a 30-node rule over the issue's box:
        the true error is at most 5× the estimate, median 1×; tests/inflation/test_quadrature.py).
        The finer rule is built and summed a chunk of points at a time, never stored.
        """
        if value is None:
            value = self.pressure(u, idx)
        n = self.n + ERROR_EXTRA_NODES
        self.neval[idx] += self.panels[idx] * n
        S = rule_sums(self.prob.k, lambda points: self._rule_nodes(n, points), self.panels * n,
                      self.prob.inner_power(u, idx), idx)
        fine = self._pressure(S, u, idx)
        return fine - value if signed else np.abs(fine - value) + self.truncation(idx, value)


class TanhSinh(_Panels):
    """scipy.integrate.tanhsinh on the same panels (adaptive within each panel; no slope)."""

    provides_slope: ClassVar[bool] = False

    def __init__(self, prob: Problem, rtol: float):
        super().__init__(prob, rtol)
        self.rtol = rtol
        self.neval = np.zeros(self.breaks.shape[0], dtype=int)
        self._set_up_tail(rtol, prob.p["wall"])
        self._P_at_Ri = None  # ΔP2 at ri = Ri, for pulls() and finite()

    @classmethod
    def build(cls, prob: Problem, rtol: float) -> TanhSinh:
        return cls(prob, rtol)

    def _integrand(self, s, a, b, idx):
        k = self.prob.k
        idx = idx.astype(int)
        Rbar_i = self.prob.p["Rbar_i"][idx]
        Rbar = Rbar_i + s
        K = second_network_kernel(k, kinematics.depth_measure(k, s, Rbar_i), a, b)
        return self.prob.alpha(Rbar, idx) * Rbar ** (k - 3) * K

    def _integrate(self, u, idx):
        p, k = self.prob.p, self.prob.k
        pre = -(k - 1) * p["mu2"][idx] * self.prob.irradiation_gap(u, idx)  # −(k − 1) μ2 c̄
        a, b = p["Rbar_i"][idx] ** k, self.prob.inner_power(u, idx)
        lo, hi = self.breaks[idx, :-1], self.breaks[idx, 1:]
        args = [np.broadcast_to(v[:, None], lo.shape) for v in (a, b, idx.astype(float))]
        from scipy.integrate import tanhsinh  # (here: importing the package needs no scipy.integrate)

        res = tanhsinh(self._integrand, lo, hi, args=tuple(args), rtol=self.rtol, atol=0.0)
        np.add.at(self.neval, idx, res.nfev.sum(axis=1))
        val = np.where(hi > lo, res.integral, 0.0).sum(axis=1)
        err = np.where(hi > lo, res.error, 0.0).sum(axis=1)
        return pre * val, np.abs(pre) * err

    def pressure(self, u, idx):
        return self._integrate(u, idx)[0]

    def pulls(self):
        return self._at_Ri() < 0

    def finite(self):
        return np.isfinite(self._at_Ri())

    def _at_Ri(self):
        """ΔP2 at ri = Ri (computed once)."""
        if self._P_at_Ri is None:
            every = np.arange(self.breaks.shape[0])
            self._P_at_Ri = self.pressure(np.zeros(every.size), every)
        return self._P_at_Ri

    def error(self, u, idx, value=None, signed=False):
        """tanhsinh's own error estimate [Pa] at u, plus the bound on the tail its panels leave out (:meth:`truncation`)."""
        value, estimate = self._integrate(u, idx)
        return estimate + self.truncation(idx, value)
