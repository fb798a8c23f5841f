"""Extreme parameters against the mpmath reference (lasmp.strip.reference) or closed forms.

Each asks that the error estimate bounds the actual error, and that the point is status 0 where
that estimate is within the tolerance:

* programming stretches λ̄ ≪ 1: the networks keep s_j = λ̄² itself (1 + r_j keeps only r_j's
  absolute ε: at λ̄ = 1e-4 the curvature came out 8e-10 off with an estimate of 2e-12);
* a light-made network 1e7 to 1e10 times stiffer than the original one, also in a thin layer;
* the front face compressed to where e = s0 − 1 keeps s0 to ~1e-9 only;
* the bound on rounding (lasmp.strip.flexure.rounding and its cheaper forms) against the same
  sums evaluated exactly (mpmath) from the same floating inputs.
"""

import warnings

import mpmath as mp
import numpy as np
import pytest
from test_strip_reference import stiff_limit_curvature

from lasmp.strip import recovered_shape_result, reference, temporary_shape_result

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
    # e = λ² − 1 keeps λ² to ε/2 absolute: at λ̄ = 1e-6 (λ² ≈ 5e-7) 2e-10 relative, beyond the tolerance
    assert res.status == (0 if stretch > 1e-4 else -5)
    assert float(res.stretch_error) <= (1e-9 if stretch > 1e-4 else 1e-8) * lam


# --------------------------------------------------------------------------- a light-made network far stiffer

STIFF = [dict(BASE, mu1=0.1), dict(BASE, mu2=1e13), dict(BASE, mu2=1e16), dict(BASE, mu2=1e13, stretch=3.0),
         dict(BASE, mu2=1e13, stretch=0.7)]


@pytest.mark.parametrize("p", STIFF, ids=lambda p: f"mu2/mu1={p['mu2'] / p['mu1']:g}-stretch={p['stretch']:g}")
def test_stiff_light_made_network_matches_reference(p):
    """μ2/μ1 from 1e7 to 1e10: Newton stalled at ~1e-16 in (e, k) (status −2) before the strains were formed from e."""
    fast, err, stretch_err = against_reference(p)
    assert fast.status == 0
    assert err <= float(fast.error) <= 1e-9 * abs(float(fast.curvature))
    assert stretch_err <= float(fast.stretch_error)


@pytest.mark.parametrize("change", [dict(mu2=1e13), dict(mu1=0.1)])
def test_stiff_network_in_a_thin_layer_matches_reference(change):
    """σ0 H/λ̄ = 667 and μ2/μ1 ≥ 1e7: α past the layer's cut-off pulls on the stiff network at the strip's strain.

    With the cut-off of a network as stiff as the original one the curvature was 1.4e-11 off
    against an estimate of 2.3e-12; the cut-off now moves on by ln(μ2/(100 μ1)).
    """
    fast, err, stretch_err = against_reference(dict(BASE, sigma0=1e6, **change))
    assert fast.status == 0
    assert err <= float(fast.error) <= 1e-9 * abs(float(fast.curvature))
    assert stretch_err <= float(fast.stretch_error)


def test_front_face_compressed_to_the_rounding_of_e():
    """λ̄ = 1e-6: the front face is compressed to λ² ≈ 1e-7, which e = λ² − 1 keeps to ~1e-9 relative only.

    Newton's steps in e stall there (status −2 before, and the curvature 1e-3 off); now they are
    taken as converged: the curvature and the mid-surface stretch match the reference within
    their estimates, and the status is −5 because the front stretch cannot meet the tolerance.
    """
    fast, err, stretch_err = against_reference(dict(BASE, stretch=1e-6, sigma0=1.0), dps=25)
    assert fast.status == -5
    assert float(fast.stretch_front) ** 2 < 1e-6
    assert err <= float(fast.error) <= 1e-9 * abs(float(fast.curvature))
    assert stretch_err <= float(fast.stretch_error)


# --------------------------------------------------------------------------- the rounding bound itself

ROUNDING_CASES = [BASE, dict(BASE, mu1=0.1), dict(BASE, mu2=1e13, stretch=3.0), dict(BASE, stretch=1e-6, sigma0=1.0),
                  dict(BASE, sigma0=1.0, T=1e6), dict(BASE, stretch=3.0, mu2=1e8, sigma0=1.0, T=1e3),
                  dict(BASE, stretch=0.7, sigma0=1e6, H=1e-2)]


def exact_sums(e, k, xi, w, moduli, stretch, original=1.0):
    """g1, g2 of (F3) in 40 digits from the same floating nodes, weights, moduli and stretch (s_j = λ̄² exactly).

    ``original``: the original network's modulus in the solver's unit (μ1/μ2 at a stiff point, else 1).
    """
    with mp.workdps(40):
        e, k, sj = mp.mpf(e), mp.mpf(k), mp.mpf(stretch) ** 2
        g1 = g2 = mp.mpf(0)
        for x, wt, b in zip(xi, w, moduli):
            if wt == 0:
                continue
            s = 1 + e - 2 * k * mp.mpf(x)
            tau = mp.mpf(original) * (s * s - 1) / s**2 + mp.mpf(b) * (s * s - sj * sj) / (sj * s**2)
            g1 += mp.mpf(wt) * tau
            g2 += mp.mpf(wt) * mp.mpf(x) * tau
        return g1, g2


@pytest.mark.parametrize("p", ROUNDING_CASES)
def test_rounding_bound_bounds_the_rounding_of_the_step(p):
    """|H⁻¹ (g − g_exact)| ≤ (noise_e, noise_k) at the solution, for each form of the bound."""
    from lasmp.strip import newton, quadrature
    from lasmp.strip.problem import set_up

    fast = temporary_shape_result(**p)
    e = np.array([float(fast.stretch_front) ** 2 - 1.0])
    k = np.array([float(fast.angle_per_length) * p["H"]])
    prob, idx = set_up(p), np.arange(1)
    breaks = np.concatenate([prob.breakpoints(idx, 1e-10), quadrature.pole_breakpoints(e, k)], axis=1)
    rule = newton.Rule.build(prob, idx, breaks, quadrature.nodes_for_rtol(1e-10) + 2)
    g1, g2 = exact_sums(e[0], k[0], rule.xi[0], rule.w[0], rule.nets.moduli[0][0], p["stretch"],
                        float(np.reshape(rule.nets.original, (-1,))[0]))
    for mode in (True, "exact", "full"):
        S = rule.sums(e, k, noise=mode)
        det = S.h0[0] * S.h2[0] - S.h1[0] ** 2
        d1, d2 = float(S.g1[0] - g1), float(S.g2[0] - g2)
        de, dk = (S.h1[0] * d2 - S.h2[0] * d1) / (2 * det), (S.h0[0] * d2 - S.h1[0] * d1) / (4 * det)
        assert abs(de) <= S.noise_e[0] and abs(dk) <= S.noise_k[0], mode


# --------------------------------------------------------------------------- beyond the doubles' μ2/μ1


@pytest.mark.parametrize("mu1, mu2", [(1.0, 1e200), (1e-8, 1e300), (1e-50, 1e200)])
def test_a_network_up_to_1e308_times_stiffer_has_the_stiff_limits_curvature(mu1, mu2):
    """In units of μ1 the Hessian of μ2/μ1 = 1e200 was ~1e200 and its determinant overflowed (status −3 with
    overflow warnings); in units of μ2 (lasmp.strip.problem.Problem.weights) the curvature is β⁻¹ times the
    stiff limit's, to rounding, and the mid-surface stretch λ̄ within its estimate, in every mode and with
    a recovery, without a warning."""

    p = dict(BASE, mu1=mu1, mu2=mu2)
    beta = mu2 / mu1
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        res = temporary_shape_result(**p)
        flat = temporary_shape_result(**dict(p, sigma0=0.0), mode="uniaxial")
        rec = recovered_shape_result(**p, T_recovery=300.0)
    exact = stiff_limit_curvature(p) / beta
    assert res.status == 0 and rec.status == 0
    assert abs(float(res.curvature) / exact - 1) < 1e-13
    assert abs(float(res.curvature) - exact) <= float(res.error)
    assert abs(float(res.stretch_mid) - 1.5) <= float(res.stretch_error)
    assert float(flat.stretch_mid) == pytest.approx(1.5, rel=1e-15, abs=0)  # λ³ = (b_1 + α λ̄)/(b_1 + α/λ̄²)
    assert np.isfinite(float(rec.curvature)) and abs(float(rec.curvature)) < 1e-100 and np.isfinite(float(rec.error))


def test_a_network_beyond_the_doubles_stiffer_leaves_the_light_made_networks_alone():
    """μ2/μ1 = 1e600 (μ2/μ1 itself overflows): the original network's weight μ1/μ2 is 0 in the doubles, and the
    strip is the light-made network's alone, flat at λ̄ (its curvature ~1e-597 1/m is below the doubles)."""
    res = temporary_shape_result(**dict(BASE, mu1=1e-300, mu2=1e300))
    assert res.status == 0 and res.curvature == 0.0 and 0.0 < float(res.error) < 1e-20
    assert abs(float(res.stretch_mid) - 1.5) <= float(res.stretch_error)


#: programmes at the edges of the ranges that fail honestly (−2: a face's λ² lost to rounding; −3: a singular
#: Hessian in the rounding bound), found by the strip audit's random sample; they printed RuntimeWarnings
FAILING_PROGRAMMES = [
    ({"stretch": 46288.42537517633, "H": 0.1999250259192687, "mu1": 6.117641374303482e+179,
      "mu2": 2.8977930142053974e+197, "I0": 323533.5446381099, "T": 0.24785371842728993, "A": 5.033719110215346e+34,
      "sigma0": 0.0009283604050771569},
     [{"stretch": 1.216072112298423e-06, "T": 0.0006628951138274539, "face": "back", "I0": 85084315.71748914},
      {"stretch": 447.86417833964543, "T": 11.485665945697127, "face": "back", "I0": 3956245.1890547983}]),
    ({"stretch": 875656.1352424242, "H": 0.005005064081784077, "mu1": 2.5640976658953927e-61,
      "mu2": 3.0679267292816897e-47, "I0": 101308.70408474679, "T": 0.2748054558991394, "A": 1.1847846010720849e+69,
      "sigma0": 45099844183625.72},
     [{"stretch": 3.5377990852139256e-06, "T": 0.326287965476956, "face": "back", "I0": 94984951.42248727},
      {"stretch": 0.00862402178847241, "T": 0.001715152349584664, "face": "back", "I0": 20881044.286004923}]),
    ({"stretch": 5616.327013190364, "H": 2.199904268142066e-09, "mu1": 60.90481495607872,
      "mu2": 3.9685210904387807e+24, "I0": 8213072979.716668, "T": 1266843.3345335552, "A": 3.011999365370691e+18,
      "sigma0": 13137882939500.844},
     [{"stretch": 0.0025348977605857735, "T": 83779292.57760061, "face": "back", "I0": 687415315678.2668},
      {"stretch": 0.6743390053631322, "T": 1016371247.2938377, "face": "back", "I0": 84423979.36971419}]),
]


@pytest.mark.parametrize("params, program", FAILING_PROGRAMMES)
def test_an_honest_failure_is_quiet(params, program):
    """Such a point is a status (−2 or −3) with NaN errors, and numpy warns of nothing: it printed 'invalid value in
    sqrt' (the shape of a face past λ = 0) and 'divide by zero' (the rounding bound's singular determinant)."""
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        res = temporary_shape_result(program=program, rtol=1e-6, **params)
    assert int(res.status) in (-2, -3)
    assert np.isnan(res.error) and np.isnan(res.stretch_error)


@pytest.mark.parametrize("name, faint, fainter, power", [
    ("I0", 1e-290, 1e-300, 1), ("A", 1e-290, 1e-300, 1), ("mu2", 1e-290, 1e-300, 1),
    ("mu1", 1e290, 1e300, -1), ("sigma0", 1e290, 1e300, -1),
])
def test_a_vanishing_light_made_network_curls_the_strip_linearly_without_a_warning(name, faint, fainter, power):
    """κ ∝ its dose, its modulus (1/μ1; 1/σ0 in a thin skin) as the network vanishes: 1e-10 apart here, the
    curvature too.  Newton's step limit s0/(−δe) overflowed to inf there (an overflow RuntimeWarning)."""
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        a, b = (temporary_shape_result(**{**BASE, name: v}) for v in (faint, fainter))
    assert a.status == b.status == 0
    assert float(b.curvature) == pytest.approx(float(a.curvature) * (fainter / faint) ** power, rel=1e-9, abs=0)

