"""Problem set-up: a call's parameters as flat arrays, with the model assembled from its scene.

:func:`set_up` validates the parameters the assembled effects read (and the mechanics'),
broadcasts them to one shape and flattens them: every solver stage then works on a 1-d
batch of points and selects some of them by an integer index array ``idx``.  The unknown is
the displacement ratio u = ri/Ri − 1 ∈ [0, ū], ū = R̄i/Ri − 1; :class:`Problem` turns u into
the kinematic quantities (:mod:`lasmp.inflation.kinematics`) and the original network's
pressure ΔP1 (closed form, 2.20, 2.44) with its slope.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from lasmp import light
from lasmp.inflation import assemble, kinematics
from lasmp.inflation.pressure import network_pressure, network_pressure_slope
from lasmp.params.checks import compact
from lasmp.params.inflation import inflation_parameters
from lasmp.photochem import check_law_doses
from lasmp.scene import Scene, resolve


@dataclass
class Problem:
    """One flattened batch of points with its assembled model.

    Attributes
    ----------
    fx : lasmp.inflation.assemble.InflationEffects
        The effects, the second network's integrator and the solver.
    p : dict
        Flat float arrays (N,) of the parameters, plus the derived ``W`` = Ro^k − Ri^k,
        ``Rbar_o``, ``wall`` = R̄o − R̄i, ``ubar`` = ū and ``Ebar`` = (R̄i^k − Ri^k)/Ri^k;
        and ``schedule`` where the photochemistry reads it.
    shape : tuple
        The parameters' broadcast shape (results are reshaped to it).
    scene : Scene
    """

    fx: assemble.InflationEffects
    p: dict
    shape: tuple
    scene: Scene = None

    @property
    def k(self) -> int:
        return self.fx.k

    @property
    def size(self) -> int:
        """Number of points N."""
        return self.p["Ri"].size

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

    def second_network(self, rtol: float):
        """The second network's integrator the model names, built for these points at tolerance ``rtol``."""
        return self.fx.second_network.build(self, rtol)

    # --- kinematics in the displacement ratio u of the points idx
    def inner_power(self, u, idx):
        """ri^k [m^k]."""
        return kinematics.inner_power(self.k, self.p["Ri"][idx], u)

    def inner_power_slope(self, u, idx):
        """d(ri^k)/du [m^k]."""
        return kinematics.inner_power_slope(self.k, self.p["Ri"][idx], u)

    def irradiation_gap(self, u, idx):
        """c̄ = R̄i^k − ri^k ≥ 0 [m^k]."""
        return kinematics.irradiation_gap(self.k, self.p["Ri"][idx], self.p["Ebar"][idx], u)

    # --- networks of uniform modulus, closed form
    def uniform_network(self, mu, ak, c, u, idx, slope=False):
        """ΔP [Pa] of a network of uniform modulus ``mu`` [Pa], stress-free at inner radius a, and dΔP/du.

        ``ak`` = a^k, ``c`` = ri^k − a^k [m^k] of the points idx at u
        (:func:`lasmp.inflation.pressure.network_pressure`); with ``slope`` also dΔP/du [Pa]
        (dc/du = d(ri^k)/du, a is fixed).
        """
        args = (self.k, mu, ak, c, self.p["W"][idx], self.inner_power(u, idx))  # (ri^k: no cancellation)
        if not slope:
            return network_pressure(*args)
        return network_pressure(*args), network_pressure_slope(*args) * self.inner_power_slope(u, idx)

    def original_pressure(self, u, idx, slope=False):
        """ΔP1 [Pa] of the original network (2.20, 2.44), and dΔP1/du if ``slope``."""
        Ri = self.p["Ri"][idx]
        return self.uniform_network(self.p["mu1"][idx], Ri**self.k, kinematics.stretch_measure(self.k, Ri, u),
                                    u, idx, slope)

    def original_pressure_slope(self, u, idx):
        """ΔP1 and dΔP1/du [Pa]."""
        return self.original_pressure(u, idx, slope=True)


def set_up(geometry, model="general", scene=None, params=None, *, quadrature="gauss_legendre", shape=()) -> Problem:
    """Validated parameters broadcast to one shape (also with ``shape``), flattened, and the model.

    Parameters
    ----------
    geometry : {"cylinder", "ball"}
    model, scene
        As for :func:`lasmp.inflation.temporary_radius_result` (:func:`lasmp.scene.resolve`).
    params : mapping
        The call's parameters (SI); only those the effects read get defaults.
    quadrature : str
        The ``quadrature=`` method (:data:`lasmp.inflation.assemble.METHODS`).
    shape : tuple
        A further shape to broadcast with (``ri`` of pressure_difference, ``depth`` of alpha_profile).
    """
    sc = resolve(model, scene)
    fx = assemble.effects(sc, geometry, quadrature)
    p = inflation_parameters(geometry, fx.parameters, params or {})
    check_light_doses(fx, p)
    shape = np.broadcast_shapes(p.pop("shape"), shape)
    flat = {n: np.ascontiguousarray(np.broadcast_to(v, shape)).reshape(-1) if isinstance(v, np.ndarray) else v
            for n, v in p.items()}
    k = fx.k
    flat["W"] = kinematics.wall_measure(k, flat["Ri"], flat["Ro"])
    flat["Rbar_o"] = kinematics.outer_radius(k, flat["Rbar_i"], flat["W"])
    flat["wall"] = kinematics.wall_thickness(k, flat["Rbar_i"], flat["Rbar_o"], flat["W"])  # R̄o − R̄i
    flat["ubar"] = kinematics.displacement_ratio(flat["Ri"], flat["Rbar_i"])  # irradiation displacement ratio
    flat["Ebar"] = kinematics.stretch_ratio(k, flat["ubar"])  # (R̄i^k − Ri^k)/Ri^k
    return Problem(fx, flat, shape, sc)


def check(geometry, model="general", scene=None, params=None, *, quadrature="gauss_legendre", program=None) -> None:
    """Validate a call as :func:`set_up` does, without broadcasting its parameters (cheap at any size).

    A blocked call (:mod:`lasmp.inflation.blocks`) runs this once first, so it reports a bad
    value exactly as the unblocked call would, before any block is solved — the ``program``'s
    stages too (:func:`lasmp.inflation.program.check_stages`, their doses
    :func:`~lasmp.inflation.program.check_stage_doses`), with the index the user's array has.
    """
    from lasmp.inflation.program import check_stage_doses, check_stages, parse_program

    fx = assemble.effects(resolve(model, scene), geometry, quadrature)
    params = params or {}
    check_light_doses(fx, inflation_parameters(geometry, fx.parameters, params))
    stages = parse_program(program)
    check_stages(stages, geometry, params)
    check_stage_doses(fx, geometry, params, stages)


def check_light_doses(fx: assemble.InflationEffects, p) -> None:
    """The programming light's doses at the inner surface R̄i, where it is brightest (:func:`lasmp.photochem.check_doses`).

    ``p``: the validated parameters (arrays as :func:`lasmp.params.inflation.inflation_parameters` gives them).
    """
    if fx.source.dark or not fx.photochemistry.reads_light:
        return
    light = {n: compact(p[n]) for n in (*fx.source.parameters, "Rbar_i")}
    check_law_doses(fx.photochemistry, p, fx.source.intensity(light["Rbar_i"], light), light)
