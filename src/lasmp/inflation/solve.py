"""Temporary shape of the irradiated body: ΔP(ri) = 0 (2.28, 2.52), vectorised.

The model is assembled from a scene (:mod:`lasmp.inflation.assemble`); the
original network's pressure is closed form, the second network's is closed form
when α is uniform and otherwise a quadrature over R̄ whose α values are computed
once per point.  The root is sought in the displacement ratio u = ri/Ri − 1 ∈
[0, ū = R̄i/Ri − 1] (the bracket the physics gives), so tiny displacements keep
their relative accuracy and every point gets its own status: by a safeguarded
Newton iteration on ln ΔP1 − ln(−ΔP2) in logit(u/ū) with the analytic slopes of
both networks (the quadrature's nodes do not depend on ri, so the slope of ΔP2
is a second sum at the same nodes; 3–4 evaluations per point), and, for any
point it leaves unconverged and for tanhsinh (no slope), with
``scipy.optimize.elementwise.find_root``.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass, field

import numpy as np
from scipy.integrate import tanhsinh
from scipy.optimize.elementwise import find_root
from scipy.special import expit

from lasmp import light
from lasmp.inflation import assemble, kinematics, naive, quadrature
from lasmp.inflation.pressure import (
    network_pressure,
    network_pressure_slope,
    second_network_kernel,
    second_network_sums,
)
from lasmp.params.checks import check_choice, check_range
from lasmp.params.inflation import inflation_parameters
from lasmp.scene import Scene, resolve

QUADRATURES = ("gauss_legendre", "tanhsinh", "quad")
NETWORKS = ("total", "original", "second")

#: status codes of :class:`TemporaryRadiusResult` (those < 0 and 0 are find_root's).
STATUS = {
    0: "converged (also: exact ri = Ri when there is no second network, or R̄i = Ri)",
    -1: "invalid bracket: ΔP does not change sign on [Ri, R̄i]",
    -2: "maximum number of iterations reached",
    -3: "non-finite value encountered",
    -5: "root converged but the quadrature error estimate exceeds rtol·ri",
}


@dataclass
class TemporaryRadiusResult:
    """Per-point outcome of a temporary-radius solve (like scipy.optimize.elementwise's results).

    Attributes
    ----------
    x : ndarray
        Temporary inner radius ri [m].
    displacement : ndarray
        ri − Ri [m], computed without cancellation (use this, not ``x - Ri``,
        where the displacement is tiny).
    status : ndarray of int
        0 = converged; see ``STATUS`` for the other codes.
    success : ndarray of bool
        ``status == 0``.
    error : ndarray
        Estimated absolute error of ri [m]: the root's (Newton's predicted error
        after the last step, or find_root's final bracket) plus the quadrature
        error (difference to the rule with 2 more nodes per panel, whose step
        Newton's result includes, or tanhsinh's own estimate) and the bound on
        the boundary layer's cut-off tail, propagated through the slope of ΔP.
    nfev : ndarray of int
        Evaluations of ΔP(ri) by the root search (a Newton evaluation gives ΔP
        and its slope at once).
    neval : ndarray of int
        Evaluations of the second network's integrand: nodes of weight > 0 summed
        (kernel, with its ri-derivative in a Newton step), including the error
        estimate's finer rule.
    nit : ndarray of int
        Root-search iterations (Newton's plus find_root's).
    """

    x: np.ndarray
    displacement: np.ndarray
    status: np.ndarray
    success: np.ndarray
    error: np.ndarray
    nfev: np.ndarray
    neval: np.ndarray
    nit: np.ndarray
    scene: Scene = field(default=None)

    def __repr__(self) -> str:
        return (
            f"TemporaryRadiusResult(x={self.x!r}, status={self.status!r}, error={self.error!r}, "
            f"nfev={self.nfev!r})"
        )


# --------------------------------------------------------------------------- set-up


@dataclass
class _Problem:
    """One flattened batch of points with its assembled effects."""

    fx: assemble.InflationEffects
    p: dict  # flat float arrays (N,) plus "schedule"
    shape: tuple

    @property
    def k(self):
        return self.fx.k

    def gather(self, idx):
        """Parameters the effects read (and R̄i) of the points ``idx`` (any integer array)."""
        q = {n: self.p[n][idx] for n in (*self.fx.parameters, "Rbar_i") if isinstance(self.p.get(n), np.ndarray)}
        q["schedule"] = self.p.get("schedule")
        return q

    def alpha(self, Rbar, idx, depth=None):
        """α at irradiation radius Rbar (depth Rbar − R̄i, if known) for points idx (broadcastable with Rbar)."""
        q = self.gather(idx)
        I = light.intensity(self.fx.source, self.fx.attenuation, Rbar, q["Rbar_i"], q, depth)
        return self.fx.photochemistry.extent(I, q)


def _scene(model, scene) -> Scene:
    return resolve(model, scene)


def _problem(geometry, model, scene, params, shape=()) -> _Problem:
    """Validated parameters broadcast to one shape (also with ``shape``), flattened."""
    sc = _scene(model, scene)
    fx = assemble.effects(sc, geometry)
    p = inflation_parameters(geometry, fx.parameters, params)
    shape = np.broadcast_shapes(p.pop("shape"), shape)
    flat = {n: np.ascontiguousarray(np.broadcast_to(v, shape)).reshape(-1) if isinstance(v, np.ndarray) else v
            for n, v in p.items()}
    k = fx.k
    flat["W"] = kinematics.wall_measure(k, flat["Ri"], flat["Ro"])
    flat["Rbar_o"] = kinematics.outer_radius(k, flat["Rbar_i"], flat["W"])
    flat["wall"] = kinematics.wall_thickness(k, flat["Rbar_i"], flat["Rbar_o"], flat["W"])  # R̄o − R̄i
    flat["ubar"] = (flat["Rbar_i"] - flat["Ri"]) / flat["Ri"]  # irradiation displacement ratio
    flat["Ebar"] = np.expm1(k * np.log1p(flat["ubar"]))  # (R̄i^k − Ri^k)/Ri^k
    return _Problem(fx, flat, shape), sc


def _centres(prob: _Problem):
    """Boundary-layer centres x0 = ln(exposure · I(R̄i)) in units of 1/σ0, one per exposure."""
    p = prob.p
    I0 = prob.fx.source.intensity(p["Rbar_i"], p)
    exposures = [e for e in prob.fx.photochemistry.exposures(p) if np.any(e > 0)]  # B = 0: no cleavage layer
    with np.errstate(divide="ignore"):
        return [np.log(np.broadcast_to(e, I0.shape) * I0) for e in exposures]


# --------------------------------------------------------------------------- second network


class _UniformSecond:
    """α uniform (saturated): closed form, no quadrature."""

    slope_free = False  # has pressure_slope

    def __init__(self, prob: _Problem):
        self.prob = prob
        self.alpha = prob.fx.photochemistry.uniform
        self.neval = np.zeros(prob.p["Ri"].size, dtype=int)  # no integrand evaluations

    def _args(self, u, idx):
        p, k = self.prob.p, self.prob.k
        return k, self.alpha * p["mu2"][idx], p["Rbar_i"][idx] ** k, -_c_second(self.prob, u, idx), p["W"][idx]

    def pressure(self, u, idx):
        return network_pressure(*self._args(u, idx))

    def pressure_slope(self, u, idx):
        """ΔP2 and dΔP2/du [Pa], closed form (d(ri^k − R̄i^k)/du = d(ri^k)/du)."""
        args = self._args(u, idx)
        return network_pressure(*args), network_pressure_slope(*args) * _dbdu(self.prob, u, idx)

    def error(self, u, idx, value=None, signed=False):
        return np.zeros_like(u)

    def truncation(self, idx, value):
        return np.zeros_like(value)

    def pulls(self):
        """Points where the second network exerts a pull at ri = Ri (else ri = Ri exactly)."""
        return self.alpha * self.prob.p["mu2"] > 0


#: points per pass when building a rule: its temporaries then stay in the CPU cache.
CHUNK = 256

#: nodes per panel added for the rule that estimates the quadrature error.
ERROR_EXTRA_NODES = 2


class _PanelSecond:
    """Shared set-up of the quadratures: panels in depth placed at the boundary layer."""

    def __init__(self, prob: _Problem, rtol: float):
        self.prob = prob
        p, k = prob.p, prob.k
        self.breaks = quadrature.depth_breakpoints(
            k, p["Ri"], p["Rbar_i"], p["wall"], prob.fx.attenuation.decay_rate(p), _centres(prob), rtol
        )

    def _prefactor(self, u, idx):
        """−(k − 1) μ2 c̄, and the per-point a = R̄i^k, b = ri^k of the kernel."""
        p, k = self.prob.p, self.prob.k
        a = p["Rbar_i"][idx] ** k
        b = p["Ri"][idx] ** k * (1.0 + np.expm1(k * np.log1p(u)))
        return -(k - 1) * p["mu2"][idx] * _c_second(self.prob, u, idx), a, b

    def _z(self, s, Rbar_i, Rbar=None):
        """R̄^k − R̄i^k at depth s = R̄ − R̄i, without cancellation: s Σ_j R̄^{k−1−j} R̄i^j."""
        Rbar = Rbar_i + s if Rbar is None else Rbar
        horner = Rbar + Rbar_i  # Σ_j R̄^{k−1−j} R̄i^j by Horner's scheme in R̄ (k ≥ 2)
        for j in range(2, self.prob.k):
            horner *= Rbar
            horner += Rbar_i**j
        horner *= s
        return horner


class _GaussSecond(_PanelSecond):
    """Composite Gauss–Legendre rule on fixed panels; α precomputed at the nodes.

    Points have different numbers of panels (the breakpoints of a point's layer and of its
    kernel grading coincide or not), the rows of a rectangular array the most of all of them.
    So the rule is stored with the points sorted by their panel count (``order``: storage row
    → point, ``slot``: point → storage row), and every pass over CHUNK sorted rows reads only
    the columns its widest row needs: in a sweep that skips most of the padding (about a
    quarter of the nodes).
    """

    slope_free = False

    def __init__(self, prob: _Problem, n: int, rtol: float):
        super().__init__(prob, rtol)
        self.n = n
        self.panels = np.count_nonzero(np.diff(self.breaks, axis=1) > 0, axis=1)  # zero-width ones are last
        self.order = np.argsort(self.panels, kind="stable")
        self.slot = np.empty_like(self.order)
        self.slot[self.order] = np.arange(self.order.size)
        self.rule = self._rule(n)
        self.neval = np.zeros(self.order.size, dtype=int)  # kernel evaluations (nodes of weight > 0) per point
        # points whose integral stops at the layer's cut-off, and the bound on what it leaves out
        self.cut = self.breaks[:, -1] < prob.p["wall"]
        self.tail = quadrature.tail_fraction(rtol)

    def _rule_rows(self, n, points):
        """z = R̄^k − R̄i^k, y = R̄^k and weight × α × R̄^{k−3} at the n-point rule's nodes.

        For the points ``points``, on their first max(panels) panels.
        """
        p, k = self.prob.p, self.prob.k
        s, w = quadrature.gauss_legendre(self.breaks[points, : self.panels[points].max() + 1], n)
        Rbar_i = p["Rbar_i"][points, None]
        Rbar = Rbar_i + s
        wa = self.prob.alpha(Rbar, points[:, None], depth=s)
        wa *= w if k == 3 else w / Rbar if k == 2 else w * Rbar ** (k - 3)
        z = self._z(s, Rbar_i, Rbar)
        return z, z + Rbar_i**k, wa

    def _rule(self, n):
        """The n-point rule in storage order, built CHUNK rows at a time (cache-sized temporaries).

        Columns a chunk does not need hold z = y = 1, weight 0 (another pass may read them).
        """
        N, M = self.breaks.shape[0], (self.breaks.shape[1] - 1) * n
        z, y, wa = np.ones((N, M)), np.ones((N, M)), np.zeros((N, M))
        for start in range(0, N, CHUNK):
            part = slice(start, min(N, start + CHUNK))
            zc, yc, wc = self._rule_rows(n, self.order[part])
            m = zc.shape[1]
            z[part, :m], y[part, :m], wa[part, :m] = zc, yc, wc
        return z, y, wa

    def _pre(self, u, idx):
        """−(k − 1) μ2, c̄ = R̄i^k − ri^k and b = ri^k of the points idx."""
        p, k = self.prob.p, self.prob.k
        b = p["Ri"][idx] ** k * (1.0 + np.expm1(k * np.log1p(u)))
        return -(k - 1) * p["mu2"][idx], _c_second(self.prob, u, idx), b

    def _sum(self, rule, u, idx, n, slope=False, rows=None):
        """ΔP2 (and dΔP2/du) of the points idx from an n-point rule's arrays.

        ``rows``: the rows of ``rule`` that hold idx (default: the stored rule's storage rows).
        """
        z, y, wa = rule
        m, cbar, b = self._pre(u, idx)
        self.neval[idx] += self.panels[idx] * n
        rows = self.slot[idx] if rows is None else rows
        sort = np.argsort(rows, kind="stable")  # passes over rows of similar width
        width = self.panels[idx[sort]] * n
        sums = second_network_sums(self.prob.k, z, y, wa, b[sort], rows[sort], slope=slope, width=width)
        S, dS = (sums, None) if not slope else sums
        S = S[np.argsort(sort)]
        if not slope:
            return m * cbar * S
        dS = dS[np.argsort(sort)]
        # ΔP2 = m c̄ S(b), dc̄/db = −1  →  dΔP2/db = m (c̄ S' − S)
        return m * cbar * S, m * (cbar * dS - S) * _dbdu(self.prob, u, idx)

    def pressure(self, u, idx):
        return self._sum(self.rule, u, idx, self.n)

    def pressure_slope(self, u, idx):
        """ΔP2 and dΔP2/du [Pa] on the same nodes."""
        return self._sum(self.rule, u, idx, self.n, slope=True)

    def pulls(self):
        return (self.prob.p["mu2"] > 0) & np.any(self.rule[2] > 0, axis=1)[self.slot]

    def error(self, u, idx, value=None, signed=False):
        """|Q_{n+2} − Q_n| at u (``value``: Q_n there if known; ``signed``: without |·|).

        Gauss–Legendre converges geometrically here (panels keep singularities at a fixed
        relative distance, ρ ≳ 2.4 in the Bernstein-ellipse bound ρ^{−2n}), so the rule with
        ERROR_EXTRA_NODES = 2 more nodes is ρ^4 ≳ 30 times more accurate and |Q_{n+2} − Q_n|
        estimates the n-point error (measured against a 30-node rule over the issue's box:
        the true error is at most 5× the estimate, median 1×; tests/inflation/test_quadrature.py).
        The finer rule is built and summed CHUNK points at a time (in storage order), never stored.
        """
        if value is None:
            value = self.pressure(u, idx)
        fine = np.empty(idx.size)
        by_slot = np.argsort(self.slot[idx], kind="stable")
        for start in range(0, idx.size, CHUNK):
            part = by_slot[start : start + CHUNK]
            points = idx[part]
            n = self.n + ERROR_EXTRA_NODES
            fine[part] = self._sum(self._rule_rows(n, points), u[part], points, n, rows=np.arange(points.size))
        return fine - value if signed else np.abs(fine - value) + self.truncation(idx, value)

    def truncation(self, idx, value):
        """Bound [Pa] on the part of ΔP2 beyond the layer's cut-off (0 where the wall ends first)."""
        return np.where(self.cut[idx], self.tail * np.abs(value), 0.0)


class _TanhSinhSecond(_PanelSecond):
    """scipy.integrate.tanhsinh on the same panels (adaptive within each panel)."""

    slope_free = True  # no pressure_slope: the root search is find_root's alone

    def __init__(self, prob: _Problem, rtol: float):
        super().__init__(prob, rtol)
        self.rtol = rtol
        self.neval = np.zeros(self.breaks.shape[0], dtype=int)

    def _integrand(self, s, a, b, idx):
        k = self.prob.k
        idx = idx.astype(int)
        Rbar_i = self.prob.p["Rbar_i"][idx]
        Rbar = Rbar_i + s
        K = second_network_kernel(k, self._z(s, Rbar_i), a, b)
        return self.prob.alpha(Rbar, idx) * Rbar ** (k - 3) * K

    def _integrate(self, u, idx):
        pre, a, b = self._prefactor(u, idx)
        lo, hi = self.breaks[idx, :-1], self.breaks[idx, 1:]
        args = [np.broadcast_to(v[:, None], lo.shape) for v in (a, b, idx.astype(float))]
        res = tanhsinh(self._integrand, lo, hi, args=tuple(args), rtol=self.rtol, atol=0.0)
        np.add.at(self.neval, idx, res.nfev.sum(axis=1))
        val = np.where(hi > lo, res.integral, 0.0).sum(axis=1)
        err = np.where(hi > lo, res.error, 0.0).sum(axis=1)
        return pre * val, np.abs(pre) * err

    def pressure(self, u, idx):
        return self._integrate(u, idx)[0]

    def pulls(self):
        every = np.arange(self.breaks.shape[0])
        return self.pressure(np.zeros(every.size), every) < 0

    def error(self, u, idx, value=None, signed=False):
        return self._integrate(u, idx)[1]


def _second_network(prob: _Problem, quadrature_name: str, rtol: float):
    if prob.fx.photochemistry.uniform is not None:
        return _UniformSecond(prob)
    if quadrature_name == "tanhsinh":
        return _TanhSinhSecond(prob, rtol)
    return _GaussSecond(prob, quadrature.nodes_for_rtol(rtol), rtol)


# --------------------------------------------------------------------------- pressures in u


def _c_original(prob, u, idx):
    """ri^k − Ri^k."""
    return prob.p["Ri"][idx] ** prob.k * np.expm1(prob.k * np.log1p(u))


def _dbdu(prob, u, idx):
    """d(ri^k)/du = k Ri^k (1 + u)^{k−1} [m^k]."""
    return prob.k * prob.p["Ri"][idx] ** prob.k * (1.0 + u) ** (prob.k - 1)


def _c_second(prob, u, idx):
    """c̄ = R̄i^k − ri^k ≥ 0, from the displacement ratios without cancelling Ri^k."""
    E = np.expm1(prob.k * np.log1p(u))
    return prob.p["Ri"][idx] ** prob.k * (prob.p["Ebar"][idx] - E)


def _original_args(prob, u, idx):
    p = prob.p
    return prob.k, p["mu1"][idx], p["Ri"][idx] ** prob.k, _c_original(prob, u, idx), p["W"][idx]


def _original_pressure(prob, u, idx):
    return network_pressure(*_original_args(prob, u, idx))


def _original_pressure_slope(prob, u, idx):
    """ΔP1 and dΔP1/du [Pa], closed form."""
    args = _original_args(prob, u, idx)
    return network_pressure(*args), network_pressure_slope(*args) * _dbdu(prob, u, idx)


# --------------------------------------------------------------------------- root search

#: Newton iterations before a point is handed to the bracketing find_root (3–5 suffice over the
#: issue's box; the limit only catches the unexpected).
NEWTON_MAXITER = 12

#: largest previous Newton step |Δv| from which the error after the next one is predicted as
#: C Δv² (C from the two steps); after a larger one the curvature seen is not the root's
#: (predicting from any shrinking pair stopped some points at 1e-8; from 1e-2 … 3e-1 the
#: results agree with find_root at rtol = 1e-13 to the quadrature's error over the box).
QUADRATIC_REGIME = 3e-2


@dataclass
class _Roots:
    """Per-point outcome of one root-search stage (arrays over the points searched)."""

    u: np.ndarray
    status: np.ndarray
    nfev: np.ndarray
    error_u: np.ndarray
    lo: np.ndarray = None  # bracket in u left for the next stage
    hi: np.ndarray = None


def _newton(prob, second, idx, rtol, maxiter) -> _Roots:
    """Safeguarded Newton on H(v) = ln ΔP1 − ln(−ΔP2) = 0 in v = logit(u/ū) (2.28, 2.52).

    ΔP1 ∝ u near u = 0 and −ΔP2 ∝ ū − u near u = ū (the second network is stress-free at
    R̄i), so H = v + (a slowly varying part): nearly linear in v over the whole bracket, and
    Newton from v = 0 (u = ū/2) takes 3–5 steps, tiny displacements included
    (u = ū expit(v) keeps their relative accuracy).  sign H = sign ΔP, so each evaluation
    also narrows a bracket in v; a step that would leave it, or is not finite, is replaced by
    bisection.  Stop when the predicted error after the step, C Δv² with C ≈ |Δv|/|Δv_prev|²
    once the steps shrink quadratically (else |Δv|), is below rtol/10 in u/u.

    Hand-written: scipy.optimize.newton's array form has one absolute tolerance for all
    elements, no bracket and no per-element counts, and scipy.optimize.elementwise has no
    derivative-based root finder.  Points left unconverged go to :func:`_bracketed`.
    """
    m = idx.size
    ubar = prob.p["ubar"][idx]
    v = np.zeros(m)
    lo, hi = np.full(m, -np.inf), np.full(m, np.inf)
    prev = np.full(m, np.nan)  # previous Newton step |Δv| (nan: none yet, or a bisection)
    out = _Roots(u=np.zeros(m), status=np.full(m, -2), nfev=np.zeros(m, dtype=int), error_u=np.zeros(m))
    last_u, last_P2, last_slope = np.zeros(m), np.zeros(m), np.ones(m)
    eps = np.finfo(float).eps
    act = np.arange(m)
    for _ in range(maxiter):
        i = idx[act]
        q = expit(-v[act])  # 1 − u/ū
        ua = ubar[act] * expit(v[act])
        P1, dP1 = _original_pressure_slope(prob, ua, i)
        P2, dP2 = second.pressure_slope(ua, i)
        out.nfev[act] += 1
        with np.errstate(all="ignore"):
            H = np.log(P1) - np.log(-P2)
            dH = (dP1 / P1 - dP2 / P2) * ua * q  # dH/dv, with du/dv = u q
            step = H / dH
            va = v[act]
            lo[act] = np.where(H < 0, va, lo[act])
            hi[act] = np.where(H > 0, va, hi[act])
            la, ha = lo[act], hi[act]
            new = va - step
            # (a step below the resolution of v leaves v where it is: that is converged, not outside)
            ok = np.isfinite(new) & (dH > 0) & (((new > la) & (new < ha)) | (new == va))
            a = np.abs(step)
            # |error in v| after the step: C a² with C ≈ a/prev² once the iteration is quadratic
            # *locally* (the previous step already small, this one much smaller), else a itself
            local = (prev[act] <= QUADRATIC_REGIME) & (a <= 0.25 * prev[act])
            pred = np.where(local, a**3 / prev[act] ** 2, a)
            qn = expit(-new)
            done = (ok & (pred * qn <= 0.1 * rtol)) | (H == 0)
            new = np.where(H == 0, va, new)
            # bisection in v; a side still open moves out by 8 (a factor e^8 in u)
            bis = np.where(np.isfinite(la) & np.isfinite(ha), 0.5 * (la + ha), np.where(np.isfinite(la), la + 8, ha - 8))
            v[act] = np.where(ok | done, new, bis)
            prev[act] = np.where(ok, a, np.nan)
        d = act[done]
        out.u[d] = ubar[d] * expit(v[d])
        out.status[d] = 0
        # root error: Newton's prediction plus the rounding noise of H (a few ulps of each log's
        # argument: 32 eps, as seen against a root found at rtol = 1e-13), carried to u (du = u q dv)
        out.error_u[d] = out.u[d] * qn[done] * (np.where(H[done] == 0, 0.0, pred[done]) + 32 * eps / dH[done])
        last_u[d], last_P2[d], last_slope[d] = ua[done], P2[done], dP1[done] + dP2[done]
        act = act[~done]
        if not act.size:
            break
    # Quadrature error of ΔP2 at each point's last iterate (one pass of the finer rule), through
    # the slope dΔP/du.  The finer rule's value moves the root by −(Q_fine − Q)/slope: that step
    # is taken (it costs nothing more), while the error reported stays the coarser rule's.
    d = np.flatnonzero(out.status == 0)
    diff = second.error(last_u[d], idx[d], value=last_P2[d], signed=True)
    with np.errstate(all="ignore"):
        shift = np.where(last_slope[d] > 0, diff / last_slope[d], 0.0)
    out.u[d] = np.clip(out.u[d] - shift, 0.0, ubar[d])
    with np.errstate(all="ignore"):
        tail = np.where(last_slope[d] > 0, second.truncation(idx[d], last_P2[d]) / last_slope[d], np.inf)
    out.error_u[d] += np.abs(shift) + tail
    out.lo, out.hi = ubar * expit(lo), ubar * expit(hi)
    out.u[act] = ubar[act] * expit(v[act])
    return out


def _bracketed(prob, second, idx, lo, hi, rtol, maxiter) -> _Roots:
    """scipy.optimize.elementwise.find_root on ΔP(u)/μ1 in the bracket [lo, hi] of u."""
    p = prob.p

    def f(u, idx):
        u, idx = np.broadcast_arrays(u, idx.astype(int))
        shape, u, idx = u.shape, u.reshape(-1), idx.reshape(-1)
        total = _original_pressure(prob, u, idx)
        pulled = u < p["ubar"][idx]  # at ri = R̄i the second network is stress-free: no quadrature
        total[pulled] += second.pressure(u[pulled], idx[pulled])
        return (total / p["mu1"][idx]).reshape(shape)

    tol = dict(xatol=np.finfo(float).tiny, xrtol=max(rtol, 4 * np.finfo(float).eps), fatol=0.0, frtol=0.0)
    res = find_root(f, (lo, hi), args=(idx.astype(float),), tolerances=tol, maxiter=maxiter)
    xl, xr = res.bracket
    fl, fr = res.f_bracket
    # Error in u: the root's distance from where f vanishes (|f(x)| plus the rounding
    # noise of f, over the slope, capped by the final bracket) plus the quadrature error.
    with np.errstate(divide="ignore", invalid="ignore"):
        slope = (fr - fl) / (xr - xl)
        ok = np.isfinite(slope) & (slope > 0)
        slope = np.where(ok, slope, np.inf)
        noise = 8 * np.finfo(float).eps * np.abs(_original_pressure(prob, res.x, idx)) / p["mu1"][idx]
        dq = second.error(res.x, idx) / p["mu1"][idx]
        root_err = np.minimum(np.abs(xr - xl), (np.abs(res.f_x) + noise) / slope)
    res.error_u = root_err + dq / slope
    return res


# --------------------------------------------------------------------------- public API


def temporary_radius_result(
    geometry: str,
    *,
    model: str = "general",
    rtol: float = 1e-10,
    scene=None,
    quadrature: str = "gauss_legendre",
    maxiter: int | None = None,
    **params,
) -> TemporaryRadiusResult:
    """Solve ΔP(ri) = 0 (2.28, 2.52) for the temporary inner radius, per point, with status.

    Parameters
    ----------
    geometry : {"cylinder", "ball"}
    model : {"general", "simple"}
        The thesis's two solutions (named scenes); ignored if ``scene`` is given.
    rtol : float
        Relative tolerance on the displacement ri − Ri (hence also on ri).
        ``gauss_legendre``: sets the nodes per panel (``quadrature.NODES_FOR_RTOL``),
        the boundary layer's cut-off (``quadrature.layer_cutoff``), Newton's stopping
        test (predicted relative error of u below rtol/10) and find_root's ``xrtol``.  ``tanhsinh``: tanhsinh's ``rtol`` on every
        panel and find_root's ``xrtol``.  ``quad``: quad's ``epsrel`` and brentq's
        ``rtol`` (``rtol=None`` there means the library defaults — the naive baseline).
    scene : Scene, mapping or str, optional
        Effects to include (:mod:`lasmp.scene`).
    quadrature : {"gauss_legendre", "tanhsinh", "quad"}
        Method for the second network's integral.  ``quad`` is the naive
        per-point loop of scipy.integrate.quad + scipy.optimize.brentq on the
        thesis's r-form integrands (the baseline; closed_form scenes only).
    maxiter : int, optional
        Root-search iteration limit: Newton's (at most ``NEWTON_MAXITER``), and
        what is left of it for find_root (default: find_root's own).
    **params
        ``Ri, Ro, Rbar_i, mu1, mu2, sigma0, A, power, T`` (SI, scalars or
        broadcastable arrays; defaults: thesis Tables 2.1–2.3), and for the
        kinetics ``B`` and ``schedule``.

    Returns
    -------
    TemporaryRadiusResult
        Arrays of the broadcast parameter shape.
    """
    check_choice("quadrature", quadrature, QUADRATURES)
    if not (quadrature == "quad" and rtol is None):
        check_range("rtol", rtol, lower=1e-15, lower_inclusive=True, upper=0.1)
    prob, sc = _problem(geometry, model, scene, params)
    if quadrature == "quad":
        return naive.solve(prob, sc, rtol)
    p, N = prob.p, prob.p["Ri"].size
    second = _second_network(prob, quadrature, rtol)
    every = np.arange(N)
    u = np.zeros(N)
    status = np.zeros(N, dtype=int)
    nfev = np.zeros(N, dtype=int)
    nit = np.zeros(N, dtype=int)
    error_u = np.zeros(N)
    # Degenerate points: no room to move (R̄i = Ri) or no second network (α ≡ 0, μ2 = 0):
    # ri = Ri exactly; everywhere else ΔP < 0 at Ri and ΔP > 0 at R̄i bracket the root.
    idx = every[(p["ubar"] > 0) & second.pulls()]
    # Newton where the second network has a slope (closed form, Gauss–Legendre); tanhsinh and
    # any point Newton leaves unconverged go to the bracketing find_root with what is left of maxiter.
    n_newton = 0 if second.slope_free else min(NEWTON_MAXITER, NEWTON_MAXITER if maxiter is None else maxiter)
    lo, hi = np.zeros(idx.size), p["ubar"][idx]
    if idx.size and n_newton:
        nw = _newton(prob, second, idx, rtol, n_newton)
        u[idx], status[idx], nfev[idx], nit[idx], error_u[idx] = nw.u, nw.status, nw.nfev, nw.nfev, nw.error_u
        lo, hi = nw.lo, nw.hi
        keep = nw.status != 0
        idx, lo, hi = idx[keep], lo[keep], hi[keep]
    left = None if maxiter is None else maxiter - n_newton
    if idx.size and (left is None or left > 0):
        res = _bracketed(prob, second, idx, lo, hi, rtol, left)
        u[idx], status[idx], nfev[idx], nit[idx], error_u[idx] = (
            res.x, res.status, nfev[idx] + res.nfev, nit[idx] + res.nit, res.error_u)
    ri = p["Ri"] * (1.0 + u)
    error = p["Ri"] * error_u
    status[(status == 0) & (error > 10 * rtol * ri)] = -5
    neval = second.neval
    sh = prob.shape
    return TemporaryRadiusResult(
        x=ri.reshape(sh),
        displacement=(p["Ri"] * u).reshape(sh),
        status=status.reshape(sh),
        success=(status == 0).reshape(sh),
        error=error.reshape(sh),
        nfev=nfev.reshape(sh),
        neval=np.asarray(neval).reshape(sh),
        nit=nit.reshape(sh),
        scene=sc,
    )


def temporary_radius(geometry: str, *, model: str = "general", rtol: float = 1e-10, scene=None,
                     quadrature: str = "gauss_legendre", **params):
    """Inner radius [m] of the unloaded irradiated body: the root of ΔP(ri) = 0 (2.28, 2.52).

    Same arguments as :func:`temporary_radius_result`; returns only ``x``
    (an array of the broadcast parameter shape; 0-d for scalars).  Points that
    did not converge are NaN here, with a RuntimeWarning saying how many and
    why — use ``temporary_radius_result`` for their status.
    """
    res = temporary_radius_result(geometry, model=model, rtol=rtol, scene=scene, quadrature=quadrature, **params)
    ok = res.success | (res.status == -5)
    if not np.all(ok):
        bad = np.argwhere(~ok)[0] if res.x.ndim else ()
        warnings.warn(
            f"temporary_radius: {int(np.sum(~ok))} point(s) did not converge and are NaN "
            f"(first at index {tuple(int(i) for i in bad)}, status {int(res.status[tuple(bad)])}: "
            f"{STATUS.get(int(res.status[tuple(bad)]), '?')}); use temporary_radius_result for details",
            RuntimeWarning, stacklevel=2,
        )
    return np.where(ok, res.x, np.nan)


def pressure_difference(geometry: str, ri, *, network: str = "total", model: str = "general", scene=None,
                        rtol: float = 1e-12, quadrature: str = "gauss_legendre", **params):
    """Pressure difference ΔP = Pi − Po [Pa] needed to hold the inner radius ``ri`` (2.27, 2.51).

    Parameters
    ----------
    geometry : {"cylinder", "ball"}
    ri : array_like
        Current inner radius [m], broadcast with the parameters.
    network : {"total", "original", "second"}
        ΔP1 + ΔP2, the original network's ΔP1 (2.20, 2.44, closed form) or the
        second network's ΔP2 (2.26, 2.50).
    model, scene, **params
        As for :func:`temporary_radius_result`.
    rtol : float
        Tolerance of the second network's quadrature.
    quadrature : {"gauss_legendre", "tanhsinh"}

    Returns
    -------
    numpy.ndarray
        ΔP [Pa], shape of ``ri`` broadcast with the parameters.
    """
    check_choice("network", network, NETWORKS)
    check_choice("quadrature", quadrature, QUADRATURES[:2])
    ri = check_range("ri", ri, lower=0.0, lower_inclusive=False, unit="m")
    prob, _ = _problem(geometry, model, scene, params, shape=ri.shape)
    p, shape = prob.p, prob.shape
    ri_flat = np.broadcast_to(ri, shape).reshape(-1)
    u = (ri_flat - p["Ri"]) / p["Ri"]
    idx = np.arange(u.size)
    out = np.zeros(u.size)
    if network in ("total", "original"):
        out += _original_pressure(prob, u, idx)
    if network in ("total", "second"):
        out += _second_network(prob, quadrature, rtol).pressure(u, idx)
    return out.reshape(shape)


def alpha_profile(geometry: str, depth, *, model: str = "general", scene=None, **params):
    """Extent α of the second network against normalised depth d (2.29, 2.53).

    Parameters
    ----------
    geometry : {"cylinder", "ball"}
    depth : array_like
        d = (R̄ − R̄i)/(R̄o − R̄i) ∈ [0, 1] in the irradiation configuration.
    model, scene, **params
        As for :func:`temporary_radius_result`.

    Returns
    -------
    numpy.ndarray
        α, shape of ``depth`` broadcast with the parameters.
    """
    d = check_range("depth", depth, lower=0.0, upper=1.0)
    prob, _ = _problem(geometry, model, scene, params, shape=d.shape)
    p = prob.p
    Rbar = p["Rbar_i"] + np.broadcast_to(d, prob.shape).reshape(-1) * p["wall"]
    return prob.alpha(Rbar, np.arange(Rbar.size)).reshape(prob.shape)
