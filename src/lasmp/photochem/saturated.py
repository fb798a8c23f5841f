"""The second network fully formed everywhere, α = 1: the thesis's "simple" solution."""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from lasmp.photochem import LAWS


@LAWS.register
@dataclass(frozen=True)
class Saturated:
    """α = 1 everywhere, whatever the light (the "simple" solution)."""

    name: ClassVar[str] = "saturated"
    parameters: ClassVar[tuple[str, ...]] = ()
    reads_light: ClassVar[bool] = False
    uniform: ClassVar[float | None] = 1.0
    tail_weight: ClassVar[float] = 0.0  # α uniform: no layer, nothing cut

    def extent(self, intensity, params):
        return np.ones_like(np.asarray(intensity, dtype=float))

    def exposures(self, params):
        return []
