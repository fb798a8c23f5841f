"""Recovery in the current light: α and the body's shape evolve together (``recovery_light: current``).

The cleaving light follows the body as it recovers.  With D(Z, t) = B ∫_0^t I dt' the cleavage
dose of the material point Z (the volume coordinate of :mod:`lasmp.inflation.material`), the
recovery of :mod:`lasmp.inflation.recovery` becomes the quasi-static coupled problem

    ∂D/∂t = B I(Z, t),   D(Z, 0) = 0,   α_j(Z, t) = α_j(Z, 0) e^{−D(Z, t)}           (1.22, Φ_UB = 0)
    I(Z, t) = S(r) e^{−τ(Z, t)},   r = (ri(t)^k + Z)^(1/k)                         (2.22, 2.46)
    τ = σ_rec (r − ri)  (1.15),  or  ∫_0^Z σ(α_tot(Z', t)) dr/dZ' dZ'  (coupled: 1.14, 1.24)
    ΔP1(ri(t)) + Σ_j ΔP_j(ri(t); α_j(·, t)) = 0                                      (recovery equilibrium)

— an index-1 differential-algebraic system: ri(t) is fixed by D at every instant.

Discretisation (method of lines)
--------------------------------
*Depth*: D is carried at the nodes of the very rules that integrate ΔP — the body's panels in Z
(its programming layers, plus the cleavage layer of the temporary configuration and of the
original one, ri = Ri, between which the moving front stays), with n and n + 2 Gauss–Legendre
nodes per panel.  α therefore reaches the quadrature with no interpolation: each rule has its
own complete discretisation, and the final solve's error estimate |Q_{n+2} − Q_n| measures
quadrature *and* depth resolution (for the coupled τ, each rule integrates σ on its own nodes:
:func:`lasmp.inflation.coupled.optical_depth`).

*Time*: ``scipy.integrate.solve_ivp`` (DOP853, error-controlled) in τ = t/T_rec ∈ [0, 1], so one
call integrates a batch of points with different recovery times.  Each right-hand side solves
the equilibrium for ri by Newton's method warm-started at the previous call's root (1–2
steps; hand-written for the same reasons as :func:`lasmp.inflation.root_search.newton`: no
scipy solver takes a per-element warm start with per-element stopping), then evaluates I and
B T_rec I at both rules' nodes.  solve_ivp's error norm is the RMS over all components; over
a batch of N points one point may then err √N times more than the norm, so the batch's
tolerance is ``time_rtol``/√N: the guarantee holds per point.

*Error*: the final ri is solved by :func:`lasmp.inflation.root_search.solve` on the tabulated α
(root and quadrature error, as for the temporary radius), plus the time integration's: the
larger of |ri − ri_loose| (a second integration at 10·``time_rtol``) and ``time_rtol``·|ri − Ri|
(:func:`with_integration_error` says why not |ri − ri_loose|/9).
"""

from __future__ import annotations

import numpy as np
from scipy.integrate import solve_ivp

from lasmp.inflation import kinematics, quadrature
from lasmp.inflation.pressure import root_k, second_network_sums
from lasmp.inflation.result import flag_inaccurate
from lasmp.inflation.second_network import ERROR_EXTRA_NODES

#: points per time integration (the √N tolerance factor and the right-hand side's cost grow with it)
BATCH = 128

#: Newton iterations per right-hand side before the bracket's bisection takes over
NEWTON_STEPS = 30


class Nodes:
    """The material points of a batch: Z at the nodes of rules n and n + 2 on the body's panels.

    Attributes
    ----------
    Z : dict
        n → (N, P n) material coordinates [m^k] of the n-point rule's nodes.
    weights : dict
        n → (N, P n) the rule's weights in Z [m^k].
    """

    def __init__(self, breaks, n: int):
        self.breaks, self.rules = breaks, (n, n + ERROR_EXTRA_NODES)
        self.Z, self.weights = {}, {}
        for m in self.rules:
            self.Z[m], self.weights[m] = quadrature.gauss_legendre(breaks, m)


class Equilibrium:
    """ΔP1 + Σ_j ΔP_j of a batch with α tabulated at the n-rule's nodes, and its root in u (warm-started).

    ``batch``: the batch's arrays (:class:`Batch`).
    """

    def __init__(self, body, batch, rtol: float):
        self.body, self.points, self.rtol = body, batch.points, rtol
        n, k = batch.rules[0], body.k
        self.Z = batch.Z[n]
        self.views = [body.view(j) for j in range(len(body.stages))]
        # per network: y_j = R̄_j^k at the nodes and the weight w α_j(Z, 0) / (k R̄_j²) (module material)
        self.y, self.w0 = [], []
        for j, view in enumerate(self.views):
            y = self.Z + view.p["Rbar_i"][self.points, None] ** k
            self.y.append(y)
            self.w0.append(batch.alpha0[n][j] * batch.weights[n] / (k * (y if k == 2 else root_k(k, y) ** 2)))
        self.ubar = body.ubar[self.points]
        self.u = None

    def pressure_slope(self, u, weights, rows):
        """ΔP [Pa] and dΔP/du at u of the batch's rows ``rows``, with the networks' node weights ``weights``."""
        p, k, idx = self.body.prob, self.body.k, self.points[rows]
        P, dP = p.original_pressure_slope(u, idx)
        b, db = p.inner_power(u, idx), p.inner_power_slope(u, idx)
        for view, y, wa in zip(self.views, self.y, weights):
            S, dS = second_network_sums(k, self.Z, y, wa, b, rows, slope=True)
            m, cbar = -(k - 1) * view.p["mu2"][idx], view.irradiation_gap(u, idx)
            P = P + m * cbar * S
            dP = dP + m * (cbar * dS - S) * db
        return P, dP

    def solve(self, left, u0=None):
        """u of ΔP = 0 for every point of the batch: safeguarded Newton from ``u0`` (default: the last root).

        ``left`` = e^{−D} at the nodes.  Per point, on an active set: a step that leaves the bracket
        the evaluations narrowed is replaced by bisection; a point is done when its step is below
        10⁻³ rtol u, or has stopped shrinking while below 10⁻⁹ u (the rounding noise of ΔP).
        """
        u = (self.u if u0 is None else u0).copy()
        weights = [w0 * left for w0 in self.w0]
        lo, hi = np.zeros_like(u), self.ubar.copy()
        prev = np.full(u.size, np.inf)
        tol = 1e-3 * self.rtol
        act = np.arange(u.size)
        for _ in range(NEWTON_STEPS):
            ua = u[act]
            P, dP = self.pressure_slope(ua, weights, act)
            lo[act] = np.where(P < 0, ua, lo[act])
            hi[act] = np.where(P > 0, ua, hi[act])
            with np.errstate(all="ignore"):
                step = P / dP
                new = ua - step
            size = np.abs(step)
            scale = np.maximum(ua, 1e-300)
            done = (P == 0) | (size <= tol * scale) | ((size >= 0.5 * prev[act]) & (size <= 1e-9 * scale))
            inside = np.isfinite(new) & (new > lo[act]) & (new < hi[act])
            u[act] = np.where(P == 0, ua, np.where(done | inside, new, 0.5 * (lo[act] + hi[act])))
            prev[act] = np.where(inside, size, np.inf)
            act = act[~done]
            if not act.size:
                break
        self.u = u
        return u


class Batch:
    """The nodes of a batch of points, cut to the columns its points use (whole panels), and the live nodes.

    ``Z``, ``weights``, ``alpha0``: m → (n_b, w_m) (``alpha0[m]``: a list over networks); ``live``:
    m → the nodes of weight > 0 (padding panels of zero width have none), the ODE's state.
    """

    def __init__(self, nodes: Nodes, alpha0, points):
        self.points, self.rules = points, nodes.rules[:1]  # the ODE lives on the n-rule's nodes
        self.Z, self.weights, self.alpha0, self.live = {}, {}, {}, {}
        for m in self.rules:
            live = nodes.weights[m][points] > 0
            width = int(live.sum(axis=1).max()) if live.size else 0
            self.Z[m] = nodes.Z[m][points, :width]
            self.weights[m] = nodes.weights[m][points, :width]
            self.alpha0[m] = [a[points, :width] for a in alpha0[m]]
            self.live[m] = live[:, :width]
        self.sizes = [int(self.live[m].sum()) for m in self.rules]

    def unpack(self, D):
        """The state vector as m → (n_b, w_m) arrays (0 at the dead nodes), each D clipped at 0."""
        out = {}
        for m, part in zip(self.rules, np.split(D, np.cumsum(self.sizes)[:-1])):
            full = np.zeros(self.live[m].shape)
            full[self.live[m]] = np.maximum(part, 0.0)  # (a trial stage may undershoot D ≥ 0)
            out[m] = full
        return out

    def pack(self, values):
        return np.concatenate([values[m][self.live[m]] for m in self.rules])


def recovery_system(body, rec, batch: Batch, rtol, optical_depth=None):
    """The batch's right-hand side f(τ, D) of dD/dτ = T_rec B I and the equilibrium it solves on the way.

    ``optical_depth`` (coupled extinction): ``(m, points, r, ri, alpha_tot) -> τ`` at the m-rule's nodes.
    """
    k, points = body.k, batch.points
    eq = Equilibrium(body, batch, rtol)
    q = rec.gather(points)
    qq = {name: v[:, None] for name, v in q.items()}
    rate = (q["B"] * q["T_recovery"])[:, None]

    def rhs(tau, D):
        Ds = batch.unpack(D)
        u = eq.solve(np.exp(-Ds[batch.rules[0]]))
        ri = body.prob.p["Ri"][points] * (1 + u)
        ri_k = body.prob.inner_power(u, points)[:, None]
        out = {}
        for m in batch.rules:
            Z = batch.Z[m]
            r = root_k(k, ri_k + Z)
            if optical_depth is None:
                factor = rec.attenuation.factor(kinematics.wall_thickness(k, ri[:, None], r, Z), qq)
            else:
                alpha_tot = sum(batch.alpha0[m]) * np.exp(-Ds[m])
                factor = np.exp(-optical_depth(m, points, r, ri, alpha_tot))
            out[m] = rate * rec.source.intensity(r, qq) * factor
        return batch.pack(out)

    return rhs, eq


def integrate(body, rec, temporary_u, nodes: Nodes, alpha0, time_rtol, rtol, optical_depth=None):
    """D at both rules' nodes after the recovery time, batch by batch: m → (N, P m).

    The moving points are batched in order of their panel count, so a batch's arrays are
    cut to few columns.
    """
    D = {m: np.zeros(nodes.Z[m].shape) for m in nodes.rules}
    moving = np.flatnonzero(rec.acts)
    moving = moving[np.argsort(np.count_nonzero(nodes.weights[nodes.rules[0]][moving] > 0, axis=1), kind="stable")]
    for start in range(0, moving.size, BATCH):
        batch = Batch(nodes, alpha0, moving[start:start + BATCH])
        rhs, eq = recovery_system(body, rec, batch, rtol, optical_depth)
        eq.u = temporary_u[batch.points].copy()
        tol = time_rtol / np.sqrt(batch.points.size)
        sol = solve_ivp(rhs, (0.0, 1.0), np.zeros(sum(batch.sizes)), method="DOP853", rtol=tol, atol=tol)
        if not sol.success:
            raise RuntimeError(f"recovery in the current light: the time integration failed ({sol.message})")
        for m, values in batch.unpack(sol.y[:, -1]).items():
            D[m][batch.points, : values.shape[1]] = values
    n, n2 = nodes.rules
    D[n2] = interpolate_dose(D[n], n, n2)
    return D


def interpolate_dose(D, n: int, m: int):
    """D at the m-rule's nodes from the n-rule's, panel by panel: the interpolating polynomial of ln D.

    ln D is nearly linear in depth (D ∝ the light, an exponential of the optical depth, summed
    over time), so its degree-(n − 1) interpolant is accurate where that of D itself would not
    be (an exponential over a panel several decay lengths wide).  The interpolation's error
    enters the m-rule's value, hence the error estimate |Q_m − Q_n|.
    """
    leg = np.polynomial.legendre
    L = leg.legvander(leg.leggauss(m)[0], n - 1) @ np.linalg.inv(leg.legvander(leg.leggauss(n)[0], n - 1))
    panels = (D.shape[0], D.shape[1] // n, n)  # (explicit: no points is a shape too)
    logD = np.log(np.maximum(D, 1e-300)).reshape(panels)
    return np.exp(logD @ L.T).reshape(D.shape[0], panels[1] * m) * (np.repeat(D.reshape(panels).max(axis=2), m, axis=1) > 0)


def tabulated(table):
    """``alpha(j)`` for :meth:`lasmp.inflation.program.Body.networks` from tables n → [α_j (N, P n)]."""
    return lambda j: (lambda n, Z, points, own=None: table[n][j][points, : Z.shape[1]])  # (fancy index: a copy)


def band_breakpoints(body, rec, temporary_u, rtol, extra_decays=None, base=None, formation=None):
    """The body's panels plus the cleavage layers of the temporary and of the original configuration.

    ``base``: the body's panels if not its own (the coupled extinction's, graded at both extreme
    rates of σ(α)); the integral ends where they end or, if deeper, where the cleavage layers' cut-offs
    are (:meth:`lasmp.inflation.recovery.RecoveryLight.reach`, in every network's own depth at the rates
    ``formation``, default the scene's).
    """
    p = body.prob.p
    breaks = body.breakpoints(rtol) if base is None else base
    riT = p["Ri"] * (1 + temporary_u)
    layers = [(inner, decay) for decay in extra_decays or [None] for inner in (riT, p["Ri"].copy())]
    reach = np.max([rec.reach(body, inner, rtol, decay, formation) for inner, decay in layers], axis=0)
    breaks = quadrature.extend_breakpoints(breaks, reach, p["W"])
    end = breaks[:, -1]
    for inner, decay in layers:
        breaks = quadrature.add_breakpoints(breaks, rec.breakpoints(inner, end, rtol, decay), end)
    return breaks


def recover(body, temporary, rec, rtol, maxiter=None, n=None, time_rtol=None, field=None, *, breaks=None,
            optical_depth=None):
    """ri after recovery in the current light: the time integration of the module docstring.

    ``field``: the programming α (a callable ``alpha(j)`` as for :meth:`Body.networks`; default
    the closed form); ``breaks``, ``optical_depth``: the coupled extinction's panels and τ.
    """
    from lasmp.inflation.recovery import temporary_inner

    n = quadrature.recovery_nodes(rtol) if n is None else n
    time_rtol = rtol if time_rtol is None else time_rtol
    riT, _ = temporary_inner(temporary, body.prob.p["Ri"])
    uT = kinematics.displacement_ratio(body.prob.p["Ri"], riT)
    if breaks is None:
        breaks = band_breakpoints(body, rec, uT, rtol)
    nodes = Nodes(breaks, n)
    field = field or body.field()
    alpha0 = {m: [np.asarray(field(j)(m, nodes.Z[m], np.arange(body.size)), dtype=float)
                  for j in range(len(body.stages))] for m in nodes.rules}

    def solve_at(tol):
        D = integrate(body, rec, uT, nodes, alpha0, tol, rtol, optical_depth)
        table = {m: [a * np.exp(-D[m]) for a in alpha0[m]] for m in nodes.rules}
        return body.solve(body.networks(rtol, breaks, tabulated(table), n, cleaved=True), rtol, maxiter)

    return with_integration_error(solve_at, time_rtol, rtol)


def with_integration_error(solve_at, tol: float, rtol: float):
    """``solve_at(tol)`` with the integrator's error added to its estimate: max(|ri(tol) − ri(10 tol)|, tol |ri − Ri|).

    Were the integrator's global error proportional to its tolerance, |ri(tol) − ri(10 tol)|/9
    would be it.  Against references at rtol = 1e-13 (the coupled extinction, 2 × 200 random
    points over T, σ0, R̄i, μ2, Ro at rtol 1e-3, 1e-6, 1e-10) it is not: that estimate fell short
    of the true error by up to 27×, the plain difference by up to 9×, while the true error stayed
    below tol |ri − Ri| (0.85 of it at most).  So the estimate is the larger of the plain
    difference and tol |ri − Ri|, which bounded the error at every one of those points.  A point
    whose estimate then exceeds 10 rtol ri gets status −5.
    """
    res, loose = solve_at(tol), solve_at(10 * tol)
    res.error = res.error + np.maximum(np.abs(res.displacement - loose.displacement), tol * np.abs(res.displacement))
    flag_inaccurate(res.status, res.error, res.x, rtol)
    return res
