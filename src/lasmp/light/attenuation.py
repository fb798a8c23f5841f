"""Attenuation through the wall: Beer–Lambert with homogeneous extinction, and the transparent null member."""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from lasmp.light import ATTENUATIONS


@ATTENUATIONS.register
@dataclass(frozen=True)
class BeerLambert:
    """Beer–Lambert attenuation with homogeneous extinction σ0 [1/m] (1.15, 2.3)."""

    name: ClassVar[str] = "beer_lambert"
    parameters: ClassVar[tuple[str, ...]] = ("sigma0",)
    couples: ClassVar[bool] = False  #: σ does not depend on α (the coupled member: lasmp.light.coupled)

    def factor(self, depth, params) -> np.ndarray:
        return np.exp(-np.asarray(params["sigma0"], dtype=float) * np.asarray(depth, dtype=float))  # (1.15)

    def decay_rate(self, params) -> np.ndarray:
        return np.asarray(params["sigma0"], dtype=float)


@ATTENUATIONS.register
@dataclass(frozen=True)
class NoAttenuation:
    """Null attenuation: the material is transparent, factor 1."""

    name: ClassVar[str] = "none"
    parameters: ClassVar[tuple[str, ...]] = ()
    couples: ClassVar[bool] = False

    def factor(self, depth, params) -> np.ndarray:
        return np.ones_like(np.asarray(depth, dtype=float))

    def decay_rate(self, params) -> np.ndarray:
        return np.asarray(0.0)
