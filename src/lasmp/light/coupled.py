"""Extinction coupled to the extent α (1.14, 1.24): the scene's ``attenuation: coupled``.

Long et al.'s extinction field (1.21) with the chromophores' conservation (1.17, 1.19) is linear
in α (1.24):

    σ(α) = (ε_B/2 − ε_UB) C0 α + C0 ε_UB + A_matrix = σ_u + a α,

σ_u = C0 ε_UB + A_matrix the extinction of the unreacted material, a = (ε_B/2 − ε_UB) C0 what
bonding changes (a < 0: the material bleaches as it reacts, a > 0: it darkens), and the light
obeys the inhomogeneous Beer–Lambert law (1.14) I(x, t) = I0 exp(−∫_0^x σ(α(ξ, t)) dξ): α and
the light evolve together.  With ε_B = 2 ε_UB (2.2c) a = 0 and σ is the homogeneous σ0 of (2.3).

Parameters (SI, declared here): ``eps_B``, ``eps_UB`` [m²/mol] (Napierian molar absorptivities
of bonded pairs and of unbonded chromophores), ``C0`` [mol/m³], ``A_matrix`` [1/m].  Defaults:
C0 = 100 mol/m³ (0.1 M), ε_UB = 40 m²/mol, A_matrix = 1000 1/m, so σ(0) = 5000 1/m, the
thesis's σ0 (Table 2.1); ε_B = 20 m²/mol: a bonded pair absorbs a quarter of what its two
unbonded chromophores did (a photo-bleaching material, as cinnamate dimerisation is at the
forming wavelength), σ(1) = 2000 1/m.  All are ≥ 0, so σ(α) ≥ 0 for α ∈ [0, 1].

The member's ``factor`` is the light *before* any bond forms (σ = σ_u): the solvers that couple
(:mod:`lasmp.inflation.coupled`) integrate the rest.  Along a ray the coupled problem reduces,
by a change of variables from time to fluence, to one ordinary differential equation per ray
(derivation in :mod:`lasmp.inflation.coupled`); its right-hand sides are here, as functions of
the dose, α and σ only — geometry-agnostic, for any body lit along a ray:
:func:`formation_log_fluence_slope`, :func:`cleavage_log_fluence_slope`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from lasmp.light import ATTENUATIONS
from lasmp.params.vocabulary import INFLATION, Parameter, declare

for _p in (
    Parameter("eps_B", "m2 mol-1", "molar absorptivity of bonded chromophore pairs (Napierian)", r"$\epsilon_B$",
              family="attenuation", default=20.0, lower=0.0, cases=INFLATION),
    Parameter("eps_UB", "m2 mol-1", "molar absorptivity of unbonded chromophores (Napierian)", r"$\epsilon_{UB}$",
              family="attenuation", default=40.0, lower=0.0, cases=INFLATION),
    Parameter("C0", "mol m-3", "concentration of unbonded chromophores before irradiation", r"$C_0$",
              family="attenuation", default=100.0, lower=0.0, cases=INFLATION),
    Parameter("A_matrix", "m-1", "absorption of the polymer matrix", r"$A_\mathrm{matrix}$",
              family="attenuation", default=1000.0, lower=0.0, cases=INFLATION),
):
    declare(_p)
del _p


def coefficients(params):
    """(σ_u, a) [1/m] of σ(α) = σ_u + a α (1.24) from ``eps_B, eps_UB, C0, A_matrix``.

    Raises
    ------
    ValueError
        If σ(α) < 0 for some α ∈ [0, 1] (naming the parameters and σ(0), σ(1)).
    """
    eps_B, eps_UB, C0, A_matrix = (np.asarray(params[n], dtype=float) for n in ("eps_B", "eps_UB", "C0", "A_matrix"))
    sigma_u = C0 * eps_UB + A_matrix
    a = (eps_B / 2 - eps_UB) * C0
    low = np.minimum(sigma_u, sigma_u + a)
    if np.any(low < 0):
        i = np.unravel_index(np.argmin(low), np.shape(low))
        raise ValueError(f"parameters eps_B, eps_UB, C0, A_matrix give an extinction sigma = {float(low[i]):.6g} 1/m "
                         f"< 0 (sigma(0) = {float(np.broadcast_to(sigma_u, low.shape)[i]):.6g}, sigma(1) = "
                         f"{float(np.broadcast_to(sigma_u + a, low.shape)[i]):.6g} 1/m): (1.24) must be >= 0 for "
                         "alpha in [0, 1]")
    return sigma_u, a


def extinction(alpha, sigma_u, a):
    """σ(α) = σ_u + a α [1/m] (1.24)."""
    return sigma_u + a * np.asarray(alpha, dtype=float)


def _log1p_over(x, d):
    """ln(1 + x)/d for x = f0 d ≥ 0 (→ f0 as d → 0), without 0/0."""
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(x > 1e-8, np.log1p(x) / np.where(d > 0, d, 1.0), (x / np.where(d > 0, d, 1.0)) * (1 - x / 2))


def formation_log_fluence_slope(dose, free, sigma_u, a):
    """d(ln Q)/dx along a ray while a stage forms bonds (1.14, 1.22, 1.24; :mod:`lasmp.inflation.coupled`).

    ``dose`` = A S Q (S the unattenuated intensity, Q = ∫ J dt the fluence of the attenuation
    factor J), ``free`` = f0 the unbonded fraction the stage starts from (σ then runs from
    σ(1 − f0) at dose 0 to σ(1) fully bonded)::

        d ln Q/dx = −(σ_u + a) + a ln(1 + f0 d)/d.
    """
    dose = np.asarray(dose, dtype=float)
    free = np.asarray(free, dtype=float)
    ratio = np.where(dose > 0, _log1p_over(free * dose, dose), free)
    return -(sigma_u + a) + a * ratio


def cleavage_log_fluence_slope(dose, alpha0, sigma_u, a):
    """d(ln Q)/dx along a ray while bonds are cleaved (1.14, 1.22 with Φ_UB = 0, 1.24).

    ``dose`` = B S Q, ``alpha0`` the bonded fraction before the light (every network alike
    keeps exp(−dose) of it)::

        d ln Q/dx = −σ_u − a α0 (1 − e^{−D})/D.
    """
    dose = np.asarray(dose, dtype=float)
    with np.errstate(divide="ignore", invalid="ignore"):
        kept = np.where(dose > 1e-8, -np.expm1(-dose) / np.where(dose > 0, dose, 1.0), 1.0 - dose / 2)
    return -sigma_u - a * np.asarray(alpha0, dtype=float) * kept


@ATTENUATIONS.register
@dataclass(frozen=True)
class CoupledExtinction:
    """Beer–Lambert with the extinction field σ(α) of (1.24) (1.14): light and chemistry together."""

    name: ClassVar[str] = "coupled"
    parameters: ClassVar[tuple[str, ...]] = ("eps_B", "eps_UB", "C0", "A_matrix")
    couples: ClassVar[bool] = True

    def factor(self, depth, params) -> np.ndarray:
        """The light before any bond forms: exp(−σ_u depth)."""
        return np.exp(-coefficients(params)[0] * np.asarray(depth, dtype=float))

    def decay_rate(self, params) -> np.ndarray:
        """σ_u = σ(0) [1/m], the unreacted material's rate."""
        return np.asarray(coefficients(params)[0], dtype=float)

    def rates(self, params):
        """(σ_min, σ_max) [1/m] over α ∈ [0, 1]: the light's decay rate lies between them everywhere."""
        sigma_u, a = coefficients(params)
        return np.minimum(sigma_u, sigma_u + a), np.maximum(sigma_u, sigma_u + a)
