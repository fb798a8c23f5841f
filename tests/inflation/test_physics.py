"""Checks that could fail: closed forms against quadrature, limits, bounds, monotonicity,
the thesis's observations at the defaults, and hypothesis properties over the box."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.integrate import quad
from scipy.optimize import minimize_scalar

from lasmp import reference
from lasmp.inflation import alpha_profile, pressure_difference, temporary_radius, temporary_radius_result
from lasmp.params.inflation import defaults

K = {"cylinder": 2, "ball": 3}


def r_form_original(geometry, ri, Ri, Ro, mu1):
    """ΔP1 by scipy quad of the thesis's r-form integrand (2.20, 2.44)."""
    k = K[geometry]
    ro = (ri**k + Ro**k - Ri**k) ** (1 / k)

    def f(r):
        R = (r**k - ri**k + Ri**k) ** (1 / k)
        return (R ** (2 * k) - r ** (2 * k)) / (r ** (2 * k - 1) * R**2)

    return -(k - 1) * mu1 * quad(f, ri, ro, epsabs=0, epsrel=1e-13, limit=200)[0]


@pytest.mark.parametrize("geometry", ["cylinder", "ball"])
@pytest.mark.parametrize("Ro_over_Ri", [1.001, 4 / 3, 5.0])
@pytest.mark.parametrize("stretch", [1.01, 1.7, 3.0, 10.0])
def test_closed_form_original_network_against_quadrature(geometry, Ro_over_Ri, stretch):
    Ri, k = 0.03, K[geometry]
    ri = stretch * Ri
    closed = pressure_difference(geometry, ri, network="original", Ri=Ri, Ro=Ro_over_Ri * Ri)
    # the float r-form itself loses eps·ri/(ro − ri) in its interval length on thin walls
    ro = (ri**k + (Ro_over_Ri * Ri) ** k - Ri**k) ** (1 / k)
    rel = 1e-12 + 8 * np.finfo(float).eps * ri / (ro - ri)
    assert closed == pytest.approx(r_form_original(geometry, ri, Ri, Ro_over_Ri * Ri, 1e6), rel=rel, abs=0)


@pytest.mark.parametrize("geometry", ["cylinder", "ball"])
@pytest.mark.parametrize("u", [1e-14, 1e-11, 1e-8])
def test_original_network_at_tiny_displacement(geometry, u):
    """Linearisation ΔP1 ≈ 2 (k−1) μ1 (1 − (Ri/Ro)^k) u with relative error O(u), no cancellation."""
    k, Ri, Ro = K[geometry], 0.03, 0.04
    ri = Ri * (1 + u)
    u_exact = (ri - Ri) / Ri  # the displacement ratio the float ri actually represents
    closed = pressure_difference(geometry, ri, network="original", Ri=Ri, Ro=Ro)
    linear = 2 * (k - 1) * 1e6 * (1 - (Ri / Ro) ** k) * u_exact
    assert closed == pytest.approx(linear, rel=10 * u + 1e-13, abs=0)


@pytest.mark.parametrize("geometry", ["cylinder", "ball"])
@pytest.mark.parametrize("ratio", [1e-2, 1e-6])
def test_original_network_compressed_far_below_ri_against_the_mpmath_reference(geometry, ratio):
    """ri ≪ Ri: ri^k was Ri^k (1 + E(u)), which cancels as E → −1 (the ball's ΔP1 −inf at ri = 1e-6 Ri, the
    cylinder's 2e-5 off); right to the rounding of u = ri/Ri − 1 itself, a relative ε/(ri/Ri) in ri."""
    Ri, Ro = 0.03, 0.04
    ri = ratio * Ri
    ref = reference.pressure_difference(geometry, ri, network="original", dps=30, Ri=Ri, Ro=Ro, Rbar_i=2 * Ri,
                                        mu1=1e6, mu2=5e6)
    closed = pressure_difference(geometry, ri, network="original", Ri=Ri, Ro=Ro)
    assert closed == pytest.approx(float(ref), rel=1e-13 + 8 * np.finfo(float).eps / ratio, abs=0)


def test_cylinder_original_network_tends_to_log_ratio():
    """For ri → ∞ the cylinder's ΔP1 → μ1 ln(Ro/Ri) (F(λ) ~ ln λ and λi/λo → Ro/Ri)."""
    Ri, Ro = 0.03, 0.04
    far = pressure_difference("cylinder", 1e4 * Ri, network="original", Ri=Ri, Ro=Ro)
    assert far == pytest.approx(1e6 * np.log(Ro / Ri), rel=1e-8, abs=0)


@pytest.mark.parametrize("geometry", ["cylinder", "ball"])
@pytest.mark.parametrize("sigma0", [5000.0, 1e6])
def test_second_network_against_mpmath(geometry, sigma0):
    d = defaults(geometry)
    ri = 0.5 * (d["Ri"] + d["Rbar_i"])
    fast = pressure_difference(geometry, ri, network="second", sigma0=sigma0)
    p = {k: d[k] for k in ("Ri", "Ro", "Rbar_i", "mu1", "mu2", "A", "power", "T")}
    ref = reference.pressure_difference(geometry, ri, network="second", sigma0=sigma0, dps=30, **p)
    assert fast == pytest.approx(float(ref), rel=1e-12, abs=0)
    assert fast < 0  # the second network pulls towards R̄i


@pytest.mark.parametrize("geometry", ["cylinder", "ball"])
def test_saturated_second_network_closed_form_against_quadrature(geometry):
    """α = 1: ΔP2 is the original network's formula about R̄i; check against quad of (2.26, 2.50)."""
    d, k = defaults(geometry), K[geometry]
    ri = 1.4 * d["Ri"]
    ro = (ri**k + d["Ro"] ** k - d["Ri"] ** k) ** (1 / k)

    def f(r):
        Rb = (r**k - ri**k + d["Rbar_i"] ** k) ** (1 / k)
        return (Rb ** (2 * k) - r ** (2 * k)) / (r ** (2 * k - 1) * Rb**2)

    expected = -(k - 1) * d["mu2"] * quad(f, ri, ro, epsabs=0, epsrel=1e-13)[0]
    assert pressure_difference(geometry, ri, network="second", model="simple") == pytest.approx(expected, rel=1e-11, abs=0)


@pytest.mark.parametrize("geometry", ["cylinder", "ball"])
def test_long_irradiation_without_attenuation_is_the_simple_model(geometry):
    simple = temporary_radius(geometry, model="simple")
    gaps = [abs(temporary_radius(geometry, T=T, sigma0=0.0) / simple - 1) for T in (1e4, 1e7, 1e10, 1e14)]
    assert gaps[-1] < 1e-10
    assert all(a > b for a, b in zip(gaps, gaps[1:]))  # approached monotonically


@pytest.mark.parametrize("quadrature", ["gauss_legendre", "tanhsinh", "quad"])
@pytest.mark.parametrize("geometry", ["cylinder", "ball"])
@pytest.mark.parametrize(
    "change", [{"T": 0.0}, {"A": 0.0}, {"power": 0.0}, {"mu2": 0.0}, {"Rbar_i": 0.03}, {"T": 0.0, "sigma0": 0.0}]
)
def test_no_second_network_gives_back_the_reference_radius(geometry, change, quadrature):
    res = temporary_radius_result(geometry, Ri=0.03, quadrature=quadrature, **change)
    assert res.status == 0 and res.x == 0.03 and res.displacement == 0.0


@pytest.mark.parametrize("geometry", ["cylinder", "ball"])
def test_vanishing_time_gives_vanishing_displacement(geometry):
    T = np.array([1e-6, 1e-4, 1e-2])
    disp = temporary_radius_result(geometry, T=T).displacement
    assert np.all(disp > 0)
    assert np.allclose(disp[1:] / disp[:-1], 100.0, rtol=1e-3)  # linear in T for A T I ≪ 1


@pytest.mark.parametrize("geometry", ["cylinder", "ball"])
def test_bounds_and_monotonicity(geometry):
    d = defaults(geometry)
    T = np.logspace(-3, 8, 23)
    ri_T = temporary_radius(geometry, T=T)
    assert np.all(np.diff(ri_T) > 0)  # more light, more second network, larger temporary radius
    sigma0 = np.concatenate([[0.0], np.logspace(0, 7, 15)])
    ri_s = temporary_radius(geometry, sigma0=sigma0)
    assert np.all(np.diff(ri_s) < 0)  # stronger attenuation, thinner layer, smaller radius
    for ri in (ri_T, ri_s):
        assert np.all((ri >= d["Ri"]) & (ri <= d["Rbar_i"]))
    assert np.all(ri_T < temporary_radius(geometry, model="simple"))


@pytest.mark.parametrize("geometry, depth", [("cylinder", 1 / 3), ("ball", 1 / 4)])
def test_thesis_little_second_network_beyond_the_layer(geometry, depth):
    """Figs 2.2 and 2.7: almost no second network beyond 1/3 (cylinder) and 1/4 (ball) of the wall."""
    d = np.linspace(0, 1, 201)
    a = alpha_profile(geometry, d)
    assert a[0] > 0.8
    assert np.all(a[d >= depth] < 0.1 * a[0])
    assert np.all(np.diff(a) < 0)


def test_thesis_ball_original_network_has_a_maximum():
    """Fig 2.8: the ball's ΔP1(ri) has a maximum (the cylinder's rises towards μ1 ln(Ro/Ri))."""
    Ri = 0.03
    res = minimize_scalar(lambda ri: -pressure_difference("ball", ri, network="original"),
                          bounds=(1.001 * Ri, 5 * Ri), method="bounded", options={"xatol": 1e-10})
    ri_max = res.x
    assert 1.05 * Ri < ri_max < 4.5 * Ri
    peak = pressure_difference("ball", ri_max, network="original")
    assert peak > pressure_difference("ball", np.array([1.01 * Ri, 5 * Ri]), network="original").max()
    ri = np.linspace(1.001 * Ri, 10 * Ri, 200)
    assert np.all(np.diff(pressure_difference("cylinder", ri, network="original")) > 0)


def test_kinetics_cleavage_undoes_the_temporary_shape():
    """Formation then cleavage (light above the critical frequency): the body returns towards Ri."""
    scene = {"photochemistry": "kinetics"}
    formed = temporary_radius("cylinder", scene=scene, B=1e-5, schedule=[{"duration": 600.0}])
    partly = temporary_radius("cylinder", scene=scene, B=1e-5,
                              schedule=[{"duration": 600.0}, {"duration": 1e3, "regime": "cleavage"}])
    undone = temporary_radius("cylinder", scene=scene, B=1e-5,
                              schedule=[{"duration": 600.0}, {"duration": 1e6, "regime": "cleavage"}])
    Ri = defaults("cylinder")["Ri"]
    assert formed == pytest.approx(float(temporary_radius("cylinder")), rel=1e-11, abs=0)
    assert Ri < undone < partly < formed
    assert undone - Ri < 1e-3 * (formed - Ri)


# --- hypothesis properties over the box of the issue -----------------------------------------

box = dict(
    sigma0=st.one_of(st.just(0.0), st.floats(0.0, 7.0).map(lambda e: 10.0**e)),
    T=st.floats(-3.0, 8.0).map(lambda e: 10.0**e),
    rb=st.floats(0.0, 1.0),
    ro=st.floats(1.001, 5.0),
    m=st.floats(-3.0, 3.0).map(lambda e: 10.0**e),
)


@settings(max_examples=40, deadline=None)
@given(geometry=st.sampled_from(["cylinder", "ball"]), **box)
def test_properties_over_the_box(geometry, sigma0, T, rb, ro, m):
    Ri = 0.03
    Rbar_i = Ri * (1 + rb * (9.0 if geometry == "cylinder" else 4.0))
    p = dict(Ri=Ri, Ro=ro * Ri, Rbar_i=Rbar_i, mu2=m * 1e6, sigma0=sigma0)
    res = temporary_radius_result(geometry, T=np.array([T, 2 * T]), **p)
    assert np.all(res.status == 0)
    assert np.all((res.x >= Ri) & (res.x <= Rbar_i))
    assert res.x[0] <= res.x[1]  # monotone in T
    # ΔP changes sign within the error estimate of the root (checked where the float ri
    # resolves the displacement; tiny displacements are checked against mpmath elsewhere)
    e = np.maximum(10 * res.error, 8 * np.spacing(res.x))
    lo = np.maximum(res.x - e, Ri)
    hi = np.minimum(res.x + e, Rbar_i)
    resolved = res.displacement > 1e-6 * Ri
    Ts = np.array([T, 2 * T])
    assert np.all(pressure_difference(geometry, lo, T=Ts, **p)[resolved] <= 0)
    assert np.all(pressure_difference(geometry, hi, T=Ts, **p)[resolved] >= 0)
    assert np.all(res.error <= 1e-9 * res.x)


@pytest.mark.parametrize("geometry,k", [("cylinder", 2), ("ball", 3)])
@pytest.mark.parametrize("stretch", [1e6, 1e10, 1e14])
def test_a_saturated_body_irradiated_far_out_keeps_its_digits(geometry, k, stretch, uniform_root):
    # 1 + c/(R̄i^k + W) cancelled where ri^k ≪ R̄i^k: at R̄i/Ri = 1e14 the ball came out at Ri with status 0
    # (the network holds it at ~9e7 m) and the cylinder 5 % off; at 1e6 both were off by 2e-10, status 0
    Ri, Ro = 3e-6, 4e-6  # (R̄i up to 3e8 m: inside LENGTH_RANGE)
    res = temporary_radius_result(geometry, model="simple", Ri=Ri, Ro=Ro, Rbar_i=Ri * stretch)
    ref = uniform_root(k, Ri, Ro, Ri * stretch, 1e6, 5e6)
    assert res.status == 0
    assert abs(float(res.x) - ref) <= max(float(res.error), 1e-10 * (ref - Ri))
    assert abs(float(res.x) - ref) <= 1e-10 * (ref - Ri)
