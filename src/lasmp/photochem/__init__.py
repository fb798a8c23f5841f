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

from collections.abc import Mapping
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
    tail_weight : float
        c of :func:`lasmp.inflation.quadrature.layer_cutoff`'s bound, α ≥ d e^{−Λ} with d the forming
        dose and Λ ≤ c e^{x0 − x} beyond the farthest layer centre x0 (the weighted doses acting):
        what bounds the α a quadrature leaves past its cut-off (0 for a law that reads no light).
    """

    name: str
    parameters: tuple[str, ...]
    reads_light: bool
    uniform: float | None
    tail_weight: float

    def extent(self, intensity, params) -> np.ndarray:
        """α [-] at intensity ``intensity`` [W/m²] (shape: ``intensity`` broadcast with the parameters)."""

    def exposures(self, params) -> list[np.ndarray]:
        """Rate constant × time [m²/W] of each process that sets a boundary layer (none if α is uniform)."""


def tail_weight(law) -> float:
    """The law's ``tail_weight`` (:class:`lasmp.photochem.Photochemistry`), or a TypeError naming what a law must declare."""
    weight = getattr(law, "tail_weight", None)
    if weight is None:
        raise TypeError(f"the photochemistry law {law.name!r} declares no tail_weight, which bounds the alpha the "
                        "quadrature leaves past its cut-off (lasmp.photochem.Photochemistry; "
                        "docs/architecture.md, 'A new photochemistry law')")
    return float(weight)


#: a dose (rate constant × time × intensity) beyond which α of (2.5) is 1 to double precision
SATURATING_DOSE = 1e17

#: the largest dose a call may ask for: far beyond saturation, far below overflow (the time
#: integrators of the current light and the coupled extinction scale a dose by further factors,
#: and a dose of 1e306 overflowed there although it is finite)
MAX_DOSE = 1e100

#: what a large dose of the cleaving light does, for :func:`check_doses`' message on a recovery light
CLEAVING_LIMIT = "the light leaves the fraction exp(−dose) of every network, 0 to double precision from a dose of 750 on"


def check_doses(what: str, exposures, intensity, named: Mapping,
                limit: str = f"α is 1 to double precision from a dose of {SATURATING_DOSE:.0e} on; "
                             f"photochemistry: saturated is that limit") -> None:
    """Refuse an absurd photo-dose: each exposure × ``intensity`` must be at most :data:`MAX_DOSE`.

    ``intensity`` [W/m²] is the light at the lit surface, where it is largest (every source and
    attenuation decreases into the body), so a dose allowed there is allowed at every depth.  The
    check runs on the arrays as given (:func:`lasmp.params.checks.compact`), element by element only
    where the product of the largest exposure and the largest intensity exceeds the limit.

    Parameters
    ----------
    what : str
        Whose doses, for the message ("the closed_form law", "the recovery light").
    exposures : list of array_like
        Rate constant × time [m²/W] of each process (a law's ``exposures``).
    intensity : array_like
        Intensity at the lit surface [W/m²], broadcastable with the exposures.
    named : mapping
        Name → value of the parameters the exposures and the intensity come from (for the message).
    limit : str
        What a large dose does (for the message).

    Raises
    ------
    ValueError
        Naming the point (its index in the broadcast parameters), the parameters' values there,
        and what is allowed.  Unchecked, an overflowing dose made α = inf/inf = NaN, and a point whose
        network is NaN looked like one with no network (ri = Ri, status 0).
    """
    from lasmp.params.checks import compact

    I0 = compact(np.asarray(intensity, dtype=float))
    with np.errstate(over="ignore", invalid="ignore"):
        for exposure in exposures:
            exposure = compact(np.asarray(exposure, dtype=float))
            if not exposure.size or not I0.size or np.max(exposure) * np.max(I0) <= MAX_DOSE:
                continue
            dose = exposure * I0
            bad = ~(dose <= MAX_DOSE)
            if not bad.any():
                continue
            at = np.unravel_index(int(np.argmax(bad)), dose.shape)
            values = ", ".join(f"{n} = {_value_at(v, at):.6g}" for n, v in named.items()
                               if np.ndim(v) == dose.ndim)
            where = f" at index {tuple(int(i) for i in at)}" if dose.ndim else ""
            raise ValueError(f"the photo-dose (rate constant × time × intensity at the lit surface) of {what} "
                             f"is {float(dose[at]):.3g}{where} ({values}): at most {MAX_DOSE:.0e} is allowed ({limit})")


def _value_at(value, at) -> float:
    """``value`` (an array as given, broadcastable to the dose's shape) at the dose's index ``at``."""
    value = np.asarray(value, dtype=float)
    return float(value[tuple(i if n > 1 else 0 for i, n in zip(at, value.shape))])


def check_law_doses(law: Photochemistry, params: Mapping, intensity, light: Mapping) -> None:
    """:func:`check_doses` of ``law``'s exposures at ``params``; ``light``: the intensity's parameters."""
    from lasmp.params.checks import compact

    small = {n: compact(v) if isinstance(v, np.ndarray) else v for n, v in params.items()}
    named = {n: small[n] for n in law.parameters if isinstance(small.get(n), np.ndarray)}
    with np.errstate(over="ignore"):  # (an exposure A·T that overflows is what check_doses reports)
        exposures = law.exposures(small)
    check_doses(f"the {law.name} law", exposures, intensity, {**named, **light})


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
    stage_free,
)
from lasmp.photochem.closed_form import ClosedForm  # noqa: E402
from lasmp.photochem.kinetics import Kinetics  # noqa: E402
from lasmp.photochem.none import NoPhotochemistry  # noqa: E402
from lasmp.photochem.saturated import Saturated  # noqa: E402

__all__ = ["ClosedForm", "Kinetics", "LAWS", "NoPhotochemistry", "Phase", "Photochemistry", "REGIMES", "Saturated",
           "check_doses", "check_law_doses", "cleaved_fraction_left", "closed_form_extent", "default_schedule", "kinetics_extent", "kinetics_step",
           "rate_constants", "stage_extent", "stage_free"]
