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
``uniform``      an optically thin sample (§2.2): α = α0 given directly (parameter ``alpha0``).
``none``         the null member: α ≡ 0, no second network (also what a law that reads
                 the light becomes in the dark scene, ``light_source: none``).

Every member (:class:`Photochemistry`) answers ``extent(I, params)`` — α at intensity I
[W/m²] — and ``exposures(params)`` — the products "rate constant × time" [m²/W] (A·T,
B·T …): α changes where exposure · I ≈ 1, which tells the quadrature where the boundary
layer sits.  ``reads_light`` says whether α depends on the light at all; a law that does
not (saturated, uniform, none) has the same α at every depth, so the inflation solver uses the
closed form, switches the light's effects to their null members and never asks for their
parameters.  ``uniform`` is the number α is everywhere where the law fixes it without
parameters (saturated 1.0, none 0.0), else None.

The formulas the laws share (:func:`closed_form_extent`, :func:`kinetics_step`,
:class:`Phase`, :func:`rate_constants`) are in :mod:`lasmp.photochem.formulas`.  A new law
is a new module here that registers its class with ``@LAWS.register`` (and declares any
new parameter with :func:`lasmp.params.vocabulary.declare`).
"""

from __future__ import annotations

from typing import Protocol

import numpy as np

from lasmp.registry import Registry


class Photochemistry(Protocol):
    """A law for the extent α of the second network.

    Attributes
    ----------
    name : str
        The scene's ``photochemistry`` value.
    parameters : tuple of str
        Parameter names the law reads (declared in :mod:`lasmp.params.vocabulary`).
    reads_light : bool
        False if α does not depend on the intensity: then α is uniform through the wall.
    uniform : float or None
        α where the law fixes it to one number without parameters, else None.
    """

    name: str
    parameters: tuple[str, ...]
    reads_light: bool
    uniform: float | None

    def extent(self, intensity, params) -> np.ndarray:
        """α [-] at intensity ``intensity`` [W/m²] (shape: ``intensity`` broadcast with the parameters)."""

    def exposures(self, params) -> list[np.ndarray]:
        """Rate constant × time [m²/W] of each process that sets a boundary layer (none if α is uniform)."""


#: scene option ``photochemistry``: value → law class
LAWS: Registry = Registry("photochemistry", package="lasmp.photochem", order=("closed_form", "kinetics", "saturated"))

# the members and shared formulas, re-exported (the members register themselves)
from lasmp.photochem.formulas import (  # noqa: E402
    REGIMES,
    Phase,
    cleaved_fraction_left,
    closed_form_extent,
    default_schedule,
    kinetics_extent,
    kinetics_step,
    rate_constants,
    stage_extent,
)
from lasmp.photochem.closed_form import ClosedForm  # noqa: E402
from lasmp.photochem.kinetics import Kinetics  # noqa: E402
from lasmp.photochem.none import NoPhotochemistry  # noqa: E402
from lasmp.photochem.saturated import Saturated  # noqa: E402

__all__ = ["ClosedForm", "Kinetics", "LAWS", "NoPhotochemistry", "Phase", "Photochemistry", "REGIMES", "Saturated",
           "cleaved_fraction_left", "closed_form_extent", "default_schedule", "kinetics_extent", "kinetics_step",
           "rate_constants", "stage_extent"]
