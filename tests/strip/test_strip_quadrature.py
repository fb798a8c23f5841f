"""Panels of the strip's quadrature: boundary layers, the grading towards the pole of 1/s, the rule."""

import numpy as np
import pytest

from lasmp.strip import quadrature


def test_layer_breakpoints_follow_the_layer_and_mirror_for_the_back_face():
    rate = np.array([1e4, 1.0, 0.0])
    x0 = np.array([np.log(12.0), np.log(12.0), np.log(12.0)])
    front = quadrature.layer_breakpoints(rate, [x0])
    back = quadrature.layer_breakpoints(rate, [x0], face=1)
    assert front.shape[0] == 3 and np.all((front >= 0) & (front <= 1))
    inside = front[0][(front[0] > 0) & (front[0] < 1)]
    assert inside.min() == pytest.approx((np.log(12.0) - 1.0) / 1e4) and inside.max() < 40 / 1e4  # thin layer
    assert np.all((front[1] == 0) | (front[1] == 1)) and np.all(front[2] == 0)  # thick layer, none
    np.testing.assert_array_equal(back, 1.0 - front)


@pytest.mark.parametrize("e, k", [(5.5, 3.1), (0.9, -0.2), (2.0, 1.49)])
def test_graded_rule_integrates_the_pole_of_1_over_s(e, k):
    """∫₀¹ s⁻³ dξ = (s0 + s1)/(2 s0² s1²) for s = 1 + e − 2kξ to 1e-11 with 7 nodes, however close the pole."""
    s0, s1 = 1 + e, 1 + e - 2 * k
    d, face = quadrature.pole_distance(np.array([e]), np.array([k]))
    assert face[0] == (1 if k > 0 else 0) and d[0] == pytest.approx(min(s0, s1) / (2 * abs(k)))
    breaks = quadrature.pole_breakpoints(np.array([e]), np.array([k]))
    xi, w = quadrature.rule(breaks, 7)
    s = 1 + e - 2 * k * xi
    assert float((w / s**3).sum()) == pytest.approx((s0 + s1) / (2 * s0**2 * s1**2), rel=1e-11, abs=0)
    plain_xi, plain_w = quadrature.rule(np.zeros((1, 0)), 7)
    plain = float((plain_w / (1 + e - 2 * k * plain_xi) ** 3).sum())
    if d[0] < 0.1:  # without the grading one panel is far off
        assert abs(plain / ((s0 + s1) / (2 * s0**2 * s1**2)) - 1) > 1e-6


def test_rule_drops_repeated_breakpoints():
    xi, w = quadrature.rule(np.array([[0.5, 0.5, 0.0, 1.0], [0.25, 0.75, 0.75, 1.0]]), 3)
    assert xi.shape == (2, 9)  # at most three panels a row
    np.testing.assert_allclose(w.sum(axis=1), 1.0, rtol=1e-15)
    assert np.all(w[0, 6:] == 0)  # the first row has two panels
    empty = quadrature.rule(np.zeros((0, 3)), 5)
    assert empty[0].shape[0] == 0


def test_layer_breakpoints_leave_no_sliver_at_either_face():
    """No panel end lies within MIN_LAYER_PANEL/rate of a face (such an end is moved onto the face): every
    end is 0, 1 or in [MIN/rate, 1 − MIN/rate] (module docstring), for layer centres swept through the
    strip and past its far face (x = rate)."""
    from lasmp.inflation.quadrature import MIN_LAYER_PANEL

    rate = np.full(400, 50.0)
    x0 = np.linspace(0.0, 80.0, 400)
    for face in (0, 1):
        xi = quadrature.layer_breakpoints(rate, [x0], face=face)
        inner = xi[(xi > 0.0) & (xi < 1.0)]
        assert inner.size and inner.min() >= MIN_LAYER_PANEL / 50.0 * (1 - 1e-12)
        assert inner.max() <= 1.0 - MIN_LAYER_PANEL / 50.0 * (1 - 1e-12)


def test_the_rules_complement_is_one_minus_each_node_to_a_few_ulps_of_itself():
    """η of rule(..., complement=True) is 1 − ξ of the same node (mpmath, from the panel ends and the unit rule)
    to 4ε of η and of its panel's width h (1 − a is rounded where a < 1/2), on panels down to 1e-12 wide at
    ξ = 1, where 1 − fl(ξ) keeps only ε/4 absolute of it."""
    import mpmath as mp

    from lasmp.inflation.quadrature import unit_rule

    breaks = np.array([[0.3, 1.0 - 1e-6, 1.0 - 1e-9, 1.0 - 1e-12], [0.5, 0.5, 0.9, 1.0]])
    xi, w, eta = quadrature.rule(breaks, 5, complement=True)
    plain_xi, plain_w = quadrature.rule(breaks, 5)
    np.testing.assert_array_equal(xi, plain_xi)
    np.testing.assert_array_equal(w, plain_w)
    x = unit_rule(5)[0]
    with mp.workdps(40):
        for row, b in enumerate(breaks):
            ends = sorted({0.0, 1.0, *b})
            exact = [(1 - (mp.mpf(a) + (mp.mpf(c) - mp.mpf(a)) * mp.mpf(float(t))), c - a)
                     for a, c in zip(ends, ends[1:]) for t in x]
            for j, (value, h) in enumerate(exact):
                assert abs(eta[row, j] - value) <= 4 * np.finfo(float).eps * (abs(value) + h), (row, j)
    assert np.abs(eta[0, -5:] - (1.0 - xi[0, -5:])).max() > 1e-5 * eta[0, -5:].max()  # what 1 − ξ would have lost


def test_a_thin_layer_lit_through_the_back_face_is_the_mirror_image_within_the_estimates():
    """One stage through the back face is the front one mirrored: curvature of the other sign.  With a layer
    2e-9 of the thickness (σ0 H/λ̄ = 5.8e9), 1 − ξ at nodes near ξ = 1 kept ε/4 absolute only, the light
    e^{−σ0 depth} rate ε/4 ≈ 4e-7 relative: the two curvatures were 4.8 (rtol 1e-10) and 28 (1e-12) times
    their summed estimates apart, both with status 0."""
    from lasmp.strip import temporary_shape_result

    p = dict(stretch=1.5, H=1e-3, I0=1000.0, sigma0=5.84e9 * 1.5 / 1e-3, A=2e-5, T=6e6, mu1=1e6, mu2=5e6)
    for rtol in (1e-10, 1e-12):
        front = temporary_shape_result(**p, rtol=rtol)
        back = temporary_shape_result(**p, program=[{"face": "back"}], rtol=rtol)
        assert front.status == 0 and back.status == 0
        assert abs(float(front.curvature) + float(back.curvature)) <= float(front.error) + float(back.error)
