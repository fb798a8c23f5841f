"""Photochemistry: closed form (2.5), the kinetics (1.22) with cleavage, molecular constants (1.23)."""

import dataclasses

import numpy as np
import pytest
from scipy import constants
from scipy.integrate import solve_ivp

from lasmp.photochem import (
    LAWS,
    ClosedForm,
    Kinetics,
    NoPhotochemistry,
    Phase,
    Saturated,
    closed_form_extent,
    kinetics_extent,
    kinetics_step,
    rate_constants,
)


def ivp(alpha0, a, b, t):
    sol = solve_ivp(lambda _, y: a * (1 - y) ** 2 - b * y, (0, t), [alpha0], rtol=1e-12, atol=1e-14, method="DOP853")
    return sol.y[0, -1]


@pytest.mark.parametrize(
    "alpha0, a, b, t",
    [
        (0.0, 1.0, 0.0, 3.0),  # formation only: (2.5)
        (0.0, 2.0, 0.5, 1.7),  # formation and cleavage
        (0.6, 0.0, 1.3, 2.0),  # cleavage only: exponential decay
        (0.9, 0.3, 4.0, 0.8),  # cleavage-dominated, starting above equilibrium
        (0.1, 1e-3, 1e-4, 50.0),  # slow rates
        (0.0, 5.0, 1e-9, 4.0),  # nearly no cleavage (D → 0 limit)
    ],
)
def test_kinetics_step_matches_solve_ivp(alpha0, a, b, t):
    assert kinetics_step(alpha0, a, b, t) == pytest.approx(ivp(alpha0, a, b, t), rel=1e-9, abs=1e-12)


def _kinetics_step_mpmath(alpha0, a, b, t):
    """The Riccati solution of kinetics_step's docstring in 50 digits (no cancellation to fear there)."""
    import mpmath as mp

    with mp.workdps(50):
        alpha0, a, b, t = map(mp.mpf, (alpha0, a, b, t))
        D = mp.sqrt(b * (4 * a + b))
        am = 2 * a / (2 * a + b + D) if 2 * a + b + D > 0 else mp.mpf(1)
        y0 = alpha0 - am
        phi = -mp.expm1(-D * t) / D if D * t > 0 else t
        return float(am + y0 * mp.exp(-D * t) / (1 - a * y0 * phi))


def test_kinetics_step_keeps_its_relative_accuracy_at_small_doses_and_long_times():
    """Against 50 digits: the tiny extents of a small dose (α₋ + y cancelled there: a t = 1e-16 gave 0, 1e-12
    an error of 9e-5) and the long tails of cleavage, and random cases across the regimes, to 1e-13."""
    rng = np.random.default_rng(3)
    cases = [(0.0, 1e-16, 0.0, 1.0), (0.0, 1e-12, 0.0, 1.0), (0.0, 1e-10, 1e-10, 1.0), (0.7, 0.0, 1e-3, 1e5),
             (1.0, 0.0, 1.0, 700.0), (0.9, 1.0, 1.0, 3.0), (0.0, 1.0, 0.0, 1e6)]
    cases += [(rng.uniform(0, 1), 10 ** rng.uniform(-12, 3), 10 ** rng.uniform(-12, 3) * (rng.uniform() < 0.7),
               10 ** rng.uniform(-3, 4)) for _ in range(300)]
    for case in cases:
        assert float(kinetics_step(*case)) == pytest.approx(_kinetics_step_mpmath(*case), rel=1e-13, abs=0), case
    np.testing.assert_allclose(kinetics_step(0.0, 1e-16, 0.0, 1.0), closed_form_extent(1.0, 1e-16, 1.0), rtol=1e-15)


def test_formation_only_is_closed_form():
    A, I, t = 2e-5, np.array([0.0, 10.0, 1e3, 1e6]), 600.0
    assert np.allclose(kinetics_step(0.0, A * I, 0.0, t), closed_form_extent(A, I, t), rtol=1e-14, atol=0)
    assert np.allclose(closed_form_extent(A, I, t), A * I * t / (1 + A * I * t), rtol=1e-15)


def test_long_irradiation_reaches_equilibrium():
    a, b = 2.0, 0.5
    # root of a(1−α)² = bα in (0, 1)
    alpha_eq = ((2 * a + b) - np.sqrt(b * (4 * a + b))) / (2 * a)
    assert kinetics_step(0.0, a, b, 1e3) == pytest.approx(alpha_eq, rel=1e-13, abs=0)


def test_cleavage_undoes_the_network():
    """Formation, then light above the critical frequency: α decays back towards 0 (1.18b)."""
    I = np.array([100.0])
    schedule = [Phase(600.0), Phase(2000.0, regime="cleavage")]
    formed = kinetics_extent(I, schedule[:1], A=2e-5, B=1e-5)
    undone = kinetics_extent(I, schedule, A=2e-5, B=1e-5)
    assert formed[0] == pytest.approx(closed_form_extent(2e-5, 100.0, 600.0), rel=1e-14, abs=0)
    assert undone[0] == pytest.approx(formed[0] * np.exp(-1e-5 * 100.0 * 2000.0), rel=1e-12, abs=0)
    # piecewise history against one ODE integration with a time-dependent right-hand side
    def rhs(t, y):
        a, b = (2e-5 * 100.0, 0.0) if t < 600.0 else (0.0, 1e-5 * 100.0)
        return a * (1 - y) ** 2 - b * y
    sol = solve_ivp(rhs, (0, 2600.0), [0.0], rtol=1e-12, atol=1e-14, method="DOP853", t_eval=[2600.0],
                    first_step=1e-3, max_step=10.0)
    assert undone[0] == pytest.approx(sol.y[0, -1], rel=1e-8, abs=0)


def test_dark_phase_changes_nothing_and_scale_scales_intensity():
    I = np.array([50.0, 500.0])
    a = kinetics_extent(I, [Phase(100.0), Phase(1e4, scale=0.0)], A=1e-4)
    b = kinetics_extent(I, [Phase(100.0)], A=1e-4)
    c = kinetics_extent(2 * I, [Phase(50.0)], A=1e-4)
    d = kinetics_extent(I, [Phase(50.0, scale=2.0)], A=1e-4)
    assert np.array_equal(a, b) and np.allclose(c, b, rtol=1e-15) and np.array_equal(c, d)


def test_rate_constants_from_molecular_constants():
    zeta, eps_B, C0 = 3.0, 7.0, 11.0
    E = constants.N_A * constants.h * constants.c / 500e-9  # photon energy per mole at 500 nm
    A, B = rate_constants(500e-9, 400e-9, zeta_UB=zeta, epsilon_B=eps_B, C0=C0)  # λ > λ̄: formation
    assert A == pytest.approx(zeta * C0 / E, rel=1e-15, abs=0) and B == 0.0
    E = constants.N_A * constants.h * constants.c / 300e-9
    A, B = rate_constants(300e-9, 400e-9, zeta_UB=zeta, epsilon_B=eps_B, C0=C0)  # λ < λ̄: cleavage
    assert A == 0.0 and B == pytest.approx(eps_B / E, rel=1e-15, abs=0)
    E = constants.N_A * constants.h * constants.c / 400e-9
    A, B = rate_constants(400e-9, 400e-9, zeta_UB=zeta, epsilon_B=eps_B, C0=C0)  # λ = λ̄: cleavage (documented)
    assert A == 0.0 and B == pytest.approx(eps_B / E, rel=1e-15, abs=0)
    with pytest.raises(ValueError, match="'wavelength'"):
        rate_constants(-1.0, 400e-9, zeta_UB=1, epsilon_B=1, C0=1)
    for lam, lam_c, name in ((0.0, 400e-9, "'wavelength'"), (400e-9, 0.0, "'critical_wavelength'")):
        with pytest.raises(ValueError, match=name + r" = 0(\.0)? m is out of range: must be > 0"):
            rate_constants(lam, lam_c, zeta_UB=1, epsilon_B=1, C0=1)  # (λ = 0: a photon of infinite energy)
    with pytest.raises(ValueError, match=r"'zeta_UB' = -1 m5 mol-2 is out of range: must be >= 0"):
        rate_constants(400e-9, 300e-9, zeta_UB=-1, epsilon_B=1, C0=1)  # (gave A < 0)


def test_phase_validation_and_coercion():
    assert Phase.coerce({"duration": 5.0, "regime": "cleavage"}) == Phase(5.0, 1.0, "cleavage")
    assert Phase.coerce((5.0, 0.5)) == Phase(5.0, 0.5)
    with pytest.raises(ValueError, match="did you mean 'cleavage'"):
        Phase(1.0, regime="cleavge")
    with pytest.raises(ValueError, match="'phase duration'"):
        Phase(-1.0)
    assert isinstance(Phase(600).duration, float)  # (the checked number kept)
    with pytest.raises(ValueError, match=r"'phase duration' = '600' is not a number"):
        Phase("600")  # (text is no number: numpy would have read it)
    with pytest.raises(ValueError, match=r"'phase scale' = True is not a number"):
        Phase(10.0, scale=True)
    assert Phase([1.0, 2.0]).to_dict()["duration"] == [1.0, 2.0]  # (a default schedule of an array T)
    with pytest.raises(dataclasses.FrozenInstanceError):  # checked once, where it is made: not to be changed
        Phase(1.0).duration = -1.0
    for value in ((), (1.0, 1.0, "formation", 2.0)):  # a tuple is (duration[, scale[, regime]])
        with pytest.raises(ValueError, match=r"schedule phase \(.*\): expected a mapping"):
            Phase.coerce(value)



@pytest.mark.parametrize("schedule, words", [
    ([{"durtion": 600.0}], ["unknown key 'durtion'", "did you mean 'duration'"]),  # (were TypeErrors)
    ([{"scale": 1.0}], ["no 'duration'"]),
    (600.0, ["'schedule' = 600.0", "a list of phases"]),
    ([600.0], ["schedule phase 600.0", "expected a mapping"]),
])
def test_a_bad_schedule_is_named(schedule, words):
    from lasmp.inflation import temporary_radius

    with pytest.raises(ValueError) as info:
        temporary_radius("cylinder", scene={"photochemistry": "kinetics"}, schedule=schedule)
    for w in words:
        assert w in str(info.value)


def test_effect_members_share_one_protocol():
    I = np.array([0.0, 1.0, 1e3])
    p = {"A": 2e-5, "T": 600.0, "B": 0.0, "schedule": None}
    assert np.array_equal(Saturated().extent(I, p), np.ones(3))
    assert np.allclose(Kinetics().extent(I, p), ClosedForm().extent(I, p), rtol=1e-14, atol=0)
    assert ClosedForm().exposures(p)[0] == pytest.approx(2e-5 * 600.0)
    assert Saturated().exposures(p) == [] and Saturated().uniform == 1.0 and ClosedForm().uniform is None


def test_null_law_and_which_laws_read_the_light():
    I = np.array([0.0, 1.0, 1e3])
    null = NoPhotochemistry()
    assert np.array_equal(null.extent(I, {}), np.zeros(3)) and null.exposures({}) == []
    assert null.parameters == () and null.uniform == 0.0 and LAWS["none"] is NoPhotochemistry
    reads = {name: LAWS[name]().reads_light for name in ("closed_form", "kinetics", "saturated", "none")}
    assert reads == {"closed_form": True, "kinetics": True, "saturated": False, "none": False}


def test_T_beside_a_schedule_is_refused():
    # the schedule's durations are the irradiation: a T beside it was ignored (a sweep over T gave one value).
    # (The strip's keywords carry the vocabulary's defaults, T = 600 s among them: there a T is always given.)
    from lasmp.inflation import temporary_radius_result

    kinetics = {"photochemistry": "kinetics"}
    with pytest.raises(ValueError, match="'T' and 'schedule' are both given"):
        temporary_radius_result("cylinder", scene=kinetics, schedule=[(600.0,)], T=[1.0, 2.0])
    assert temporary_radius_result("cylinder", scene=kinetics, schedule=[(600.0,)]).status == 0


def test_a_given_schedule_holds_one_duration_and_scale_a_phase():
    # arrays there met the parameters' shape nowhere: numpy's broadcast message named nothing
    from lasmp.inflation import temporary_radius_result

    kinetics = {"photochemistry": "kinetics"}
    for phase, name in (((np.array([600.0, 1200.0]),), "duration"), ((600.0, [1.0, 2.0]), "scale")):
        with pytest.raises(ValueError, match=rf"schedule phase 1: {name} = \[.*\] is not one number"):
            temporary_radius_result("cylinder", scene=kinetics, schedule=[phase])
    swept = temporary_radius_result("cylinder", scene=kinetics, T=[60.0, 600.0])  # the way to sweep it
    assert swept.x.shape == (2,) and np.all(swept.status == 0)


def test_kinetics_exposures_sum_each_process_over_the_phases_it_is_on_in():
    """The exposures that place the boundary layers: A Σ scale·duration over the phases that form bonds
    (``formation`` and ``both``) and B Σ scale·duration over those that cleave (``cleavage`` and ``both``)."""
    schedule = [(100.0, 1.0, "formation"), (50.0, 2.0, "both"), (30.0, 0.5, "cleavage"), (70.0, 0.0, "formation")]
    formation, cleavage = Kinetics().exposures({"A": 2.0, "B": 3.0, "schedule": schedule})
    assert float(formation) == 2.0 * (100.0 + 100.0) and float(cleavage) == 3.0 * (100.0 + 15.0)


def test_a_phase_counts_only_the_rates_its_regime_has():
    """Formation for 100 s, then cleavage for 200 s at I = 50 W/m²: (2.5) α1 = d/(1 + d), d = A I 100 s,
    then α1 e^{−B I 200 s}; with A = 0 nothing forms (0, not 0·B/0's NaN: the off rate is a zero), and in
    a ``both`` phase without a B (default 0) the kinetics are (2.5) again."""
    A, B, I = np.array([0.0, 1e-4]), 2e-5, 50.0
    alpha = kinetics_extent(I, [Phase(100.0), Phase(200.0, regime="cleavage")], A, B)
    d = A * I * 100.0
    np.testing.assert_allclose(alpha, d / (1.0 + d) * np.exp(-B * I * 200.0), rtol=1e-14, atol=0)
    assert alpha[0] == 0.0
    both = kinetics_extent(I, [Phase(300.0, regime="both")], 1e-4)
    assert float(both) == pytest.approx(1.5 / 2.5, rel=1e-14, abs=0)  # d = 1e-4 · 50 · 300 = 1.5
