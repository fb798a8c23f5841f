"""The face source: a parallel beam of surface intensity I0 falling on one face of a strip.

The light of the strip (:mod:`lasmp.strip`): a plane wave normal to the irradiated face, so
the unattenuated intensity is I0 at every depth (no geometric spreading, unlike the line and
point sources of the hollow bodies); the attenuation (Beer–Lambert, 1.15) acts on the depth
below the face.  It fits the strip only, and is what ``light_source: central`` means there
(:data:`lasmp.geometries.GEOMETRIES`).  The parameter ``I0`` [W/m²] is declared in
:mod:`lasmp.params.vocabulary`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from lasmp.light import SOURCES, SourceOption


@dataclass(frozen=True)
class FaceSource:
    """A parallel beam of intensity ``I0`` [W/m²] on the irradiated face: I = I0 at every depth."""

    name: ClassVar[str] = "face"
    parameters: ClassVar[tuple[str, ...]] = ("I0",)
    dark: ClassVar[bool] = False

    def intensity(self, depth, params) -> np.ndarray:
        """I0 [W/m²], broadcast with ``depth`` (the depth below the face [m]: the beam does not spread)."""
        I0 = np.asarray(params["I0"], dtype=float)
        return np.broadcast_to(I0, np.broadcast_shapes(I0.shape, np.shape(depth))).copy()


SOURCES.register(SourceOption("face", lambda geometry: FaceSource(), ("strip",)))
