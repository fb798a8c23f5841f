"""Hard cases of the inflation solver, each against the independent mpmath reference.

One factor at a time is pushed to an end of the issue's box from the thesis
defaults (Tables 2.1–2.3): σ0 = 1e6 1/m, T = 1e-3 s and 1e8 s, R̄i/Ri = 1.0001
and 10, Ro/Ri = 1.001 and 5, μ2/μ1 = 1e-3 and 1e3, for the cylinder and the
ball (tests/inflation/test_accuracy.py covers corners where several factors are
extreme at once).

Agreement is proved by the reference's own ΔP: lasmp.reference (34 digits, the
thesis's r-form integrands, no shared code) must change sign between
Ri + d(1 − δ) and Ri + d(1 + δ), d the fast solver's displacement and
δ = 1e-8, so the displacement — and with it ri — is within 1e-8 of the true
root, whatever its size.  That needs two reference evaluations instead of a
full root search.  Also asserted: status 0, the bracket the physics gives
(Ri < ri < R̄i), an honest error estimate, and orderings that must hold (more
light or a stiffer second network pulls further; α ≤ 1 pulls no further than
the saturated "simple" model).
"""

import functools

import mpmath as mp
import numpy as np
import pytest

from lasmp import reference
from lasmp.inflation import temporary_radius_result
from lasmp.params.inflation import defaults

NAMES = ("Ri", "Ro", "Rbar_i", "mu1", "mu2", "sigma0", "A", "power", "T")
DELTA = 1e-8  # relative bracket on the displacement ri − Ri


def default_point(geometry):
    d = defaults(geometry)
    return {n: float(d[n]) for n in NAMES}


def hard_point(geometry, factor, value):
    p = default_point(geometry)
    if factor in ("sigma0", "T"):
        p[factor] = value
    elif factor == "Rbar_i/Ri":
        p["Rbar_i"] = value * p["Ri"]
    elif factor == "Ro/Ri":
        p["Ro"] = value * p["Ri"]
    elif factor == "mu2/mu1":
        p["mu2"] = value * p["mu1"]
    return p


CASES = [("sigma0", 1e6), ("T", 1e-3), ("T", 1e8), ("Rbar_i/Ri", 1.0001), ("Rbar_i/Ri", 10.0),
         ("Ro/Ri", 1.001), ("Ro/Ri", 5.0), ("mu2/mu1", 1e-3), ("mu2/mu1", 1e3)]
IDS = [f"{f}={v:g}" for f, v in CASES]


@functools.lru_cache(maxsize=None)
def solve(geometry, factor, value, model="general"):
    p = hard_point(geometry, factor, value)
    return p, temporary_radius_result(geometry, model=model, **p)  # default rtol = 1e-10


@pytest.mark.parametrize("geometry", ["cylinder", "ball"])
@pytest.mark.parametrize("factor, value", CASES, ids=IDS)
def test_hard_case_converges_within_the_physical_bracket_and_agrees_with_the_reference(geometry, factor, value):
    p, res = solve(geometry, factor, value)
    assert res.status == 0, res
    ri, d = float(res.x), float(res.displacement)
    assert np.isfinite(ri) and np.isfinite(d)
    assert p["Ri"] < ri < p["Rbar_i"] and 0.0 < d < p["Rbar_i"] - p["Ri"]
    assert 0.0 < float(res.error) <= 10 * 1e-10 * ri
    with mp.workdps(reference.DEFAULT_DPS):
        below, above = (mp.mpf(p["Ri"]) + mp.mpf(d) * (1 + s * mp.mpf(DELTA)) for s in (-1, 1))
        dp_below, dp_above = (reference.pressure_difference(geometry, r, **p) for r in (below, above))
    # ΔP < 0 below the root (the second network pulls harder than the first resists), > 0 above
    assert dp_below < 0 < dp_above, (float(dp_below), float(dp_above))


@pytest.mark.parametrize("geometry", ["cylinder", "ball"])
def test_orderings_across_the_hard_cases(geometry):
    ri = lambda factor, value, model="general": float(solve(geometry, factor, value, model)[1].x)  # noqa: E731
    base = float(temporary_radius_result(geometry, **default_point(geometry)).x)
    # longer irradiation: more of the second network, a larger temporary radius
    assert ri("T", 1e-3) < base < ri("T", 1e8)
    # a thinner boundary layer (larger σ0) makes less of the second network
    assert ri("sigma0", 1e6) < base
    # a stiffer second network pulls closer to R̄i
    assert ri("mu2/mu1", 1e-3) < base < ri("mu2/mu1", 1e3)
    # α ≤ 1: never further than the saturated model (the thesis's simple solution)
    for factor, value in CASES:
        assert ri(factor, value) <= ri(factor, value, "simple") * (1 + 1e-12)


@pytest.mark.parametrize("geometry", ["cylinder", "ball"])
def test_the_extremes_approach_their_limits_at_the_expected_rate(geometry):
    """Asymptotics that the extremes must follow (one decade further each)."""
    solved = lambda factor, value: solve(geometry, factor, value)  # noqa: E731
    disp = lambda factor, value: float(solved(factor, value)[1].displacement)  # noqa: E731
    # T → 0: α ≈ A T I, so the displacement is proportional to T
    assert disp("T", 1e-3) / disp("T", 1e-4) == pytest.approx(10.0, rel=1e-3, abs=0)
    # μ2/μ1 → ∞: ri → R̄i (the second network is stress-free there), deficit ∝ μ1/μ2
    deficit = lambda v: solved("mu2/mu1", v)[0]["Rbar_i"] - float(solved("mu2/mu1", v)[1].x)  # noqa: E731
    assert 0.0 < deficit(1e4) < deficit(1e3)
    assert deficit(1e3) / deficit(1e4) == pytest.approx(10.0, rel=0.05, abs=0)
    # R̄i → Ri: the displacement is a fixed fraction of the irradiation stretch R̄i − Ri (linear response)
    gap = lambda v: solved("Rbar_i/Ri", v)[0]["Rbar_i"] - solved("Rbar_i/Ri", v)[0]["Ri"]  # noqa: E731
    frac = lambda v: disp("Rbar_i/Ri", v) / gap(v)  # noqa: E731
    assert 0.0 < frac(1.0001) < 1.0
    assert frac(1.0001) == pytest.approx(frac(1.00001), rel=1e-3, abs=0)
    # Ro → Ri: the thin-wall (membrane) limit exists
    assert disp("Ro/Ri", 1.001) == pytest.approx(disp("Ro/Ri", 1.0001), rel=1e-3, abs=0)
