"""Dihedral angle, gradient and Hessian (Liu & Paulino 2017) against independent checks."""

import warnings

import numpy as np
import pytest
from derivatives import central_difference, rotation

from lasmp.origami.dihedral import dihedral_angle, dihedral_angle_derivatives, dihedral_gradient, unwrap


def spring(theta, rng=None, noise=0.0):
    """Four nodes (i, j, k, l), hinge j–k along x, with dihedral angle ``theta``.

    Triangle (i, j, k) lies in the half-plane y > 0; node l is the image of a
    point at y > 0 rotated about the hinge by ``theta`` (so theta = π is flat).
    """
    x = np.array([
        [0.4, 0.9, 0.0],
        [0.0, 0.0, 0.0],
        [1.1, 0.0, 0.0],
        [0.7, 0.8 * np.cos(theta), 0.8 * np.sin(theta)],
    ])
    if rng is not None:
        x = x + noise * rng.normal(size=x.shape)
    return x


def independent_angle(x):
    """Angle between the half-planes by projecting i and l normal to the hinge.

    Uses only the perpendicular feet of i and l on the hinge line and atan2;
    shares no formula with the distance-vector code.
    """
    xi, xj, xk, xl = x
    e = (xk - xj) / np.linalg.norm(xk - xj)
    a = (xi - xj) - np.dot(xi - xj, e) * e
    b = (xl - xj) - np.dot(xl - xj, e) * e
    return np.remainder(np.arctan2(np.dot(np.cross(a, b), e), np.dot(a, b)), 2 * np.pi)


ANGLES = [1e-3, 0.05, np.radians(10.0), 1.0, np.pi - 1e-7, np.pi, np.pi + 1e-7, 4.0,
          np.radians(350.0), 2 * np.pi - 1e-3]


@pytest.mark.parametrize("theta", ANGLES)
def test_angle_matches_construction_and_independent_formula(theta):
    # convention: θ is the angle from the half-plane of i to that of l,
    # right-handed about the hinge direction k − j (flat = π)
    x = spring(theta)
    assert dihedral_angle(x) == pytest.approx(independent_angle(x), abs=1e-14)
    rng = np.random.default_rng(1)
    for _ in range(5):
        y = spring(theta, rng, 0.05)
        assert dihedral_angle(y) == pytest.approx(independent_angle(y), abs=2e-14)


def test_flat_is_pi_and_angle_is_well_conditioned_near_flat():
    # arccos would give an error ~ sqrt(eps) ~ 1e-8 here; atan2 keeps ~1e-16
    for d in [1e-12, 1e-9, 1e-6]:
        assert dihedral_angle(spring(np.pi + d)) - np.pi == pytest.approx(
            independent_angle(spring(np.pi + d)) - np.pi, rel=1e-6, abs=1e-15)
    assert dihedral_angle(spring(np.pi)) == pytest.approx(np.pi, abs=1e-15)


@pytest.mark.parametrize("theta", ANGLES)
def test_gradient_and_hessian_match_finite_differences(theta):
    rng = np.random.default_rng(7)
    for trial in range(3):
        x = spring(theta, rng, 0.03 * trial)
        ref = dihedral_angle(x)
        th, g, H = dihedral_angle_derivatives(x[None])
        # angle: unwrap against the centre so differences never straddle the seam
        fd_g = central_difference(lambda y: dihedral_angle(y.reshape(4, 3), ref), x.ravel(), 1e-6)
        fd_H = central_difference(lambda y: dihedral_gradient(y.reshape(4, 3)).ravel(), x.ravel(), 1e-6)
        assert np.linalg.norm(g[0] - fd_g) <= 1e-7 * np.linalg.norm(g[0])
        assert np.linalg.norm(H[0] - fd_H) <= 1e-6 * np.linalg.norm(H[0])
        assert np.allclose(H[0], H[0].T, atol=1e-14 * np.abs(H[0]).max())


def test_gradient_finite_difference_step_study():
    # the central-difference error falls like h² until round-off takes over,
    # so the agreement is a property of the formula, not of one lucky step
    x = spring(np.pi - 1e-7, np.random.default_rng(3), 0.02)
    g = dihedral_gradient(x).ravel()
    ref = dihedral_angle(x)
    errors = []
    for h in [1e-2, 1e-3, 1e-4]:
        fd = central_difference(lambda y: dihedral_angle(y.reshape(4, 3), ref), x.ravel(), h)
        errors.append(np.linalg.norm(fd - g))
    rates = np.log10(np.array(errors[:-1]) / np.array(errors[1:]))
    assert np.all(rates > 1.8)


def test_angle_continues_across_the_seam():
    # close the spring through θ = 0: raw angles jump to 2π, unwrapped ones do not
    path = np.linspace(0.3, -0.3, 61)
    raw = np.array([dihedral_angle(spring(t)) for t in path])
    assert raw.min() >= 0 and raw.max() < 2 * np.pi and np.ptp(raw) > 6
    theta = raw[0]
    followed = [theta]
    for t in path[1:]:
        theta = dihedral_angle(spring(t), theta)
        followed.append(theta)
    assert np.allclose(followed, path, atol=1e-13)
    assert unwrap(0.1, 6.2) == pytest.approx(0.1 + 2 * np.pi)


def test_invariant_under_rigid_motion():
    x = spring(2.3, np.random.default_rng(5), 0.05)
    Q = rotation([0.3, -1.0, 0.5], 1.1)
    y = x @ Q.T + np.array([0.2, -3.0, 1.0])
    assert dihedral_angle(y) == pytest.approx(dihedral_angle(x), abs=1e-14)
    _, g, H = dihedral_angle_derivatives(np.stack([x, y]))
    # gradients rotate with the body (objectivity)
    assert np.allclose(g[1].reshape(4, 3), g[0].reshape(4, 3) @ Q.T, atol=1e-13)
    # translating all nodes does not change θ: the gradient sums to zero
    assert np.allclose(g[0].reshape(4, 3).sum(axis=0), 0, atol=1e-13)


def test_a_collapsed_triangle_gives_nan_derivatives_without_a_warning():
    """A Newton trial state whose hinge triangle has collapsed (node i on the hinge line, |m| = 0): 0/0 in the
    derivatives leaked numpy's "invalid value encountered in divide" before the equilibrium refused the
    non-finite step (lasmp.origami.equilibrium, NON_FINITE)."""
    x = spring(2.0)
    x[0] = [0.5, 0.0, 0.0]  # node i on the hinge j–k
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        theta, gradient, hessian = dihedral_angle_derivatives(x[None])
    assert np.isnan(gradient[0, :3]).all() and np.isnan(hessian).any()


def test_a_force_at_its_bound_fails_with_a_status_not_a_warning():
    # 1e12 N (lasmp.params.origami.MAX_FORCE) on the Beelze's 5 cm arms: a Newton trial state collapses a
    # triangle; the step is refused and the cycle ends with a status, no RuntimeWarning on the way
    from lasmp.origami import patterns, shape_memory_cycle

    with warnings.catch_warnings():
        warnings.simplefilter("error", RuntimeWarning)
        r = shape_memory_cycle(patterns.beelze(force=1e12), check_intersections=False)
    assert r.status != 0 and r.message.startswith("loading")
