"""The null photochemistry: no light-made network, α ≡ 0 (what the dark scene assembles to)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from lasmp.photochem import LAWS


@LAWS.register
@dataclass(frozen=True)
class NoPhotochemistry:
    """α = 0 everywhere: the second network never forms (the body springs back to Ri).

    The scene selects it as ``photochemistry: none``; assembly also puts it in place of any law
    that reads the light when there is no light (``light_source: none``,
    :func:`lasmp.inflation.assemble.effects`).  It reads no parameters.
    """

    name: ClassVar[str] = "none"
    parameters: ClassVar[tuple[str, ...]] = ()
    reads_light: ClassVar[bool] = False
    uniform: ClassVar[float | None] = 0.0
    tail_weight: ClassVar[float] = 0.0  # α uniform: no layer, nothing cut

    def extent(self, intensity, params):
        return np.zeros_like(np.asarray(intensity, dtype=float))

    def exposures(self, params):
        return []
