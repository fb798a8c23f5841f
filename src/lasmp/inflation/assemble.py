"""Assemble the inflation model from a scene: the one place where options become effects.

Each scene option value names one member of its effect family's registry
(:data:`lasmp.light.SOURCES`, :data:`lasmp.light.ATTENUATIONS`,
:data:`lasmp.photochem.LAWS`); the solver only ever calls the effects' protocol methods.
A photochemistry that does not read the light (``saturated``) switches the light effects
to their null members, so their parameters (power, sigma0, A, T) are never required.
"""

from __future__ import annotations

from dataclasses import dataclass

from lasmp import light, photochem
from lasmp.geometries import GEOMETRIES
from lasmp.params.inflation import dimension
from lasmp.scene import Scene


@dataclass(frozen=True)
class InflationEffects:
    """The effects one inflation computation is built from."""

    k: int
    source: light.LightSource
    attenuation: light.Attenuation
    photochemistry: photochem.Photochemistry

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


def effects(scene: Scene, geometry: str) -> InflationEffects:
    """The effects ``scene`` calls for on ``geometry`` (see :func:`light_source` for the errors)."""
    k = dimension(geometry)
    source = light_source(scene, geometry)
    attenuation = light.ATTENUATIONS[scene["attenuation"]]()
    chem = photochem.LAWS[scene["photochemistry"]]()
    if chem.uniform is not None:  # α does not depend on the light: no light effects
        source, attenuation = light.NoSource(), light.NoAttenuation()
    return InflationEffects(k, source, attenuation, chem)
