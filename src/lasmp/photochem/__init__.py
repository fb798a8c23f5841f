"""Extent α of the light-made (second) network: the photochemistry effect family.

Members of one protocol (docs/architecture.md, "Effects"), the values of the scene's
``photochemistry`` option, each in its own module of this package and registered in
:data:`LAWS`:

``closed_form``  formation at constant intensity for a time T:
                 α = A I T / (1 + A I T)  (2.5, 2.23, 2.47).
``kinetics``     the rate law (1.22) dα/dt = A I (1 − α)² − B I α, α(0) = 0 (1.20),
                 integrated over an irradiation history (a list of :class:`Phase`).
                 A later phase in the cleavage regime (1.18b) undoes the network.
``saturated``    α = 1 everywhere (the thesis's "simple" solution).

Every member answers ``extent(I, params)`` and ``exposures(params)`` — the
products "rate constant × time" [m²/W] (A·T, B·T …): α changes where
exposure · I ≈ 1, which tells the quadrature where the boundary layer sits.
``uniform`` is the constant value of α when it does not depend on the light
(``1.0`` for saturated, ``None`` otherwise); the solver then uses the closed form.

The formulas the laws share (:func:`closed_form_extent`, :func:`kinetics_step`,
:class:`Phase`, :func:`rate_constants`) are in :mod:`lasmp.photochem.formulas`.
"""

from __future__ import annotations

from typing import Protocol

import numpy as np

from lasmp.registry import Registry


class Photochemistry(Protocol):
    name: str
    parameters: tuple[str, ...]
    uniform: float | None

    def extent(self, intensity, params) -> np.ndarray: ...

    def exposures(self, params) -> list[np.ndarray]: ...


#: scene option ``photochemistry``: value → law class
LAWS: Registry = Registry("photochemistry", package="lasmp.photochem", order=("closed_form", "kinetics", "saturated"))

# the members and shared formulas, re-exported (the members register themselves)
from lasmp.photochem.formulas import (  # noqa: E402
    REGIMES,
    Phase,
    closed_form_extent,
    default_schedule,
    kinetics_extent,
    kinetics_step,
    rate_constants,
)
from lasmp.photochem.closed_form import ClosedForm  # noqa: E402
from lasmp.photochem.kinetics import Kinetics  # noqa: E402
from lasmp.photochem.saturated import Saturated  # noqa: E402

__all__ = ["ClosedForm", "Kinetics", "LAWS", "Phase", "Photochemistry", "REGIMES", "Saturated",
           "closed_form_extent", "default_schedule", "kinetics_extent", "kinetics_step", "rate_constants"]
