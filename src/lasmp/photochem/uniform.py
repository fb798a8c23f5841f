"""An optically thin sample: the extent α = α0 of the second network given directly, uniform.

If the sample is optically thin, the light's intensity, and with it α, is the same throughout
the sample (thesis §2.2, after Sodhi and Rao 2010).  This law takes that uniform extent as a
parameter, ``alpha0`` ∈ [0, 1] — the outcome of the irradiation, not derived from the light —
so the scene ``photochemistry: uniform`` reads neither the light nor the chemistry's rate
constants, and the inflation solver integrates the second network in closed form (α0 = 1 is
the thesis's "simple" solution, α0 = 0 no second network).  Unless given, α0 = 0.5: the thesis
gives the thin sample no value, and 0.5 lies half-way between those two ends.

This module is the whole law: it declares its parameter in the vocabulary and registers the
law; the scene, the solvers and the pipeline's sweeps find both from there.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from lasmp.params.vocabulary import MATERIAL, Parameter, declare
from lasmp.photochem import LAWS

declare(Parameter("alpha0", "1", "extent of the second network, uniform through an optically thin sample",
                  r"$\alpha_0$", family="photochemistry", default=0.5, lower=0.0, upper=1.0,
                  cases=MATERIAL))  # (the strip too: known everywhere, read where the scene's law is uniform)


@LAWS.register
@dataclass(frozen=True)
class Uniform:
    """α = α0 everywhere, whatever the light (an optically thin sample; ``alpha0`` [-] read)."""

    name: ClassVar[str] = "uniform"
    parameters: ClassVar[tuple[str, ...]] = ("alpha0",)
    reads_light: ClassVar[bool] = False
    uniform: ClassVar[float | None] = None  # uniform, but a parameter rather than one number
    tail_weight: ClassVar[float] = 0.0  # α uniform: no layer, nothing cut

    def extent(self, intensity, params):
        alpha0 = np.asarray(params["alpha0"], dtype=float)
        return np.broadcast_to(alpha0, np.broadcast_shapes(np.shape(intensity), alpha0.shape)).copy()

    def exposures(self, params):
        return []
