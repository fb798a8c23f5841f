"""The cycle's kinetics pieces (lasmp.photochem.formulas): N-network formation and cleavage, against solve_ivp."""

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from lasmp.photochem import cleaved_fraction_left, closed_form_extent, stage_extent


def three_stages(A, intensities, times):
    """∂α_j/∂t = A I_j (1 − Σ α)² in stage j (every other α_m constant), integrated numerically."""
    alphas = np.zeros(len(times))
    for j, (I, T) in enumerate(zip(intensities, times)):
        free0 = 1.0 - alphas.sum()
        sol = solve_ivp(lambda t, a: [A * I * (free0 - a[0]) ** 2], (0.0, T), [0.0], rtol=1e-12, atol=1e-15,
                        method="DOP853")
        alphas[j] = sol.y[0, -1]
    return alphas


@pytest.mark.parametrize("intensities, times", [((100.0, 50.0, 200.0), (600.0, 300.0, 1e4)),
                                                ((1e4, 1e4, 1e4), (1.0, 10.0, 100.0)),
                                                ((1.0, 0.0, 5.0), (60.0, 600.0, 6.0))])
def test_stage_extent_is_the_n_network_kinetics(intensities, times):
    A = 2e-5
    expected = three_stages(A, intensities, times)
    free, got = 1.0, []
    for I, T in zip(intensities, times):
        got.append(stage_extent(free, A * I * T))
        free -= got[-1]
    np.testing.assert_allclose(got, expected, rtol=1e-9, atol=1e-14)
    assert sum(got) <= 1.0


def test_one_stage_is_the_closed_form_and_two_compose():
    d = np.array([0.0, 1e-3, 1.0, 1e4])
    np.testing.assert_allclose(stage_extent(1.0, d), closed_form_extent(1.0, d, 1.0), rtol=1e-15)
    first = stage_extent(1.0, d / 3)
    np.testing.assert_allclose(first + stage_extent(1.0 - first, 2 * d / 3), stage_extent(1.0, d), rtol=1e-13)


def test_cleavage_leaves_an_exponential_fraction():
    b, t = 3e-3, 500.0
    sol = solve_ivp(lambda _, a: [-b * a[0]], (0.0, t), [0.7], rtol=1e-12, atol=1e-15, method="DOP853")
    assert 0.7 * cleaved_fraction_left(b * t) == pytest.approx(sol.y[0, -1], rel=1e-10, abs=0)
    assert cleaved_fraction_left(0.0) == 1.0
