r"""Recovery of the strip by cleaving light: the released, curled strip irradiated from one face, uncurling.

The strip in its temporary shape (a Rivlin flexure, :mod:`lasmp.strip.flexure`) is irradiated
through one face with light above the critical frequency (Φ_UB = 0, Φ_B = 1, 1.18b) for the
time T_recovery, surface intensity ``I0_recovery`` and extinction ``sigma0_recovery``
(defaults: the programming I0 and σ0), cleavage constant ``B`` (default A, as for the hollow
bodies, :mod:`lasmp.inflation.recovery`).  No bond forms; (1.22) leaves ∂α_j/∂t = −B I α_j for
every network alike, so at the frozen light I(X) of the temporary shape

    α_j(X) → α_j(X) · e^{−B I(X) T_rec}            (:func:`lasmp.photochem.cleaved_fraction_left`).

Cleavage only removes bonds: network j stays stress-free in its own (programming) configuration,
the flat block at λ_j, with the reduced density; recovery is slow against the mechanics, so the
strip passes through unloaded equilibria, and the recovered shape is the flexure that solves the
same two equations (F3) with the reduced α_j — the same solver, the networks' moduli scaled at
each node (:attr:`lasmp.strip.problem.Problem.cleavages`).  T_rec → ∞ cleaves every bond the
light reaches: α → 0, the original strip (stretch 1, curvature 0).

The light in the curled strip
-----------------------------
In the flexure r(X)² = r0² − 2X/κ the material plane X is the arc of radius r(X), and
|dr/dX| = 1/(|κ| r) = 1/λ(X): the thickness stretch is 1/λ.  Its current depth below the
front face X = 0, measured along the normal (the radius), is therefore

    D(X) = |r(0) − r(X)| = ∫₀ˣ dX'/λ(X') = (λ(0) − λ(X))/κ = 2X/(λ(0) + λ(X)),

λ(X)² = s0 − 2κX (F1) — the normal depth, each slice stretched by its own thickness stretch;
the last form has no cancellation and holds at κ = 0 (D = X/λ).  Below the back face X = H it
is D(X) = 2(H − X)/(λ(X) + λ(H)).  Inverting, the plane at depth D is
X = D (λ(0) − κD/2) (front) or H − X = D (λ(H) + κD/2) (back) (:func:`plane_at_depth`).

*Approximation*: the light is taken to cross the thickness along the normal with the intensity
``I0_recovery`` on every part of the face, and Beer–Lambert along that path,
I(X) = I0_rec e^{−σ_rec D(X)} — the light of a flat face, laid on the curled one.  A radial ray
is straight, so the path is exact for light that meets the face at normal incidence; what is
neglected is (i) the spreading or focusing of the beam between the faces, a factor
r(X)/r(face) = 1 + O(t/r) (t the thickness, r the radius of curvature: t·|curvature| ≤ 0.1
for the default strip), and (ii) for a fixed parallel beam, the obliquity cos φ at the angle φ
from the beam's axis along a curled strip (the strip is lit conformally, e.g. by a diffuse or
scanned source).  The light field is computed once, in the temporary shape, and frozen (as
``recovery_light: temporary`` of the hollow bodies); a light that followed the uncurling strip
would be a time-dependent problem (not done: ``recovery_light: current`` is refused here).

The error the recovered shape inherits (:func:`light_sensitivity`, :func:`inherited_errors`)
-------------------------------------------------------------------------------------------
The recovered shape depends on the temporary one only through the cleaving light's geometry,
θ = (k_T, λ_f): k_T = κ_T H and the lit face's stretch λ_f (λ(0) front, λ(H) back), which fix
D(X) above.  Its unknowns u = (e, k) (:mod:`lasmp.strip.flexure`) solve

    ∇Π(u; θ) = 0                                                                      (R1)

(F3 with the cleaved moduli), so by the implicit function theorem, H the Hessian of Π at u,

    ∂u/∂θ = −H⁻¹ ∂∇Π/∂θ.                                                               (R2)

This is one Newton step of the recovery from its converged solution u with the light computed
on the shape θ + δθ, −H⁻¹ ∇Π(u; θ + δθ), to first order in δθ (∇Π(u; θ) = 0); taken as the
derivative it has no cancellation: a flat temporary strip known to 5.7e-13 1/m moves D by
~1e-16 of itself, which a perturbed light would only show as rounding.  θ enters ∇Π only
through the fraction left at each node, ln left = −B T_rec I0_rec e^{−σ_rec D}, so

    ∂ ln(left)/∂D = σ_rec B T_rec I(D)                                                 (R3)

(0 without attenuation: the light then does not depend on the shape), and with d = D/H,
λ(ξ) of the temporary flexure (F1),

    front: d = 2ξ/(λ0 + λ),  λ² = λ0² − 2k_T ξ:   ∂d/∂k_T =  d²/(2λ),  ∂d/∂λ0 = −d/λ,
    back:  d = 2η/(λ + λH),  λ² = λH² + 2k_T η:   ∂d/∂k_T = −d²/(2λ),  ∂d/∂λH = −d/λ    (R4)

(η = 1 − ξ): D deepens at every X with k_T + δ and λ0 − δ (front), k_T − δ and λH − δ (back).
(F3) is linear in the moduli and the original network is not cleaved, so ∂∇Π/∂θ is ∇Π's sums
with every light-made b_j replaced by b_j ∂ln(left)/∂D ∂D/∂θ and the original b_1 by 0:

    ∂(g1, g2)/∂θ = ∫ (1, ξ) τ_light ∂ln(left)/∂D ∂D/∂θ dξ,                             (R5)

τ_light = Σ_j b_j (s − s_j)(s + s_j)/(s_j s²) the light-made networks' share of (F2).
The temporary estimates δc (``error``, on c_T) and δλ_mid (``stretch_error``) bound θ's errors
to first order: κ_T = c_T λ_mid and λ_f² = λ_mid² ± k_T give

    δk_T ≤ H (λ_mid δc + |c_T| δλ_mid),   δλ_f ≤ (λ_mid δλ_mid + δk_T/2)/λ_f,          (R6)

and u, linear in θ, moves over that box by at most |∂u/∂k_T| δk_T + |∂u/∂λ_f| δλ_f — its worst
corner, which need not be the one that deepens D everywhere: ∂u/∂θ has either sign.  That goes
to the curvature and stretch as (e, k)'s own errors do (:func:`lasmp.strip.flexure.shape_errors`),
times :data:`INHERITED_FACTOR` = 2, a margin for the first-order steps (the linearisation, (R6),
the shape's errors) and for the sensitivity being integrated on the recovery's layer panels at
its solution rather than on the solver's refined rule; full re-solves from a temporary shape
perturbed by 1e-6 agree with (R2) to 3e-4 or better, front and back, curled and flat
(tests/strip/test_strip_recovery.py).  Before, the temporary estimates were added in full
(sensitivity 1): far too much where the light's front has nearly crossed the strip — a flat
temporary strip (the simple model, κ_T = 0 ± 5.7e-13 1/m) recovered for 2.4e4–5.6e4 s, κ_rec
−4.7e-4 … −2.9e-12 1/m, got status −5, though its errors are 1.8e-18 … 1.8e-26 1/m (the
mpmath reference) — and not enough where the sensitivity exceeds 1 (the default strip after
T = 2848 s, recovered for 1707 s: 1.18 times the temporary estimate).

Fixity and recovery (the ratios SMP papers report; :func:`fixity`, :func:`recovery_ratio`)
---------------------------------------------------------------------------------------
On the stretch of the mid-surface, as the hollow bodies on their radius: fixity
(λ_temp − 1)/(λ̄ − 1) with λ̄ the stretch the strip is released from (the last stage's), and
recovery (λ_temp − λ_rec)/(λ_temp − 1).  The curvature has no programmed value — the strip is
programmed flat and is flat originally, so a fixity (c_temp − 0)/(0 − 0) does not exist — and
only its recovery (c_temp − c_rec)/c_temp is reported: 1 flat again, above 1 where the strip
curls the other way (the cleaving light took the irradiated face's network and left the back's),
below 0 where it curls more (light through the back face takes the weaker network first).
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

from lasmp import light, photochem, ratios
from lasmp.inflation.quadrature import CLEAVAGE_OFFSETS, MIN_LAYER_PANEL
from lasmp.params.vocabulary import QUANTITIES, as_float_array, check_value, recovery_value
from lasmp.ratios import recovery_ratio  # of a stretch (original 1) or a curvature (original 0)
from lasmp.status import kept
from lasmp.strip import flexure, quadrature
from lasmp.strip.problem import GEOMETRY, Problem
from lasmp.strip.result import StripShapeResult, flag_inaccurate

#: the far-face sliver's panel ends: L (e^y − 1) at these values (:meth:`Cleavage.breakpoints`)
FAR_OFFSETS = np.array([0.5, 1.0, 2.0, 3.5, 5.5, 8.5, 13.0, 19.0, 28.0, 40.0])

#: beyond L = e^{x0 − x_t} of this the fraction left at the far face, e^{−L}, is 0 in double precision
FAR_LIMIT = 800.0

#: the recovery light's parameters (defaults: the programming ones, lasmp.params.vocabulary.RECOVERY_COUNTERPARTS;
#: T_recovery has none and is always given)
RECOVERY_LIGHT = ("T_recovery", "B", "sigma0_recovery", "I0_recovery")

#: safety factor on the linearised error the recovered shape inherits from the temporary one (:func:`recover`)
INHERITED_FACTOR = 2.0


def flexure_depth(xi, lam_front, lam_back, k, face: int, eta=None):
    """Depth per unit H of the plane ξ = X/H below the lit face of the flexure, along the normal [-].

    2ξ/(λ(0) + λ(ξ)) below the front, 2(1 − ξ)/(λ(ξ) + λ(1)) below the back, with
    λ(ξ)² = λ(0)² − 2kξ (F1, k = κH): ∫ dξ/λ (module docstring).  ``eta``: 1 − ξ to a few ε of
    itself (:func:`lasmp.strip.quadrature.rule`; default 1 − ξ, ε/4 of it absolute only).
    """
    lam = np.sqrt(lam_front * lam_front - 2.0 * k * xi)
    if face == 0:
        return 2.0 * xi / (lam_front + lam)
    return 2.0 * (1.0 - xi if eta is None else eta) / (lam + lam_back)


def plane_at_depth(d, lam_front, lam_back, k, face: int):
    """ξ of the plane at depth d (per unit H) below the lit face: the inverse of :func:`flexure_depth`.

    ξ = d (λ(0) − k d/2) (front), 1 − ξ = d (λ(1) + k d/2) (back): dξ/dd = ±λ > 0.
    """
    if face == 0:
        return d * (lam_front - 0.5 * k * d)
    return 1.0 - d * (lam_back + 0.5 * k * d)


def fixity(stretch_temp, stretch_programmed):
    """Fixity of the stretch (λ_temp − 1)/(λ̄ − 1) [-] (:func:`lasmp.ratios.fixity`, the original
    stretch 1); NaN where λ̄ = 1 (nothing was programmed)."""
    return ratios.fixity(*ratios.numbers(stretch_temp=stretch_temp, stretch_programmed=stretch_programmed), 1.0)


@dataclass
class Cleavage:
    """The cleaving light on one face of the temporary flexure, frozen: the fraction of every network it leaves.

    Attributes
    ----------
    source, attenuation
        The scene's light effects (the real ones even where the programming law reads no light).
    p : dict
        Flat arrays (N,): ``I0`` (= I0_recovery), ``sigma0`` (= sigma0_recovery), ``B``,
        ``T_recovery`` and ``H``.
    lam_front, lam_back, k : ndarray, shape (N,)
        λ(0), λ(H) and κH of the temporary shape (a failed point: the flat unit strip).
    face : {0, 1}
        The face the cleaving light enters (X = 0 or X = H).
    """

    source: light.LightSource
    attenuation: light.Attenuation
    p: dict
    lam_front: np.ndarray
    lam_back: np.ndarray
    k: np.ndarray
    face: int = 0

    @property
    def acts(self) -> np.ndarray:
        """Points where any bond is cleaved: light, a cleavage constant and time (elsewhere α stays)."""
        if self.source.dark:
            return np.zeros(self.p["B"].shape, dtype=bool)
        return self.p["B"] * self.p["T_recovery"] * self.p["I0"] > 0

    def gather(self, idx) -> dict:
        return {n: v[idx] for n, v in self.p.items()}

    def depth(self, xi, idx, eta=None):
        """Current depth [m] of the plane ξ below the lit face (nodes of the points ``idx``; ``eta``: 1 − ξ, :func:`flexure_depth`)."""
        return self.p["H"][idx] * flexure_depth(xi, self.lam_front[idx], self.lam_back[idx], self.k[idx], self.face,
                                                eta)

    def left(self, xi, idx, eta=None) -> np.ndarray:
        """exp(−B I T_rec) at ξ: the fraction of every network the frozen light leaves (1.22, 1.18b)."""
        q = self.gather(idx)
        depth = self.depth(xi, idx, eta)
        dose = light.intensity(self.source, self.attenuation, depth, 0.0, q, depth)
        dose *= q["B"] * q["T_recovery"]
        return photochem.cleaved_fraction_left(dose)

    def breakpoints(self, idx, rtol: float) -> np.ndarray:
        """Panel ends in ξ about the cleavage layer at the points ``idx`` (one row each).

        Centre x0 = ln(B T_rec I0_rec) in units of 1/σ_rec of current depth, offsets
        :data:`lasmp.inflation.quadrature.CLEAVAGE_OFFSETS` (the fraction left is 0 to round-off
        on the light's side, tends to 1 like 1 − e^{x0 − x} beyond), mapped to ξ by
        :func:`plane_at_depth`; none where the light is not attenuated.  A small dose on the face
        has its panels too (x0 below 0 is taken as 0, as a programming layer's): the fraction it
        cleaves is O(dose) of α, but not smooth on the rule of the temporary shape where the layer
        is thin, and it may be all the recovered shape has — a flat temporary strip lit with a
        dose of 1.4e-7 in a layer 1.5e-7 of the thickness curls to −1.8e-16 1/m, which with
        no panels for a dose below ``rtol`` (as before) came out 0 with status 0 and an
        estimate 33 times below that, and its stretch 2.8 times beyond its estimate.

        Where the layer lies beyond the far face (x0 > x_t, the thickness in x), all that is left
        sits in a sliver at that face: with y = x_t − x and L = e^{x0 − x_t} the fraction is
        e^{−L} e^{−L (e^y − 1)}, so panels end at L (e^y − 1) = :data:`FAR_OFFSETS` (its exponent
        grows by at most ~1.5× a panel; beyond 40 it is e^{−40} of the face's value).  Without
        them a nearly recovered strip (left ~ e^{−300} at the far face) has its last, tiny
        curvature unresolved.
        """
        idx = np.asarray(idx).reshape(-1)
        q = self.gather(idx)
        rate = np.broadcast_to(self.attenuation.decay_rate(q), idx.shape) * q["H"]  # per unit depth/H
        dose = q["B"] * q["T_recovery"] * self.source.intensity(np.zeros(idx.shape), q)
        with np.errstate(divide="ignore"):
            x0 = np.clip(np.nan_to_num(np.log(dose), nan=0.0, neginf=0.0, posinf=0.0), 0.0, None)
        lf, lb, k = self.lam_front[idx, None], self.lam_back[idx, None], self.k[idx, None]
        total = (2.0 / (self.lam_front[idx] + self.lam_back[idx]) * rate)[:, None]  # the thickness, in x
        x = np.clip(x0[:, None] + CLEAVAGE_OFFSETS, 0.0, None)
        x = np.where(x < MIN_LAYER_PANEL, 0.0, np.where(x > total - MIN_LAYER_PANEL, total, x))
        # the front beyond the far face (L = e^{x0 − total} > 1): what is left lives in a sliver there
        with np.errstate(over="ignore", invalid="ignore"):
            L = np.exp(np.log(np.where(dose > 0, dose, 1.0))[:, None] - total)
        far = (L > 1.0) & (L < FAR_LIMIT)
        y = np.log1p(FAR_OFFSETS / np.where(far, L, 1.0))  # distance from the far face, in x
        x = np.concatenate([x, np.where(far, np.clip(total - y, 0.0, None), total)], axis=1)
        safe = np.where(rate > 0, rate, 1.0)[:, None]
        xi = np.clip(plane_at_depth(np.minimum(x, total) / safe, lf, lb, k, self.face), 0.0, 1.0)
        none = ((rate <= 0) | ~self.acts[idx])[:, None]
        return np.where(none, float(self.face), xi)

    def describe(self, i: int) -> str:
        """The cleaving light of point i, for a message."""
        names = ("I0_recovery", "sigma0_recovery", "B", "T_recovery")
        keys = ("I0", "sigma0", "B", "T_recovery")
        return ", ".join(f"{n} = {float(self.p[k][i]):g} {QUANTITIES[n].unit_text}".rstrip() for n, k in zip(names, keys))


def recovery_parameters(given: dict, rec: dict, shape: tuple, size: int) -> dict:
    """The recovery light's flat arrays (N,): the given values, else the programming ones (B = A, …), checked."""
    out = {}
    for name in RECOVERY_LIGHT:
        value = rec.get(name) if name == "T_recovery" else recovery_value(name, GEOMETRY, rec, given)
        value = check_value(name, as_float_array(name, value))
        out[name] = np.ascontiguousarray(np.broadcast_to(value, shape), dtype=float).reshape(size)
    return out


def check_recovery_doses(scene, rec: dict, shape: tuple) -> None:
    """The cleaving light's dose B T_rec I0_rec on the lit face, where it is brightest (as the hollow bodies').

    At most :data:`lasmp.photochem.MAX_DOSE` (:func:`lasmp.photochem.check_doses`): beyond it the
    dose overflowed at the nodes (the answer, all cleaved, came with overflow warnings).
    ``rec``: the recovery light's flat arrays (:func:`recovery_parameters`), of the call's ``shape``.
    """
    from lasmp.inflation.assemble import light_source

    source = light_source(scene, GEOMETRY)
    if source.dark:
        return
    rec = {n: rec[n].reshape(shape) for n in ("B", "T_recovery", "I0_recovery")}  # (the message's index is the call's)
    with np.errstate(over="ignore"):  # (a product that overflows is what check_doses reports)
        exposure = rec["B"] * rec["T_recovery"]
    photochem.check_doses("the recovery light", [exposure], source.intensity(0.0, {"I0": rec["I0_recovery"]}), rec,
                          photochem.CLEAVING_LIMIT)


def cleavage(prob: Problem, temporary: StripShapeResult, rec: dict, face: int) -> tuple[Cleavage, np.ndarray]:
    """The cleaving light on the temporary shape of ``prob``, and the points whose temporary solve succeeded."""
    from lasmp.inflation.assemble import light_source

    status = temporary.status.reshape(-1)
    ok = np.isin(status, (0, -5))
    lam_front, lam_back = temporary.stretch_front.reshape(-1), temporary.stretch_back.reshape(-1)
    k = temporary.angle_per_length.reshape(-1) * prob.p["H"]
    good = ok & np.isfinite(lam_front) & np.isfinite(lam_back) & np.isfinite(k)
    lam_front, lam_back, k = (np.where(good, v, d) for v, d in ((lam_front, 1.0), (lam_back, 1.0), (k, 0.0)))
    q = {"I0": rec["I0_recovery"], "sigma0": rec["sigma0_recovery"], "B": rec["B"], "T_recovery": rec["T_recovery"],
         "H": prob.p["H"]}
    attenuation = light.ATTENUATIONS[prob.scene["attenuation"]]()
    return Cleavage(light_source(prob.scene, GEOMETRY), attenuation, q, lam_front, lam_back, k, face), good


@dataclass
class RecoveredShapeResult(StripShapeResult):
    """Per-point shape after recovery by cleaving light, with the temporary shape it started from.

    The attributes of :class:`StripShapeResult` describe the recovered shape (``error``,
    ``stretch_error``: its estimates, with what it inherits from the temporary shape's through the
    light, :func:`inherited_errors`; ``status``: the recovery solve's, or the temporary solve's
    where that one failed or has −5), plus:

    Attributes
    ----------
    temporary : StripShapeResult
        The temporary shape the recovery started from.
    programmed : ndarray
        λ̄ the strip was released from (the last stage's stretch) [-].
    fixity, recovery, recovery_curvature : ndarray
        :func:`fixity` of the mid-surface stretch, :func:`recovery_ratio` of the stretch and of
        the mid-surface curvature (module docstring: the curvature has no fixity); NaN where a
        shape they use failed (status other than 0 and −5) and, for a recovery, where the temporary
        change is within its error (:func:`lasmp.ratios.where_measured`: a flat temporary strip
        of curvature 1e-14 gave a recovery of −3e16).
    """

    temporary: StripShapeResult = field(default=None)
    programmed: np.ndarray = field(default=None)

    @property
    def fixity(self):
        return ratios.where_measured(fixity(self.temporary.stretch_mid, self.programmed), kept(self.temporary.status))

    @property
    def recovery(self):
        temporary = self.temporary
        return ratios.where_measured(recovery_ratio(temporary.stretch_mid, self.stretch_mid, 1.0), self._usable,
                                     temporary.stretch_mid - 1.0, temporary.stretch_error)

    @property
    def recovery_curvature(self):
        temporary = self.temporary
        return ratios.where_measured(recovery_ratio(temporary.curvature, self.curvature, 0.0), self._usable,
                                     temporary.curvature, temporary.error)

    @property
    def _usable(self):
        return kept(self.temporary.status) & kept(self.status)


def light_sensitivity(prob: Problem, light_on: Cleavage, e, k, idx, rtol: float):
    """∂(e, k)/∂θ of the recovered shapes at the points ``idx``: their change per unit change of the light's geometry.

    θ = (k_T, λ_f): κ_T H and the lit face's stretch λ_f (λ(0) front, λ(H) back) of the temporary
    shape the cleaving light ``light_on`` is frozen in; ``prob`` is the recovery problem (its
    cleavage ``light_on``), (e, k) its converged solution at the points ``idx`` (arrays like it).
    Returns (∂e/∂k_T, ∂k/∂k_T, ∂e/∂λ_f, ∂k/∂λ_f): −H⁻¹ ∂∇Π/∂θ (the module docstring, (R1)–(R5)),
    integrated by the recovery's layer panels (and the pole's where it is within 2 thicknesses of a
    face, as stage 3 of :mod:`lasmp.strip.newton`) with the nodes of ``rtol``.
    """
    idx = np.asarray(idx).reshape(-1)
    at = idx[:, None]
    gap, near = quadrature.pole_distance(e, k)
    pole = quadrature.graded_breakpoints(np.where(gap < 2.0, gap, np.inf), near)
    breaks = np.concatenate([prob.breakpoints(idx, rtol), pole], axis=1)
    xi, w, eta = quadrature.rule(breaks, quadrature.nodes_for_rtol(rtol), complement=True)
    nets = prob.fields(xi, at, eta)
    S = flexure.sums(e, k, xi, w, nets)  # the Hessian at the solution
    # τ_light: the light-made networks' share of (F2) at the nodes, Σ_j b_j (s − s_j)(s + s_j)/(s_j s²)
    p = 2.0 * k[:, None] * xi
    d = e[:, None] - p
    light_share = nets.shares(d, 1.0 / ((1.0 + d) * (1.0 + d)), nets.strains(e, p, d))[0]
    # ∂ ln(left)/∂d = σ_rec H B T_rec I at the depth d = D/H of each node (R3)
    q = light_on.gather(at)
    depth = flexure_depth(xi, light_on.lam_front[at], light_on.lam_back[at], light_on.k[at], light_on.face, eta)
    intensity = light.intensity(light_on.source, light_on.attenuation, q["H"] * depth, 0.0, q, q["H"] * depth)
    weight = w * light_share * (light_on.attenuation.decay_rate(q) * q["H"] * q["B"] * q["T_recovery"] * intensity)
    # λ(ξ) of the temporary shape from the lit face (F1), and ∂d/∂k_T = ±d²/(2λ), ∂d/∂λ_f = −d/λ (R4)
    lam_f = (light_on.lam_front if light_on.face == 0 else light_on.lam_back)[at]
    lam = np.sqrt(lam_f * lam_f + 2.0 * light_on.k[at] * (eta if light_on.face else -xi))
    sign = 1.0 if light_on.face == 0 else -1.0
    out = []
    for slope in (sign * depth * depth / (2.0 * lam), -depth / lam):
        # ∂(g1, g2)/∂θ = ∫ (1, ξ) τ_light ∂ln(left)/∂θ dξ (R5)
        dg1, dg2 = (weight * slope).sum(axis=1), (weight * slope * xi).sum(axis=1)
        out += flexure.Sums(dg1, dg2, S.h0, S.h1, S.h2, None, None).newton_step()  # −H⁻¹ ∂∇Π/∂θ (R2)
    return tuple(out)


def inherited_errors(prob: Problem, light_on: Cleavage, temporary: StripShapeResult, recovered: StripShapeResult,
                     idx, rtol: float):
    """Bounds on the errors of the recovered (curvature [1/m], stretch_mid [-]) at ``idx`` from the temporary shape's.

    The temporary estimates (``temporary.error`` on c_T, ``stretch_error`` on λ_mid) bound the
    errors of θ = (k_T, λ_f) by (R6); the recovered (e, k) move by |∂(e, k)/∂k_T| δk_T +
    |∂(e, k)/∂λ_f| δλ_f at most (:func:`light_sensitivity`, linear in θ: the box's worst corner),
    carried to the curvature and stretch as their own errors (:func:`lasmp.strip.flexure.shape_errors`),
    times :data:`INHERITED_FACTOR` (:func:`recover`).
    """
    idx = np.asarray(idx).reshape(-1)
    H = prob.p["H"][idx]
    c, lam_mid = temporary.curvature.reshape(-1)[idx], temporary.stretch_mid.reshape(-1)[idx]
    err_c, err_s = temporary.error.reshape(-1)[idx], temporary.stretch_error.reshape(-1)[idx]
    lam_f = (light_on.lam_front if light_on.face == 0 else light_on.lam_back)[idx]
    dk_t = H * (lam_mid * err_c + np.abs(c) * err_s)  # κ_T = c λ_mid (R6)
    dlam_f = (lam_mid * err_s + 0.5 * dk_t) / lam_f  # λ_f² = λ_mid² ± k_T
    lam0, kappa = recovered.stretch_front.reshape(-1)[idx], recovered.angle_per_length.reshape(-1)[idx]
    e, k = (lam0 - 1.0) * (lam0 + 1.0), kappa * H
    de_k, dk_k, de_l, dk_l = light_sensitivity(prob, light_on, e, k, idx, rtol)
    de = np.abs(de_k) * dk_t + np.abs(de_l) * dlam_f
    dk = np.abs(dk_k) * dk_t + np.abs(dk_l) * dlam_f
    curvature, stretch = flexure.shape_errors(e, k, H, de, dk, rounding=False)
    return INHERITED_FACTOR * curvature, INHERITED_FACTOR * stretch


def recover(prob: Problem, temporary: StripShapeResult, rec: dict, face: int, rtol: float, maxiter=None):
    """The recovered shape of every point of ``prob`` from its ``temporary`` shape (:class:`RecoveredShapeResult`).

    Its error estimates are the recovery solve's plus what it inherits from the temporary shape
    through the light's geometry (:func:`inherited_errors`, module docstring (R1)–(R6)); a temporary
    status −5 stays −5.
    """
    from lasmp.strip.api import solve_problem

    light_on, ok = cleavage(prob, temporary, rec, face)
    cleaved = replace(prob, cleavages=[light_on])
    recovered = solve_problem(cleaved, rtol, maxiter)
    keep = ~light_on.acts | ~ok  # nothing cleaved, or no temporary shape to cleave: the temporary values
    fields = [f for f in StripShapeResult.__dataclass_fields__ if f not in ("scene", "mode", "success")]
    out = {}
    for name in fields:
        r, t = np.asarray(getattr(recovered, name)).reshape(-1).copy(), np.asarray(getattr(temporary, name)).reshape(-1)
        r[keep] = t[keep]
        out[name] = r
    # the light's geometry is the temporary shape's, known to its error: the recovered shape inherits that error
    # through its sensitivity to the light (R1–R6) where the light depends on the geometry (attenuated), and a
    # temporary status −5 (an estimate above the tolerance)
    attenuated = np.broadcast_to(light_on.attenuation.decay_rate(light_on.p) > 0, keep.shape)
    lit = np.flatnonzero(~keep & attenuated & kept(out["status"]))
    if lit.size:
        curvature, stretch = inherited_errors(cleaved, light_on, temporary, recovered, lit, rtol)
        out["error"][lit] += curvature
        out["stretch_error"][lit] += stretch
        lost = lit[~np.isfinite(curvature + stretch)]  # (none is known: as newton.solve's last guard)
        out["status"][lost] = -3
        out["error"][lost], out["stretch_error"][lost] = np.nan, np.nan
    out = {name: v.reshape(prob.shape) for name, v in out.items()}
    loose = ~keep.reshape(prob.shape) & (out["status"] == 0) & (np.asarray(temporary.status) == -5)
    out["status"] = np.where(loose, -5, out["status"])
    # and the estimates with the inherited error against the tolerance, on the scale of the cycle's curvature
    # (the temporary one's, as the hollow bodies' ri: see flag_inaccurate)
    flag_inaccurate(out["status"], out["curvature"], out["error"], out["stretch_mid"], out["stretch_error"], rtol,
                    scale=np.asarray(temporary.curvature))
    return RecoveredShapeResult(**out, success=out["status"] == 0, scene=prob.scene, mode=prob.mode,
                                temporary=temporary, programmed=prob.released_stretch.reshape(prob.shape))
