"""Element laws and assembled forces/tangents against finite differences."""

import numpy as np
import pytest
from derivatives import central_difference, rotation

from lasmp.origami import build_structure
from lasmp.origami.assembly import Model
from lasmp.origami.bars import ogden_law
from lasmp.origami.hinges import enhanced_linear_law
from lasmp.origami.loads import ArmFollowerLoad, NodalLoad, PanelFollowerLoad

T1, T2 = np.radians(15.0), np.radians(345.0)


def test_ogden_bar_law():
    mu = 3.0e8
    W, S, C = ogden_law(np.array([1.0]), mu)
    assert W[0] == 0 and S[0] == 0  # (3.11): stress-free reference
    assert C[0] == pytest.approx(2 * mu, rel=1e-15, abs=0)  # small-strain modulus 2μ (4.1–4.2)
    # S = dW/dE and C = dS/dE with E = (λ² − 1)/2
    E = np.linspace(-0.3, 0.5, 9)
    lam = lambda e: np.sqrt(2 * e + 1)  # noqa: E731
    h = 1e-6
    dW = (ogden_law(lam(E + h), mu)[0] - ogden_law(lam(E - h), mu)[0]) / (2 * h)
    dS = (ogden_law(lam(E + h), mu)[1] - ogden_law(lam(E - h), mu)[1]) / (2 * h)
    W, S, C = ogden_law(lam(E), mu)
    assert np.allclose(dW, S, rtol=1e-7, atol=1e-9 * mu)
    assert np.allclose(dS, C, rtol=1e-7)
    # closed form of (3.10) with (4.2): S = μ/2 (λ³ − 1/λ)
    assert np.allclose(S, 0.5 * mu * (lam(E) ** 3 - 1 / lam(E)), rtol=1e-14)


def moment_piecewise(theta, theta0, K, L):
    """(3.15) written out zone by zone, independently of the library's one-liner."""
    if theta < T1:
        return L * (K * (T1 - theta0) + 2 * K * T1 / np.pi * np.tan(np.pi * (theta - T1) / (2 * T1)))
    if theta > T2:
        w = 2 * np.pi - T2
        return L * (K * (T2 - theta0) + 2 * K * w / np.pi * np.tan(np.pi * (theta - T2) / (2 * w)))
    return L * K * (theta - theta0)


@pytest.mark.parametrize("theta0", [np.pi, 2.0, 4.5])
def test_enhanced_linear_law(theta0):
    K, L = 1.7, 0.03
    theta = np.concatenate([np.linspace(1e-3, T1, 7), np.linspace(T1, T2, 7), np.linspace(T2, 2 * np.pi - 1e-3, 7)])
    psi, M, k = enhanced_linear_law(theta, theta0, K, L, T1, T2)
    assert np.allclose(M, [moment_piecewise(t, theta0, K, L) for t in theta], rtol=1e-13, atol=1e-15)
    h = 1e-7
    for fun, deriv in ((0, M), (1, k)):
        fd = (enhanced_linear_law(theta + h, theta0, K, L, T1, T2)[fun]
              - enhanced_linear_law(theta - h, theta0, K, L, T1, T2)[fun]) / (2 * h)
        assert np.allclose(fd, deriv, rtol=1e-6)
    # continuous moment and tangent at the zone limits; steep towards contact
    for limit in (T1, T2):
        lo = enhanced_linear_law(limit - 1e-12, theta0, K, L, T1, T2)
        hi = enhanced_linear_law(limit + 1e-12, theta0, K, L, T1, T2)
        assert np.allclose(lo, hi, rtol=1e-9, atol=1e-12)
    assert k[0] > 1e4 * L * K and k[-1] > 1e4 * L * K  # sec² ≈ (2θ1/(π·1e-3))² ≈ 2.8e4



def test_a_zone_switched_off_is_linear_past_closed():
    """θ1 = 0 (θ2 = 2π) switches its zone off: the spring is linear on that side with no pole, so a fold may
    pass 0 (2π) with M = L K (θ − θ0), k = L K and ψ = L K (θ − θ0)²/2 (the first version's linear springs)."""
    from lasmp.origami.hinges import poles

    K, L, theta0 = 1.7, 0.03, 2.0
    theta = np.array([-0.4, -1e-3, 0.5, 6.0, 2 * np.pi + 0.3])
    psi, M, k = enhanced_linear_law(theta, theta0, K, L, 0.0, 2 * np.pi)
    np.testing.assert_allclose(M, L * K * (theta - theta0), rtol=1e-14)
    np.testing.assert_allclose(k, L * K, rtol=1e-14)
    np.testing.assert_allclose(psi, 0.5 * L * K * (theta - theta0) ** 2, rtol=1e-14)
    assert poles(0.0, 2 * np.pi) == (-np.inf, np.inf) and poles(T1, T2) == (0.0, 2 * np.pi)


def two_panel_structure(fold_angle, rng, noise):
    """A bird-like pair of triangles folded to ``fold_angle`` (plus noise), and a
    quad panel (N5B8, bends) attached so that bars, folds and bends all appear."""
    nodes = np.array([
        [0.0, 0.0, 0.0], [0.06, 0.0, 0.0],  # hinge
        [0.03, 0.05, 0.0],  # i
        [0.03, 0.05 * np.cos(fold_angle), 0.05 * np.sin(fold_angle)],  # l
        [0.09, 0.05, 0.0], [0.09, 0.0, 0.01],
    ])
    panels = [(0, 1, 2), (1, 0, 3), (1, 5, 4, 2)]
    s = build_structure(nodes, panels, [(0, 1, 1, 1)], mu=1e8, KF=1.3, KB=4.0, theta1=T1, theta2=T2,
                        fold_rest_angle=None)
    return s, noise * rng.normal(size=s.nodes.shape)


@pytest.mark.parametrize("fold_angle", [np.pi - 1e-7, np.pi + 0.3, np.radians(9.0), np.radians(352.0), 1.0])
def test_internal_force_and_tangent_are_derivatives_of_the_energy(fold_angle):
    rng = np.random.default_rng(11)
    s, u = two_panel_structure(np.pi, rng, 0.0)
    # rest state flat; deform to the requested fold angle (tan zones at 9° and 352°)
    target, _ = two_panel_structure(fold_angle, rng, 0.0)
    u = (target.nodes - s.nodes).ravel() + 2e-4 * rng.normal(size=s.n_dofs)
    m = Model(s)
    ref = m.hinge_angles(u, s.hinge_rest_angle)
    fold = ref[0]
    if fold_angle < T1 or fold_angle > T2:
        assert not (T1 <= fold <= T2)  # really in a tangent zone
    T = m.internal_force(u, ref)
    fd_T = central_difference(lambda v: m.strain_energy(v, ref), u, 1e-7)
    assert np.linalg.norm(T - fd_T) <= 1e-6 * np.linalg.norm(T)
    K = m.state(u, 0.0, ref).tangent.toarray()
    fd_K = central_difference(lambda v: m.internal_force(v, ref)[m.free], u, 1e-7)[:, m.free]
    assert np.linalg.norm(K - fd_K) <= 1e-6 * np.linalg.norm(K)


def test_zero_internal_force_under_rigid_motion():
    rng = np.random.default_rng(2)
    s, _ = two_panel_structure(np.pi, rng, 0.0)
    m = Model(s)
    X = s.nodes
    Q = rotation([1.0, 2.0, -0.5], 0.9)  # a finite rotation
    for y in (X + [0.3, -0.2, 0.5], X @ Q.T, X @ Q.T + [1.0, 0.0, -2.0]):
        T = m.internal_force((y - X).ravel())
        assert np.abs(T).max() <= 1e-9 * 1.3  # N; element forces would be O(1) for O(1) strains
    # objectivity of a deformed state: T(Q x) = Q T(x)
    u = 1e-3 * rng.normal(size=X.shape)
    T0 = m.internal_force(u.ravel()).reshape(-1, 3)
    T1_ = m.internal_force(((X + u) @ Q.T - X).ravel()).reshape(-1, 3)
    assert np.allclose(T1_, T0 @ Q.T, atol=1e-9 * np.abs(T0).max())


def test_load_stiffness_of_follower_loads():
    rng = np.random.default_rng(4)
    X = rng.normal(size=(6, 3))
    loads = [
        PanelFollowerLoad([0, 3], [(0, 1, 2), (3, 4, 1)], [2.0, 0.5], X, [0, 0, 1]),
        ArmFollowerLoad([1, 2], [0, 5], [[0, 0, 1.0], [1.0, 0.2, 0]], [3.0, 1.0], X, [1, 0, 0]),
        ArmFollowerLoad([1], [0], None, [3.0], X, [0, 1, 0], plane_nodes=[(4, 5)]),
    ]
    for load in loads:
        K = load.stiffness(X)
        for q in range(load.nodes.size):
            cols = load.depends_on[q]

            def f(v, q=q, cols=cols):
                Y = X.copy()
                Y[cols] = v.reshape(-1, 3)
                return load.force(Y)[q]

            fd = central_difference(f, X[cols].ravel(), 1e-6)
            assert np.allclose(K[q], fd, rtol=1e-7, atol=1e-8)
            assert np.linalg.norm(load.force(X)[q]) == pytest.approx(load.magnitude[q])
    assert NodalLoad([1], [0, 0, 2.0]).stiffness(X) is None
