"""Extreme parameters against the mpmath reference (lasmp.strip.reference) or closed forms.

Each asks that the error estimate bounds the actual error, and that the point is status 0 where
that estimate is within the tolerance:

* programming stretches λ̄ ≪ 1: the networks keep s_j = λ̄² itself (1 + r_j keeps only r_j's
  absolute ε: at λ̄ = 1e-4 the curvature came out 8e-10 off with an estimate of 2e-12);
"""

import mpmath as mp
import numpy as np
import pytest

from lasmp.strip import reference, temporary_shape_result

BASE = dict(stretch=1.5, H=1e-3, I0=1000.0, sigma0=5000.0, A=2e-5, T=600.0, mu1=1e6, mu2=5e6)


def against_reference(p, dps=25):
    fast = temporary_shape_result(**p)
    curvature, stretch_mid, _, _ = reference.temporary_shape(
        guess=(float(fast.stretch_front), float(fast.angle_per_length)), dps=dps, **p)
    return fast, abs(float(fast.curvature) - float(curvature)), abs(float(fast.stretch_mid) - float(stretch_mid))


@pytest.mark.parametrize("stretch", [1e-4, 1e-3])
def test_small_programming_stretch_matches_reference(stretch):
    fast, err, stretch_err = against_reference(dict(BASE, stretch=stretch))
    assert fast.status == 0
    assert err <= float(fast.error) <= 1e-9 * abs(float(fast.curvature))
    assert stretch_err <= float(fast.stretch_error)


@pytest.mark.parametrize("stretch", [1e-6, 1e-3, 0.3])
def test_flat_strip_at_small_stretch_matches_its_closed_form(stretch):
    """σ0 = 0: α = d/(1 + d) everywhere (d = A I0 T) and λ⁴ = (μ1 + μ2 α λ̄²)/(μ1 + μ2 α/λ̄²)."""
    res = temporary_shape_result(**dict(BASE, stretch=stretch, sigma0=0.0))
    with mp.workdps(40):
        dose = mp.mpf(BASE["A"]) * BASE["I0"] * BASE["T"]
        b, sj = mp.mpf(BASE["mu2"]) / BASE["mu1"] * dose / (1 + dose), mp.mpf(stretch) ** 2
        lam = float(((1 + b * sj) / (1 + b / sj)) ** mp.mpf(0.25))
    assert res.curvature == 0.0
    assert abs(float(res.stretch_mid) - lam) <= float(res.stretch_error)
    # e = λ² − 1 keeps λ² to ε/2 absolute: at λ̄ = 1e-6 (λ² ≈ 5e-7) that is 2e-10 relative, beyond the tolerance
    assert res.status == (0 if stretch > 1e-4 else -5)
    assert float(res.stretch_error) <= (1e-9 if stretch > 1e-4 else 1e-8) * lam
