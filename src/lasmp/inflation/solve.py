"""Temporary shape of the irradiated body: ΔP(ri) = 0 (2.28, 2.52), vectorised.

The model is assembled from a scene (:mod:`lasmp.inflation.assemble`); the
original network's pressure is closed form, the second network's is closed form
when α is uniform and otherwise a quadrature over R̄ whose α values are computed
once per point.  The root is sought in the displacement ratio u = ri/Ri − 1 ∈
[0, R̄i/Ri − 1] (the bracket the physics gives) with
``scipy.optimize.elementwise.find_root``, so tiny displacements keep their
relative accuracy and every point gets its own status.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass, field

import numpy as np
from scipy.integrate import tanhsinh
from scipy.optimize.elementwise import find_root

from lasmp import light
from lasmp.inflation import assemble, kinematics, naive, quadrature
from lasmp.inflation.pressure import network_pressure, second_network_kernel, second_network_sum
from lasmp.params.checks import check_choice, check_range
from lasmp.params.inflation import inflation_parameters
from lasmp.scene import Scene, scene_for_model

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
        Estimated absolute error of ri [m]: final bracket width plus the
        quadrature error (difference to the rule with 4 more nodes per panel,
        or tanhsinh's own estimate) propagated through the slope of ΔP.
    nfev : ndarray of int
        Evaluations of ΔP(ri) by the root search.
    neval : ndarray of int
        Evaluations of the second network's integrand (α and kernel).
    nit : ndarray of int
        Root-search iterations.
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
        """Parameters of the points ``idx`` (any integer array), for the effects."""
        q = {n: v[idx] for n, v in self.p.items() if isinstance(v, np.ndarray)}
        q["schedule"] = self.p.get("schedule")
        return q

    def alpha(self, Rbar, idx):
        """α at irradiation radius Rbar for points idx (broadcastable with Rbar)."""
        q = self.gather(idx)
        I = light.intensity(self.fx.source, self.fx.attenuation, Rbar, q["Rbar_i"], q)
        return self.fx.photochemistry.extent(I, q)


def _scene(model, scene) -> Scene:
    if scene is None:
        return scene_for_model(model)
    if model != "general":
        raise ValueError(f"give either model= ({model!r}) or scene=, not both")
    return Scene.coerce(scene)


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

    nodes = error_nodes = 0

    def __init__(self, prob: _Problem):
        self.prob = prob
        self.alpha = prob.fx.photochemistry.uniform

    def pressure(self, u, idx):
        p, k = self.prob.p, self.prob.k
        return network_pressure(k, self.alpha * p["mu2"][idx], p["Rbar_i"][idx] ** k, -_c_second(self.prob, u, idx),
                                p["W"][idx])

    def error(self, u, idx):
        return np.zeros_like(u)

    def pulls(self):
        """Points where the second network exerts a pull at ri = Ri (else ri = Ri exactly)."""
        return self.alpha * self.prob.p["mu2"] > 0


class _PanelSecond:
    """Shared set-up of the quadratures: panels in depth placed at the boundary layer."""

    def __init__(self, prob: _Problem):
        self.prob = prob
        p, k = prob.p, prob.k
        self.breaks = quadrature.depth_breakpoints(
            k, p["Ri"], p["Rbar_i"], p["wall"], prob.fx.attenuation.decay_rate(p), _centres(prob)
        )

    def _prefactor(self, u, idx):
        """−(k − 1) μ2 c̄, and the per-point a = R̄i^k, b = ri^k of the kernel."""
        p, k = self.prob.p, self.prob.k
        a = p["Rbar_i"][idx] ** k
        b = p["Ri"][idx] ** k * (1.0 + np.expm1(k * np.log1p(u)))
        return -(k - 1) * p["mu2"][idx] * _c_second(self.prob, u, idx), a, b

    def _z(self, s, Rbar_i):
        """R̄^k − R̄i^k at depth s = R̄ − R̄i, without cancellation: s Σ_j R̄^{k−1−j} R̄i^j."""
        Rbar = Rbar_i + s
        return s * sum(Rbar ** (self.prob.k - 1 - j) * Rbar_i**j for j in range(self.prob.k))


class _GaussSecond(_PanelSecond):
    """Composite Gauss–Legendre rule on fixed panels; α precomputed at the nodes."""

    def __init__(self, prob: _Problem, n: int):
        super().__init__(prob)
        self.n = n
        self.z, self.wa = self._rule(n)
        self.nodes = self.z.shape[1]
        self.error_nodes = self.nodes * (n + 4) // n

    def _rule(self, n):
        p, k = self.prob.p, self.prob.k
        s, w = quadrature.gauss_legendre(self.breaks, n)
        Rbar_i = p["Rbar_i"][:, None]
        Rbar = Rbar_i + s
        idx = np.arange(Rbar.shape[0])[:, None]
        wa = w * self.prob.alpha(Rbar, idx)
        if k != 3:
            wa *= Rbar ** (k - 3)
        return self._z(s, Rbar_i), wa

    def _sum(self, z, wa, u, idx):
        pre, a, b = self._prefactor(u, idx)
        return pre * second_network_sum(self.prob.k, z, wa, a, b, idx)

    def pressure(self, u, idx):
        return self._sum(self.z, self.wa, u, idx)

    def pulls(self):
        return (self.prob.p["mu2"] > 0) & np.any(self.wa > 0, axis=1)

    def error(self, u, idx):
        # Gauss–Legendre converges geometrically here (panels keep singularities at a fixed
        # relative distance), so the rule with 4 more nodes is orders more accurate and
        # |Q_{n+4} − Q_n| estimates the n-point error.
        z2, wa2 = self._rule(self.n + 4)
        return np.abs(self._sum(z2, wa2, u, idx) - self.pressure(u, idx))


class _TanhSinhSecond(_PanelSecond):
    """scipy.integrate.tanhsinh on the same panels (adaptive within each panel)."""

    nodes = error_nodes = 0

    def __init__(self, prob: _Problem, rtol: float):
        super().__init__(prob)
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

    def error(self, u, idx):
        return self._integrate(u, idx)[1]


def _second_network(prob: _Problem, quadrature_name: str, rtol: float):
    if prob.fx.photochemistry.uniform is not None:
        return _UniformSecond(prob)
    if quadrature_name == "tanhsinh":
        return _TanhSinhSecond(prob, rtol)
    return _GaussSecond(prob, quadrature.nodes_for_rtol(rtol))


# --------------------------------------------------------------------------- pressures in u


def _c_original(prob, u, idx):
    """ri^k − Ri^k."""
    return prob.p["Ri"][idx] ** prob.k * np.expm1(prob.k * np.log1p(u))


def _c_second(prob, u, idx):
    """c̄ = R̄i^k − ri^k ≥ 0, from the displacement ratios without cancelling Ri^k."""
    E = np.expm1(prob.k * np.log1p(u))
    return prob.p["Ri"][idx] ** prob.k * (prob.p["Ebar"][idx] - E)


def _original_pressure(prob, u, idx):
    p = prob.p
    return network_pressure(prob.k, p["mu1"][idx], p["Ri"][idx] ** prob.k, _c_original(prob, u, idx), p["W"][idx])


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
        ``gauss_legendre``: sets the nodes per panel (``quadrature.NODES_FOR_RTOL``)
        and find_root's ``xrtol``.  ``tanhsinh``: tanhsinh's ``rtol`` on every
        panel and find_root's ``xrtol``.  ``quad``: quad's ``epsrel`` and brentq's
        ``rtol`` (``rtol=None`` there means the library defaults — the naive baseline).
    scene : Scene, mapping or str, optional
        Effects to include (:mod:`lasmp.scene`).
    quadrature : {"gauss_legendre", "tanhsinh", "quad"}
        Method for the second network's integral.  ``quad`` is the naive
        per-point loop of scipy.integrate.quad + scipy.optimize.brentq on the
        thesis's r-form integrands (the baseline; closed_form scenes only).
    maxiter : int, optional
        Root-search iteration limit (default: find_root's).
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

    def f(u, idx):
        u, idx = np.broadcast_arrays(u, idx.astype(int))
        shape, u, idx = u.shape, u.reshape(-1), idx.reshape(-1)
        total = _original_pressure(prob, u, idx)
        pulled = u < p["ubar"][idx]  # at ri = R̄i the second network is stress-free: no quadrature
        total[pulled] += second.pressure(u[pulled], idx[pulled])
        return (total / p["mu1"][idx]).reshape(shape)

    u = np.zeros(N)
    status = np.zeros(N, dtype=int)
    nfev = np.zeros(N, dtype=int)
    nit = np.zeros(N, dtype=int)
    error_u = np.zeros(N)
    # Degenerate points: no room to move (R̄i = Ri) or no second network (α ≡ 0, μ2 = 0):
    # ri = Ri exactly; everywhere else ΔP < 0 at Ri and ΔP > 0 at R̄i bracket the root.
    live = (p["ubar"] > 0) & second.pulls()
    if np.any(live):
        idx = every[live]
        tol = dict(xatol=np.finfo(float).tiny, xrtol=max(rtol, 4 * np.finfo(float).eps), fatol=0.0, frtol=0.0)
        res = find_root(
            f, (np.zeros(idx.size), p["ubar"][idx]), args=(idx.astype(float),), tolerances=tol, maxiter=maxiter
        )
        u[idx], status[idx], nfev[idx], nit[idx] = res.x, res.status, nfev[idx] + res.nfev, res.nit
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
            error_u[idx] = root_err + dq / slope
    ri = p["Ri"] * (1.0 + u)
    error = p["Ri"] * error_u
    status[(status == 0) & (error > 10 * rtol * ri)] = -5
    # kernel evaluations: every ΔP evaluation but the one at ri = R̄i, plus the error estimate's rule
    neval = np.where(nfev > 0, (nfev - 1) * second.nodes + second.error_nodes, 0)
    if isinstance(second, _TanhSinhSecond):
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
