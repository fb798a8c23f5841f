"""An independent statement of the bar-and-hinge internal force, for equilibrium checks.

Shares no formula with :mod:`lasmp.origami`: the dihedral angle from the feet of i and l on
the hinge line (not the triangles' normals), its gradient from the heights of i and l over
the hinge (a node's rotation about the hinge, not Liu & Paulino's m, n, p, q), the bars'
axial force N = dU/dℓ in closed form, and an irradiated hinge as the *sum* of two
enhanced-linear springs (the original (K, θ0) and the network's (K*, θ*)) instead of the
library's one spring with (K̄, θ̄) of (3.22).
"""

import numpy as np


def dihedral(x, reference):
    """θ (rad) of springs x, shape (n, 4, 3), nodes (i, j, k, l): from the half-plane of i to that of l,
    right-handed about k − j, the representative within π of ``reference``; also the feet data
    (e, a, b, s_i, s_l): hinge unit vector, perpendiculars of i and l and their feet's positions along j→k."""
    xi, xj, xk, xl = (x[:, q] for q in range(4))
    h = xk - xj
    e = h / np.linalg.norm(h, axis=1)[:, None]
    a, b = xi - xj, xl - xj
    s_i = np.einsum("na,na->n", a, h) / np.einsum("na,na->n", h, h)
    s_l = np.einsum("na,na->n", b, h) / np.einsum("na,na->n", h, h)
    a = a - s_i[:, None] * h
    b = b - s_l[:, None] * h
    theta = np.arctan2(np.einsum("na,na->n", np.cross(a, b), e), np.einsum("na,na->n", a, b))
    theta = reference + np.remainder(theta - reference + np.pi, 2 * np.pi) - np.pi
    return theta, (e, a, b, s_i, s_l)


def dihedral_gradient(feet):
    """∂θ/∂x, shape (n, 4, 3): turning l about the hinge by dφ moves it by dφ e × b and raises θ by dφ,
    so ∂θ/∂x_l = e × b/|b|², and ∂θ/∂x_i = −e × a/|a|²; the hinge nodes share them by where the feet lie,
    ∂θ/∂x_j = −(1 − s_i) g_i − (1 − s_l) g_l and ∂θ/∂x_k = −s_i g_i − s_l g_l (θ does not change when
    the four nodes translate or turn together)."""
    e, a, b, s_i, s_l = feet
    g_i = -np.cross(e, a) / np.einsum("na,na->n", a, a)[:, None]
    g_l = np.cross(e, b) / np.einsum("na,na->n", b, b)[:, None]
    g_j = -(1 - s_i)[:, None] * g_i - (1 - s_l)[:, None] * g_l
    g_k = -s_i[:, None] * g_i - s_l[:, None] * g_l
    return np.stack([g_i, g_j, g_k, g_l], axis=1)


def moment(theta, theta0, K, L, theta1, theta2):
    """M (N·m) of the enhanced-linear law (3.15), zone by zone (θ1 = 0, θ2 = 2π: no zone)."""
    theta = np.asarray(theta, dtype=float)
    M = L * K * (theta - theta0)
    w2 = 2 * np.pi - theta2
    low = (theta < theta1) & (theta1 > 0)
    high = (theta > theta2) & (theta2 < 2 * np.pi)
    with np.errstate(divide="ignore", invalid="ignore"):
        m_low = L * (K * (theta1 - theta0) + 2 * K * theta1 / np.pi * np.tan(np.pi * (theta - theta1) / (2 * theta1)))
        m_high = L * (K * (theta2 - theta0) + 2 * K * w2 / np.pi * np.tan(np.pi * (theta - theta2) / (2 * w2)))
    return np.where(low, m_low, np.where(high, m_high, M))


def ogden_axial_force(ell, L0, area, mu):
    """N = dU/dℓ (N) of a bar with U = A L0 [μ/10 (λ⁵ − 1) − μ/2 (λ − 1)] (3.8, 4.2), λ = ℓ/L0:
    N = A μ/2 (λ⁴ − 1)."""
    return area * 0.5 * mu * ((ell / L0) ** 4 - 1.0)


def internal_force(structure, x, networks=None, reference=None):
    """T = ∂U/∂x on all DOFs (N) at coordinates x (n_nodes, 3).

    ``networks``: family name ("bars", "folds", "bends") → list of SecondNetwork (moduli, memory), one per
    stage.  ``reference``: hinge angles to unwrap against (default the neutral angles).
    """
    s = structure
    networks = networks or {}
    T = np.zeros_like(x)
    # bars: N along the bar, + at the second node
    d = x[s.bars[:, 1]] - x[s.bars[:, 0]]
    ell = np.linalg.norm(d, axis=1)
    N = ogden_axial_force(ell, s.bar_length, s.bar_area, s.bar_mu)
    for net in networks.get("bars", []):
        # the network's Ogden term in λ/λ* on the volume A L0: N2 = A (L0/L*) μ2/2 ((ℓ/L*)⁴ − 1)
        N = N + ogden_axial_force(ell, net.memory, s.bar_area * s.bar_length / net.memory, net.modulus)
    f = N[:, None] * d / ell[:, None]
    np.add.at(T, s.bars[:, 1], f)
    np.add.at(T, s.bars[:, 0], -f)
    # hinges: M ∂θ/∂x, M the sum of the original spring's and each network's
    h = s.hinges
    ref = s.hinge_rest_angle if reference is None else reference
    theta, feet = dihedral(x[h], ref)
    args = (s.hinge_length, s.theta1, s.theta2)
    M = moment(theta, s.hinge_rest_angle, s.hinge_modulus, s.hinge_length, s.theta1, s.theta2)
    rows = {"folds": slice(0, s.n_folds), "bends": slice(s.n_folds, len(h))}
    for name, sl in rows.items():
        for net in networks.get(name, []):
            Kstar = np.zeros(len(h))
            theta_star = np.full(len(h), np.pi)
            Kstar[sl] = net.modulus
            theta_star[sl] = net.memory
            M = M + moment(theta, theta_star, Kstar, *args)
    g = dihedral_gradient(feet)
    for q in range(4):
        np.add.at(T, h[:, q], M[:, None] * g[:, q])
    return T.ravel(), theta
