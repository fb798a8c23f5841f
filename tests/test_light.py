"""Light sources (2.21–2.22, 2.45–2.46) and attenuation (1.15)."""

import numpy as np
import pytest

from lasmp.light import BeerLambert, CentralSource, NoAttenuation, NoSource, intensity, sphere_area


def test_line_and_point_sources():
    R = np.array([0.03, 0.09])
    assert np.allclose(CentralSource(2).intensity(R, {"power": 1000.0}), 1000.0 / (2 * np.pi * R), rtol=1e-15)
    assert np.allclose(CentralSource(3).intensity(R, {"power": 20.0}), 20.0 / (4 * np.pi * R**2), rtol=1e-15)
    assert CentralSource(2).name == "line" and CentralSource(3).name == "point"
    assert sphere_area(2) == pytest.approx(2 * np.pi) and sphere_area(3) == pytest.approx(4 * np.pi)


def test_power_is_conserved_through_every_shell():
    """Without attenuation the power through a shell of radius R is independent of R."""
    for k, power in ((2, 1000.0), (3, 20.0)):
        R = np.array([0.01, 0.05, 0.3])
        flux = CentralSource(k).intensity(R, {"power": power}) * sphere_area(k) * R ** (k - 1)
        assert np.allclose(flux, power, rtol=1e-14)


def test_beer_lambert_and_null_members():
    p = {"power": 1000.0, "sigma0": 5000.0}
    R = np.array([0.09, 0.0902])
    I = intensity(CentralSource(2), BeerLambert(), R, 0.09, p)
    assert np.allclose(I, 1000.0 / (2 * np.pi * R) * np.exp(-5000.0 * (R - 0.09)), rtol=1e-15)
    assert np.array_equal(intensity(CentralSource(2), NoAttenuation(), R, 0.09, p), CentralSource(2).intensity(R, p))
    assert np.array_equal(intensity(NoSource(), BeerLambert(), R, 0.09, p), np.zeros(2))
    assert NoAttenuation().decay_rate(p) == 0.0 and BeerLambert().decay_rate(p) == 5000.0


def test_only_the_null_source_is_dark():
    assert NoSource().dark and not CentralSource(2).dark and not CentralSource(3).dark


def test_the_face_source_is_I0_at_every_depth_broadcast_with_it():
    """A parallel beam does not spread: I = I0 at every depth, in the depths' shape (broadcast with I0's)."""
    from lasmp.light.face import FaceSource

    depth = np.linspace(0.0, 1e-3, 12).reshape(3, 4)
    np.testing.assert_array_equal(FaceSource().intensity(depth, {"I0": 250.0}), np.full((3, 4), 250.0))
    I0 = np.array([[1.0], [2.0], [3.0]])
    np.testing.assert_array_equal(FaceSource().intensity(depth, {"I0": I0}), np.broadcast_to(I0, (3, 4)))


@pytest.mark.parametrize("x", [1e-16, 1e-12, 3e-9, 9e-9, 2e-8, 1e-3])
def test_coupled_slopes_at_small_doses_match_mpmath(x):
    """The right-hand sides of the coupled rays' equations (lasmp.light.coupled) to 1e-14 where their
    closed forms ln(1 + f0 d)/d and (1 − e^{−D})/D are taken by series (tiny doses) and where not,
    against mpmath at 40 digits: −(σ_u + a) + a ln(1 + f0 d)/d and −σ_u − a α0 (1 − e^{−D})/D."""
    import mpmath as mp

    from lasmp.light.coupled import cleavage_log_fluence_slope, formation_log_fluence_slope

    mp.mp.dps = 40
    sigma_u, a, free, alpha0 = 5000.0, -3000.0, 0.5, 0.8
    d = x / free
    exact_f = -(sigma_u + a) + a * mp.log1p(mp.mpf(free) * mp.mpf(d)) / mp.mpf(d)
    exact_c = -sigma_u - a * alpha0 * (-mp.expm1(-mp.mpf(x))) / mp.mpf(x)
    assert float(formation_log_fluence_slope(d, free, sigma_u, a)) == pytest.approx(float(exact_f), rel=1e-14, abs=0)
    assert float(cleavage_log_fluence_slope(x, alpha0, sigma_u, a)) == pytest.approx(float(exact_c), rel=1e-14, abs=0)


@pytest.mark.parametrize("geometry, option", [("cylinder", "central"), ("cylinder", "line"), ("ball", "central"),
                                              ("ball", "point")])
def test_the_scenes_source_options_build_the_line_and_point_sources(geometry, option):
    """``light_source`` as a scene names it: on the cylinder a line source, I = p/(2π R̄) (2.21–2.22), in
    the ball a point source, I = P/(4π R̄²) (2.45–2.46).  (The scene's "central" is "line" or "point" itself,
    so comparing the two, as tests/test_scene.py does, cannot see a wrong member behind both.)"""
    from lasmp.geometries import GEOMETRIES
    from lasmp.light import SOURCES

    source = SOURCES[option].build(GEOMETRIES[geometry])
    R = np.array([0.03, 0.09])
    expected = 1000.0 / (2 * np.pi * R) if geometry == "cylinder" else 1000.0 / (4 * np.pi * R**2)
    np.testing.assert_allclose(source.intensity(R, {"power": 1000.0}), expected, rtol=1e-15, atol=0)
