"""Light in the irradiated body: sources at the centre and attenuation.

The intensity at radius R̄ of the irradiation configuration is the product of a
source term and an attenuation factor (2.22, 2.46)::

    I(R̄) = source.intensity(R̄) · attenuation.factor(R̄ − R̄i)

Each effect family is a small protocol with a *null* member that supplies the
same quantities (DESIGN.md §4): ``NoSource`` gives I = 0, ``NoAttenuation``
gives a factor of 1 and a decay rate of 0.  Downstream code never asks whether
an effect is "on".

All functions are NumPy-vectorised; parameters broadcast with the radii.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import ClassVar, Protocol

import numpy as np


class LightSource(Protocol):
    """A light source at the centre of the body."""

    name: str
    parameters: tuple[str, ...]  #: parameter names the source reads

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


def sphere_area(k: int) -> float:
    """Measure of the unit sphere in k dimensions: 2π (circle, k = 2), 4π (sphere, k = 3)."""
    return 2.0 * math.pi ** (k / 2) / math.gamma(k / 2)


@dataclass(frozen=True)
class CentralSource:
    """Source at the centre of a k-dimensional body, radiating isotropically.

    ``k = 2``: infinite line source on the cylinder's axis, ``power`` = p [W/m],
    I = p / (2π R̄) (2.21–2.22).
    ``k = 3``: point source at the ball's centre, ``power`` = P [W],
    I = P / (4π R̄²) (2.45–2.46).
    One formula serves both: I = power / (|S^{k-1}| R̄^{k-1}).
    """

    k: int
    parameters: ClassVar[tuple[str, ...]] = ("power",)

    @property
    def name(self) -> str:
        return {2: "line", 3: "point"}[self.k]

    def intensity(self, Rbar, params) -> np.ndarray:
        Rbar = np.asarray(Rbar, dtype=float)
        # power/|S| first: it has the parameters' (small) shape, Rbar may have one more axis of nodes
        scale = np.asarray(params["power"], dtype=float) / sphere_area(self.k)
        return scale / Rbar if self.k == 2 else scale / Rbar ** (self.k - 1)


@dataclass(frozen=True)
class NoSource:
    """Null source: no light, I = 0 everywhere."""

    name: ClassVar[str] = "none"
    parameters: ClassVar[tuple[str, ...]] = ()

    def intensity(self, Rbar, params) -> np.ndarray:
        return np.zeros_like(np.asarray(Rbar, dtype=float))


@dataclass(frozen=True)
class BeerLambert:
    """Beer–Lambert attenuation with homogeneous extinction σ0 [1/m] (1.15, 2.3)."""

    name: ClassVar[str] = "beer_lambert"
    parameters: ClassVar[tuple[str, ...]] = ("sigma0",)

    def factor(self, depth, params) -> np.ndarray:
        return np.exp(-np.asarray(params["sigma0"], dtype=float) * np.asarray(depth, dtype=float))  # (1.15)

    def decay_rate(self, params) -> np.ndarray:
        return np.asarray(params["sigma0"], dtype=float)


@dataclass(frozen=True)
class NoAttenuation:
    """Null attenuation: the material is transparent, factor 1."""

    name: ClassVar[str] = "none"
    parameters: ClassVar[tuple[str, ...]] = ()

    def factor(self, depth, params) -> np.ndarray:
        return np.ones_like(np.asarray(depth, dtype=float))

    def decay_rate(self, params) -> np.ndarray:
        return np.asarray(0.0)


def intensity(source: LightSource, attenuation: Attenuation, Rbar, Rbar_i, params, depth=None) -> np.ndarray:
    """Intensity [W/m²] at radius ``Rbar`` of a body whose irradiated inner surface is ``Rbar_i``.

    ``depth`` = Rbar − Rbar_i [m] may be given where the caller has it already (the
    quadrature's nodes are placed in depth): one subtraction fewer per node.
    """
    Rbar = np.asarray(Rbar, dtype=float)
    depth = Rbar - Rbar_i if depth is None else depth
    return source.intensity(Rbar, params) * attenuation.factor(depth, params)
