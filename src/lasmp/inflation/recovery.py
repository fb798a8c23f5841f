"""Recovery: the unloaded temporary body irradiated with cleaving light, back towards its original shape.

The unloaded body in its temporary shape (inner radius ri_T) is irradiated from the same central
source with light above the critical frequency (Φ_UB = 0, Φ_B = 1, 1.18b) for the time
T_recovery, with its own extinction ``sigma0_recovery`` and source power ``power_recovery``
(defaults: the programming values).  No bond forms; (1.22) leaves ∂α_j/∂t = −B I α_j for every
network alike, with the cleavage constant B (1.23b; default B = A, the formation constant:
the same chromophore absorbing at the two wavelengths with equal quantum efficiency — set B
from :func:`lasmp.photochem.rate_constants` for a real material).

Recovery equilibrium
--------------------
A material point keeps its α: α_j(Z, t) is attached to the material point Z (the volume
coordinate, :mod:`lasmp.inflation.material`), which during recovery sits at
r = (ri(t)^k + Z)^(1/k) — not where it was irradiated, R̄_j = (R̄i_j^k + Z)^(1/k).  Cleavage
only removes bonds; every bond network j still has was made in configuration j, so network j
stays stress-free in its *irradiation* configuration, with the reduced density α_j(Z, t):

    W = W1(B) + Σ_j α_j(Z, t) W2(B̃_j),   B̃_j from configuration j          (1.27–1.29)

Recovery is slow against the body's mechanics (seconds to hours against the elastic waves'
microseconds), so the body passes through equilibria, unloaded at each instant.  The radial
equilibrium is then (2.19–2.27, 2.43–2.51) with each α_j replaced by its current value, and
the same kernels:

    ΔP1(ri(t)) + Σ_j ΔP_j(ri(t); α_j(·, t)) = 0.

Since α_j only falls, each pull −ΔP_j weakens and the body moves towards Ri; as T_recovery → ∞
every α_j → 0 and ri → Ri (full recovery) wherever the cleaving light reaches.

The light (scene option ``recovery_light``)
-------------------------------------------
``temporary``  the light field is computed once, in the temporary configuration: the material
               point Z is lit at r_T = (ri_T^k + Z)^(1/k) with I(Z) = source(r_T) ·
               attenuation(r_T − ri_T), constant in time, so α_j(Z) = α_j(Z, 0) exp(−B I T_rec)
               (closed form, :func:`lasmp.photochem.cleaved_fraction_left`) and one root solve
               gives ri.
``current``    the light follows the body: I(Z, t) is computed in the current configuration
               r(Z, t), which itself solves the equilibrium for the current α — a quasi-static
               coupled problem, integrated in time (:mod:`lasmp.inflation.current`).

A dark scene (``light_source: none``) has no recovery light: α, and the shape, stay.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from lasmp import light, ratios
from lasmp.inflation import assemble, blocks, kinematics, quadrature
from lasmp.inflation.material import radius_and_depth, to_material
from lasmp.inflation.problem import check
from lasmp.inflation.result import FIELDS, TemporaryRadiusResult, flag_inaccurate
from lasmp.params.checks import compact, solver_settings
from lasmp.params.inflation import defaults, dimension, inflation_parameters
from lasmp.params.vocabulary import RECOVERY_COUNTERPARTS, as_float_array, check_value, recovery_value
from lasmp.photochem import CLEAVING_LIMIT, check_doses
from lasmp.scene import resolve
from lasmp.status import kept

#: the recovery light's parameters besides T_recovery (defaults: lasmp.params.vocabulary.RECOVERY_COUNTERPARTS)
RECOVERY_LIGHT = ("B", "sigma0_recovery", "power_recovery")


def fixity(ri_temp, Ri, Rbar_i):
    """Shape fixity (ri_temp − Ri)/(R̄i − Ri) [-]: how much of the programmed displacement stays.

    ``Rbar_i`` is the radius the body was unloaded from (a program's last stage).  NaN where
    R̄i = Ri (nothing was programmed).  In [0, 1] for one stage; a program's earlier networks can
    hold the body beyond its last stage (above 1, e.g. stages at 3 Ri then 1.17 Ri give about 4.5)
    or short of it, and a last stage at Ri gives NaN however much the earlier ones fixed.
    """
    ri_temp, Ri, Rbar_i = ratios.numbers(ri_temp=ri_temp, Ri=Ri, Rbar_i=Rbar_i)
    # a loaded radius below Ri is no programme either: taken as Ri, it gives NaN
    return ratios.fixity(ri_temp, np.maximum(Rbar_i, Ri), Ri)


def recovery_ratio(ri_temp, ri_rec, Ri):
    """Shape recovery (ri_temp − ri_rec)/(ri_temp − Ri) [-]: 0 none, 1 back to the original shape.

    NaN where ri_temp = Ri (nothing was fixed).
    """
    ri_temp, ri_rec, Ri = ratios.numbers(ri_temp=ri_temp, ri_rec=ri_rec, Ri=Ri)
    # nor a temporary radius below Ri: taken as Ri, it gives NaN
    return ratios.recovery_ratio(np.maximum(ri_temp, Ri), ri_rec, Ri)


@dataclass
class RecoveredRadiusResult(TemporaryRadiusResult):
    """Per-point outcome of a recovery: the recovered radius (``x``) with its status and error.

    The attributes of :class:`TemporaryRadiusResult` describe the recovered inner radius
    ri_rec [m] (``error``: its estimate, which includes the temporary radius's; ``status``: the
    recovery solve's, or the temporary solve's where that one failed, and −5 where the error
    estimate exceeds 10 rtol ri_rec — always where the temporary radius has −5), plus:

    Attributes
    ----------
    temporary : TemporaryRadiusResult
        The temporary radius ri_temp the recovery started from.
    loaded : ndarray
        R̄i the body was unloaded from (a program's last stage) [m].
    reference : ndarray
        Ri [m].
    fixity, recovery : ndarray
        :func:`fixity` and :func:`recovery_ratio` of the point (from the displacements, without
        cancellation); NaN where a radius they use failed (status other than 0 and −5) and, for the
        recovery, where the temporary displacement is within its error (:func:`lasmp.ratios.where_measured`).
    fixity_error, recovery_error : ndarray
        Their estimated absolute errors [-], propagated from the radii's: e_T/(R̄i − Ri) for the
        fixity F = d_T/(R̄i − Ri), and (e_rec + |1 − R| e_T)/|d_T| for the recovery R = 1 − d_rec/d_T
        (first order; d = r − Ri, e the radii's ``error``, e_rec including e_T), each plus the ratio's
        own rounding, 2 eps |ratio|; NaN where the ratio is.
    """

    temporary: TemporaryRadiusResult = field(default=None)
    loaded: np.ndarray = field(default=None)
    reference: np.ndarray = field(default=None)

    @property
    def fixity(self):
        return ratios.where_measured(fixity(self.temporary.displacement, 0.0, self.loaded - self.reference),
                                     kept(self.temporary.status))

    @property
    def recovery(self):
        temporary = self.temporary
        return ratios.where_measured(recovery_ratio(temporary.displacement, self.displacement, 0.0),
                                     kept(temporary.status) & kept(self.status), temporary.displacement, temporary.error)

    @property
    def fixity_error(self):
        rounding = 2 * np.finfo(float).eps * np.abs(self.fixity)  # (NaN where the fixity is, and so the sum)
        with np.errstate(divide="ignore", invalid="ignore"):
            return self.temporary.error / (self.loaded - self.reference) + rounding

    @property
    def recovery_error(self):
        R, temporary = self.recovery, self.temporary
        with np.errstate(divide="ignore", invalid="ignore"):
            return ((self.error + np.abs(1 - R) * temporary.error) / np.abs(temporary.displacement)
                    + 2 * np.finfo(float).eps * np.abs(R))


@dataclass
class RecoveryLight:
    """The cleaving light: the scene's source and attenuation at the recovery parameters.

    Attributes
    ----------
    source, attenuation
        The scene's light effects (the real ones even where the programming law reads no light).
    p : dict
        Flat arrays (N,): ``power`` (= power_recovery), ``sigma0`` (= sigma0_recovery), ``B`` (the
        recovery's, not the programming law's), ``T_recovery`` and the coupled attenuation's
        parameters where the scene has it.
    """

    k: int
    source: light.LightSource
    attenuation: light.Attenuation
    p: dict

    @classmethod
    def of(cls, body, geometry: str, scene, B) -> RecoveryLight:
        """The recovery light of ``body`` (its parameters from the body's), with the cleavage constant ``B``."""
        p = body.prob.p
        q = {"power": p["power_recovery"], "sigma0": p["sigma0_recovery"], "T_recovery": p["T_recovery"],
             "B": np.ascontiguousarray(np.broadcast_to(B, body.prob.shape), dtype=float).reshape(-1)}
        attenuation = light.ATTENUATIONS[scene["attenuation"]]()
        q.update({n: p[n] for n in attenuation.parameters if n in p and n not in q})  # (the coupled σ's)
        return cls(body.k, assemble.light_source(scene, geometry), attenuation, q)

    def gather(self, points):
        return {n: v[points] for n, v in self.p.items()}

    @property
    def acts(self):
        """Points where any bond is cleaved: light, a cleavage constant and time (elsewhere α stays)."""
        if self.source.dark:
            return np.zeros(self.p["B"].shape, dtype=bool)
        return (self.p["B"] * self.p["T_recovery"] * self.p["power"]) > 0

    def left_after(self, inner):
        """``left(Z, points)``: the fraction exp(−B I T_rec) of every network the light of the configuration
        with inner radius ``inner`` (N,) leaves at material points Z (1.22, 1.18b; constant I).

        The source term is taken at the power B T_rec P, so I there is the dose itself (the sources
        are linear in their power), and the exponentials are taken in place: this runs at every node.
        """
        scale = {"power": self.p["B"] * self.p["T_recovery"] * self.p["power"]}
        params = {n: v for n, v in self.p.items() if n != "power"}

        def left(Z, points):
            r, depth = radius_and_depth(self.k, Z, inner[points, None])
            dose = self.source.intensity(r, {"power": scale["power"][points, None]})
            dose *= self.attenuation.factor(depth, {n: v[points, None] for n, v in params.items()})
            np.negative(dose, out=dose)
            return np.exp(dose, out=dose)

        return left

    def _layer(self, inner, rtol, decay):
        """The cleavage layer below ``inner`` (N,): its centre x0 = ln(B T_rec I(inner)) ≥ 0 and its rate σ
        [1/m] (``decay``, default the recovery light's), σ = 0 where the surface dose is below ``rtol``
        (the fraction cleaved is then O(rtol) everywhere and smooth: no layer) or the light is not attenuated."""
        p = self.p
        decay = np.broadcast_to(self.attenuation.decay_rate(p) if decay is None else decay, inner.shape)
        dose = p["B"] * p["T_recovery"] * self.source.intensity(inner, p)
        with np.errstate(divide="ignore"):
            x0 = np.log(dose)
        x0 = np.clip(np.nan_to_num(x0, nan=0.0, neginf=0.0, posinf=0.0), 0.0, None)
        return x0, np.where(dose >= rtol, np.asarray(decay, dtype=float), 0.0)

    def breakpoints(self, inner, end, rtol, decay=None):
        """The cleavage layer's breakpoints in Z [m^k] for the configuration with inner radius ``inner`` (N,).

        Centre x0 = ln(B T_rec I(inner)) in units of 1/σ (``decay``, default the recovery light's
        rate) of depth below ``inner``, offsets :data:`lasmp.inflation.quadrature.CLEAVAGE_OFFSETS`,
        up to ``end`` (N,) [m^k], where the body's panels end (:meth:`reach` says how far they must
        go).  Where the dose at the surface B T_rec I is below ``rtol`` there is no layer (its
        breakpoints are put at ``end``).
        """
        x0, decay = self._layer(inner, rtol, decay)
        depth_end = radius_and_depth(self.k, end, inner)[1]
        s = quadrature.layer_breakpoints(x0, decay, depth_end, quadrature.CLEAVAGE_OFFSETS)
        return to_material(self.k, s, inner[:, None])

    def reach(self, body, inner, rtol, decay=None, formation=None):
        """Z [m^k] down to which the panels of ``body`` must go for the cleavage layer below ``inner`` (N,).

        The programming's panels stop at the formation layers' cut-off, where what α has left
        beyond is a bounded fraction of what it has before (:func:`lasmp.inflation.quadrature.layer_cutoff`).
        Cleavage removes α from the surface down to its own layer, x ≲ x0 + 3, and leaves the deep
        α: where its layer lies near or past the formation's cut-off, the α before the cut-off is
        cleaved and the tail is most of what is left, with no bound — at Ro = 2 Ri (thick wall),
        μ2/μ1 = 1e3 and rtol 1e-6 the recovered displacement came out 1.9e-10 m against the true
        3.5e-9 m, with status 0 and an estimate of 2.9e-11 m.

        Where the tail really ends, in the material coordinate Z (:mod:`lasmp.inflation.material`).
        The recovered network is α_j(Z) e^{−D(Z)}, D = B T_rec I the cleaving dose, lit in the
        configuration of inner radius ``inner`` (the temporary one, or one the current light passes);
        it is at most 1 beyond the centre Z0 = (a + x0/σ_R)^k − a^k (a = ``inner``, σ_R the recovery
        light's rate) — a set of material points, the same in every configuration.  Beyond Z0, with
        every formation dose also ≤ 1 (the body's own cut-off takes care of those),
        α_j e^{−D} ≥ d_j e^{−c} while α_j e^{−D} ≤ d_j, and the formation dose d_j ∝ e^{−σ_j s_j}
        decays in network j's *own* depth s_j = (R̄i_j^k + Z)^(1/k) − R̄i_j at its rate σ_j.  The tail past
        an end Z_e is then at most d_j(Z0) e^{−σ_j (s_j(Z_e) − s_j(Z0))} against an integral before it of
        order d_j(Z0) e^{−c}: bounded by e^{−L} only where Z_e lies L/σ_j past Z0 in network j's depth
        (:meth:`lasmp.inflation.program.Body.reach_past`).  The length measured in the lit configuration,
        L/σ_R past x0, is the span σ_j ds_j = (σ_j/σ_R) (r/R̄_j)^{k−1} σ_R ds of network j's: shorter than L
        where the lit configuration is less expanded than the forming one (r < R̄_j, a temporary shape
        of low fixity: R̄i ≫ ri) or σ_R > σ_j.  So the tail left was e^{−κL} of the integral, κ that
        ratio: for a ball Ri = 0.03, Ro = 0.12, R̄i = 0.18 m, μ2/μ1 = 100 (ri_T = 0.123 m, κ ≈ 0.47),
        a surface cleaving dose e^{17.2} and rtol 1e-6 the recovered displacement was 8.5e-6 of itself
        off (mpmath, :mod:`lasmp.reference.cycle`), 20× its estimate, with status 0.

        The panels therefore go to the farther of the two: L past Z0 in every network's own depth at
        its rate (``formation``: those rates, default the scene's; :meth:`Body.reach_past`), and L past
        x0 in the lit configuration's depth at σ_R (there the light leaves the fraction
        exp(−e^{−L}) ≥ 1 − rtol/100 of α: cleaved and uncleaved α are alike beyond it), extended by
        :func:`lasmp.inflation.quadrature.extend_breakpoints`: at most the wall's W, 0 where there is no layer.
        """
        x0, decay = self._layer(inner, rtol, decay)
        layered = decay > 0
        safe = np.where(layered, decay, 1.0)
        W = body.prob.p["W"]
        wall = kinematics.wall_thickness(self.k, inner, kinematics.outer_radius(self.k, inner, W), W)  # (lit)
        with np.errstate(over="ignore"):  # depths past the wall are the wall's (σ_R = 1e-300 1/m: 1e300 m, Z = inf)
            depth, centre = (np.where(layered, np.minimum(s / safe, wall), 0.0)
                             for s in (x0 + quadrature.layer_cutoff(rtol), x0))
        own = to_material(self.k, depth, inner)  # (depth 0: Z = 0)
        formed = body.reach_past(to_material(self.k, centre, inner), rtol, formation)
        return np.where(layered, np.maximum(own, formed), 0.0)


def temporary_inner(temporary: TemporaryRadiusResult, Ri):
    """Flat ri_T [m] of the temporary result (Ri where its solve failed: such points are not recovered)."""
    u = (temporary.displacement.reshape(-1) / Ri)
    ok = np.isfinite(u) & np.isin(temporary.status.reshape(-1), (0, -5))
    return Ri * (1.0 + np.where(ok, u, 0.0)), ok


def distinct_temporary(body, rtol, maxiter=None, nodes=None) -> TemporaryRadiusResult:
    """The temporary radius of every point, solved once per distinct programmed body.

    A recovery sweep varies the recovery light (T_recovery, B, σ_rec, P_rec) over few programmed
    bodies: those parameters are not read by the programming (unless its own law reads B), so
    points that differ only in them share one temporary solve (:meth:`Body.distinct`).  A point's
    solve does not depend on the other points of its batch (:mod:`lasmp.inflation.rule`), so
    the result is bit for bit the one every point would get alone; the per-point counts
    (nfev, neval) are the shared solve's.
    """
    first, group = body.distinct(ignore={"T_recovery", *RECOVERY_LIGHT} - set(body.prob.fx.parameters))
    if first.size == body.size:
        return body.temporary(rtol, maxiter, nodes)
    shared = body.take(first).temporary(rtol, maxiter, nodes)
    return TemporaryRadiusResult.from_flat(body.prob.shape, shared.scene,
                                           **{n: v[group] for n, v in shared.fields().items()})


def recover_in_temporary_light(body, temporary, rec: RecoveryLight, rtol, maxiter=None, n=None):
    """ri after recovery with the light field of the temporary configuration (closed-form α_j)."""
    n = quadrature.recovery_nodes(rtol) if n is None else n
    riT, _ = temporary_inner(temporary, body.prob.p["Ri"])
    breaks0 = quadrature.extend_breakpoints(body.breakpoints(rtol), rec.reach(body, riT, rtol), body.prob.p["W"])
    end = breaks0[:, -1]
    breaks = quadrature.add_breakpoints(breaks0, rec.breakpoints(riT, end, rtol), end)

    left = rec.left_after(riT)  # exp(−B I T_rec) (lasmp.photochem.cleaved_fraction_left, in place)

    def alpha(j):
        return lambda n, Z, points, own=None: body.alpha(j, Z, points, own) * left(Z, points)

    # Newton starts from the temporary shape (the recovered one is near it unless T_rec is long)
    start = np.minimum(riT / body.prob.p["Ri"] - 1.0, body.ubar)
    return body.solve(body.networks(rtol, breaks, alpha, n, cleaved=True), rtol, maxiter, start)


def recovery_parameters(geometry: str, params: dict, **given) -> dict:
    """The recovery parameters with their defaults: B = A, sigma0_recovery = sigma0, power_recovery = power."""
    out = {name: recovery_value(name, geometry, given, params) for name in RECOVERY_LIGHT}
    out["T_recovery"] = given["T_recovery"]
    return out


def all_parameters(geometry, model, scene, params, given) -> tuple[dict, np.ndarray]:
    """The body's parameters — the call's with the recovery light's (``given``, defaults filled in) — and B.

    The recovery's cleavage constant B is returned apart, checked.  A B the call gives is the
    material's, for the programming law too (the cleavage phases of a kinetics schedule); the
    default differs: the recovery's is A, the programming's its own, 0.  Either way the temporary
    shape a recovery starts from is :func:`lasmp.inflation.temporary_radius_result`'s for the
    same arguments.
    """
    dimension(geometry)  # (before its defaults are looked up: an unknown geometry was a KeyError there)
    rec_params = recovery_parameters(geometry, params, **given)
    source = "B" if given.get("B") is not None else RECOVERY_COUNTERPARTS["B"]  # (B = A: a bad A is named A)
    B = check_value(source, as_float_array(source, rec_params.pop("B")))
    d = defaults(geometry)  # the recovery light's attenuation reads its parameters even where programming does not
    rec_params.update({n: params.get(n, d[n]) for n in light.ATTENUATIONS[resolve(model, scene)["attenuation"]].parameters})
    programming = {**params, **rec_params}
    if given.get("B") is not None:
        programming["B"] = B
    check_recovery_doses(geometry, resolve(model, scene), programming, B)
    return programming, B


def check_recovery_doses(geometry, scene, programming, B) -> None:
    """The recovery light's doses B T_rec I at Ri, the innermost its lit surface can be (the brightest):
    :func:`lasmp.photochem.check_doses` (an overflowing dose stalled the current light's integration)."""
    source = assemble.light_source(scene, geometry)
    if source.dark:
        return
    p = inflation_parameters(geometry, ("power_recovery", "T_recovery"), programming)
    light_at = {"power_recovery": compact(p["power_recovery"]), "Ri": compact(p["Ri"])}
    T_recovery = compact(p["T_recovery"])
    check_doses("the recovery light", [compact(B) * T_recovery],
                source.intensity(light_at["Ri"], {"power": light_at["power_recovery"]}),
                {"B": B, "T_recovery": T_recovery, **light_at},
                CLEAVING_LIMIT)


def combine(temporary, recovered, acts, ok, body, shape, rtol) -> RecoveredRadiusResult:
    """The recovery's result: the temporary values where nothing is cleaved, its failure where it failed.

    The recovered radius inherits the temporary one's error (the recovery starts from it, and the
    light's geometry depends on it), so a point whose sum then exceeds 10 rtol ri gets status −5 —
    a temporary radius of status −5 always passes it on.
    """
    flat = {n: v.copy() for n, v in recovered.fields().items()}
    t = temporary.fields()
    keep = ~acts | ~ok
    for n in flat:
        flat[n][keep] = t[n][keep]
    flat["error"][~keep] += t["error"][~keep]
    flag_inaccurate(flat["status"], flat["error"], flat["x"], rtol)
    res = RecoveredRadiusResult.from_flat(shape, body.prob.scene, **flat)
    res.temporary, res.loaded, res.reference = temporary, body.last_Rbar_i.reshape(shape), body.prob.p["Ri"].reshape(shape)
    return res


def recovered_radius_result(geometry: str, *, T_recovery, B=None, sigma0_recovery=None, power_recovery=None,
                            rtol: float = 1e-10, scene=None, model: str = "general", program=None,
                            maxiter: int | None = None, time_rtol: float | None = None, nodes: int | None = None,
                            **params) -> RecoveredRadiusResult:
    """Inner radius after recovery by cleaving light, per point, with status and error.

    Parameters
    ----------
    geometry : {"cylinder", "ball"}
    T_recovery : array_like
        Recovery irradiation time [s] (≥ 0; 0 returns the temporary radius itself).
    B : array_like, optional
        Cleavage constant (1.23b) [m²/(W s)] (≥ 0), of the recovery light and, where a kinetics
        schedule cleaves while programming, of the programming too; default: A for the recovery,
        0 (its own default) for the programming — the temporary radius is always
        :func:`lasmp.inflation.temporary_radius_result`'s with the same arguments.
    sigma0_recovery : array_like, optional
        Extinction coefficient of the recovery light [1/m]; default: sigma0.  Beer–Lambert's: with
        ``attenuation: coupled`` the recovery light's extinction is σ(α) of (1.24) with the
        programming's absorptivities, and this parameter has no effect.
    power_recovery : array_like, optional
        Recovery source power [W/m (cylinder), W (ball)]; default: power.
    rtol : float
        Relative tolerance of ri − Ri, for both solves (panels, nodes, root search) and for the
        time integration of the ``current`` light.  Where the recovery brings the body back to
        within about rtol · ri of Ri, ri − Ri keeps fewer relative digits (a displacement of
        5e-18 ri came out 1.6e-9 of itself off at rtol = 1e-10, against lasmp.reference.cycle):
        ``error`` still bounds it, and status −5 marks an error above 10 rtol ri only.
    scene, model
        Effects (:mod:`lasmp.scene`); ``recovery_light`` (``temporary``, ``current``) selects
        how the light follows the body; ``attenuation: coupled`` couples σ to α (1.24).
    program : sequence of mapping, optional
        Multi-stage programming (:mod:`lasmp.inflation.program`).
    maxiter : int, optional
        Root-search iteration limit (as :func:`lasmp.inflation.temporary_radius_result`).
    time_rtol : float, optional
        Tolerance of the time integrator (``current``; default ``rtol``).
    nodes : int, optional
        Gauss–Legendre nodes per panel (default from ``rtol``); also the depth resolution of
        the time-integrated fields.
    **params
        As for :func:`lasmp.inflation.temporary_radius_result` (SI; defaults: thesis Tables 2.1–2.3).

    Returns
    -------
    RecoveredRadiusResult
        ``x`` = ri_rec [m], arrays of the broadcast parameter shape; ``temporary`` holds ri_temp.
    """
    if T_recovery is None:
        raise ValueError("parameter 'T_recovery' = None is not a number: give the recovery time (s, >= 0)")
    rtol, maxiter, nodes, time_rtol = solver_settings(rtol, maxiter, nodes, time_rtol)
    given = {n: v for n, v in dict(T_recovery=T_recovery, B=B, sigma0_recovery=sigma0_recovery,
                                    power_recovery=power_recovery).items() if v is not None}
    kw = dict(rtol=rtol, scene=scene, model=model, maxiter=maxiter, time_rtol=time_rtol, nodes=nodes)
    found = []

    def solve(q, prog, ex):
        res = _recovered_radius_result(geometry, q, prog, ex, **kw)
        found.append(res.scene)
        flat = res.fields()
        flat.update({f"temporary_{n}": v for n, v in res.temporary.fields().items()})
        flat.update(loaded=res.loaded.reshape(-1), reference=res.reference.reshape(-1))
        return flat

    blocked = blocks.run(solve, params, program, given,
                         check=lambda: check(geometry, model, scene, all_parameters(geometry, model, scene, params, given)[0],
                                             program=program))
    if blocked is None:
        return _recovered_radius_result(geometry, params, program, given, **kw)
    flat, shape = blocked
    res = RecoveredRadiusResult.from_flat(shape, found[0], **{n: flat[n] for n in FIELDS})
    res.temporary = TemporaryRadiusResult.from_flat(shape, found[0], **{n: flat[f"temporary_{n}"] for n in FIELDS})
    res.loaded, res.reference = flat["loaded"].reshape(shape), flat["reference"].reshape(shape)
    return res


def _recovered_radius_result(geometry, params, program, given, *, rtol, scene, model, maxiter, time_rtol, nodes):
    """:func:`recovered_radius_result` on one batch of points (``given``: the recovery light's arguments)."""
    from lasmp.inflation.program import set_up_body

    sc = resolve(model, scene)
    programming, B = all_parameters(geometry, model, scene, params, given)
    body = set_up_body(geometry, model, scene, programming, program, shape=B.shape)
    rec = RecoveryLight.of(body, geometry, sc, B)
    coupled_light = getattr(rec.attenuation, "couples", False)
    if coupled_light:  # α and the light evolve together (1.24): lasmp.inflation.coupled
        from lasmp.inflation import coupled

        temporary = coupled.temporary(body, rtol, maxiter, nodes, time_rtol)[0]
    else:
        temporary = distinct_temporary(body, rtol, maxiter, nodes)
    ok = temporary_inner(temporary, body.prob.p["Ri"])[1]
    if sc["recovery_light"] == "current" and coupled_light:
        recovered = coupled.recover_in_current_light(body, temporary, rec, rtol, maxiter, nodes, time_rtol)
    elif sc["recovery_light"] == "current":
        from lasmp.inflation import current

        recovered = current.recover(body, temporary, rec, rtol, maxiter, nodes, time_rtol)
    elif coupled_light:
        recovered = coupled.recover_in_temporary_light(body, temporary, rec, rtol, maxiter, nodes, time_rtol)
    else:
        recovered = recover_in_temporary_light(body, temporary, rec, rtol, maxiter, nodes)
    return combine(temporary, recovered, rec.acts, ok, body, body.prob.shape, rtol)


def recovered_radius(geometry: str, *, T_recovery, B=None, sigma0_recovery=None, power_recovery=None,
                     rtol: float = 1e-10, scene=None, **params):
    """Inner radius [m] after recovery by cleaving light (vectorised like :func:`temporary_radius`).

    Same arguments as :func:`recovered_radius_result`; returns only ``x``, NaN where a solve
    did not converge (with a RuntimeWarning; use ``recovered_radius_result`` for the status).
    """
    from lasmp.inflation.api import converged_or_nan

    res = recovered_radius_result(geometry, T_recovery=T_recovery, B=B, sigma0_recovery=sigma0_recovery,
                                  power_recovery=power_recovery, rtol=rtol, scene=scene, **params)
    return converged_or_nan(res, "recovered_radius", "recovered_radius_result")
