"""Light in the irradiated body: sources and attenuation, two effect families.

The intensity at radius R̄ of the irradiation configuration is the product of a
source term and an attenuation factor (2.22, 2.46)::

    I(R̄) = source.intensity(R̄) · attenuation.factor(R̄ − R̄i)

Each effect family is a small protocol with a *null* member that supplies the
same quantities (docs/architecture.md, "Effects"): ``NoSource`` gives I = 0,
``NoAttenuation`` gives a factor of 1 and a decay rate of 0.  Downstream code
never asks whether an effect is "on"; only the assembly of a model
(:func:`lasmp.inflation.assemble.effects`) reads a source's ``dark`` to put the null
photochemistry in place of a law that would see no light.

The members are registered by name — the values of the scene options
``light_source`` (:data:`SOURCES`) and ``attenuation`` (:data:`ATTENUATIONS`) — in
this package's modules (:mod:`~lasmp.light.sources`, :mod:`~lasmp.light.attenuation`,
:mod:`~lasmp.light.coupled`: the extinction coupled to α, 1.24, whose ``couples`` tells the
solvers to integrate light and chemistry together); a new member is a new module here.  All functions are NumPy-vectorised; parameters
broadcast with the radii.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Protocol

import numpy as np

from lasmp.registry import Registry


class LightSource(Protocol):
    """A light source at the centre of the body."""

    name: str
    parameters: tuple[str, ...]  #: parameter names the source reads
    dark: bool  #: True for the null source (I ≡ 0): no light reaches the material

    def intensity(self, Rbar, params) -> np.ndarray:
        """Unattenuated intensity [W/m²] at radius ``Rbar`` [m]."""


class Attenuation(Protocol):
    """Attenuation of light along the radius inside the material."""

    name: str
    parameters: tuple[str, ...]

    def factor(self, depth, params) -> np.ndarray:
        """Fraction of the surface intensity left at ``depth`` = R̄ − R̄i [m]."""

    def decay_rate(self, params) -> np.ndarray:
        """Rate [1/m] of the exponential decay (0 if none): sets the boundary layer width."""


@dataclass(frozen=True)
class SourceOption:
    """A value of the scene option ``light_source``: which source it builds on a geometry.

    Attributes
    ----------
    name : str
        The option value (``"line"``).
    build : callable
        ``build(geometry) -> LightSource`` for a :class:`lasmp.geometries.Geometry`.
    geometries : tuple of str
        Geometries it fits (``()``: every one).
    """

    name: str
    build: Callable
    geometries: tuple[str, ...] = ()

    def fits(self, geometry) -> bool:
        return not self.geometries or geometry.name in self.geometries


#: scene option ``light_source``: value → SourceOption
SOURCES: Registry[SourceOption] = Registry("light_source", package="lasmp.light",
                                           order=("central", "line", "point", "none"))
#: scene option ``attenuation``: value → Attenuation class
ATTENUATIONS: Registry = Registry("attenuation", package="lasmp.light", order=("beer_lambert", "none"))


def sphere_area(k: int) -> float:
    """Measure of the unit sphere in k dimensions: 2π (circle, k = 2), 4π (sphere, k = 3)."""
    return 2.0 * math.pi ** (k / 2) / math.gamma(k / 2)


def intensity(source: LightSource, attenuation: Attenuation, Rbar, Rbar_i, params, depth=None) -> np.ndarray:
    """Intensity [W/m²] at radius ``Rbar`` of a body whose irradiated inner surface is ``Rbar_i``.

    ``depth`` = Rbar − Rbar_i [m] may be given where the caller has it already (the
    quadrature's nodes are placed in depth): one subtraction fewer per node.
    """
    Rbar = np.asarray(Rbar, dtype=float)
    depth = Rbar - Rbar_i if depth is None else depth
    return source.intensity(Rbar, params) * attenuation.factor(depth, params)


# the members, re-exported (they register themselves)
from lasmp.light.attenuation import BeerLambert, NoAttenuation  # noqa: E402
from lasmp.light.sources import CentralSource, NoSource  # noqa: E402

__all__ = ["ATTENUATIONS", "Attenuation", "BeerLambert", "CentralSource", "LightSource", "NoAttenuation",
           "NoSource", "SOURCES", "SourceOption", "intensity", "sphere_area"]
