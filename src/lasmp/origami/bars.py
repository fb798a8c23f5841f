"""Bar elements with the one-dimensional Ogden law (thesis §3.1.2–3.1.3, 4.1).

A bar of reference length L0 and area A has the strain energy U = A L0 W(E)
(3.5), E = (L² − L0²)/(2 L0²) the Green–Lagrange strain and λ = √(2E + 1) = L/L0
(3.9).  With only λ1 non-trivial, the Ogden density (3.8) is

    W(λ) = Σ_p μp/αp (λ^αp − 1)     (W(1) = 0),

whose second Piola–Kirchhoff stress is S = dW/dE = Σ μp λ^(αp − 2) (3.10).  The
thesis's choice N = 2, α = (5, 1), μp = (μ/2, −μ/2) (4.2) satisfies Σ μp = 0 (3.11)
and has the small-strain modulus dS/dE = 2μ at λ = 1.

:class:`OgdenLaw` is the constitutive data of a bar family (μ and A per bar); the
topology (end nodes, L0) lives in :class:`lasmp.origami.families.BarFamily`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

_DDE = np.kron(np.array([[1.0, -1.0], [-1.0, 1.0]]), np.eye(3))

#: Ogden exponents αp of (4.2)
OGDEN_ALPHA = (5.0, 1.0)


def ogden_coefficients(mu):
    """μp = (μ/2, −μ/2) of (4.2) for shear modulus ``mu`` (Pa)."""
    return (0.5 * mu, -0.5 * mu)


def ogden_law(stretch, mu):
    """Energy density W, stress S and tangent C = dS/dE of the 1D Ogden bar.

    Parameters
    ----------
    stretch : array_like
        λ = L/L0 (-).
    mu : array_like
        Shear modulus μ (Pa), broadcast against ``stretch``.

    Returns
    -------
    W, S, C : ndarray
        Energy density (J/m³), second Piola–Kirchhoff stress (Pa, 3.10) and its
        derivative with respect to the Green–Lagrange strain (Pa).  W = O(μ (λ − 1)²) is
        formed from expm1(αp ln λ), so its relative error is ~eps/|λ − 1| (the round-off of
        λ − 1 itself), not the ~eps/(λ − 1)² of λ^αp − 1.
    """
    lam = np.asarray(stretch, dtype=float)
    W = np.zeros_like(lam)
    S = np.zeros_like(lam)
    C = np.zeros_like(lam)
    with np.errstate(divide="ignore"):  # (λ = 0: ln λ = −∞ and expm1 gives −1 = λ^α − 1)
        log_lam = np.log(lam)
    for mu_p, alpha_p in zip(ogden_coefficients(mu), OGDEN_ALPHA):
        # (3.8), λ2 = λ3 = 1; λ^α − 1 as expm1(α ln λ): the terms are O(λ − 1) and cancel to
        # W = O((λ − 1)²), so λ**α − 1 (absolute error eps) lost every digit below |λ − 1| ~ 1e-8
        W = W + mu_p / alpha_p * np.expm1(alpha_p * log_lam)
        S = S + mu_p * lam ** (alpha_p - 2.0)
        # dS/dE = dS/dλ · dλ/dE = dS/dλ / λ
        C = C + mu_p * (alpha_p - 2.0) * lam ** (alpha_p - 4.0)
    return W, S, C


def bar_elements(x, rest_length, area, mu):
    """Energy, internal force and tangent of bars, vectorised over bars.

    Parameters
    ----------
    x : ndarray, shape (n, 2, 3)
        End-node coordinates (m).
    rest_length : ndarray, shape (n,)
        L0 (m).
    area : ndarray, shape (n,)
        A (m²).
    mu : ndarray, shape (n,)
        Ogden shear modulus μ (Pa).

    Returns
    -------
    energy : ndarray, shape (n,)
        A L0 W (J), (3.5).
    force : ndarray, shape (n, 6)
        A L0 S ∂E/∂x (N), (3.7).
    stiffness : ndarray, shape (n, 6, 6)
        A L0 (C ∂E/∂x ⊗ ∂E/∂x + S ∂²E/∂x²) (N/m).
    """
    d = x[:, 1, :] - x[:, 0, :]
    L0 = rest_length
    lam = np.sqrt(np.einsum("na,na->n", d, d)) / L0
    W, S, C = ogden_law(lam, mu)
    vol = area * L0
    dE = np.concatenate([-d, d], axis=1) / L0[:, None] ** 2  # ∂E/∂x
    ddE = _DDE  # L0² ∂²E/∂x²
    energy = vol * W
    force = (vol * S)[:, None] * dE
    stiffness = (vol * C)[:, None, None] * dE[:, :, None] * dE[:, None, :] + (
        vol * S / L0**2
    )[:, None, None] * ddE
    return energy, force, stiffness


@dataclass(frozen=True)
class OgdenLaw:
    """Constitutive data of a bar family: the one-dimensional Ogden law (4.2).

    Attributes
    ----------
    mu : ndarray, shape (n,)
        Ogden shear modulus μ of each bar (Pa).
    area : ndarray, shape (n,)
        Cross-section A of each bar (m²).
    """

    mu: np.ndarray
    area: np.ndarray

    def elements(self, x, rest_length, rows=slice(None)):
        """Energy, force and tangent of bars ``rows`` with end nodes ``x`` (see :func:`bar_elements`)."""
        return bar_elements(x, rest_length, self.area[rows], self.mu[rows])

    def with_second_network(self, second) -> "MultiNetworkOgdenLaw":
        """The law with a light-made second network (see :class:`MultiNetworkOgdenLaw`).

        ``second.modulus`` is μ2 (Pa), ``second.memory`` the lengths L* at irradiation (m).
        """
        return MultiNetworkOgdenLaw(self, (second,))


@dataclass(frozen=True)
class MultiNetworkOgdenLaw:
    """Bars with light-made networks: the original Ogden law plus one term per network.

    A network formed when the bar had the length L* is stress-free there: it is the same
    Ogden law (4.2) in the Green strain measured from L*,

        E2 = (ℓ² − L*²)/(2 L*²),   λ2 = ℓ/L* = λ/λ*,   λ* = L*/L0,

    with its own modulus μ2, and its energy is counted on the bar's original volume
    A·L0 (the material that crosslinks is the material of the bar):

        U = A L0 [W(λ; μ) + Σ_j W(λ/λ*_j; μ2_j)].

    Each term is exactly :func:`bar_elements` with rest length L*_j and area A L0/L*_j
    (volume A L0), so forces and tangents are the sums of the terms'.  The axial
    force of a bar is N = dU/dℓ = A [S(λ) λ + Σ_j S(λ/λ*_j; μ2_j) λ/λ*_j²]; after
    unloading, a free bar stops where N = 0.

    Agreement with MERLIN2.LUX, the thesis author's modification of MERLIN2 with light-
    reactive bars (as issue 14 describes it; its source is not part of lasmp): the same
    construction — a second Ogden term in the strain from L*, on the original volume —
    and, with K* given directly, the same automatic rule for its modulus, μ2 = μ K*/KF
    (the bars' second network stands to the first as the folds' does).  Differences, and
    why: here μ2 may also follow the light's dose, μ2 = μ (K2/KF) ᾱ_m with ᾱ_m the extent
    averaged over the thickness (:mod:`lasmp.origami.irradiation`), because the sweeps
    name the light, not K*; a bar may be irradiated in several stages (one term each) and
    its networks cleaved again (μ2 → 0 in the recovery), because the cycle has stages and a
    recovery; MERLIN2.LUX irradiates once, uniformly.

    Attributes
    ----------
    base : OgdenLaw
        The original network (μ, A).
    networks : tuple of SecondNetwork
        ``modulus`` μ2 (Pa) and ``memory`` L* (m) of each light-made network, per bar.
    """

    base: OgdenLaw
    networks: tuple

    @property
    def mu(self) -> np.ndarray:
        return self.base.mu

    @property
    def area(self) -> np.ndarray:
        return self.base.area

    def elements(self, x, rest_length, rows=slice(None)):
        """Energy, force and tangent of bars ``rows``: the original term and every network's."""
        energy, force, stiffness = self.base.elements(x, rest_length, rows)
        volume = self.base.area[rows] * rest_length
        for net in self.networks:
            L_star = np.asarray(net.memory, dtype=float)[rows]
            mu2 = np.broadcast_to(np.asarray(net.modulus, dtype=float), np.shape(net.memory))[rows]
            e, f, k = bar_elements(x, L_star, volume / L_star, mu2)  # volume A·L0 on the strain from L*
            energy, force, stiffness = energy + e, force + f, stiffness + k
        return energy, force, stiffness

    def with_second_network(self, second) -> "MultiNetworkOgdenLaw":
        """One more network (a later irradiation stage)."""
        return MultiNetworkOgdenLaw(self.base, self.networks + (second,))
