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
from lasmp.strip.problem import GEOMETRY, Problem
from lasmp.strip.result import StripShapeResult, flag_inaccurate

#: the far-face sliver's panel ends: L (e^y − 1) at these values (:meth:`Cleavage.breakpoints`)
FAR_OFFSETS = np.array([0.5, 1.0, 2.0, 3.5, 5.5, 8.5, 13.0, 19.0, 28.0, 40.0])

#: beyond L = e^{x0 − x_t} of this the fraction left at the far face, e^{−L}, is 0 in double precision
FAR_LIMIT = 800.0

#: the recovery light's parameters (defaults: the programming ones, lasmp.params.vocabulary.RECOVERY_COUNTERPARTS;
#: T_recovery has none and is always given)
RECOVERY_LIGHT = ("T_recovery", "B", "sigma0_recovery", "I0_recovery")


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
    ``stretch_error``: its estimates, which include the temporary shape's; ``status``: the
    recovery solve's, or the temporary solve's where that one failed or has −5), plus:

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


def recover(prob: Problem, temporary: StripShapeResult, rec: dict, face: int, rtol: float, maxiter=None):
    """The recovered shape of every point of ``prob`` from its ``temporary`` shape (:class:`RecoveredShapeResult`)."""
    from lasmp.strip.api import solve_problem

    light_on, ok = cleavage(prob, temporary, rec, face)
    recovered = solve_problem(replace(prob, cleavages=[light_on]), rtol, maxiter)
    keep = ~light_on.acts | ~ok  # nothing cleaved, or no temporary shape to cleave: the temporary values
    fields = [f for f in StripShapeResult.__dataclass_fields__ if f not in ("scene", "mode", "success")]
    out = {}
    for name in fields:
        r, t = np.asarray(getattr(recovered, name)).reshape(-1).copy(), np.asarray(getattr(temporary, name)).reshape(-1)
        r[keep] = t[keep]
        out[name] = r.reshape(prob.shape)
    # the light's geometry is the temporary shape's, known to its error: the recovered shape inherits it,
    # and with it a temporary status −5 (an error estimate above the tolerance)
    for name in ("error", "stretch_error"):
        out[name] = np.where(keep.reshape(prob.shape), out[name], out[name] + getattr(temporary, name))
    loose = ~keep.reshape(prob.shape) & (out["status"] == 0) & (np.asarray(temporary.status) == -5)
    out["status"] = np.where(loose, -5, out["status"])
    # and the estimates with the temporary shape's against the tolerance, on the scale of the cycle's curvature
    # (the temporary one's, as the hollow bodies' ri: see flag_inaccurate)
    flag_inaccurate(out["status"], out["curvature"], out["error"], out["stretch_mid"], out["stretch_error"], rtol,
                    scale=np.asarray(temporary.curvature))
    return RecoveredShapeResult(**out, success=out["status"] == 0, scene=prob.scene, mode=prob.mode,
                                temporary=temporary, programmed=prob.released_stretch.reshape(prob.shape))
