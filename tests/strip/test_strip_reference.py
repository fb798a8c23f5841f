"""The mpmath reference of the strip (lasmp.strip.reference) fails clearly and boundedly from a bad guess.

A guess, or a Newton trial point, with the pole of 1/λ (λ² = λ0² − 2κX = 0) inside [0, H] used to
hang the grading towards the pole (its step never doubled past H, the list of split points grew
to 20 GB); now such a guess is refused, such a trial point is halved away, and the Newton search is
bounded by MAX_NEWTON_STEPS and MAX_EVALUATIONS.
"""

import mpmath as mp
import pytest

from lasmp.strip import reference

#: the strip of lasmp's defaults (SI units), as tests/strip/conftest.py
DEFAULT_STRIP = dict(stretch=1.5, H=1e-3, I0=1000.0, sigma0=5000.0, A=2e-5, T=600.0, mu1=1e6, mu2=5e6)

#: the default strip's solution (λ0, κ [1/m]) to 16 digits, and its curvature [1/m]
SOLUTION = (1.4055552313739699, 142.0843765501158)
CURVATURE = 104.93146463224815


@pytest.mark.parametrize("guess, why", [
    ((1.0, 3000.0), "the pole inside the strip: λ0² − 2κH = −5"),  # ran away to 20 GB before
    ((1.4, 0.0), "κ = 0"),
    ((-1.4, 142.0), "λ0 < 0"),
    ((float("nan"), 142.0), "not a number"),
])
def test_a_guess_that_is_not_a_strip_is_refused(guess, why):
    with pytest.raises(ValueError, match=r"parameter 'guess' = .* is not allowed: must be \(λ0, κ\) .* λ0² − 2κH > 0"):
        reference.temporary_shape(guess=guess, dps=30, **DEFAULT_STRIP)


def test_a_start_whose_newton_steps_cross_the_pole_converges():
    # (3, 10 1/m) is a strip, but Newton's full steps from it put the pole inside [0, H]: those trial points
    # are not evaluated (∇Π = ∞ there), the damping halves them away (before: MemoryError at 1.3 GB)
    curvature, _, lam0, kappa = reference.temporary_shape(guess=(3.0, 10.0), dps=30, **DEFAULT_STRIP)
    assert float(curvature) == pytest.approx(CURVATURE, rel=1e-14)
    assert (float(lam0), float(kappa)) == pytest.approx(SOLUTION, rel=1e-14)


@pytest.mark.parametrize("bound, value", [("MAX_NEWTON_STEPS", 1), ("MAX_EVALUATIONS", 2)])
def test_a_search_that_does_not_converge_within_its_bounds_is_an_error(monkeypatch, bound, value):
    monkeypatch.setattr(reference, bound, value)
    with pytest.raises(ValueError, match=r"Newton's method from the guess \(λ0, κ\) = \(3\.0, 10\.0 1/m\) did not "
                                         r"converge .*give a guess near the solution"):
        reference.temporary_shape(guess=(3.0, 10.0), dps=30, **DEFAULT_STRIP)


def test_a_temporary_shape_that_is_not_a_strip_is_refused_by_the_recovery():
    stage = {"stretch": 1.5, "T": 600.0, "I0": 1000.0, "face": "front"}
    p = {n: DEFAULT_STRIP[n] for n in ("H", "sigma0", "A", "mu1", "mu2")}
    with pytest.raises(ValueError, match=r"parameter 'temporary' = \(1\.0, 3000\.0\) is not allowed"):
        reference.recovered_shape(stages=[stage], temporary=(1.0, 3000.0), T_recovery=600.0, B=2e-5, I0_recovery=1000.0,
                                  sigma0_recovery=5000.0, face="front", guess=SOLUTION, dps=30, **p)


# --------------------------------------------------------------------------- its units


def stiff_limit_curvature(p):
    """β κ as β = μ2/μ1 → ∞, from the moments A_n = ∫ ξⁿ α dξ of α (2.5) (mpmath, 30 digits).

    The stiff network holds s = λ² at s_j = λ̄² up to s − s_j = u − 2kξ = O(1/β): linearised about
    it, (F3) read ∫ ξⁿ [(s_j² − 1)/s_j² + 2β α (u − 2kξ)/s_j²] dξ = 0 (n = 0, 1), so
    k = c (A0/2 − A1)/(2 (A1² − A0 A2)) with c = −(s_j² − 1)/(2β), and κ = k/(H λ̄).
    """
    import mpmath as mp

    with mp.workdps(30):
        lam, H = mp.mpf(p["stretch"]), mp.mpf(p["H"])
        dose, rate = mp.mpf(p["A"]) * p["I0"] * p["T"], mp.mpf(p["sigma0"]) * H / lam
        A = [mp.quad(lambda x, n=n: x**n * dose * mp.exp(-rate * x) / (1 + dose * mp.exp(-rate * x)), [0, 1])
             for n in range(3)]
        k = -(lam**4 - 1) / 2 * (A[0] / 2 - A[1]) / (2 * (A[1] ** 2 - A[0] * A[2]))
        return float(k / (H * lam))


@pytest.mark.parametrize("scale", [1e-100, 1e100])
def test_the_reference_does_not_depend_on_the_unit_of_the_moduli(scale):
    """μ1 and μ2 times one factor leave the strip's shape as it is ((F3) is homogeneous in the moduli).

    mpmath's quadrature stops at an absolute error of 10^-dps: in SI units the integrands at
    μ1 = 1e-94 Pa were integrated to about 1e-8 of themselves (the curvature 1.5e-10 off), those at
    μ1 = 1e106 Pa far past their own digits (33 s instead of 2); now in units of (μ1 + μ2) H.
    """
    p = dict(DEFAULT_STRIP, mu1=DEFAULT_STRIP["mu1"] * scale, mu2=DEFAULT_STRIP["mu2"] * scale)
    curvature = reference.temporary_shape(guess=SOLUTION, dps=34, **p)[0]
    assert abs(float(curvature) / CURVATURE - 1) < 1e-15


def test_the_reference_converges_for_a_stiff_network_from_the_fast_solvers_guess():
    """μ2/μ1 = 1e20: in units of μ1 H the gradient's terms (~1e20) had to cancel to 10^(5 − dps), 20 digits
    past what the quadrature kept, and Newton from the fast solver's guess did not converge (at dps 54, in
    22 s); in units of (μ1 + μ2) H it does, to the stiff limit β κ → 1145.0061567228 1/m (corrections O(1/β))."""
    from lasmp.strip import temporary_shape_result

    p = dict(DEFAULT_STRIP, mu1=1.0, mu2=1e20)
    fast = temporary_shape_result(**p)
    curvature = float(reference.temporary_shape(guess=(float(fast.stretch_front), float(fast.angle_per_length)),
                                                dps=54, **p)[0])
    assert abs(curvature * 1e20 / stiff_limit_curvature(p) - 1) < 1e-14
    assert abs(float(fast.curvature) - curvature) <= float(fast.error)


@pytest.mark.parametrize("face", ["front", "back"])
@pytest.mark.parametrize("kh", [1e-3, 1e-40, -1e-80])
def test_the_recovery_lights_depth_in_a_nearly_flat_temporary_shape(face, kh):
    """|r(0) − r(X)| of radii r ~ λ0/|κ| ≫ H loses log10(r/H) digits: at the working precision alone a
    temporary flexure of κH = 1e-80 (a flat strip's κ, found to 10^(5 − dps)) had every depth 0, so the
    reference lit its whole recovering strip at I0_rec.  Against the closed form of the same depth,
    ∫ dX/λ = 2X/(λ(0) + λ(X)) (front; back: 2(H − X)/(λ(X) + λ(H))), to 30 digits."""
    import mpmath as mp

    with mp.workdps(40):
        H, lam0, X = mp.mpf("1e-3"), mp.mpf("1.5"), mp.mpf("3e-4")
        kappa = mp.mpf(kh) / H
        lam = lambda x: mp.sqrt(lam0**2 - 2 * kappa * x)  # noqa: E731
        exact = 2 * X / (lam0 + lam(X)) if face == "front" else 2 * (H - X) / (lam(X) + lam(H))
        depth = reference.curled_depth(X, lam0, kappa, H, face)
        assert abs(depth - exact) <= mp.mpf("1e-30") * exact


def test_the_reference_programme_keeps_the_free_fraction_after_a_saturating_stage():
    """After a first dose of 1e40, 1e-40 of the groups are free: f = 1/(1 + d1) from the stage's kinetics.  As
    1 − α1 at 30 digits it was 0, and the second stage formed nothing (α2 = 0 against 1e-40)."""
    with mp.workdps(30):
        p = {"H": mp.mpf(1), "A": mp.mpf(1), "sigma0": mp.mpf(0)}
        stages = [{"face": "front", "stretch": 1, "T": mp.mpf(10) ** 40, "I0": 1},
                  {"face": "back", "stretch": 2, "T": mp.mpf(10) ** 45, "I0": 1}]
        alpha = reference._program_alphas(mp.mpf("0.5"), stages, p)
        f1 = 1 / (1 + mp.mpf(10) ** 40)
        expected = f1**2 * mp.mpf(10) ** 45 / (1 + f1 * mp.mpf(10) ** 45)
        assert abs(alpha[1] - expected) <= mp.mpf(10) ** -25 * expected
