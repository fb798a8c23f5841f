"""Light sources at the centre of a hollow body: the line and point sources, and the dark null member."""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from lasmp.light import SOURCES, SourceOption, sphere_area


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
    dark: ClassVar[bool] = False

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
    """Null source: no light, I = 0 everywhere (the dark scene)."""

    name: ClassVar[str] = "none"
    parameters: ClassVar[tuple[str, ...]] = ()
    dark: ClassVar[bool] = True

    def intensity(self, Rbar, params) -> np.ndarray:
        return np.zeros_like(np.asarray(Rbar, dtype=float))


def _central(geometry):
    """The geometry's own source (``Geometry.central_source``): line on the cylinder, point in the ball."""
    return SOURCES[geometry.central_source].build(geometry)


SOURCES.register(SourceOption("central", _central))
SOURCES.register(SourceOption("line", lambda geometry: CentralSource(2), ("cylinder",)))
SOURCES.register(SourceOption("point", lambda geometry: CentralSource(3), ("ball",)))
SOURCES.register(SourceOption("none", lambda geometry: NoSource()))
