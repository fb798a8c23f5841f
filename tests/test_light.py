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
