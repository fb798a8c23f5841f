"""The strip's problem: parameters as flat arrays, the scene's effects, and the programme's networks.

:func:`effects` assembles the light and the photochemistry from the scene with the same two
rules as the hollow bodies (:mod:`lasmp.inflation.assemble`): no light makes a law that reads
it the null law (α ≡ 0), and a law that does not read the light switches the light effects to
their null members, so their parameters are never asked for.  The light source comes from the
scene through the geometry registry (``light_source: central`` is the face source here).

:func:`set_up` validates the parameters against the vocabulary (:mod:`lasmp.params.vocabulary`:
units, ranges, defaults), broadcasts and flattens them, and builds the *programme*: a list of
:class:`Stage`, each an irradiation that leaves a light-made network stress-free in the
stretched block of that stage.  The solver sees the programme only through
:meth:`Problem.fields` (the networks' moduli and rests at any nodes,
:class:`lasmp.strip.flexure.Networks`) and :meth:`Problem.breakpoints` (their boundary layers), so a programme of several stages
(a second irradiation from the other face, a cleaving one) is more stages, not a new solver.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np

from lasmp import light, photochem
from lasmp.params.checks import check_choice, suggest
from lasmp.params.vocabulary import as_float_array, check_value, parameters
from lasmp.scene import Scene
from lasmp.strip import flexure, quadrature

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


def effects(scene: Scene) -> StripEffects:
    """The effects ``scene`` calls for on the strip (a source that does not fit it is a ValueError)."""
    from lasmp.inflation.assemble import light_source  # the geometry registry's source, and its check

    source = light_source(scene, GEOMETRY)
    attenuation = light.ATTENUATIONS[scene["attenuation"]]()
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

    def alpha(self, xi, idx) -> np.ndarray:
        """α of this stage's network at ξ (nodes of the points ``idx``, broadcastable with ``xi``)."""
        q = self.gather(idx)
        depth = self.depth_scale[idx] * (xi if self.face == 0 else 1.0 - xi)  # below the irradiated face [m]
        I = light.intensity(self.fx.source, self.fx.attenuation, depth, 0.0, q, depth)  # (1.15)
        return self.fx.photochemistry.extent(I, q)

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

    def breakpoints(self, idx, rtol: float) -> np.ndarray:
        """Panel ends in ξ about the stage's boundary layers (:func:`lasmp.strip.quadrature.layer_breakpoints`)."""
        rate, centres = self.layers(idx)
        return quadrature.layer_breakpoints(rate, centres, self.face, rtol)

    def cut(self, idx, rtol: float) -> np.ndarray:
        """Points whose layers all end (at the cut-off, :func:`lasmp.inflation.quadrature.layer_cutoff`) inside the strip."""
        rate, centres = self.layers(idx)
        ends = [np.clip(np.nan_to_num(x0, nan=0.0, neginf=0.0), 0.0, None) + quadrature.layer_cutoff(rtol)
                for x0 in centres]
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
    """

    p: dict
    stages: list = field(default_factory=list)
    shape: tuple = ()
    scene: Scene = None
    mode: str = "plane_strain"

    @property
    def size(self) -> int:
        return self.p["H"].size

    def networks(self, xi, idx):
        """[(μ_j/μ1, λ_j)] of the light-made networks at ξ (nodes of the points ``idx``)."""
        beta = self.p["mu2"][idx] / self.p["mu1"][idx]
        return [(beta * stage.alpha(xi, idx), stage.p["stretch"][idx]) for stage in self.stages]

    def fields(self, xi, idx) -> flexure.Networks:
        """The light-made networks at ξ as the solver takes them: b_j = μ_j/μ1 and r_j = λ_j² − 1."""
        shape = np.shape(xi)
        moduli, rests = [], []
        for beta, lam in self.networks(xi, idx):
            moduli.append(np.ascontiguousarray(np.broadcast_to(beta, shape), dtype=float))
            rests.append(np.broadcast_to((lam - 1.0) * (lam + 1.0), shape[:1] + (1,)))  # λ² − 1
        return flexure.Networks(moduli, rests)

    def breakpoints(self, idx, rtol: float) -> np.ndarray:
        """Panel ends in ξ of every stage's boundary layers, one row per point of ``idx`` (placed for ``rtol``)."""
        rows = [stage.breakpoints(idx, rtol) for stage in self.stages]
        return np.concatenate(rows, axis=1) if rows else np.zeros((idx.size, 0))

    def cut(self, idx, rtol: float) -> np.ndarray:
        """Points where some stage's α is integrated past its layer's cut-off (bounded tail, :meth:`Stage.cut`)."""
        out = np.zeros(idx.shape, dtype=bool)
        for stage in self.stages:
            out |= stage.cut(idx, rtol)
        return out


def check_names(given, read) -> None:
    """Reject parameter names the strip does not know, with a "did you mean" hint."""
    known = list(dict.fromkeys([*parameters(GEOMETRY), *read]))
    for name in given:
        if name not in known:
            raise ValueError(f"unknown parameter {name!r}{suggest(name, known)}; "
                             f"known parameters of the strip: {', '.join(known)}")


def strip_parameters(read, params: Mapping) -> dict:
    """Validated parameter arrays, broadcast to one shape (key ``"shape"``), defaults from the vocabulary.

    ``read``: the parameters the scene's effects read (the mechanics' are always read); only
    those get defaults.  Every given parameter is validated and takes part in broadcasting.
    """
    from lasmp.params.vocabulary import QUANTITIES

    check_names(params, read)
    p = {n: as_float_array(n, v) for n, v in params.items() if n != "schedule"}
    for name in dict.fromkeys([*MECHANICS, *read]):
        if name not in p and name != "schedule":
            p[name] = as_float_array(name, QUANTITIES[name].default_for(GEOMETRY, p))
    for name, value in p.items():
        check_value(name, value, p)
    try:
        shape = np.broadcast_shapes(*(v.shape for v in p.values()))
    except ValueError:
        shapes = ", ".join(f"{k}{v.shape}" for k, v in p.items() if v.ndim)
        raise ValueError(f"parameter arrays do not broadcast: {shapes}") from None
    out = {n: np.ascontiguousarray(np.broadcast_to(v, shape)).reshape(-1) for n, v in p.items()}
    if "schedule" in read:
        out["schedule"] = params.get("schedule", QUANTITIES["schedule"].default)
    out["shape"] = shape
    return out


def set_up(params: Mapping, scene=None, mode: str = "plane_strain") -> Problem:
    """The problem of one call: the scene's effects, validated flat parameters, one irradiation stage.

    Parameters
    ----------
    params : mapping
        The call's parameters (SI units, scalars or broadcastable arrays).
    scene : Scene, mapping or str, optional
        Effects to include (:mod:`lasmp.scene`; default: the general scene).
    mode : {"plane_strain", "uniaxial"}
    """
    check_choice("mode", mode, MODES)
    sc = Scene() if scene is None else Scene.coerce(scene)
    fx = effects(sc)
    p = strip_parameters(fx.parameters, params)
    shape = p.pop("shape")
    stretch = p["stretch"]
    thinning = stretch if mode == "plane_strain" else np.sqrt(stretch)  # thickness of the stretched block: H/…
    stage = Stage(fx, {n: p[n] for n in ("stretch", *fx.parameters) if n in p}, p["H"] / thinning)
    return Problem(p, [stage], shape, sc, mode)
