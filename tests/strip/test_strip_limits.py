"""Limits of the strip that could fail: the original strip, the flat strip's closed forms, symmetry, sign."""

import numpy as np
import pytest
from scipy.integrate import quad
from scipy.optimize import brentq

from lasmp.strip import temporary_shape_result
from lasmp.strip.problem import Stage, set_up
from lasmp.strip.newton import solve

DEFAULTS = dict(stretch=1.5, H=1e-3, I0=1000.0, sigma0=5000.0, A=2e-5, T=600.0, mu1=1e6, mu2=5e6)


def plane_strain_stretch(mu1, mu2_alpha, stretch):
    """λ of μ1(λ² − λ⁻²) + μ2 α((λ/λ̄)² − (λ̄/λ)²) = 0 by brentq on [1, λ̄] (or [λ̄, 1])."""
    def f(lam):
        return mu1 * (lam**2 - lam**-2) + mu2_alpha * ((lam / stretch) ** 2 - (stretch / lam) ** 2)
    lo, hi = sorted((1.0, stretch))
    return brentq(f, lo, hi, xtol=1e-15, rtol=1e-15) if lo < hi else 1.0


@pytest.mark.parametrize("change", [{"mu2": 0.0}, {"T": 0.0}, {"A": 0.0}, {"I0": 0.0}, {"stretch": 1.0},
                                    {"scene": {"light_source": "none"}}, {"scene": {"photochemistry": "none"}}])
def test_no_light_made_network_gives_the_original_strip(change):
    res = temporary_shape_result(**{**DEFAULTS, **change})
    assert res.status == 0
    assert res.curvature == 0.0 and res.angle_per_length == 0.0
    assert res.stretch_mid == 1.0 and res.thickness == DEFAULTS["H"]


@pytest.mark.parametrize("stretch", [0.7, 1.01, 1.5, 3.0])
@pytest.mark.parametrize("mu2", [1e4, 5e6, 1e8])
def test_uniform_alpha_is_flat_with_the_closed_form_stretch(stretch, mu2):
    res = temporary_shape_result(**{**DEFAULTS, "sigma0": 0.0, "stretch": stretch, "mu2": mu2})
    alpha = 2e-5 * 1000.0 * 600.0 / (1 + 2e-5 * 1000.0 * 600.0)  # (2.5), no attenuation
    lam = plane_strain_stretch(1e6, mu2 * alpha, stretch)
    assert res.status == 0 and res.curvature == 0.0 and res.angle_per_length == 0.0
    assert float(res.stretch_mid) == pytest.approx(lam, rel=1e-14, abs=0)
    assert res.stretch_front == res.stretch_mid == res.stretch_back
    assert float(res.thickness) == pytest.approx(DEFAULTS["H"] / lam, rel=1e-14, abs=0)  # plane strain: H/λ


@pytest.mark.parametrize("scene", [{"photochemistry": "saturated"}, {"photochemistry": "uniform"},
                                   {"attenuation": "none"}])
def test_scenes_with_a_uniform_alpha_are_flat(scene):
    res = temporary_shape_result(**DEFAULTS, scene=scene)
    assert res.status == 0 and res.curvature == 0.0 and res.stretch_mid > 1.0


def test_a_law_that_reads_no_light_keeps_its_alpha_in_the_dark():
    """No light makes a law that reads it the null law, α ≡ 0; ``saturated`` reads none (α ≡ 1 whatever
    the light), so in a dark scene it keeps α = 1: the flat strip of the closed-form stretch with μ2 α = μ2."""
    res = temporary_shape_result(**DEFAULTS, scene={"photochemistry": "saturated", "light_source": "none"})
    assert res.status == 0 and res.curvature == 0.0
    assert float(res.stretch_mid) == pytest.approx(plane_strain_stretch(1e6, 5e6, 1.5), rel=1e-14, abs=0)
    dark = temporary_shape_result(**DEFAULTS, scene={"light_source": "none"})  # closed_form reads the light
    assert dark.stretch_mid == 1.0


def test_flat_limit_is_continuous():
    """σ0 → 0: the curvature vanishes linearly in σ0 and the stretch tends to the closed form (no special case).

    At σ0 H/λ̄ ≲ 1e-4 the curvature rests on α's variation of ~1e-5 of α: rounding leaves it ~1e-9
    relative, which the solver's status (−5) and error estimate say.
    """
    sigma0 = np.array([1e-2, 1e-1, 1.0, 10.0])
    res = temporary_shape_result(**{**DEFAULTS, "sigma0": sigma0})
    flat = temporary_shape_result(**{**DEFAULTS, "sigma0": 0.0})
    assert np.all(res.status[2:] == 0) and np.all(res.status[:2] == -5) and np.all(res.curvature > 0)
    assert np.all(res.error[:2] < 1e-7 * res.curvature[:2])
    slope = res.curvature / sigma0
    assert np.allclose(slope[:3], slope[0], rtol=2e-3)  # ∝ σ0 (the next order is σ0 H/λ̄ ~ 1e-3)
    assert abs(float(res.stretch_mid[0] - flat.stretch_mid)) < 1e-6


def test_alpha_symmetric_about_the_mid_plane_gives_no_curvature():
    """Two irradiations at the same stretch, from either face, make α(X) = α(H − X): the strip stays flat.

    The stretch is then that of the flat strip with the mean extent (both faces' networks at λ̄).
    """
    prob = set_up(DEFAULTS)
    first = prob.stages[0]
    prob.stages.append(Stage(first.fx, first.p, first.depth_scale, face=1))
    res = solve(prob, 1e-10)
    one = temporary_shape_result(**DEFAULTS)
    assert res.status == 0
    assert abs(float(res.curvature)) < 1e-9 * float(one.curvature)
    mean, _ = quad(lambda X: 2 * float(first.alpha(np.array([X / 1e-3]), np.array([0]))[0]), 0, 1e-3,
                   epsabs=0, epsrel=1e-13, limit=200)
    lam = plane_strain_stretch(1e6, 5e6 * mean / 1e-3, 1.5)
    assert float(res.stretch_mid) == pytest.approx(lam, rel=1e-12, abs=0)


def test_sign_of_the_curvature():
    """Stretched: the irradiated face keeps more stretch and is convex (κ > 0); compressed: the reverse."""
    res = temporary_shape_result(**{**DEFAULTS, "stretch": np.array([0.7, 1.5, 3.0])})
    assert np.all(res.status == 0)
    assert res.curvature[0] < 0 and res.angle_per_length[0] < 0 and res.stretch_front[0] < res.stretch_back[0]
    assert np.all(res.curvature[1:] > 0) and np.all(res.stretch_front[1:] > res.stretch_back[1:])
    # mid-surface curvature and angle per length: r_mid = λ_mid/|κ|
    assert np.allclose(res.curvature, res.angle_per_length / res.stretch_mid, rtol=1e-15)
    # the stretch lies between the original network's rest (1) and the light-made one's (λ̄)
    assert np.all((res.stretch_mid - 1) * (res.stretch_mid - np.array([0.7, 1.5, 3.0])) < 0)


def test_uniaxial_mode_matches_the_abaqus_material_check():
    """α = 5/7, μ2/μ1 = 3, λ̄ = 3: λ³ = (μ1 + μ2 α λ̄)/(μ1 + μ2 α/λ̄²) = 6."""
    res = temporary_shape_result(mode="uniaxial", stretch=3.0, mu1=1e6, mu2=3e6, scene={"photochemistry": "uniform"},
                                 alpha0=5 / 7)
    assert float(res.stretch_mid) == pytest.approx(6 ** (1 / 3), rel=1e-15, abs=0)
    assert float(res.stretch_mid) == pytest.approx(1.8171205928321397, rel=1e-15, abs=0)
    assert res.curvature == 0.0 and res.status == 0
    assert float(res.thickness) == pytest.approx(1e-3 / 6 ** (1 / 6), rel=1e-15, abs=0)  # free width: H/√λ


def test_uniaxial_mode_closed_form_with_unattenuated_light():
    res = temporary_shape_result(mode="uniaxial", **{**DEFAULTS, "sigma0": 0.0})
    alpha = 12.0 / 13.0
    assert float(res.stretch_mid) ** 3 == pytest.approx((1e6 + 5e6 * alpha * 1.5) / (1e6 + 5e6 * alpha / 1.5**2),
                                                        rel=1e-14, abs=0)


def test_a_step_that_is_not_finite_is_status_minus_3(default_rule):
    """A network modulus that is NaN makes Newton's step NaN: the point stops after that step with
    status −3 (module docstring of lasmp.strip.newton), not −2 (iterations exhausted)."""
    from lasmp.strip import flexure
    from lasmp.strip.newton import Rule, newton

    rule, e = default_rule
    moduli = [np.full_like(rule.nets.moduli[0], np.nan)]
    bad = Rule(rule.idx, rule.breaks, rule.xi, rule.w, flexure.Networks(moduli, rule.nets.rests, rule.nets.squares,
                                                                      rule.nets.stiff))
    it = newton(bad, e, np.zeros(1), 1e-10, 40)
    assert it.status.tolist() == [-3] and it.nit.tolist() == [1]


def test_a_step_keeps_s_above_a_tenth_of_its_value_at_each_face(default_rule):
    """The step fraction keeps s = 1 + e − 2kξ at both faces at or above TO_BOUNDARY of its present value
    (the domain s > 0): from a strip far too long and curled (s0 = 11, s_H = 3), Newton's full step
    would take s at the front face far below 0 (it falls like −s³ there) while the back's grows; it is
    cut to land at TO_BOUNDARY s0 or above, and the back face stays above its bound too."""
    from lasmp.strip.newton import TO_BOUNDARY, _step_length

    rule, _ = default_rule
    e, k = np.array([10.0]), np.array([4.0])
    S = rule.sums(e, k)
    de, dk = S.newton_step()
    s0, sH = 1.0 + e, 1.0 + e - 2.0 * k
    assert s0 + de < 0 < de - 2 * dk  # the full step leaves the domain at the front face only
    tau = _step_length(rule, np.arange(1), e, k, de, dk, S, np.full(1, np.nan))
    assert 0 < tau[0] < 1
    assert s0[0] + tau[0] * de[0] >= TO_BOUNDARY * s0[0] * (1 - 1e-12)
    assert sH[0] + tau[0] * (de[0] - 2 * dk[0]) >= TO_BOUNDARY * sH[0]


def test_the_line_search_lowers_the_energy(default_rule):
    """A step past the minimum along Newton's direction (2.2 × the Newton step, which a quadratic energy
    would climb on, from −2.2 to +0.22 of the decrement) is cut until the energy falls by the Armijo
    margin: the energy after the step taken is below the energy before it."""
    from lasmp.strip.newton import _step_length

    rule, e = default_rule
    k = np.zeros(1)
    S = rule.sums(e, k)
    de, dk = S.newton_step()
    de, dk = 2.2 * de, 2.2 * dk
    tau = _step_length(rule, np.arange(1), e, k, de, dk, S, np.full(1, np.nan))
    before, after = rule.energy(e, k), rule.energy(e + tau * de, k + tau * dk)
    assert tau[0] < 1 and after[0] < before[0]


@pytest.mark.parametrize("extra", [{}, {"stretch": 3.0, "mu2": 5e8}])
def test_the_thickness_at_both_ends_of_length_range_against_the_reference(extra):
    # a 1 nm film: κ tends to a constant as H → 0 (21.37 1/m here) while the solver holds κH to ~1e-16, so at
    # rtol 1e-10 the point is flagged −5 with an honest estimate; below 1e-18 m κH was under rounding and the
    # strip came out flat with status 0, hence the bound.  1e9 m: status 0 and accurate.
    from lasmp.params.vocabulary import LENGTH_RANGE
    from lasmp.strip import reference

    for H, status in ((LENGTH_RANGE[0], -5), (LENGTH_RANGE[1], 0)):
        p = {**DEFAULTS, **extra, "H": H}
        res = temporary_shape_result(**p)
        ref = float(reference.temporary_shape(guess=(float(res.stretch_front), float(res.angle_per_length)),
                                              dps=34, **p)[0])
        assert res.status == status
        assert abs(float(res.curvature) - ref) <= float(res.error)
        if status == 0:
            assert abs(float(res.curvature) - ref) <= 1e-10 * abs(ref)
    with pytest.raises(ValueError, match=r"parameter 'H' = 1e-10 m is out of range: must be >= 1e-09 m and <= 1e\+09 m"):
        temporary_shape_result(**{**DEFAULTS, "H": 1e-10})


@pytest.mark.parametrize("end, extra", [(0, {}), (1, {}), (0, {"sigma0": 1e6}), (1, {"sigma0": 1e6}), (0, {"H": 1e9})],
                         ids=["smallest", "largest", "smallest-thin-layer", "largest-thin-layer", "smallest-thick"])
def test_the_stretch_at_both_ends_of_stretch_range_against_the_reference(end, extra):
    # beyond STRETCH_RANGE status 0 was wrong: κ = 0 with error 0 at λ̄ = 1e20 (it is ~1.4e-8 1/m), NaN at 1e100;
    # at its ends the estimates bound the errors and −5 flags where the tolerance is not met
    from lasmp.params.vocabulary import STRETCH_RANGE
    from lasmp.strip import reference

    p = {**DEFAULTS, **extra, "stretch": STRETCH_RANGE[end]}
    res = temporary_shape_result(**p)
    curvature, stretch_mid = (float(v) for v in reference.temporary_shape(
        guess=(float(res.stretch_front), float(res.angle_per_length)), dps=34, **p)[:2])
    assert res.status in (0, -5)
    assert abs(float(res.curvature) - curvature) <= float(res.error)
    assert abs(float(res.stretch_mid) - stretch_mid) <= float(res.stretch_error)
    if res.status == 0:
        assert abs(float(res.curvature) - curvature) <= 1e-9 * abs(curvature)


def test_a_stretch_beyond_stretch_range_is_refused_in_the_call_and_in_a_stage():
    from lasmp.params.vocabulary import STRETCH_RANGE

    assert STRETCH_RANGE == (1e-6, 1e6)
    with pytest.raises(ValueError, match=r"parameter 'stretch' = 1e\+07 is out of range: must be >= 1e-06 and <= "
                                         r"1e\+06"):
        temporary_shape_result(**{**DEFAULTS, "stretch": 1e7})
    with pytest.raises(ValueError, match=r"program stage 2: parameter 'stretch' = 1e-07 is out of range"):
        temporary_shape_result(program=[{"stretch": 1.3}, {"stretch": 1e-7, "face": "back"}])


def test_the_flat_strip_at_the_largest_stretch_has_the_closed_form_stretch():
    # α ≡ 1: λ⁴ = (μ1 + μ2 λ̄²)/(μ1 + μ2/λ̄²), by brentq (a separate solution of the same balance)
    res = temporary_shape_result(**{**DEFAULTS, "stretch": 1e6}, scene={"photochemistry": "saturated"})
    assert res.status == 0 and res.curvature == 0.0
    lam = plane_strain_stretch(DEFAULTS["mu1"], DEFAULTS["mu2"], 1e6)
    assert float(res.stretch_mid) == pytest.approx(lam, rel=1e-13, abs=0)
    assert abs(float(res.stretch_mid) - lam) <= float(res.stretch_error)


def test_a_value_that_is_not_finite_is_never_kept(monkeypatch):
    # the last guard of lasmp.strip.newton.solve: whatever the stages said, a curvature, stretch or estimate
    # that is not finite is status −3 (beyond STRETCH_RANGE the curvature had been NaN with status 0)
    from lasmp.strip import flexure, newton

    true_shape = flexure.shape

    def nan_at_the_second_point(e, k, H):
        out = true_shape(e, k, H)
        out.curvature[1] = np.nan
        return out

    monkeypatch.setattr(newton.flexure, "shape", nan_at_the_second_point)
    res = temporary_shape_result(**{**DEFAULTS, "T": [600.0, 700.0, 800.0]})
    assert res.status.tolist() == [0, -3, 0]
    assert np.isnan(res.error[1]) and np.isnan(res.stretch_error[1])
    assert np.all(np.isfinite(res.error[[0, 2]]))


def test_a_graded_alpha_that_rounds_to_uniform_has_its_curvature_within_the_estimate():
    """A I0 T = 1.2e28: α = 1 − 1/(1 + d e^{−x}) is 1 in the doubles at every node, so the networks look uniform
    and the strip comes out flat (κ = 0, stage 1), but α is graded by ~1e-28 and the curvature is 3.07e-30 1/m
    (mpmath).  The estimate was 0; now it is the bound on what rounding of α moves κ by, and it holds it."""
    from lasmp.strip import reference

    p = {**DEFAULTS, "A": 1e27}
    res = temporary_shape_result(**p)
    assert res.status == 0 and res.curvature == 0.0 and res.nit == 0  # the closed form of stage 1
    curvature = float(reference.temporary_shape(guess=(float(res.stretch_front), 1e-20), dps=70, **p)[0])
    assert 1e-31 < curvature <= float(res.error) < 1e-11
