"""Element forces and tangents against the derivatives of energies written again, in mpmath.

test_elements.py and test_families.py difference the library's own energy and force in floating point
(agreement ~1e-6).  Here the energies are stated independently and differentiated at 40 digits
(``mpmath.diff``), so the library's force and tangent must agree to round-off:

* a bar: U = A L0 [W(λ; μ) + Σ_j W(λ/λ*_j; μ2_j)], W(λ; μ) = μ/10 (λ⁵ − 1) − μ/2 (λ − 1) (3.8, 4.2);
* a hinge: ψ(θ) integrated zone by zone from the moment (3.15), θ from the feet of i and l on the hinge
  line (not the library's triangle normals), and an irradiated hinge as the *sum* of the original spring
  (K, θ0) and one spring (K*_j, θ*_j) per network, where the library uses one spring with K̄, θ̄ (3.22).

Geometries are random, with the angle set exactly by turning node l about the hinge: next to flat
(π ± 1e-9, π), in both tan-stiffening zones, and 1e-3 from the poles at 0 and 2π.
"""

import mpmath as mp
import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from lasmp.origami.bars import OgdenLaw, ogden_law
from lasmp.origami.dihedral import dihedral_angle
from lasmp.origami.families import SecondNetwork
from lasmp.origami.hinges import EnhancedLinearLaw

T1, T2 = np.radians(15.0), np.radians(345.0)
DPS = 40


def mp_angle(x, reference):
    """Dihedral angle of x (4 × 3 mpf), from the half-plane of i to that of l about k − j, nearest ``reference``."""
    xi, xj, xk, xl = (mp.matrix(r) for r in x)
    e = (xk - xj) / mp.norm(xk - xj)
    a = (xi - xj) - ((xi - xj).T * e)[0] * e
    b = (xl - xj) - ((xl - xj).T * e)[0] * e
    axb = mp.matrix([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]])
    theta = mp.atan2((axb.T * e)[0], (a.T * b)[0])
    return theta + 2 * mp.pi * mp.nint((reference - theta) / (2 * mp.pi))


def mp_spring_energy(theta, theta0, K, L):
    """ψ = ∫ M dθ of (3.15) with θ1 = 15°, θ2 = 345°, zone by zone (∫ tan(c t) dt = −ln cos(c t)/c)."""
    t1, t2 = mp.radians(15), mp.radians(345)
    if theta < t1:
        w, edge = t1, t1
    elif theta > t2:
        w, edge = 2 * mp.pi - t2, t2
    else:
        return L * K * (theta - theta0) ** 2 / 2
    return L * K * ((edge - theta0) ** 2 / 2 + (edge - theta0) * (theta - edge)
                    - (2 * w / mp.pi) ** 2 * mp.log(mp.cos(mp.pi * (theta - edge) / (2 * w))))


def mp_derivatives(energy, x):
    """Gradient and Hessian of ``energy(*coordinates)`` at the float coordinates ``x`` (flat), by mpmath.diff."""
    with mp.workdps(DPS):
        v = [mp.mpf(float(c)) for c in x]
        n = len(v)

        def orders(*axes):
            o = [0] * n
            for a in axes:
                o[a] += 1
            return tuple(o)

        g = np.array([float(mp.diff(energy, v, orders(a))) for a in range(n)])
        H = np.zeros((n, n))
        for a in range(n):
            for b in range(a, n):
                H[a, b] = H[b, a] = float(mp.diff(energy, v, orders(a, b)))
    return g, H


def spring_at(theta, seed):
    """Four random nodes (i, j, k, l) with node l turned about the hinge j–k to the angle ``theta`` (float)."""
    x = np.random.default_rng(seed).normal(size=(4, 3))
    axis = (x[2] - x[1]) / np.linalg.norm(x[2] - x[1])
    x[3] = x[1] + Rotation.from_rotvec(axis * (theta - dihedral_angle(x))).apply(x[3] - x[1])
    return x


def relative(a, b):
    return np.linalg.norm(a - b) / np.linalg.norm(b)


ANGLES = [1e-3, np.radians(8.0), T1 - 1e-9, 1.0, np.pi - 1e-9, np.pi, np.pi + 1e-9, 4.5,
          np.radians(352.0), 2 * np.pi - 1e-3]


@pytest.mark.parametrize("theta", ANGLES)
def test_hinge_force_and_tangent_are_the_derivatives_of_the_spring_energy(theta):
    theta0, K, L = 2.5, 1.3, 0.7
    x = spring_at(theta, 1 + ANGLES.index(theta))  # another random spring for every angle
    law = EnhancedLinearLaw(np.array([K]), np.array([theta0]), np.array([T1]), np.array([T2]))
    angle, _, force, stiffness = law.elements(x[None], np.array([theta]), np.array([L]))
    assert angle[0] == pytest.approx(theta, abs=1e-14)  # (the construction)
    reference = mp.mpf(float(angle[0]))
    g, H = mp_derivatives(lambda *v: mp_spring_energy(mp_angle(np.reshape(v, (4, 3)).tolist(), reference),
                                                      theta0, K, L), x.ravel())
    # round-off of θ itself, ~eps/(distance to the pole), amplified by the law's tan next to a pole
    tol = 1e-13 if T1 <= theta <= T2 else 5e-12  # measured ≤ 1e-15 inside, 1.4e-12 at 1e-3 from a pole
    assert relative(force[0], g) <= tol
    assert relative(stiffness[0], H) <= tol


@pytest.mark.parametrize("theta", [np.radians(6.0), np.pi + 1e-9, 4.0, np.radians(354.0)])
def test_a_twice_irradiated_hinge_is_the_sum_of_its_three_springs(theta):
    # (K̄, θ̄) of (3.22) applied twice in the library; here the original spring and one per network,
    # each with the same θ1, θ2: equal in force and tangent in every zone (hinges.py)
    theta0, K, L = np.pi, 1.1, 0.4
    stages = [(2.0, 2.2), (0.7, 4.1)]  # (K*, θ*) of two irradiations
    law = EnhancedLinearLaw(np.array([K]), np.array([theta0]), np.array([T1]), np.array([T2]))
    for Kstar, theta_star in stages:
        law = law.with_second_network(SecondNetwork(np.array([Kstar]), np.array([theta_star])))
    x = spring_at(theta, 20 + int(1e3 * theta))
    angle, _, force, stiffness = law.elements(x[None], np.array([theta]), np.array([L]))
    reference = mp.mpf(float(angle[0]))

    def energy(*v):
        t = mp_angle(np.reshape(v, (4, 3)).tolist(), reference)
        return mp_spring_energy(t, theta0, K, L) + sum(mp_spring_energy(t, ts, Ks, L) for Ks, ts in stages)

    g, H = mp_derivatives(energy, x.ravel())
    assert relative(force[0], g) <= 1e-13
    assert relative(stiffness[0], H) <= 1e-13


def mp_ogden(stretch, mu):
    """W(λ; μ) = μ/10 (λ⁵ − 1) − μ/2 (λ − 1): (3.8) with N = 2, α = (5, 1), μp = (μ/2, −μ/2) (4.2)."""
    return mu / 10 * (stretch**5 - 1) - mu / 2 * (stretch - 1)


@pytest.mark.parametrize("stretch", [0.3, 1.0 - 1e-6, 1.0, 1.7, 3.0])
@pytest.mark.parametrize("networks", [(), ((5e8, 0.9), (2e8, 1.3))], ids=["plain", "two networks"])
def test_bar_force_and_tangent_are_the_derivatives_of_the_ogden_energy(stretch, networks):
    mu, area, L0 = 3e8, 2e-6, 0.7
    rng = np.random.default_rng(4)
    d = rng.normal(size=3)
    x0 = rng.normal(size=3)
    x = np.array([x0, x0 + stretch * L0 * d / np.linalg.norm(d)])
    law = OgdenLaw(np.array([mu]), np.array([area]))
    for mu2, memory in networks:  # L* = memory · L0
        law = law.with_second_network(SecondNetwork(np.array([mu2]), np.array([memory * L0])))
    energy, force, stiffness = law.elements(x[None], np.array([L0]))

    def mp_energy(*v):
        ell = mp.norm(mp.matrix(v[3:]) - mp.matrix(v[:3]))
        return area * L0 * (mp_ogden(ell / L0, mu) + sum(mp_ogden(ell / (m * L0), mu2) for mu2, m in networks))

    g, H = mp_derivatives(mp_energy, x.ravel())
    assert relative(stiffness[0], H) <= 1e-14
    # the force of an unstrained bar is round-off (|S| ~ μ eps): compare absolutely, on the scale of μ A
    assert np.linalg.norm(force[0] - g) <= 1e-14 * np.linalg.norm(g) + 4e-16 * mu * area
    with mp.workdps(DPS):
        exact = float(mp_energy(*[mp.mpf(float(c)) for c in x.ravel()]))
    # W = O(δ²) at λ = 1 + δ: its two O(δ) terms cancel, so the error is eps relative to the terms
    eps = np.finfo(float).eps
    assert abs(energy[0] - exact) <= 4e-15 * abs(exact) + 4 * eps * mu * area * L0 * (abs(stretch - 1) + eps)


@pytest.mark.parametrize("delta", [1e-3, 1e-5, -1e-6, 1e-8])
def test_the_ogden_energy_of_a_small_strain_keeps_its_digits(delta):
    # W(1 + δ) = μ (δ² + δ³ + δ⁴/2 + δ⁵/10) exactly; λ^5 − 1 and λ − 1 each carry an absolute error eps, so
    # W = μ/10 (λ⁵ − 1) − μ/2 (λ − 1) lost all digits below |δ| ~ 1e-8 (relative error ~eps/δ² of the
    # two cancelling terms); through expm1(α ln λ) the error is ~eps/|δ|, the round-off of δ = λ − 1 itself
    mu = 25e9
    lam = 1.0 + delta
    d = mp.mpf(lam) - 1  # the stretch as stored, exactly
    exact = float(mu * (d**2 + d**3 + d**4 / 2 + d**5 / 10))
    W = ogden_law(np.array([lam]), mu)[0][0]
    assert abs(W - exact) <= 4 * np.finfo(float).eps / abs(delta) * exact
