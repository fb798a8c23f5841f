"""The strip's problem: parameters as flat arrays, the scene's effects, and the programme's networks.

:func:`effects` assembles the light and the photochemistry from the scene with the same two
rules as the hollow bodies (:mod:`lasmp.inflation.assemble`): no light makes a law that reads
it the null law (α ≡ 0), and a law that does not read the light switches the light effects to
their null members, so their parameters are never asked for.  The light source comes from the
scene through the geometry registry (``light_source: central`` is the face source here).

:func:`set_up` validates the parameters against the vocabulary (:mod:`lasmp.params.vocabulary`:
units, ranges, defaults), broadcasts and flattens them, and builds the *programme*: a list of
:class:`Stage`, each an irradiation that leaves a light-made network stress-free in the
stretched block of that stage (:mod:`lasmp.strip.program`: several stages share the groups,
α_j = f0² d/(1 + f0 d)).  The solver sees the programme only through :meth:`Problem.fields`
(the networks' moduli and rests at any nodes, :class:`lasmp.strip.flexure.Networks`) and
:meth:`Problem.breakpoints` (their boundary layers), so a programme of several stages (a second
irradiation from the other face) is more stages, and a recovery by cleaving light
(:mod:`lasmp.strip.recovery`) a *cleavage* that scales every network's α at each node — not a new
solver.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np

from lasmp import light, photochem
from lasmp.params.checks import broadcast_shape, check_choice, suggest
from lasmp.params.vocabulary import as_float_array, check_value, parameters
from lasmp.scene import Scene
from lasmp.strip import flexure, quadrature
from lasmp.strip.program import check_law, parse_program, stage_arrays, stage_values

GEOMETRY = "strip"

#: parameters of the mechanics, always read
MECHANICS = ("stretch", "H", "mu1", "mu2")

#: ``mode=``: the width held (plane strain, the exact flexure) or free (uniaxial, uniform α only)
MODES = ("plane_strain", "uniaxial")


@dataclass(frozen=True)
class StripEffects:
    """The light and photochemistry of one irradiation of the strip (protocols of :mod:`lasmp.light`, :mod:`lasmp.photochem`)."""

    source: light.LightSource
    attenuation: light.Attenuation
    photochemistry: photochem.Photochemistry

    @property
    def parameters(self) -> tuple[str, ...]:
        """Parameter names the effects read (the mechanics' come on top)."""
        return tuple(dict.fromkeys(self.source.parameters + self.attenuation.parameters
                                   + self.photochemistry.parameters))


def check_recovery_light(scene: Scene) -> None:
    """The scene's ``recovery_light`` is one the strip has: the temporary one (ValueError otherwise)."""
    if scene["recovery_light"] != "temporary":
        raise ValueError(f"recovery_light {scene['recovery_light']!r} is not implemented for the strip (a light that "
                         "follows the uncurling strip); allowed: 'temporary' (the light frozen in the temporary shape)")


def effects(scene: Scene) -> StripEffects:
    """The effects ``scene`` calls for on the strip (a source that does not fit it is a ValueError)."""
    from lasmp.inflation.assemble import light_source  # the geometry registry's source, and its check

    source = light_source(scene, GEOMETRY)
    attenuation = light.ATTENUATIONS[scene["attenuation"]]()
    if getattr(attenuation, "couples", False):
        raise ValueError(f"attenuation {attenuation.name!r} is not implemented for the strip (its light and α would "
                         "have to be integrated together through the thickness); allowed: 'beer_lambert', 'none'")
    chem = photochem.LAWS[scene["photochemistry"]]()
    if source.dark and chem.reads_light:  # no light, no light-made network: α ≡ 0
        chem = photochem.NoPhotochemistry()
    if not chem.reads_light:  # α uniform through the thickness: no light effects
        source, attenuation = light.NoSource(), light.NoAttenuation()
    return StripEffects(source, attenuation, chem)


@dataclass
class Stage:
    """One irradiation of the programme: the network it makes, stress-free at the stage's stretch.

    Attributes
    ----------
    fx : StripEffects
    p : dict
        Flat arrays (N,) of the parameters the stage reads (its ``stretch`` λ_j, the effects'),
        plus ``schedule`` where the law reads it.
    depth_scale : ndarray, shape (N,)
        Thickness of the stretched block during the stage [m] (H/λ_j in plane strain,
        H/√λ_j with a free width): depth = depth_scale · ξ from the irradiated face.
    face : {0, 1}
        The face the light enters: ξ = 0 (X = 0) or ξ = 1.
    """

    fx: StripEffects
    p: dict
    depth_scale: np.ndarray
    face: int = 0

    def gather(self, idx) -> dict:
        """The stage's parameters at the points ``idx`` (any integer array; broadcast with nodes)."""
        q = {n: v[idx] for n, v in self.p.items() if isinstance(v, np.ndarray)}
        q["schedule"] = self.p.get("schedule")
        return q

    def intensity(self, xi, idx, q, eta=None) -> np.ndarray:
        """The stage's light [W/m²] at ξ: Beer–Lambert (1.15) through the depth in its flat block.

        ``eta``: 1 − ξ of the nodes to a few ε of itself (:func:`lasmp.strip.quadrature.rule`), for
        the back face (default 1 − ξ, which keeps ε/4 of it absolute only).
        """
        back = 1.0 - xi if eta is None else eta
        depth = self.depth_scale[idx] * (xi if self.face == 0 else back)  # below the irradiated face [m]
        return light.intensity(self.fx.source, self.fx.attenuation, depth, 0.0, q, depth)

    def alpha(self, xi, idx, eta=None) -> np.ndarray:
        """α of this stage's network at ξ by the scene's law (nodes of the points ``idx``, broadcastable with ``xi``)."""
        q = self.gather(idx)
        return self.fx.photochemistry.extent(self.intensity(xi, idx, q, eta), q)

    def extent(self, xi, idx, free, first: bool, eta=None):
        """(α_j, f): the network this stage of a programme forms from the free fraction ``free`` at ξ, and what it leaves free.

        α_j = f0² d/(1 + f0 d), d = A I_j T_j (:func:`lasmp.photochem.stage_extent`), and the free
        fraction after it f = f0/(1 + f0 d) (the same kinetics, df/dt = −A I_j f²), both to a few ε
        of themselves.  Not f0 − α_j: where a stage nearly saturates (f ≪ f0) the difference keeps f
        to ε f0 absolute only, and every later stage's α, ∝ f², to ~2ε f0/f relative — a first stage
        of dose 2e11 left f ≈ 5e-12 to 5e-5 of itself, and a stiff later network (μ2 α_2 ~ μ1) gave
        a curvature 1.3e-4 off (131 rtol at rtol 1e-6) with status 0 and an estimate 4e4 times
        below the error, which knows α to ``ALPHA_ULPS`` only (:func:`lasmp.strip.flexure.rounding`).
        A law that reads no light fixes α: ``saturated`` bonds everything in the first stage,
        ``none`` nothing (f0 − α exact there: α is 0 or f0 = 1).
        """
        chem = self.fx.photochemistry
        if not chem.reads_light:
            shape = np.broadcast_shapes(np.shape(xi), np.shape(free), np.shape(idx))
            alpha = np.full(shape, chem.uniform if first else 0.0)
            return alpha, free - alpha
        q = self.gather(idx)
        dose = q["A"] * q["T"] * self.intensity(xi, idx, q, eta)
        return photochem.stage_extent(free, dose), photochem.stage_free(free, dose)

    def layers(self, idx):
        """The stage's boundary layers at the points ``idx``: attenuation rate per unit ξ, and centres.

        Centres x0 = ln(exposure · I0) in units of 1/rate, one per process of the law that sets a
        layer (:meth:`lasmp.photochem.Photochemistry.exposures`), as for the hollow bodies.
        """
        q = self.gather(idx)
        rate = np.broadcast_to(self.fx.attenuation.decay_rate(q) * self.depth_scale[idx], idx.shape)
        I0 = self.fx.source.intensity(np.zeros(idx.shape), q)
        exposures = [x for x in self.fx.photochemistry.exposures(q) if np.any(x > 0)]
        with np.errstate(divide="ignore"):
            return rate, [np.log(np.broadcast_to(x, I0.shape) * I0) for x in exposures]

    def breakpoints(self, idx, rtol: float, margin=0.0) -> np.ndarray:
        """Panel ends in ξ about the stage's boundary layers (:func:`lasmp.strip.quadrature.layer_breakpoints`)."""
        rate, centres = self.layers(idx)
        return quadrature.layer_breakpoints(rate, centres, self.face, rtol, margin)

    def cut(self, idx, rtol: float, margin=0.0) -> np.ndarray:
        """Points whose layers all end (at the cut-off, :func:`lasmp.inflation.quadrature.layer_cutoff`) inside the strip."""
        rate, centres = self.layers(idx)
        ends = [quadrature.centre_depth(x0) + quadrature.layer_cutoff(rtol) + margin for x0 in centres]
        return (rate > np.max(ends, axis=0)) if ends else np.zeros(idx.shape, dtype=bool)


@dataclass
class Problem:
    """One flattened batch of strips and its programme.

    Attributes
    ----------
    p : dict
        Flat float arrays (N,) of the mechanics (``H``, ``mu1``, ``mu2``, ``stretch``) and of
        every parameter given.
    stages : list of Stage
        The irradiations, in order.
    shape : tuple
        The parameters' broadcast shape.
    scene : Scene
    mode : str
    program : bool
        The stages share the groups (a programme: :meth:`Stage.extent`); else each stage's α is
        the scene's law on its own (one stage: today's model).
    cleavages : list
        Cleaving irradiations after release (:class:`lasmp.strip.recovery.Cleavage`): each
        scales every network's α by the fraction ``left(xi, idx)`` it leaves, and adds its
        layer's ``breakpoints(idx, rtol)``.
    """

    p: dict
    stages: list = field(default_factory=list)
    shape: tuple = ()
    scene: Scene = None
    mode: str = "plane_strain"
    program: bool = False
    cleavages: list = field(default_factory=list)

    @property
    def size(self) -> int:
        return self.p["H"].size

    @property
    def released_stretch(self) -> np.ndarray:
        """λ̄ of the last stage: the stretch the strip is released from (N,)."""
        return self.stages[-1].p["stretch"]

    def extents(self, xi, idx, eta=None) -> list:
        """α_j of every stage's network at ξ after programming (and after the cleavages, if any).

        ``eta``: 1 − ξ of the nodes to a few ε of itself, for the lights through the back face
        (:func:`lasmp.strip.quadrature.rule`; default 1 − ξ).
        """
        if not self.program:
            out = [stage.alpha(xi, idx, eta) for stage in self.stages]
        else:
            out, free = [], 1.0
            for j, stage in enumerate(self.stages):
                alpha, free = stage.extent(xi, idx, free, j == 0, eta)  # f from its own kinetics, not 1 − Σ α
                out.append(alpha)
        if self.cleavages:
            left = self.left(xi, idx, eta)
            out = [a * left for a in out]
        return out

    def left(self, xi, idx, eta=None):
        """The fraction of every network the cleavages leave at ξ (1.0 without any)."""
        out = 1.0
        for cleavage in self.cleavages:
            out = out * cleavage.left(xi, idx, eta)
        return out

    def weights(self, idx):
        """The moduli μ1/M and μ2/M [-] in the unit M of the points ``idx``: μ1, or μ2 where μ2 > STIFF_COVERED μ1.

        The equations (F3) and the energy are homogeneous of degree one in the moduli, so dividing
        every μ_j by one modulus M per point changes neither their solution (e, k) nor Newton's
        steps (H⁻¹ g), nor any bound relative to the sums: in units of μ1 (M = μ1, the weights 1 and
        β = μ2/μ1 — the numbers the solver always had) a stiff light-made network made the Hessian
        ~β and its determinant ~β², which overflowed from β ≈ 1e154 on (status −3, with overflow
        warnings, from μ2/μ1 = 1e200; β itself overflows beyond 1.8e308 μ1).  In units of μ2
        (M = μ2 at the stiff points, :data:`lasmp.strip.quadrature.STIFF_COVERED`) the light-made
        networks' weight is 1 and the original network's 1/β ∈ [0, 1e-2): nothing exceeds the
        networks' own stretches.  Where 1/β is below the doubles (μ2/μ1 > 1e308) it is 0 and the
        original network does not enter: the strip is the light-made networks' alone.
        """
        mu1, mu2 = self.p["mu1"][idx], self.p["mu2"][idx]
        stiff = self.stiff(idx)
        unit = np.where(stiff, mu2, mu1)
        return np.where(stiff, mu1 / unit, 1.0), np.where(stiff, 1.0, mu2 / unit)

    def stiff(self, idx) -> np.ndarray:
        """Points of ``idx`` whose light-made network is far stiffer than the original one, μ2 > STIFF_COVERED μ1
        (:data:`lasmp.strip.quadrature.STIFF_COVERED`: their unit is μ2, :meth:`weights`; :attr:`flexure.Networks.stiff`)."""
        return self.p["mu2"][idx] > quadrature.STIFF_COVERED * self.p["mu1"][idx]

    def networks(self, xi, idx, eta=None):
        """[(μ_j/M, λ_j)] of the light-made networks at ξ (nodes of the points ``idx``; M of :meth:`weights`)."""
        beta = self.weights(idx)[1]
        return [(beta * a, stage.p["stretch"][idx]) for a, stage in zip(self.extents(xi, idx, eta), self.stages)]

    def fields(self, xi, idx, eta=None) -> flexure.Networks:
        """The networks at ξ as the solver takes them: b_j = μ_j/M, r_j = λ_j² − 1, s_j = λ_j², the original's μ1/M.

        ``eta``: 1 − ξ of the nodes to a few ε of itself (:meth:`extents`).
        """
        shape = np.shape(xi)
        moduli, rests, squares = [], [], []
        for beta, lam in self.networks(xi, idx, eta):
            moduli.append(np.ascontiguousarray(np.broadcast_to(beta, shape), dtype=float))
            rest = np.broadcast_to((lam - 1.0) * (lam + 1.0), shape[:1] + (1,))  # λ² − 1
            rests.append(rest)
            squares.append(flexure.rest_squares(np.broadcast_to(lam, rest.shape), rest))  # λ² itself
        column = shape[:1] + (1,)
        stiff = self.stiff(idx).reshape(column)
        original = np.broadcast_to(self.weights(idx)[0], np.shape(idx)).reshape(column)
        return flexure.Networks(moduli, rests, squares, stiff, np.ascontiguousarray(original, dtype=float))

    def margin(self, idx) -> np.ndarray:
        """How much further the layers' cut-offs go for a stiff light-made network (:func:`lasmp.strip.quadrature.stiff_margin`)."""
        return quadrature.stiff_margin(self.p["mu2"][idx], self.p["mu1"][idx])

    def breakpoints(self, idx, rtol: float) -> np.ndarray:
        """Panel ends in ξ of every stage's boundary layers, one row per point of ``idx`` (placed for ``rtol``)."""
        margin = self.margin(idx)
        rows = [stage.breakpoints(idx, rtol, margin) for stage in self.stages]
        rows += [cleavage.breakpoints(idx, rtol) for cleavage in self.cleavages]
        return np.concatenate(rows, axis=1) if rows else np.zeros((idx.size, 0))

    def cut(self, idx, rtol: float) -> np.ndarray:
        """Points where some stage's α is integrated past its layer's cut-off (bounded tail, :meth:`Stage.cut`)."""
        margin = self.margin(idx)
        out = np.zeros(idx.shape, dtype=bool)
        for stage in self.stages:
            out |= stage.cut(idx, rtol, margin)
        return out

    def tail_fraction(self, idx, rtol: float) -> np.ndarray:
        """Bound on ∫ α past the cut-offs relative to ∫ α (:func:`lasmp.strip.quadrature.tail_fraction`; 0 where none is cut)."""
        return quadrature.tail_fraction(rtol, self.tail_weight) * np.exp(-self.margin(idx)) * self.cut(idx, rtol)

    @property
    def tail_weight(self) -> float:
        """c of the tail bound (:func:`lasmp.inflation.quadrature.layer_cutoff`) of the network with the largest:
        1 + 2j for a programme's stage j (0-based, :meth:`Stage.extent`), else the law's; 1 more per cleavage."""
        law = max(photochem.tail_weight(stage.fx.photochemistry) for stage in self.stages)
        own = max(law, 1.0 + 2.0 * (len(self.stages) - 1)) if self.program else law
        return own + len(self.cleavages)


def check_names(given, read) -> None:
    """Reject parameter names the strip does not know, with a "did you mean" hint.

    The recovery light's parameters (family ``recovery``) are known only where ``read`` names
    them (:func:`lasmp.strip.recovered_shape_result`): a temporary shape would ignore them.
    """
    every = parameters(GEOMETRY)
    known = list(dict.fromkeys([*(n for n, q in every.items() if q.family != "recovery"), *read]))
    for name in given:
        if name in every and name not in known:
            raise ValueError(f"parameter {name!r} is the recovery light's: a temporary shape does not read it "
                             f"(recovered_shape_result does)")
        if name not in known:  # (the hint from every name: a misspelt recovery keyword is one of those)
            raise ValueError(f"unknown parameter {name!r}{suggest(name, every)}; "
                             f"known parameters of the strip: {', '.join(known)}"
                             + ("" if set(every) <= set(known) else
                                f" (and, for recovered_shape_result, "
                                f"{', '.join(n for n in every if n not in known)})"))


def strip_parameters(read, params: Mapping, extra: Mapping | None = None) -> dict:
    """Validated parameter arrays, broadcast to one shape (key ``"shape"``), defaults from the vocabulary.

    ``read``: the parameters the scene's effects read (the mechanics' are always read); only
    those get defaults.  Every given parameter is validated and takes part in broadcasting, with
    the arrays ``extra`` (name → array: a programme's stage values, the recovery light's), which
    are not returned; a ValueError names every array and its shape where they do not broadcast.
    """
    from lasmp.params.vocabulary import QUANTITIES

    check_names(params, read)
    p = {n: as_float_array(n, v) for n, v in params.items() if n != "schedule"}
    for name in dict.fromkeys([*MECHANICS, *read]):
        if name not in p and name != "schedule":
            p[name] = as_float_array(name, QUANTITIES[name].default_for(GEOMETRY, p))
    for name, value in p.items():
        check_value(name, value, p)
    shape = broadcast_shape("parameter", {**dict(extra or {}), **p})
    out = {n: np.ascontiguousarray(np.broadcast_to(v, shape)).reshape(-1) for n, v in p.items()}
    if "schedule" in read:
        out["schedule"] = params.get("schedule", QUANTITIES["schedule"].default)
    out["shape"] = shape
    return out


def set_up(params: Mapping, scene=None, mode: str = "plane_strain", program=None, extra: Mapping | None = None) -> Problem:
    """The problem of one call: the scene's effects, validated flat parameters, the programme's stages.

    Parameters
    ----------
    params : mapping
        The call's parameters (SI units, scalars or broadcastable arrays).
    scene : Scene, mapping or str, optional
        Effects to include (:mod:`lasmp.scene`; default: the general scene).
    mode : {"plane_strain", "uniaxial"}
    program : sequence of mapping, optional
        Stages ``{"stretch", "T", "face", "I0"}`` (:mod:`lasmp.strip.program`); default: one
        stage of the call's own ``stretch``, ``T``, ``I0`` through the front face.  One stage
        is the call's parameters with the stage's values put in (today's model exactly).
    extra : mapping, optional
        Arrays by name the parameters are broadcast with (the recovery light's, checked).

    Raises
    ------
    ValueError
        Bad parameters, a malformed programme or a stage out of range (naming the stage), or a
        programme of several stages with a law it cannot split into stages.
    """
    check_choice("mode", mode, MODES)
    stages = parse_program(program)
    if stages is not None and len(stages) == 1:  # the call's parameters with the stage's values put in
        one = stages[0]
        prob = set_up({**params, **{k: v for k, v in one.items() if k != "face" and v is not None}}, scene, mode,
                      extra=extra)
        prob.stages[0].face = one["face"]
        return prob
    sc = Scene() if scene is None else Scene.coerce(scene)
    fx = effects(sc)
    p = strip_parameters(fx.parameters, params, {**stage_arrays(stages), **dict(extra or {})})
    shape = p.pop("shape")
    own = {n: p[n] for n in ("stretch", *fx.parameters) if n in p}
    if stages is None:
        check_stage_doses(fx, own, shape)
        return Problem(p, [Stage(fx, own, _depth_scale(p["H"], p["stretch"], mode))], shape, sc, mode)
    check_law(fx.photochemistry, params, len(stages))
    out = []
    for j, stage in enumerate(stages):
        q = {**own, **stage_values(stage, p, fx.parameters, shape, p["H"].size)}
        check_stage_doses(fx, q, shape, f"program stage {j + 1}: ")
        out.append(Stage(fx, q, _depth_scale(p["H"], q["stretch"], mode), stage["face"]))
    return Problem(p, out, shape, sc, mode, program=True)


def check_stage_doses(fx: StripEffects, q: Mapping, shape: tuple, where: str = "") -> None:
    """The stage's photo-dose on its lit face, where the light is brightest (:func:`lasmp.photochem.check_law_doses`).

    As the hollow bodies' (at most :data:`lasmp.photochem.MAX_DOSE`): unchecked, a dose that
    overflowed made α NaN and the point failed with status −3 and overflow warnings.  ``q``: the
    stage's flat parameters, of the call's ``shape`` (the message's index is the call's);
    ``where``: the message's prefix (the stage).
    """
    if fx.source.dark or not fx.photochemistry.reads_light:
        return
    q = {n: v.reshape(shape) if isinstance(v, np.ndarray) else v for n, v in q.items()}
    light_at = {n: q[n] for n in fx.source.parameters}
    try:
        photochem.check_law_doses(fx.photochemistry, q, fx.source.intensity(0.0, light_at), light_at)
    except ValueError as error:
        raise ValueError(f"{where}{error}") from None


def _depth_scale(H, stretch, mode: str):
    """Thickness of the block held at ``stretch`` [m]: H/λ in plane strain, H/√λ with a free width."""
    return H / (stretch if mode == "plane_strain" else np.sqrt(stretch))
