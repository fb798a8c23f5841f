"""The kinetics (1.22) with formation and cleavage over an irradiation schedule."""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from lasmp.photochem import LAWS
from lasmp.photochem.formulas import Phase, default_schedule, kinetics_extent


@LAWS.register
@dataclass(frozen=True)
class Kinetics:
    """The kinetics (1.22) with formation and cleavage over an irradiation ``schedule``.

    Parameters read: ``A``, ``B`` (default 0) and ``schedule`` (default: one
    formation phase of length ``T``).
    """

    name: ClassVar[str] = "kinetics"
    parameters: ClassVar[tuple[str, ...]] = ("A", "B", "schedule", "T")
    reads_light: ClassVar[bool] = True
    uniform: ClassVar[float | None] = None
    tail_weight: ClassVar[float] = 3.0  # α ≥ d_A e^{−(2 d_A + d_B)}: (1 − α)² ≥ 1 − 2α in (1.22)

    @staticmethod
    def schedule(params) -> list[Phase]:
        given = params.get("schedule")
        return Phase.schedule(given) if given is not None else default_schedule(params["T"])

    def extent(self, intensity, params):
        return kinetics_extent(intensity, self.schedule(params), params["A"], params["B"])

    def exposures(self, params):
        schedule = self.schedule(params)
        formation = sum(p.scale * p.duration for p in schedule if p.regime != "cleavage")
        cleavage = sum(p.scale * p.duration for p in schedule if p.regime != "formation")
        return [np.asarray(params["A"] * formation, dtype=float), np.asarray(params["B"] * cleavage, dtype=float)]
