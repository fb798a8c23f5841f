"""The extinction coupled to α (``attenuation: coupled``, 1.14, 1.24): light and chemistry along each ray.

The light of stage j travels out along the radius of configuration j, its attenuation factor
J = I/S (S the unattenuated intensity of the line or point source, 2.22, 2.46) obeying (1.13)
with the extinction field of (1.24), while the stage forms network j (1.22, N networks,
:func:`lasmp.photochem.stage_extent`), β = Σ_{m<j} α_m frozen, f0 = 1 − β:

    ∂J/∂R̄ = −σ(β + α_j) J,   J(R̄i_j) = 1,      ∂α_j/∂t = A S J (f0 − α_j)²,   α_j(t = 0) = 0,
    σ(α) = σ_u + a α   (lasmp.light.coupled).

Change of variables: time → fluence
-----------------------------------
Let Q(R̄, t) = ∫_0^t J dt' (the fluence of J).  At fixed R̄ the kinetics integrate in Q:
1/(f0 − α_j) − 1/f0 = A S Q, i.e. α_j = f0² d/(1 + f0 d), d = A S Q.  With Σ(α) = ∫_0^α
σ(β + s)/(f0 − s)² ds = (σ_u + a) d − a ln(1 + f0 d), the light equation times J reads
σ J = ∂_t Σ(α_j)/(A S), and integrating ∂J/∂R̄ = −σ J over the stage's time T_j gives one
ordinary differential equation along the ray, exact — no time discretisation at all:

    ∂ ln Q/∂R̄ = −(σ_u + a) + a ln(1 + f0 d)/d,   Q(R̄i_j) = T_j          (formation)

(:func:`lasmp.light.coupled.formation_log_fluence_slope`).  Its right-hand side stays between
−σ(β) (d → 0, unreacted) and −σ(1) (d → ∞, all bonded): ln Q is smooth, nearly linear in depth,
*the moving front is not in the unknown* — it is in α = φ(A S Q) alone, which is evaluated in
closed form wherever α is needed.  With a = 0 (ε_B = 2 ε_UB) Q = T e^{−σ_u (R̄ − R̄i)} and α is
the homogeneous closed form (2.5, 2.23, 2.47).  Cleavage in the temporary light (Φ_UB = 0,
every network keeps the fraction e^{−D} of its bonds, D = B S Q, α0 = Σ_j α_j before it) gives
in the same way, along the ray of the temporary configuration from ri_T,

    ∂ ln Q/∂r = −σ_u − a α0 (1 − e^{−D})/D,   Q(ri_T) = T_rec                 (recovery)

(:func:`lasmp.light.coupled.cleavage_log_fluence_slope`).  In the current light the ray moves
as the body does, the reduction does not apply, and :mod:`lasmp.inflation.current` integrates
in time, with the optical depth of :func:`optical_depth`.

Discretisation: how α reaches the quadrature
--------------------------------------------
The stages' equations (and the recovery's) are integrated together in the material coordinate
Z (every one of them is a function of the material point, :mod:`lasmp.inflation.material`), by
``scipy.integrate.solve_ivp`` (DOP853, error-controlled), panel by panel on the body's panels
— the panels of the homogeneous light at both extreme rates σ_min, σ_max of σ(α) (the front
lies between the two layer positions) with the cut-off of σ_min (α_j ≤ A S_j T_j e^{−σ_min s}
since ∂ ln Q ≤ −σ_min).  On each panel the integration runs in θ ∈ [0, 1] (Z linear in θ), so
the rules' nodes sit at the same θ for every point and a batch of points is integrated in one
call, with ``t_eval`` at exactly the nodes of the n- and (n + 2)-point rules (DOP853's dense
output, 7th order).  α at every quadrature node is φ(A S e^{ln Q}) there: the error it carries
is the depth integration's, below ``time_rtol`` in ln Q (relative in Q, hence in α); the
quadrature's error estimate |Q_{n+2} − Q_n| is then that of the integral alone.  As in
:mod:`lasmp.inflation.current` the batch's tolerance is ``time_rtol``/√N so that the RMS norm
of solve_ivp guarantees it per point.
"""

from __future__ import annotations

import numpy as np
from scipy.integrate import solve_ivp

from lasmp.inflation import quadrature
from lasmp.inflation.current import band_breakpoints, tabulated, with_integration_error
from lasmp.inflation.material import to_material
from lasmp.inflation.pressure import root_k
from lasmp.inflation.second_network import ERROR_EXTRA_NODES
from lasmp.light.coupled import cleavage_log_fluence_slope, coefficients, formation_log_fluence_slope
from lasmp.photochem.formulas import stage_extent, stage_free

#: points per depth integration
BATCH = 1024


def _couples(prob) -> bool:
    return getattr(prob.fx.attenuation, "couples", False)


def _check_law(body):
    chem = body.prob.fx.photochemistry
    if chem.name == "kinetics" and body.prob.p.get("schedule") is not None:
        raise ValueError("attenuation 'coupled' is solved for formation stages (the default schedule); "
                         "a kinetics schedule is not supported with it")


class Rays:
    """The rays' ODE system of a batch of points: one ln Q per coupled stage, and the recovery's.

    ``rec``: the recovery light (with ``riT`` the temporary inner radius, flat) or None.
    """

    def __init__(self, body, points, rec=None, riT=None):
        self.body, self.points, self.rec = body, points, rec
        p, k = body.prob.p, body.k
        self.coupled = _couples(body.prob)
        self.stages = []  # per coupled stage: R̄i^k, the source's power, A_eff (0 where T = 0), ln Q(0)
        if self.coupled:
            self.sigma_u, self.a = coefficients({n: p[n][points] for n in ("eps_B", "eps_UB", "C0", "A_matrix")})
            for stage in body.stages:
                T = stage["T"][points]
                self.stages.append((stage["Rbar_i"][points] ** k, np.where(T > 0, p["A"][points], 0.0),
                                    np.log(np.where(T > 0, T, 1.0))))
        if rec is not None:
            q = rec.gather(points)
            self.rsigma_u, self.ra = coefficients(q)
            T = q["T_recovery"]
            self.recovery = (riT[points] ** k, np.where(T > 0, q["B"], 0.0), np.log(np.where(T > 0, T, 1.0)))

    @property
    def initial(self):
        y0 = [s[2] for s in self.stages] + ([self.recovery[2]] if self.rec is not None else [])
        return np.array(y0)

    def alphas(self, Y, Z):
        """α_j of every network at material points Z (shape of Z) from the stages' ln Q (or the closed form)."""
        body, k = self.body, self.body.k
        if not self.coupled:
            return [body.alpha(j, Z.reshape(Z.shape[0], -1), self.points).reshape(Z.shape)
                    for j in range(len(body.stages))]
        out, free = [], 1.0
        view = body.prob
        for (Rbk, A, _), y in zip(self.stages, Y):
            S = view.fx.source.intensity(root_k(k, _col(Rbk, Z) + Z), {"power": _col(view.p["power"][self.points], Z)})
            dose = _col(A, Z) * S * np.exp(y)
            out.append(stage_extent(free, dose))
            free = stage_free(free, dose)  # (its own kinetics, not free − α: see stage_free)
        return out

    def survival(self, y, Z):
        """e^{−D} of the recovery at material points Z from its ln Q."""
        riTk, B, _ = self.recovery
        S = self.rec.source.intensity(root_k(self.body.k, _col(riTk, Z) + Z), {"power": _col(self.rec.p["power"][self.points], Z)})
        return np.exp(-_col(B, Z) * S * np.exp(y))

    def rhs(self, Z0, dZ):
        """f(θ, y) on the panel Z = Z0 + θ dZ (all points of the batch)."""
        body, k, view = self.body, self.body.k, self.body.prob
        power = view.p["power"][self.points] if self.coupled else None  # (the programming light's)

        def f(theta, yflat):
            Y = yflat.reshape(-1, self.points.size)
            Z = Z0 + theta * dZ
            dY = np.empty_like(Y)
            free = np.ones_like(Z)
            if self.coupled:
                for j, (Rbk, A, _) in enumerate(self.stages):
                    Rbar = root_k(k, Rbk + Z)
                    d = A * view.fx.source.intensity(Rbar, {"power": power}) * np.exp(Y[j])
                    dY[j] = formation_log_fluence_slope(d, free, self.sigma_u, self.a) * dZ / (k * Rbar ** (k - 1))
                    free = stage_free(free, d)
                bonded = 1.0 - free
            elif self.rec is not None:
                bonded = sum(a[:, 0] for a in self.alphas(None, Z[:, None]))
            if self.rec is not None:
                riTk, B, _ = self.recovery
                r = root_k(k, riTk + Z)
                D = B * self.rec.source.intensity(r, {"power": self.rec.p["power"][self.points]}) * np.exp(Y[-1])
                dY[-1] = cleavage_log_fluence_slope(D, bonded, self.rsigma_u, self.ra) * dZ / (k * r ** (k - 1))
            return dY.reshape(-1)

        return f


def _col(v, like):
    """A per-point array (n,) as a column broadcasting against ``like`` (n, m), or as is for (n,)."""
    v = np.asarray(v)
    return v[:, None] if np.ndim(like) == 2 and v.ndim == 1 else v


def integrate_rays(body, breaks, x, tol, rec=None, riT=None):
    """ln Q of every ray component at panel-local positions ``x`` ∈ (0, 1] of every panel: (C, N, P, len(x)).

    Batches of :data:`BATCH` points; on each panel one solve_ivp call with ``t_eval`` = x.
    """
    N, P = breaks.shape[0], breaks.shape[1] - 1
    if N == 0:  # (no points: no batch tells the component count, the rays of no points do)
        return np.zeros((Rays(body, np.arange(0), rec, riT).initial.shape[0], 0, P, len(x)))
    out = None
    for start in range(0, N, BATCH):
        points = np.arange(start, min(N, start + BATCH))
        rays = Rays(body, points, rec, riT)
        y = rays.initial
        if out is None:
            out = np.zeros((y.shape[0], N, P, len(x)))
        btol = tol / np.sqrt(points.size)
        for j in range(P):
            Z0, dZ = breaks[points, j], breaks[points, j + 1] - breaks[points, j]
            if not np.any(dZ > 0):  # only padding from here on: nothing changes
                out[:, points, j:, :] = y[:, :, None, None]
                break
            t_eval = x if x[-1] == 1.0 else np.append(x, 1.0)
            sol = solve_ivp(rays.rhs(Z0, dZ), (0.0, 1.0), y.reshape(-1), method="DOP853", t_eval=t_eval,
                            rtol=btol, atol=btol)
            if not sol.success:
                raise RuntimeError(f"coupled extinction: the depth integration failed ({sol.message})")
            Y = sol.y.reshape(y.shape[0], points.size, -1)
            out[:, points, j, :] = Y[:, :, : len(x)]
            y = Y[:, :, -1]
    return out


def tables(body, breaks, rules, tol, rec=None, riT=None):
    """α_j at the nodes of each rule on ``breaks`` (with the recovery's e^{−D} if ``rec``): m → [(N, P m)]."""
    nodes = {m: (np.polynomial.legendre.leggauss(m)[0] + 1.0) / 2.0 for m in rules}
    x, where = np.unique(np.concatenate(list(nodes.values())), return_inverse=True)
    Y = integrate_rays(body, breaks, x, tol, rec, riT)
    out, offset = {}, 0
    points = np.arange(breaks.shape[0])
    for m in rules:
        cols = where[offset:offset + m]
        offset += m
        Ym = Y[:, :, :, cols].reshape(Y.shape[0], Y.shape[1], Y.shape[2] * m)  # (C, N, P m): panel-major, as the rules
        Z = quadrature.gauss_legendre(breaks, m)[0]
        rays = Rays(body, points, rec, riT)
        alphas = rays.alphas(Ym, Z)
        if rec is not None:
            alphas = [a * rays.survival(Ym[-1], Z) for a in alphas]
        out[m] = [np.asarray(a, dtype=float) for a in alphas]
    return out


def breakpoints(body, rtol, extra=()):
    """The body's panels at both extreme rates of σ(α) (the front lies between), with ``extra``.

    (Where programming does not couple — a law that reads no light — its own panels.)
    """
    if not _couples(body.prob):
        return body.breakpoints(rtol, extra=extra)
    lo, hi = body.prob.fx.attenuation.rates(body.prob.p)
    return body.breakpoints(rtol, decays=[lo, hi], extra=extra)


def _rules(rtol, n, recovery=False):
    if n is None:
        n = quadrature.recovery_nodes(rtol) if recovery else quadrature.nodes_for_rtol(rtol)
    return n, (n, n + ERROR_EXTRA_NODES)


def temporary(body, rtol, maxiter=None, n=None, time_rtol=None):
    """(temporary radius, None) with the coupled extinction of programming."""
    _check_law(body)
    if not _couples(body.prob):  # the law reads no light: nothing couples while programming
        return body.temporary(rtol, maxiter, n), None
    return _solve(body, breakpoints(body, rtol), rtol, maxiter, n, time_rtol), None


def _solve(body, breaks, rtol, maxiter, n, time_rtol, rec=None, riT=None):
    """The root with α tabulated by the rays' integration, its error estimate including that integration's."""
    n, rules = _rules(rtol, n, recovery=rec is not None)

    def solve_at(tol):
        return body.solve(body.networks(rtol, breaks, tabulated(tables(body, breaks, rules, tol, rec, riT)), n,
                                        cleaved=rec is not None), rtol, maxiter)

    return with_integration_error(solve_at, rtol if time_rtol is None else time_rtol, rtol)


def networks(body, rtol, n=None, time_rtol=None):
    """The second-network integrator of a coupled body (for ΔP at given radii)."""
    _check_law(body)
    n, rules = _rules(rtol, n)
    breaks = breakpoints(body, rtol)
    table = tables(body, breaks, rules, rtol if time_rtol is None else time_rtol)
    return body.networks(rtol, breaks, tabulated(table), n)


def _formation_rates(body):
    """The extreme rates of σ(α) the body's networks formed under (coupled extinction), else None (the scene's rate):
    the depths in which a cleavage layer's reach is measured (:meth:`lasmp.inflation.recovery.RecoveryLight.reach`)."""
    return list(body.prob.fx.attenuation.rates(body.prob.p)) if _couples(body.prob) else None


def _recovery_rates(rec):
    sigma_u, a = coefficients(rec.p)
    return [np.minimum(sigma_u, sigma_u + a), np.maximum(sigma_u, sigma_u + a)]


def recover_in_temporary_light(body, temporary_result, rec, rtol, maxiter=None, n=None, time_rtol=None):
    """ri after recovery in the temporary light with the coupled extinction (the recovery ODE above)."""
    from lasmp.inflation.recovery import temporary_inner

    riT, _ = temporary_inner(temporary_result, body.prob.p["Ri"])
    # the programming's panels, extended to the cleavage layers' reach (RecoveryLight.reach: what α the
    # light leaves lies beyond its front, where the programming's cut-off may already have stopped; at
    # Ro = 1.5 Ri, μ2/μ1 = 1e3 in the homogeneous limit the displacement was 15 % low with status 0)
    formation = _formation_rates(body)
    reach = np.max([rec.reach(body, riT, rtol, rate, formation) for rate in _recovery_rates(rec)], axis=0)
    breaks0 = quadrature.extend_breakpoints(breakpoints(body, rtol), reach, body.prob.p["W"])
    end = breaks0[:, -1]
    breaks = breaks0
    for rate in _recovery_rates(rec):
        breaks = quadrature.add_breakpoints(breaks, rec.breakpoints(riT, end, rtol, rate), end)
    return _solve(body, breaks, rtol, maxiter, n, time_rtol, rec, riT)


def cumulative_matrix(m: int) -> np.ndarray:
    """C[i, l] = ∫_0^{x_i} ℓ_l(x) dx on [0, 1] for the m Gauss–Legendre nodes x_i (Lagrange basis ℓ_l).

    The partial integrals of the interpolating polynomial: spectrally accurate where the panels
    resolve the integrand (numpy's Legendre series: Vandermonde inverse, then ``legint``).
    """
    leg = np.polynomial.legendre
    t = leg.leggauss(m)[0]
    coef = np.linalg.inv(leg.legvander(t, m - 1))  # columns: Legendre coefficients of ℓ_l on [−1, 1]
    return 0.5 * leg.legvander(t, m) @ leg.legint(coef, lbnd=-1, axis=0)


def optical_depth_along(body, rec, nodes):
    """τ(m, points, r, ri, α_tot): ∫ σ_rec(α_tot) dr from ri to each node of the m-rule (current ray).

    ∫_0^Z σ(α_tot(Z')) / (k r'^{k−1}) dZ' by the rule's own nodes: whole panels by the weights,
    the part of a node's panel by :func:`cumulative_matrix`.
    """
    k = body.k
    sigma_u, a = coefficients(rec.p)
    mats = {m: cumulative_matrix(m) for m in nodes.rules}
    weights = {m: np.polynomial.legendre.leggauss(m)[1] / 2.0 for m in nodes.rules}
    widths = np.diff(nodes.breaks, axis=1)

    def tau(m, points, r, ri, alpha_tot):
        f = (sigma_u[points, None] + a[points, None] * alpha_tot) / (k * r ** (k - 1))
        f = f.reshape(points.size, -1, m)  # (the batch's panels: the first ones of every point)
        dZ = widths[points, : f.shape[1]]
        panel = (f @ weights[m]) * dZ
        before = np.cumsum(panel, axis=1) - panel
        return (before[..., None] + (f @ mats[m].T) * dZ[..., None]).reshape(points.size, -1)

    return tau


def recover_in_current_light(body, temporary_result, rec, rtol, maxiter=None, n=None, time_rtol=None):
    """ri after recovery in the current light with the coupled extinction (:mod:`lasmp.inflation.current`)."""
    from lasmp.inflation import current
    from lasmp.inflation.recovery import temporary_inner

    n, rules = _rules(rtol, n, recovery=True)
    riT, _ = temporary_inner(temporary_result, body.prob.p["Ri"])
    uT = riT / body.prob.p["Ri"] - 1.0
    # the cleavage bands on the programming's panels, which end where the slower of σ(0), σ(1) has
    # left α at the dose bound (graded at the σ_u rate alone they cut off the network beyond)
    formation = _formation_rates(body)
    breaks = band_breakpoints(body, rec, uT, rtol, extra_decays=_recovery_rates(rec), base=breakpoints(body, rtol),
                              formation=formation)
    if _couples(body.prob):
        field = tabulated(tables(body, breaks, rules, rtol if time_rtol is None else time_rtol))
    else:
        field = body.field()
    nodes = current.Nodes(breaks, n)
    return current.recover(body, temporary_result, rec, rtol, maxiter, n, time_rtol, field, breaks=breaks,
                           optical_depth=optical_depth_along(body, rec, nodes))


def alpha_profile(body, depth, time_rtol=1e-10):
    """Σ_j α_j at normalised depth ``depth`` (flat, one per point) of the irradiation configuration."""
    _check_law(body)
    p, k = body.prob.p, body.k
    Z = to_material(k, depth * p["wall"], p["Rbar_i"])
    breaks = np.stack([np.zeros_like(Z), Z], axis=1)
    Y = integrate_rays(body, breaks, np.array([1.0]), time_rtol)[:, :, 0, :]
    rays = Rays(body, np.arange(Z.size))
    return sum(rays.alphas(Y, Z[:, None]))[:, 0]
