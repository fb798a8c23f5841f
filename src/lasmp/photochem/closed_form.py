"""Formation at constant intensity for the irradiation time T, in closed form (2.5)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from lasmp.photochem import LAWS
from lasmp.photochem.formulas import closed_form_extent


@LAWS.register
@dataclass(frozen=True)
class ClosedForm:
    """Formation at constant intensity for the irradiation time T (2.5)."""

    name: ClassVar[str] = "closed_form"
    parameters: ClassVar[tuple[str, ...]] = ("A", "T")
    reads_light: ClassVar[bool] = True
    uniform: ClassVar[float | None] = None
    tail_weight: ClassVar[float] = 1.0  # α = d/(1 + d) ≥ d e^{−d}

    def extent(self, intensity, params):
        return closed_form_extent(params["A"], intensity, params["T"])

    def exposures(self, params):
        return [np.asarray(params["A"] * params["T"], dtype=float)]
