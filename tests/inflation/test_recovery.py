"""Recovery by cleaving light (lasmp.inflation.recovery, .current): limits, references, ratios, bad input.

The temporary light is checked against the independent 34-digit mpmath solution
(lasmp.reference.cycle), the current light against fixed-step RK4 with a brentq root at every
stage on a uniform grid (lasmp.reference.time_stepping): references that share no code with
the fast path.
"""

import functools
import re
import warnings

import numpy as np
import pytest

from lasmp.inflation import fixity, recovered_radius, recovered_radius_result, recovery_ratio, temporary_radius_result
from lasmp.params.inflation import defaults
from lasmp.reference import cycle, time_stepping

#: scene option values whose integration test is here (tests/test_scene.py finds them)
SCENE_OPTION_TESTS = {"recovery_light": ("temporary", "current")}

GEOMETRIES = ("cylinder", "ball")
CURRENT = {"recovery_light": "current"}


def point(geometry, **changes):
    d = defaults(geometry)
    return {k: d[k] for k in ("Ri", "Ro", "Rbar_i", "mu1", "mu2", "sigma0", "A", "power", "T")} | changes


def test_scene_option():
    """Both values solve, and the light that follows the body recovers it less (it moves deeper into the dark)."""
    for geometry in GEOMETRIES:
        temporary = recovered_radius(geometry, T_recovery=3000.0)
        current = recovered_radius(geometry, T_recovery=3000.0, scene=CURRENT)
        ri_T = temporary_radius_result(geometry).x
        Ri = defaults(geometry)["Ri"]
        assert Ri < temporary < current < ri_T


@pytest.mark.parametrize("geometry", GEOMETRIES)
@pytest.mark.parametrize("light", ["temporary", "current"])
def test_no_recovery_time_is_the_temporary_radius_exactly(geometry, light):
    res = recovered_radius_result(geometry, T_recovery=np.array([0.0, 10.0]), scene={"recovery_light": light})
    assert res.x[0] == res.temporary.x[0] and res.status[0] == 0
    assert res.x[1] < res.temporary.x[1]
    assert res.recovery[0] == 0.0


SCENES = [
    {},
    {"photochemistry": "saturated"},
    {"photochemistry": "kinetics"},
    {"photochemistry": "uniform"},
    {"attenuation": "none"},
    {"light_source": "none"},
    {"photochemistry": "none"},
    {"recovery_light": "current"},
    {"recovery_light": "current", "photochemistry": "saturated"},
]


@pytest.mark.parametrize("geometry", GEOMETRIES)
@pytest.mark.parametrize("scene", SCENES, ids=lambda s: ",".join(f"{k}={v}" for k, v in s.items()) or "general")
def test_long_recovery_returns_to_the_original_shape(geometry, scene):
    """T_recovery → ∞: every bond the light reaches is cleaved, ri → Ri (σ_rec small enough for light
    to reach the whole wall; the dark scene formed nothing, so it is at Ri already)."""
    Ri = defaults(geometry)["Ri"]
    res = recovered_radius_result(geometry, T_recovery=np.array([1e2, 1e6, 1e12]), sigma0_recovery=200.0,
                                  scene=scene)
    assert np.all(res.status == 0)
    assert np.all(np.diff(res.x) <= 0)  # monotone towards Ri
    assert res.x[-1] - Ri <= 1e-9 * Ri
    ok = np.isfinite(res.recovery)
    assert np.all((res.recovery[ok] >= 0) & (res.recovery[ok] <= 1 + 1e-12))


@functools.lru_cache(maxsize=None)
def temporary_light_case(geometry, T_recovery, changes):
    p = point(geometry, **dict(changes))
    kw = {"B": p["A"] / 2, "sigma0_recovery": 1.5 * p["sigma0"], "power_recovery": 2 * p["power"]}
    res = recovered_radius_result(geometry, T_recovery=T_recovery, **kw, **p)
    riT, ri, disp = cycle.recovered_radius(geometry, T_recovery=T_recovery, **kw, guess=float(res.displacement),
                                           guess_temporary=float(res.temporary.displacement), **p)
    return res, riT, ri, disp


@pytest.mark.parametrize("geometry", GEOMETRIES)
@pytest.mark.parametrize("T_recovery, changes", [(300.0, ()), (1e3, (("sigma0", 1e5),)),
                                                 (100.0, (("Ro", 0.06), ("mu2", 5e7)))])
def test_temporary_light_matches_the_mpmath_reference(geometry, T_recovery, changes):
    res, riT, ri, disp = temporary_light_case(geometry, T_recovery, changes)
    assert res.status == 0
    assert abs(float((res.temporary.x - riT) / riT)) <= 1e-12
    assert abs(float((res.x - ri) / ri)) <= 1e-10
    assert abs(float((res.displacement - disp) / disp)) <= 1e-9
    assert abs(float(res.x - ri)) <= 100 * float(res.error)  # the estimate bounds the actual error


def test_a_cleavage_layer_past_the_formation_cut_off_is_integrated_to_its_own_cut_off():
    """A thick wall (σ0·wall = 30 in the irradiated shape) and a high fixity (μ2/μ1 = 1e3): the temporary shape is
    near the irradiated one, and a long recovery cleaves down to x ≈ 20, near where the programming's panels stop
    (x0 + ln(100/rtol) ≈ 21).  What α is left lies mostly beyond: the panels must follow the cleavage layer to its
    own cut-off (RecoveryLight.reach).  Before, the displacement came out 7.20e-8 m against the reference's
    8.48e-8 m (15 % low) with status 0 and an estimate of 1.8e-11 m."""
    p = dict(Ri=0.03, Ro=0.045, Rbar_i=0.09, mu1=1e6, mu2=1e9, power=1000.0, sigma0=5000.0, A=2e-5, T=600.0)
    kw = {"T_recovery": 1.45e10, "B": 2e-5, "sigma0_recovery": 5000.0, "power_recovery": 1000.0}
    res = recovered_radius_result("cylinder", rtol=1e-6, **kw, **p)
    _, _, disp = cycle.recovered_radius("cylinder", dps=30, **kw, **p)
    assert res.status == 0
    error = abs(float(res.displacement - disp))
    assert error <= 1e-6 * float(disp) and error <= float(res.error)


@pytest.mark.parametrize("geometry, program, T_recovery, before", [
    ("ball", None, 1.37e10, "8.5e-6 of itself off, 20x its estimate"),
    ("cylinder", [{"Rbar_i": 0.06, "T": 100.0}, {"Rbar_i": 0.21, "T": 600.0}, {"Rbar_i": 0.12, "T": 300.0}], 4.57e9,
     "1.5e-5 of itself off, 4.5x its estimate"),
])
def test_the_cleavage_reach_is_measured_in_each_network_s_own_depth(geometry, program, T_recovery, before):
    """A temporary shape far inside the one the network formed in (R̄i = 6 Ri; ri_T = 0.12 m against the ball's
    R̄i = 0.18 m, μ2/μ1 = 100), a thick wall and a cleaving dose e^17–e^20 at the lit surface: what α is left lies
    beyond the cleavage front, where its tail falls as the formation dose, e^{−σ0 s_j} in the network's own depth.
    The L = ln(100/rtol) past the centre measured in the temporary shape's depth is only (ri_T/R̄i)^{k−1} L of that
    depth (RecoveryLight.reach).  With the panels stopping there the recovered displacement was ``before``, status 0
    (against rtol-1e-12 solves and this reference).  The reference's ΔP is taken at the fast solver's temporary
    radius, so only the recovery solve's own estimate (its error less the temporary radius's) brackets the root;
    the signs are the same at dps 30 and 40."""
    p = dict(Ri=0.03, Ro=0.12, Rbar_i=0.18, mu1=1e6, mu2=1e8, sigma0=5000.0, A=2e-5, T=600.0,
             power=1000.0 if geometry == "cylinder" else 20.0)
    kw = {"T_recovery": T_recovery, "B": 2e-5, "sigma0_recovery": 5000.0, "power_recovery": p["power"]}
    res = recovered_radius_result(geometry, rtol=1e-6, program=program, **kw, **p)
    assert res.status == 0
    own = float(res.error - res.temporary.error)
    assert 0 < own <= 1e-6 * float(res.displacement)
    stages = None if program is None else [(s["Rbar_i"], s["T"]) for s in program]
    signs = [cycle.recovered_pressure_difference(geometry, float(res.x) + e, temporary_radius=float(res.temporary.x),
                                                 stages=stages, dps=30, **kw, **p) for e in (-own, own)]
    assert signs[0] < 0 < signs[1]


@functools.lru_cache(maxsize=None)
def current_light_case(geometry, T_recovery, mu2):
    p = point(geometry, mu2=mu2)
    kw = {"B": p["A"], "sigma0_recovery": p["sigma0"], "power_recovery": p["power"]}
    res = recovered_radius_result(geometry, T_recovery=T_recovery, scene=CURRENT, **kw, **p)
    _, ri, disp = time_stepping.recovered_radius(geometry, T_recovery=T_recovery, **kw, **p)
    return res, ri, disp


@pytest.mark.parametrize("geometry", GEOMETRIES)
def test_current_light_matches_fixed_step_time_stepping(geometry):
    res, ri, disp = current_light_case(geometry, 1000.0, 5e6)
    assert res.status == 0
    assert abs(float((res.displacement - disp) / disp)) <= 1e-9
    assert abs(float(res.x - ri)) <= 10 * float(res.error) + 1e-13 * ri


def test_the_reference_s_two_clocks_agree_and_a_bad_one_is_refused():
    """RK4 steps uniform in ln t give the recovery that steps uniform in t give, where these converge (the default
    cylinder at T_recovery = 1000 s, as test_current_light_matches_fixed_step_time_stepping)."""
    p = point("cylinder", mu2=5e6)
    kw = {"T_recovery": 1000.0, "B": p["A"], "sigma0_recovery": p["sigma0"], "power_recovery": p["power"]}
    _, _, linear = time_stepping.recovered_radius("cylinder", **kw, **p)
    _, _, log = time_stepping.recovered_radius("cylinder", steps=100, clock="log", **kw, **p)
    assert abs(log - linear) <= 1e-8 * linear  # 2.3e-9 (50 steps: 7e-8, 200: 7e-11)
    with pytest.raises(ValueError, match="clock='days'"):
        time_stepping.recovered_radius("cylinder", clock="days", **kw, **p)


@pytest.mark.parametrize("geometry", GEOMETRIES)
def test_the_time_stepping_reference_keeps_the_digits_of_a_tiny_displacement(geometry):
    """R̄i/Ri − 1 = 1e-5: against the mpmath reference's (lasmp.reference.temporary_radius).  R̄i^k − ri^k formed
    as R̄i^k − (r^k − Z) left u 5.2e-12 off (cylinder), and ri − Ri formed from the float ri 1.4e-11 (the
    displacement is now returned beside the radius)."""
    from lasmp import reference

    p = point(geometry, Rbar_i=0.0300003)
    _, exact = reference.temporary_radius(geometry, **p)
    ri, disp = time_stepping.temporary_radius(geometry, **p)
    assert abs(float((disp - exact) / exact)) <= 1e-12
    assert ri == p["Ri"] + disp


def test_the_reference_s_linear_clock_takes_a_step_per_fastest_cleavage_time():
    """B I T = 318 at the inner surface (the default cylinder at T_recovery = 3000 s): the 100 steps uniform in t that
    the reference took away from the coupled extinction (its only step rule) were 3.0e-10 of the displacement off
    (against 600 steps), the 319 of one step per cleavage time 1/(B I) 7e-13; 200 in ln t are 8.7e-11 off.  (101 grid
    points: the clocks are compared on one grid.)"""
    p = point("cylinder", mu2=5e6)
    kw = {"T_recovery": 3000.0, "B": p["A"], "sigma0_recovery": p["sigma0"], "power_recovery": p["power"]}
    _, _, linear = time_stepping.recovered_radius("cylinder", points=101, **kw, **p)
    _, _, log = time_stepping.recovered_radius("cylinder", points=101, steps=200, clock="log", **kw, **p)
    assert abs(linear - log) <= 2e-10 * log


def test_the_current_light_follows_the_cleavage_layer_past_the_formation_cut_off():
    """The thick-wall corner of the temporary light's test above (Ro = 2 Ri, μ2/μ1 = 1e3, a long strong recovery) in
    the current light, against fixed RK4 steps uniform in ln t (time_stepping, clock="log").  With the panels stopping
    at the programming's cut-off the displacement was 5.7e-9 m off, 2.2× its estimate, status 0."""
    p = dict(Ri=0.03, Ro=0.06, Rbar_i=0.09, mu1=1e6, mu2=1e9, power=1000.0, sigma0=5000.0, A=2e-5, T=600.0)
    kw = {"T_recovery": 2.91e11, "B": 2e-5, "sigma0_recovery": 5000.0, "power_recovery": 1000.0}
    res = recovered_radius_result("cylinder", rtol=1e-6, scene=CURRENT, **kw, **p)
    _, ri, _ = time_stepping.recovered_radius("cylinder", steps=50, clock="log", **kw, **p)
    assert res.status == 0
    error = abs(float(res.x) - ri)
    assert error <= float(res.error) and error <= 1e-7 * float(res.displacement)


@pytest.mark.parametrize("geometry", GEOMETRIES)
def test_current_light_tends_to_temporary_light_as_the_new_network_softens(geometry):
    """μ2 → 0: the body barely moves while it recovers, so the light's configuration hardly changes."""
    gaps = []
    for mu2 in (5e6, 5e4, 5e2):
        a = recovered_radius_result(geometry, T_recovery=1e3, mu2=mu2)
        b = recovered_radius_result(geometry, T_recovery=1e3, mu2=mu2, scene=CURRENT)
        gaps.append(abs(float((b.displacement - a.displacement) / a.displacement)))
    assert gaps[0] > 1e-2
    assert gaps[1] < 3e-2 and gaps[2] < 3e-4
    assert gaps[2] < 2e-2 * gaps[1]  # the difference vanishes with μ2 (∝ μ2)


def test_ratios_as_functions_and_in_the_result():
    res = recovered_radius_result("cylinder", T_recovery=np.array([0.0, 1e3, 1e30]))
    Ri, Rbar_i = 0.03, 0.09
    f = fixity(res.temporary.x, Ri, Rbar_i)
    np.testing.assert_allclose(res.fixity, f, rtol=1e-12)
    assert np.all((f > 0) & (f < 1))
    r = recovery_ratio(res.temporary.x, res.x, Ri)
    np.testing.assert_allclose(res.recovery, r, rtol=1e-9, atol=1e-12)
    assert r[0] == 0.0 and 0 < r[1] < 1
    assert np.isnan(fixity(0.03, 0.03, 0.03)) and np.isnan(recovery_ratio(0.03, 0.03, 0.03))


def test_vectorised_like_the_temporary_radius():
    T_rec = np.logspace(0, 4, 5)
    sigma0 = np.array([[1e3], [5e3]])
    sweep = recovered_radius("ball", T_recovery=T_rec, sigma0=sigma0)
    assert sweep.shape == (2, 5)
    for i in range(2):
        for j in (0, 4):
            one = recovered_radius("ball", T_recovery=T_rec[j], sigma0=float(sigma0[i, 0]))
            assert sweep[i, j] == pytest.approx(float(one), rel=1e-12, abs=0)


@pytest.mark.parametrize("geometry", GEOMETRIES)
@pytest.mark.parametrize("program", [None, [{"Rbar_i": 0.045, "T": 300.0}, {"T": 200.0}]])
def test_points_sharing_a_programmed_body_get_what_each_gets_alone(geometry, program):
    """A recovery sweep over few bodies solves each temporary radius once (recovery.distinct_temporary):
    every field of every point, the temporary one's too, is bit for bit that of the point solved alone."""
    T_rec = np.array([[0.0], [30.0], [3e3]])
    B = np.array([[1e-5], [2e-5], [1e-5]])  # not read by the programming law: bodies still shared
    Rbar_i = np.array([0.04, 0.05, 0.04])  # two of the three bodies are one
    res = recovered_radius_result(geometry, T_recovery=T_rec, B=B, Rbar_i=Rbar_i, program=program)
    assert res.x.shape == (3, 3)
    for i in range(3):
        for j in range(3):
            one = recovered_radius_result(geometry, T_recovery=float(T_rec[i, 0]), B=float(B[i, 0]),
                                          Rbar_i=float(Rbar_i[j]), program=program)
            for name in ("x", "displacement", "status", "error", "nfev", "neval"):
                assert getattr(res, name)[i, j] == getattr(one, name), name
                assert getattr(res.temporary, name)[i, j] == getattr(one.temporary, name), name


@pytest.mark.parametrize("geometry", GEOMETRIES)
@pytest.mark.parametrize("scene, nodes", [(None, None), (None, 4), (CURRENT, None)])
def test_the_recovered_error_includes_the_temporary_radius_error(geometry, scene, nodes):
    """The recovery starts from the temporary radius and lights it there: its error carries over."""
    res = recovered_radius_result(geometry, T_recovery=np.array([30.0, 300.0, 3000.0]), scene=scene, nodes=nodes)
    assert np.all(res.error >= res.temporary.error) and np.all(res.temporary.error > 0)


def test_defaults_of_the_recovery_light_are_the_programming_ones():
    a = recovered_radius("cylinder", T_recovery=500.0, sigma0=3000.0, power=800.0, A=3e-5)
    b = recovered_radius("cylinder", T_recovery=500.0, sigma0=3000.0, power=800.0, A=3e-5, B=3e-5,
                         sigma0_recovery=3000.0, power_recovery=800.0)
    assert a == b


@pytest.mark.parametrize("geometry", GEOMETRIES)
@pytest.mark.parametrize("B", [None, 1e-6])
def test_the_temporary_radius_of_a_recovery_is_temporary_radius_with_the_same_arguments(geometry, B):
    """A programming schedule that also cleaves (the general law 1.22, regime ``both``) reads B: a given B is
    the material's, for both lights; without one the programming keeps its own default (0) while the
    recovery's is A — either way the recovery starts from temporary_radius's shape for the same arguments
    (B's default A was handed to the programming, and a given B was not)."""
    kinetics = {"photochemistry": "kinetics"}
    schedule = [{"duration": 600.0, "regime": "both"}]
    res = recovered_radius_result(geometry, T_recovery=100.0, B=B, scene=kinetics, schedule=schedule)
    alone = temporary_radius_result(geometry, scene=kinetics, schedule=schedule, **({} if B is None else {"B": B}))
    uncleaved = temporary_radius_result(geometry, scene=kinetics, schedule=schedule)
    cleaving = temporary_radius_result(geometry, scene=kinetics, schedule=schedule, B=2e-5)
    assert res.temporary.x == alone.x
    assert abs(cleaving.x - uncleaved.x) > 1e-3 * (uncleaved.x - defaults(geometry)["Ri"])  # (the schedule reads B)
    assert res.x < res.temporary.x


@pytest.mark.parametrize("kwargs, words", [
    ({"T_recovery": -1.0}, ["'T_recovery'", "-1", ">= 0"]),
    ({"T_recovery": 10.0, "B": -1e-5}, ["'B'", "-1e-05", ">= 0"]),
    ({"T_recovery": 10.0, "sigma0_recovery": -3.0}, ["'sigma0_recovery'", ">= 0"]),
    ({"T_recovery": 10.0, "power_recovery": np.array([1.0, -2.0])}, ["'power_recovery'", "-2", ">= 0"]),
    # B defaults to A: a bad A was refused as "parameter 'B' = nan", a parameter the call did not give
    ({"T_recovery": 10.0, "A": np.nan}, ["parameter 'A' = nan", ">= 0"]),
    ({"T_recovery": 10.0, "A": -2e-5}, ["parameter 'A' = -2e-05", ">= 0"]),
])
def test_bad_recovery_input_names_the_parameter(kwargs, words):
    with pytest.raises(ValueError) as info:
        recovered_radius_result("ball", **kwargs)
    for w in words:
        assert w in str(info.value)


@pytest.mark.parametrize("geometry", ["cylinder", "ball"])
@pytest.mark.parametrize("light", ["temporary", "current"])
def test_a_recovery_light_of_vanishing_extinction_is_the_transparent_one_without_a_warning(geometry, light):
    """σ_rec → 0 tends to σ_rec = 0, the light without a layer (another code path); its layer 1e300 m deep
    overflowed its reach to Z = inf (RuntimeWarnings: overflow, then inf/inf in the programming's reach)."""
    scene = {"recovery_light": light}
    transparent = recovered_radius_result(geometry, T_recovery=100.0, sigma0_recovery=0.0, scene=scene)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        for faint in (1e-300, 1e-200):
            res = recovered_radius_result(geometry, T_recovery=100.0, sigma0_recovery=faint, scene=scene)
            assert res.status == 0 and res.x == pytest.approx(transparent.x, rel=1e-12, abs=0)
        res = recovered_radius_result(geometry, T_recovery=100.0, sigma0=1e-300)  # (both lights: sigma0_rec = sigma0)
        assert res.x == pytest.approx(recovered_radius_result(geometry, T_recovery=100.0, sigma0=0.0).x, rel=1e-12)


@pytest.mark.parametrize("geometry", ["sphere", None, "Ball"])
def test_an_unknown_geometry_is_named_with_the_allowed_ones(geometry):
    # (its recovery defaults were looked up first: a KeyError)
    with pytest.raises(ValueError, match=rf"^geometry {re.escape(repr(geometry))} is not allowed.*allowed values: "
                                         r"'cylinder', 'ball'$"):
        recovered_radius_result(geometry, T_recovery=10.0)


def test_a_temporary_radius_of_status_minus_5_is_still_recovered():
    """Status −5 is a converged radius, only less accurate than asked (3 nodes per panel here): the recovery
    starts from it and lights it there like any other — the radius falls towards Ri, the more the longer the
    light — and passes the −5 on (it inherits the error)."""
    res = recovered_radius_result("cylinder", T_recovery=np.array([30.0, 3000.0]), nodes=3)
    assert np.all(res.temporary.status == -5) and np.all(res.status == -5)
    Ri = defaults("cylinder")["Ri"]
    assert Ri < res.x[1] < res.x[0] < res.temporary.x[0]


def test_a_recovery_light_reaching_beyond_the_programming_cut_off_keeps_an_honest_estimate():
    """σ_rec = σ0/2 and a long recovery cleave the programmed layer and leave the network beyond the
    programming's cut-off (x0 + ln(100/rtol) in σ0 units), where the integral stopped: that tail is no
    longer 0.015 rtol of what remains.  The panels go on to the cleavage layer's own cut-off
    (lasmp.inflation.recovery.RecoveryLight.reach): the mpmath reference over the full wall, with the
    light of the same temporary radius, changes sign within ri_rec ± error.  (With the panels stopping at
    the programming's cut-off the root lay 8.8 errors away.)"""
    import mpmath as mp

    p = {"Ri": 0.03, "Ro": 0.04, "mu1": 1e6, "mu2": 5e8, "sigma0": 1e5, "A": 2e-5, "power": 1000.0}
    Rbar_i = 0.09
    T = 1.0 / (p["A"] * p["power"] / (2 * np.pi * Rbar_i))  # a dose of 1 at the lit surface
    rec = {"B": 2e-5, "sigma0_recovery": 5e4, "power_recovery": 1000.0,
           "T_recovery": 1e5 / (2e-5 * 1000.0 / (2 * np.pi * 0.035))}
    res = recovered_radius_result("cylinder", rtol=1e-6, Rbar_i=Rbar_i, T=T, **rec, **p)
    assert res.status == 0
    ends = [mp.mpf(p["Ri"]) + mp.mpf(float(res.displacement)) + s * mp.mpf(float(res.error)) for s in (-1, 1)]
    below, above = (cycle.recovered_pressure_difference("cylinder", ri, temporary_radius=float(res.temporary.x),
                                                         Rbar_i=Rbar_i, T=T, dps=30, **rec, **p) for ri in ends)
    assert below < 0 < above


@pytest.mark.parametrize("geometry", GEOMETRIES)
@pytest.mark.parametrize("T_recovery, changes", [(300.0, ()), (1e3, (("sigma0", 1e5),))])
def test_the_ratios_errors_bound_theirs_against_the_mpmath_reference(geometry, T_recovery, changes):
    """fixity_error, recovery_error (propagated from the radii's estimates) bound the ratios' errors against the
    34-digit cycle (the ratios in mpmath from its radii), and are NaN where the ratios are."""
    import mpmath as mp

    res, riT, ri, disp = temporary_light_case(geometry, T_recovery, changes)
    p = point(geometry, **dict(changes))
    dT = riT - mp.mpf(p["Ri"])
    fixity_ref, recovery_ref = dT / (mp.mpf(p["Rbar_i"]) - p["Ri"]), (dT - disp) / dT
    assert abs(float(res.fixity - fixity_ref)) <= res.fixity_error
    assert abs(float(res.recovery - recovery_ref)) <= res.recovery_error
    assert 0 < res.recovery_error < 1e-8 and 0 < res.fixity_error < 1e-8
    none = recovered_radius_result(geometry, T_recovery=0.0, Rbar_i=defaults(geometry)["Ri"])
    assert np.isnan(none.fixity) and np.isnan(none.fixity_error) and np.isnan(none.recovery_error)
