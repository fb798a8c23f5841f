"""photochemistry: uniform — an optically thin sample, α = α0 given directly (thesis §2.2).

The worked example of a new photochemistry law: src/lasmp/photochem/uniform.py and this file
are all it takes.  Checked against the closed form's limits (α0 = 1 is the "simple" model,
α0 → 0 gives ri → Ri linearly), against scipy quad + brentq of the thesis's r-form integrands,
and for what it must not do (read the light, build a quadrature).
"""

import numpy as np
import pytest
from scipy.integrate import quad
from scipy.optimize import brentq

from lasmp.inflation import alpha_profile, assemble, pressure_difference, second_network, temporary_radius_result
from lasmp.params.inflation import defaults
from lasmp.params.vocabulary import QUANTITIES
from lasmp.photochem.uniform import Uniform
from lasmp.scene import OPTIONS, Scene

#: read by tests/test_scene.py::test_every_option_has_a_test
SCENE_OPTION_TESTS = {"photochemistry": ("uniform",)}
SCENE = {"photochemistry": "uniform"}
GEOMETRIES = ["cylinder", "ball"]
K = {"cylinder": 2, "ball": 3}


@pytest.mark.parametrize("geometry", GEOMETRIES)
def test_scene_option(geometry):
    """The scene accepts the value; the body takes a temporary shape between Ri and the simple model's."""
    assert "uniform" in OPTIONS["photochemistry"] and Scene(SCENE)["photochemistry"] == "uniform"
    res = temporary_radius_result(geometry, scene=SCENE)  # default α0 = 0.5
    simple = temporary_radius_result(geometry, model="simple")
    assert res.status == 0 and defaults(geometry)["Ri"] < res.x < simple.x


@pytest.mark.parametrize("geometry", GEOMETRIES)
def test_no_light_and_no_quadrature(geometry):
    fx = assemble.effects(Scene(SCENE), geometry)
    assert fx.parameters == ("alpha0",) and fx.second_network is second_network.Uniform
    res = temporary_radius_result(geometry, scene=SCENE, alpha0=0.3)
    assert res.neval == 0 and res.nfev > 0


@pytest.mark.parametrize("geometry", GEOMETRIES)
def test_limits_of_the_closed_form(geometry):
    simple = temporary_radius_result(geometry, model="simple")
    one = temporary_radius_result(geometry, scene=SCENE, alpha0=1.0)
    assert one.x == simple.x and one.displacement == simple.displacement  # α0 = 1: the simple model
    zero = temporary_radius_result(geometry, scene=SCENE, alpha0=0.0)
    assert zero.status == 0 and zero.x == defaults(geometry)["Ri"] and zero.displacement == 0.0
    small = temporary_radius_result(geometry, scene=SCENE, alpha0=np.array([1e-12, 1e-10, 1e-8])).displacement
    assert np.all(small > 0) and np.allclose(small[1:] / small[:-1], 100.0, rtol=1e-4)  # ri − Ri ∝ α0


@pytest.mark.parametrize("geometry", GEOMETRIES)
def test_against_quad_and_brentq_of_the_r_form_integrands(geometry):
    """Independent of the closed form: scipy quad of (2.20, 2.26 / 2.44, 2.50) with α = α0, brentq on ΔP."""
    k, alpha0 = K[geometry], 0.3
    d = defaults(geometry)
    Ri, Ro, Rbi, mu1, mu2 = (d[n] for n in ("Ri", "Ro", "Rbar_i", "mu1", "mu2"))

    def dP(ri):
        ro = (ri**k + Ro**k - Ri**k) ** (1 / k)

        def f(r, a):  # a = the network's stress-free inner radius
            R = (r**k - ri**k + a**k) ** (1 / k)
            return (R ** (2 * k) - r ** (2 * k)) / (r ** (2 * k - 1) * R**2)

        I1 = quad(f, ri, ro, args=(Ri,), epsabs=0, epsrel=1e-12, limit=200)[0]
        I2 = quad(f, ri, ro, args=(Rbi,), epsabs=0, epsrel=1e-12, limit=200)[0]
        return -(k - 1) * (mu1 * I1 + alpha0 * mu2 * I2)

    # (a bracket inside [Ri, R̄i]: at its ends one integrand vanishes and quad cannot meet epsrel)
    expected = brentq(dP, 1.001 * Ri, 0.999 * Rbi, xtol=1e-15, rtol=1e-14)
    res = temporary_radius_result(geometry, scene=SCENE, alpha0=alpha0)
    assert float(res.x) == pytest.approx(expected, rel=1e-11, abs=0)
    # ΔP2 is linear in α0
    ri = 0.5 * (Ri + Rbi)
    second = pressure_difference(geometry, ri, network="second", scene=SCENE, alpha0=alpha0)
    assert second == pytest.approx(alpha0 * pressure_difference(geometry, ri, network="second", model="simple"),
                                   rel=1e-14, abs=0)


@pytest.mark.parametrize("geometry", GEOMETRIES)
def test_array_alpha0_broadcasts(geometry):
    alpha0 = np.array([0.0, 0.25, 0.5, 1.0])
    Ri = np.array([[0.02], [0.03]])
    res = temporary_radius_result(geometry, scene=SCENE, alpha0=alpha0, Ri=Ri)
    assert res.x.shape == (2, 4) and np.all(res.status == 0) and np.all(res.neval == 0)
    assert np.all(np.diff(res.x, axis=1) > 0)  # more second network, larger temporary radius
    for i in range(2):
        for j in range(4):
            single = temporary_radius_result(geometry, scene=SCENE, alpha0=alpha0[j], Ri=Ri[i, 0])
            assert res.x[i, j] == single.x
    a = alpha_profile(geometry, np.linspace(0, 1, 5), scene=SCENE, alpha0=alpha0[:, None])
    assert a.shape == (4, 5) and np.all(a == alpha0[:, None])  # uniform through the wall


def test_alpha0_is_declared_sweepable_and_checked():
    q = QUANTITIES["alpha0"]
    assert q.family == "photochemistry" and q.sweepable and q.units == "1" and q.cases == ("cylinder", "ball", "strip")
    assert Uniform().extent(np.zeros(3), {"alpha0": 0.4}).tolist() == [0.4] * 3 and Uniform().exposures({}) == []
    for bad in (1.5, -0.1, np.nan):
        with pytest.raises(ValueError, match="'alpha0'"):
            temporary_radius_result("ball", scene=SCENE, alpha0=bad)


def test_alpha0_is_known_to_the_strip_as_to_the_hollow_bodies():
    # known everywhere, read where the law is uniform (the convention of docs/architecture.md): one sweep of
    # alpha0 serves a uniform and a general scene of the strip, as it does the hollow bodies'
    from lasmp.strip import temporary_shape_result

    assert temporary_shape_result(alpha0=0.3).curvature == temporary_shape_result().curvature
    assert temporary_shape_result(scene=SCENE, alpha0=0.3).curvature == 0.0  # uniform α: no curl
    with pytest.raises(ValueError, match="'alpha0'"):
        temporary_shape_result(alpha0=1.5)
