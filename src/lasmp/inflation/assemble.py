"""Assemble the inflation model from a scene: the one place where options become submodels.

Each scene option value names one member of its effect family's registry
(:data:`lasmp.light.SOURCES`, :data:`lasmp.light.ATTENUATIONS`,
:data:`lasmp.photochem.LAWS`); the solver only ever calls the effects' protocol methods.
Two rules make the null members reach all the way down:

* no light (``light_source: none``): a law that reads the light becomes the null
  photochemistry (:class:`lasmp.photochem.NoPhotochemistry`, α ≡ 0) — the dark scene reads
  no light or chemistry parameter, builds no quadrature and evaluates no α;
* a law that does not read the light (``saturated``, ``none``: α uniform through the wall)
  switches the light effects to their null members, so their parameters (power, sigma0, A,
  T) are never required, and the second network is integrated in closed form.

(A law that does not read the light keeps its α in the dark: ``saturated`` states α = 1
whatever the light, as before.)

The numerics are submodels chosen here too: the second network's integrator
(:mod:`lasmp.inflation.second_network`: closed form where α is uniform, else the quadrature
the ``quadrature=`` keyword names) and the solver that uses it (:data:`METHODS`).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from lasmp import light, photochem
from lasmp.geometries import GEOMETRIES
from lasmp.inflation import naive, root_search, second_network
from lasmp.params.checks import check_choice
from lasmp.params.inflation import dimension
from lasmp.scene import Scene


@dataclass(frozen=True)
class Method:
    """One value of the ``quadrature=`` keyword.

    Attributes
    ----------
    integrator : type or None
        The second network's integrator where α varies with depth (a
        :class:`~lasmp.inflation.second_network.SecondNetwork`); None for a method that
        integrates both networks itself.
    solver : callable
        ``solver(prob, rtol, maxiter) -> TemporaryRadiusResult``.
    """

    integrator: type | None
    solver: Callable


#: ``quadrature=`` → Method (the first is the default)
METHODS = {
    "gauss_legendre": Method(second_network.GaussLegendre, root_search.solve),
    "tanhsinh": Method(second_network.TanhSinh, root_search.solve),
    # the naive baseline: scipy quad of both networks' r-form integrands inside brentq, per point
    "quad": Method(None, naive.solve),
}


@dataclass(frozen=True)
class InflationEffects:
    """The effects one inflation computation is built from, and the numerics that use them.

    Attributes
    ----------
    k : int
        Dimension (2 cylinder, 3 ball).
    source, attenuation, photochemistry
        The effects (protocols of :mod:`lasmp.light`, :mod:`lasmp.photochem`).
    second_network : type or None
        The second network's integrator (None: the solver integrates itself).
    solver : callable
        ``solver(prob, rtol, maxiter)``: the root search (:data:`METHODS`).
    """

    k: int
    source: light.LightSource
    attenuation: light.Attenuation
    photochemistry: photochem.Photochemistry
    second_network: type | None = second_network.GaussLegendre
    solver: Callable = root_search.solve

    @property
    def parameters(self) -> tuple[str, ...]:
        """Parameter names the active effects read (the mechanics' come on top)."""
        names = self.source.parameters + self.attenuation.parameters + self.photochemistry.parameters
        return tuple(dict.fromkeys(names))


def light_source(scene: Scene, geometry: str) -> light.LightSource:
    """The source ``scene`` names, built for ``geometry``.

    Raises
    ------
    ValueError
        If the light source does not fit the geometry (a line source needs the
        cylinder's axis, a point source the ball's centre).
    """
    g = GEOMETRIES[geometry]
    option = light.SOURCES[scene["light_source"]]
    if not option.fits(g):
        fitting = [name for name in light.SOURCES if light.SOURCES[name].fits(g)]
        raise ValueError(
            f"scene option 'light_source' = {option.name!r} does not fit geometry {geometry!r} "
            f"(a {option.name} source needs the {' or the '.join(option.geometries)}); allowed for {geometry!r}: "
            f"{', '.join(repr(n) for n in fitting)}"
        )
    return option.build(g)


def integrator(chem: photochem.Photochemistry, method: Method) -> type | None:
    """The second network's integrator: closed form where α is uniform, else the method's quadrature."""
    if method.integrator is None:  # the method integrates both networks itself
        return None
    return method.integrator if chem.reads_light else second_network.Uniform


def effects(scene: Scene, geometry: str, quadrature: str = "gauss_legendre") -> InflationEffects:
    """The effects ``scene`` calls for on ``geometry``, and the numerics of ``quadrature``.

    See :func:`light_source` for the errors.
    """
    k = dimension(geometry)
    source = light_source(scene, geometry)
    attenuation = light.ATTENUATIONS[scene["attenuation"]]()
    chem = photochem.LAWS[scene["photochemistry"]]()
    if source.dark and chem.reads_light:  # no light, no light-made network: α ≡ 0
        chem = photochem.NoPhotochemistry()
    if not chem.reads_light:  # α uniform through the wall: no light effects
        source, attenuation = light.NoSource(), light.NoAttenuation()
    method = METHODS[check_choice("quadrature", quadrature, METHODS)]
    return InflationEffects(k, source, attenuation, chem, integrator(chem, method), method.solver)
