"""The mpmath reference of the strip (lasmp.strip.reference) fails clearly and boundedly from a bad guess.

A guess, or a Newton trial point, with the pole of 1/λ (λ² = λ0² − 2κX = 0) inside [0, H] used to
hang the grading towards the pole (its step never doubled past H, the list of split points grew
to 20 GB); now such a guess is refused, such a trial point is halved away, and the Newton search is
bounded by MAX_NEWTON_STEPS and MAX_EVALUATIONS.
"""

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
