"""Rotational springs with the enhanced-linear law (thesis §3.1.4–3.1.5, §3.5.1).

Folding hinges (creases) and bending hinges (panel diagonals) are kinematically
the same and differ only in their modulus per length K (KF or KB), so one function
serves both.  The law (3.15–3.16), with L the undeformed hinge length multiplying
the whole moment (see equations.md):

    θ1 ≤ θ ≤ θ2:  M = L K (θ − θ0),                              k = L K
    θ < θ1:       M = L [K (θ1 − θ0) + (2Kθ1/π) tan(π(θ − θ1)/(2θ1))],
                  k = L K sec²(π(θ − θ1)/(2θ1))
    θ > θ2:       same with θ1 → θ2 and the width θ1 → 2π − θ2.

The three zones are one expression: with the boundary angle θb = clip(θ, θ1, θ2)
and the zone width w (θ1 below, 2π − θ2 above)

    M = L [K (θb − θ0) + (2Kw/π) tan(π(θ − θb)/(2w))],

which reduces to the linear law where θ = θb.  Its energy ψ = ∫ M dθ is

    ψ = L [K (θb − θ0)²/2 + K (θb − θ0)(θ − θb) − K (2w/π)² ln cos(π(θ − θb)/(2w))].

θ1 = 0 or θ2 = 2π switch a zone off: the spring is then linear on that side, as the
linear springs of MERLIN's first version, with no pole — such a fold can fold past
closed (θ beyond 0 or 2π), which the path follower then allows and
:mod:`lasmp.origami.intersections` reports.

Irradiated folds use the same law with (K̄, θ̄) of (3.22) (3.23–3.24): the
second network is folded into the law's constants, as the thesis does.  Since the
moment (3.15) is linear in (K, K θ0) jointly with the same θ1, θ2, this law equals the
sum of the two enhanced-linear springs (KF, θ0) and (K*, θ*) in moment and tangent in
every zone; the energies differ by the constant L KF K* (θ0 − θ*)²/(2 K̄).  (So a fold
irradiated outside [θ1, θ2] is out of balance: the second spring is not moment-free at
its own θ* there.)  A later stage adds one more spring the same way: (3.22) applied to
(K̄, θ̄) and the new (K*, θ*).  :class:`EnhancedLinearLaw` is the
constitutive data of a hinge family; the topology (nodes i, j, k, l and L) lives
in :class:`lasmp.origami.families.HingeFamily`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from lasmp.origami.dihedral import dihedral_angle_derivatives


def enhanced_linear_law(theta, theta0, modulus, length, theta1, theta2):
    """Energy ψ, moment M and tangent k of the enhanced-linear spring law.

    Parameters
    ----------
    theta : array_like
        Dihedral angle θ (rad), π = flat; must lie between the poles, (0, 2π) with both
        zones (see :func:`poles`).
    theta0 : array_like
        Neutral angle θ0 (rad).
    modulus : array_like
        Rotational modulus per length K (N, i.e. N·m/(rad·m)).
    length : array_like
        Undeformed hinge length L (m).
    theta1, theta2 : array_like
        Limits of the linear zone, 0 ≤ θ1 < θ2 ≤ 2π (rad); θ1 = 0 (θ2 = 2π) switches the
        lower (upper) zone off.

    Returns
    -------
    psi, M, k : ndarray
        Energy (J), moment (N·m, 3.15) and tangent dM/dθ (N·m/rad, 3.16).
    """
    theta = np.asarray(theta, dtype=float)
    lower, upper = angle_limits(theta1, theta2)
    theta_b = np.clip(theta, lower, upper)
    width = np.where(theta < lower, theta1, 2.0 * np.pi - theta2)
    width = np.where(width > 0.0, width, 1.0)  # a zone switched off: θ = θb there, any width
    phase = np.pi * (theta - theta_b) / (2.0 * width)  # 0 in the linear zone
    c = 2.0 * width / np.pi
    LK = length * modulus
    tan = np.tan(phase)
    offset = theta_b - theta0
    # outside (0, 2π) the law is undefined (cos(phase) < 0): ψ is NaN there and
    # the path follower rejects such iterates explicitly
    with np.errstate(invalid="ignore"):
        log_cos = np.log(np.cos(phase))
    psi = LK * (0.5 * offset**2 + offset * (theta - theta_b) - c**2 * log_cos)
    M = LK * (offset + c * tan)
    k = LK * (1.0 + tan**2)  # sec² = 1 + tan²
    return psi, M, k


def angle_limits(theta1, theta2):
    """Where the linear zone ends: θ1 and θ2, or ∓∞ for a zone switched off (θ1 = 0, θ2 = 2π).

    They are also the poles of the law (the angles a hinge cannot pass): 0 and 2π, or ∓∞.
    """
    theta1, theta2 = np.asarray(theta1, dtype=float), np.asarray(theta2, dtype=float)
    return np.where(theta1 > 0.0, theta1, -np.inf), np.where(theta2 < 2.0 * np.pi, theta2, np.inf)


def poles(theta1, theta2):
    """The angles (rad) a hinge with limits θ1, θ2 cannot reach: 0 and 2π, or ∓∞ without the zone."""
    lower, upper = angle_limits(theta1, theta2)
    return np.where(np.isfinite(lower), 0.0, lower), np.where(np.isfinite(upper), 2.0 * np.pi, upper)


def hinge_elements(x, reference_angle, theta0, modulus, length, theta1, theta2):
    """Energy, internal force and tangent of rotational springs, vectorised.

    Parameters
    ----------
    x : ndarray, shape (n, 4, 3)
        Coordinates of each spring's nodes i, j, k, l (m), hinge j–k.
    reference_angle : ndarray, shape (n,)
        Last converged angle (rad), used to continue θ across the 0/2π seam.
    theta0, modulus, length, theta1, theta2 : ndarray, shape (n,)
        Law constants, see :func:`enhanced_linear_law`.

    Returns
    -------
    theta : ndarray, shape (n,)
        Current angles (rad, unwrapped against ``reference_angle``).
    energy : ndarray, shape (n,)
        ψ (J).
    force : ndarray, shape (n, 12)
        M ∂θ/∂x (N), (3.14).
    stiffness : ndarray, shape (n, 12, 12)
        k ∂θ/∂x ⊗ ∂θ/∂x + M ∂²θ/∂x² (N/m).
    """
    theta, grad, hess = dihedral_angle_derivatives(x, reference_angle)
    psi, M, k = enhanced_linear_law(theta, theta0, modulus, length, theta1, theta2)
    force = M[:, None] * grad
    stiffness = k[:, None, None] * grad[:, :, None] * grad[:, None, :] + M[:, None, None] * hess
    return theta, psi, force, stiffness


def irradiated_fold_law(KF, Kstar, theta0, theta_star):
    """K̄ = KF + K* and θ̄ = (KF θ0 + K* θ*)/(KF + K*) (3.22a, 3.22b)."""
    K_bar = np.asarray(KF + Kstar, dtype=float)
    with np.errstate(invalid="ignore", divide="ignore"):
        theta_bar = (KF * theta0 + Kstar * theta_star) / K_bar
    theta_bar = np.where(K_bar > 0, theta_bar, theta0)  # a fold without stiffness keeps θ0
    return K_bar, theta_bar


@dataclass(frozen=True)
class EnhancedLinearLaw:
    """Constitutive data of a hinge family: the enhanced-linear law (3.15–3.16).

    Attributes
    ----------
    modulus : ndarray, shape (n,)
        Rotational modulus per length K (N): KF for folds, KB for bends.
    theta0 : ndarray, shape (n,)
        Neutral angle θ0 (rad, π = flat).
    theta1, theta2 : ndarray, shape (n,)
        Limits of the linear zone (rad).
    """

    modulus: np.ndarray
    theta0: np.ndarray
    theta1: np.ndarray
    theta2: np.ndarray

    def elements(self, x, reference_angle, length, rows=slice(None)):
        """Angles, energy, force and tangent of hinges ``rows`` (see :func:`hinge_elements`)."""
        return hinge_elements(x, reference_angle, self.theta0[rows], self.modulus[rows], length,
                              self.theta1[rows], self.theta2[rows])

    def with_second_network(self, second) -> "EnhancedLinearLaw":
        """The irradiated law: the same law with K̄ and θ̄ of (3.22) (3.23–3.24).

        ``second.modulus`` is K* (N), ``second.memory`` the angles θ* at irradiation (rad).
        """
        K_bar, theta_bar = irradiated_fold_law(self.modulus, second.modulus, self.theta0, second.memory)
        return EnhancedLinearLaw(K_bar, theta_bar, self.theta1, self.theta2)
