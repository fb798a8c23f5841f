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

Irradiated folds use the same law with (K̄, θ̄) of (3.22) (3.23–3.24).
"""

from __future__ import annotations

import numpy as np

from lasmp.origami.dihedral import dihedral_angle_derivatives


def enhanced_linear_law(theta, theta0, modulus, length, theta1, theta2):
    """Energy ψ, moment M and tangent k of the enhanced-linear spring law.

    Parameters
    ----------
    theta : array_like
        Dihedral angle θ (rad), π = flat; must lie in (0, 2π) (open interval).
    theta0 : array_like
        Neutral angle θ0 (rad).
    modulus : array_like
        Rotational modulus per length K (N, i.e. N·m/(rad·m)).
    length : array_like
        Undeformed hinge length L (m).
    theta1, theta2 : array_like
        Limits of the linear zone, 0 < θ1 < θ2 < 2π (rad).

    Returns
    -------
    psi, M, k : ndarray
        Energy (J), moment (N·m, 3.15) and tangent dM/dθ (N·m/rad, 3.16).
    """
    theta = np.asarray(theta, dtype=float)
    theta_b = np.clip(theta, theta1, theta2)
    width = np.where(theta < theta1, theta1, 2.0 * np.pi - theta2)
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
