"""The second network's quadrature: construction, convergence, cut-off and its error estimate.

Checked against things that could disagree: the panels' direct node formula, the mpmath
reference (lasmp.reference, 30 digits, the thesis's r-form integrands, full wall), a
30-node rule on the same panels, and the geometric convergence that Gauss–Legendre must
show when every panel keeps its singularities at a fixed relative distance.
"""

import functools

import numpy as np
import pytest

from lasmp import reference
from lasmp.inflation import pressure_difference, quadrature, second_network
from lasmp.inflation.problem import set_up
from lasmp.params.inflation import defaults

NAMES = ("Ri", "Ro", "Rbar_i", "mu1", "mu2", "A", "power", "T")


def test_rule_from_panel_maps_is_gauss_legendre_on_each_panel():
    breaks = np.array([[0.0, 0.1, 0.35, 1.0], [0.0, 2.0, 2.0, 2.0]])
    for n in (3, 7):
        s, w = quadrature.gauss_legendre(breaks, n)
        x, wx = np.polynomial.legendre.leggauss(n)
        for i in range(2):
            a, h = breaks[i, :-1, None], np.diff(breaks[i])[:, None]
            np.testing.assert_allclose(s[i], (a + h * (x + 1) / 2).ravel(), rtol=1e-15, atol=1e-16)
            np.testing.assert_allclose(w[i], (h * wx / 2).ravel(), rtol=1e-14, atol=0)
        # integrates polynomials of degree 2n − 1 exactly, zero-width panels add nothing
        np.testing.assert_allclose((w * s ** (2 * n - 1)).sum(axis=1), breaks[:, -1] ** (2 * n) / (2 * n), rtol=1e-13)


@functools.lru_cache(maxsize=None)
def box_sample(geometry, size=300, seed=3):
    """Points over the issue's box (σ0, T, R̄i/Ri, Ro/Ri at random; 10 % without attenuation) and a u each."""
    rng = np.random.default_rng(seed)
    d = defaults(geometry)
    T = 10 ** rng.uniform(-3, 8, size)
    sigma0 = np.where(rng.uniform(size=size) < 0.1, 0.0, 10 ** rng.uniform(0, 7, size))
    Rbar_i = d["Ri"] * (1 + rng.uniform(0, 1, size) * (9 if geometry == "cylinder" else 4))
    Ro = d["Ri"] * rng.uniform(1.001, 5, size)
    prob = set_up(geometry, "general", None, dict(T=T, sigma0=sigma0, Rbar_i=Rbar_i, Ro=Ro))
    u = prob.p["ubar"] * rng.uniform(0, 1, size)
    return prob, u


@pytest.mark.parametrize("geometry", ["cylinder", "ball"])
@pytest.mark.parametrize("rtol", [1e-4, 1e-7, 1e-10])
def test_nodes_for_rtol_meet_rtol_and_the_error_estimate_is_honest(geometry, rtol):
    prob, u = box_sample(geometry)
    idx = np.arange(u.size)
    n = quadrature.nodes_for_rtol(rtol)
    rule = second_network.GaussLegendre(prob, n, rtol)
    value = rule.pressure(u, idx)
    exact = second_network.GaussLegendre(prob, 30, rtol).pressure(u, idx)
    true = np.abs(value - exact)
    assert np.all(true <= rtol * np.abs(exact))
    estimate = rule.error(u, idx, value=value)
    # the n+2 rule's difference is at most a few times below the true error (measured ≤ 5×)
    assert np.all(true <= 10 * estimate + 1e-14 * np.abs(exact))


@pytest.mark.parametrize("geometry", ["cylinder", "ball"])
def test_gauss_legendre_converges_geometrically_on_the_constructed_panels(geometry):
    """Thin layer (σ0 = 1e6) and long irradiation: the error must fall geometrically with the
    nodes per panel (ρ² per node in the Bernstein-ellipse bound), on average by more than 15
    per node (panels' contributions of both signs make single steps uneven)."""
    p = {**defaults(geometry), "sigma0": 1e6, "T": 1e5}
    prob = set_up(geometry, "general", None, {k: p[k] for k in (*NAMES, "sigma0")})
    u, idx = 0.5 * prob.p["ubar"], np.arange(1)
    exact = second_network.GaussLegendre(prob, 30, 1e-10).pressure(u, idx)
    errors = np.array([abs(float(second_network.GaussLegendre(prob, n, 1e-10).pressure(u, idx)[0] / exact[0] - 1))
                       for n in range(2, 8)])
    factors = errors[:-1] / errors[1:]
    assert np.all(factors > 3)
    assert np.exp(np.mean(np.log(factors))) > 15
    assert errors[-1] < 1e-10  # n = 7 is the rule for rtol = 1e-10


@pytest.mark.parametrize("geometry", ["cylinder", "ball"])
def test_cut_layer_meets_rtol_against_the_full_wall_in_mpmath(geometry):
    """σ0 = 1e6: the integral stops at x0 + ln(100/rtol), 1/100 of the wall; mpmath integrates it all."""
    d = defaults(geometry)
    ri = 0.5 * (d["Ri"] + d["Rbar_i"])
    p = {k: d[k] for k in NAMES}
    fast = pressure_difference(geometry, ri, network="second", sigma0=1e6, rtol=1e-10)
    ref = float(reference.pressure_difference(geometry, ri, network="second", sigma0=1e6, dps=30, **p))
    assert abs(fast / ref - 1) <= 1e-10
    prob = set_up(geometry, "general", None, {**p, "sigma0": 1e6})
    end = second_network.GaussLegendre(prob, 7, 1e-10).breaks[0, -1]
    assert end < 0.02 * prob.p["wall"][0]  # the cut-off is active here


@pytest.mark.parametrize("rtol", [1e-4, 1e-6, 1e-8, 1e-10, 1e-12])
def test_a_cleavage_layer_meets_rtol_against_its_closed_form(rtol):
    """The fraction a recovery leaves, exp(−D e^{−x}) (x = σ_rec depth, D the dose at the surface), on the
    cleavage layer's panels with a recovery's nodes: ∫_0^X exp(−D e^{−x}) dx = E1(D e^{−X}) − E1(D)
    (t = D e^{−x}), to rtol and within |Q_{n+2} − Q_n| (plus rounding).  With the offsets stopping at −3
    the fraction's climb from x0 − 4 to x0 − 3 (1.8e-24 to 1.9e-9) sat in the panel from the surface:
    up to 3 rtol off and 900× the estimate."""
    from scipy.special import exp1

    lnD = np.linspace(0.5, 60.0, 120)
    D, X = np.exp(lnD), lnD + 30.0
    layer = quadrature.layer_breakpoints(lnD, np.ones_like(lnD), X, quadrature.CLEAVAGE_OFFSETS)
    breaks = quadrature.merge_breakpoints([np.zeros((lnD.size, 1)), X[:, None], layer], X)
    n = quadrature.recovery_nodes(rtol)

    def rule(m):
        x, w = quadrature.gauss_legendre(breaks, m)
        return (w * np.exp(-D[:, None] * np.exp(-x))).sum(axis=1)

    exact = exp1(D * np.exp(-X)) - exp1(D)
    value = rule(n)
    assert np.all(np.abs(value - exact) <= rtol * exact)
    assert np.all(np.abs(value - exact) <= np.abs(rule(n + 2) - value) + 1e-14 * exact)
