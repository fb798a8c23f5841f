"""Assemble the inflation model from a scene: the one place where options become effects.

Each scene option value maps to one effect object (lasmp.light, lasmp.photochem);
the solver only ever calls the effects' protocol methods.  A photochemistry that
does not read the light (``saturated``) switches the light effects to their null
members, so their parameters (power, sigma0, A, T) are never required.
"""

from __future__ import annotations

from dataclasses import dataclass

from lasmp import light, photochem
from lasmp.params.inflation import dimension
from lasmp.scene import Scene

#: geometry → the light source that ``light_source: central`` stands for.
CENTRAL_SOURCE = {"cylinder": "line", "ball": "point"}

PHOTOCHEMISTRY = {
    "closed_form": photochem.ClosedForm,
    "kinetics": photochem.Kinetics,
    "saturated": photochem.Saturated,
}

ATTENUATION = {
    "beer_lambert": light.BeerLambert,
    "none": light.NoAttenuation,
}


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


def effects(scene: Scene, geometry: str) -> InflationEffects:
    """The effects ``scene`` calls for on ``geometry``.

    Raises
    ------
    ValueError
        If the light source does not fit the geometry (a line source needs the
        cylinder's axis, a point source the ball's centre).
    """
    k = dimension(geometry)
    source_name = scene["light_source"]
    if source_name == "central":
        source_name = CENTRAL_SOURCE[geometry]
    if source_name == "none":
        source = light.NoSource()
    elif source_name == CENTRAL_SOURCE[geometry]:
        source = light.CentralSource(k)
    else:
        fits = [g for g, s in CENTRAL_SOURCE.items() if s == source_name]
        raise ValueError(
            f"scene option 'light_source' = {source_name!r} does not fit geometry {geometry!r} "
            f"(a {source_name} source needs the {fits[0]}); allowed for {geometry!r}: "
            f"'central', {CENTRAL_SOURCE[geometry]!r}, 'none'"
        )
    attenuation = ATTENUATION[scene["attenuation"]]()
    chem = PHOTOCHEMISTRY[scene["photochemistry"]]()
    if chem.uniform is not None:  # α does not depend on the light: no light effects
        source, attenuation = light.NoSource(), light.NoAttenuation()
    return InflationEffects(k, source, attenuation, chem)
