"""The extinction coupled to α (attenuation: coupled, 1.14, 1.24; lasmp.inflation.coupled).

Checked against the homogeneous closed form where (1.24) is homogeneous (ε_B = 2 ε_UB), against
the method of lines *in time* on a uniform grid (lasmp.reference.time_stepping: a different
integrator than the fast path's depth integration of the fluence), and for the consistency of
its multi-stage form (a second stage at the same radius continues the first).
"""

import functools

import numpy as np
import pytest

from lasmp.inflation import alpha_profile, pressure_difference, recovered_radius_result, temporary_radius_result
from lasmp.inflation.program import set_up_body
from lasmp.light.coupled import cleavage_log_fluence_slope, coefficients, formation_log_fluence_slope
from lasmp.params.inflation import defaults
from lasmp.reference import time_stepping

#: scene option values whose integration test is here (tests/test_scene.py finds them)
SCENE_OPTION_TESTS = {"attenuation": ("coupled",)}

GEOMETRIES = ("cylinder", "ball")
COUPLED = {"attenuation": "coupled"}
HOMOGENEOUS = {"eps_B": 80.0}  # = 2 ε_UB: σ ≡ σ0 = C0 ε_UB + A_matrix = 5000 1/m


def point(geometry, **changes):
    d = defaults(geometry)
    names = ("Ri", "Ro", "Rbar_i", "mu1", "mu2", "A", "power", "T", "eps_B", "eps_UB", "C0", "A_matrix")
    return {k: d[k] for k in names} | changes


def test_scene_option():
    """The default material bleaches as it reacts (σ 5000 → 2000 1/m): light reaches deeper, more is fixed."""
    for geometry in GEOMETRIES:
        coupled = temporary_radius_result(geometry, scene=COUPLED)
        plain = temporary_radius_result(geometry)
        assert coupled.status == 0 and coupled.x > plain.x
        darkening = temporary_radius_result(geometry, scene=COUPLED, eps_B=400.0)
        assert darkening.x < plain.x


def test_defaults_give_the_thesis_extinction():
    sigma_u, a = coefficients(defaults("ball"))
    assert sigma_u == 5000.0 and sigma_u + a == 2000.0


@pytest.mark.parametrize("geometry", GEOMETRIES)
def test_homogeneous_limit_is_the_closed_form(geometry):
    T = np.array([1.0, 60.0, 600.0, 1e5])
    Rbar_i = np.array([[1.5], [1.0]]) * defaults(geometry)["Rbar_i"]
    coupled = temporary_radius_result(geometry, scene=COUPLED, T=T, Rbar_i=Rbar_i, **HOMOGENEOUS)
    plain = temporary_radius_result(geometry, T=T, Rbar_i=Rbar_i, sigma0=5000.0)
    assert np.all(coupled.status == 0)
    np.testing.assert_allclose(coupled.displacement, plain.displacement, rtol=1e-11)
    d = np.linspace(0.0, 1.0, 11)
    np.testing.assert_allclose(alpha_profile(geometry, d, scene=COUPLED, **HOMOGENEOUS), alpha_profile(geometry, d),
                               rtol=1e-9, atol=1e-15)
    for light in ("temporary", "current"):
        scene = {"recovery_light": light}
        a = recovered_radius_result(geometry, T_recovery=1e3, scene=COUPLED | scene, **HOMOGENEOUS)
        b = recovered_radius_result(geometry, T_recovery=1e3, scene=scene, sigma0=5000.0, sigma0_recovery=5000.0)
        assert a.status == 0 and float(a.displacement) == pytest.approx(float(b.displacement), rel=1e-10, abs=0)


@functools.lru_cache(maxsize=None)
def mol_programming(geometry, eps_B, T):
    p = point(geometry, eps_B=eps_B, T=T)
    return p, time_stepping.temporary_radius(geometry, **p)


@pytest.mark.parametrize("geometry", GEOMETRIES)
@pytest.mark.parametrize("eps_B, T", [(20.0, 600.0), (200.0, 600.0), (20.0, 1e4)])
def test_programming_matches_the_method_of_lines_in_time(geometry, eps_B, T):
    p, (_, ref) = mol_programming(geometry, eps_B, T)
    res = temporary_radius_result(geometry, scene=COUPLED, **p)
    assert res.status == 0
    assert abs(float((res.displacement - ref) / ref)) <= 1e-9


@pytest.mark.parametrize("geometry", GEOMETRIES)
@pytest.mark.parametrize("light", ["temporary", "current"])
def test_recovery_matches_the_method_of_lines_in_time(geometry, light):
    p = point(geometry)
    kw = {"B": p["A"], "sigma0_recovery": 5000.0, "power_recovery": p["power"]}
    res = recovered_radius_result(geometry, T_recovery=300.0, scene=COUPLED | {"recovery_light": light}, **kw, **p)
    _, _, ref = time_stepping.recovered_radius(geometry, T_recovery=300.0, light=light, points=4001, **kw, **p)
    assert res.status == 0
    assert abs(float((res.displacement - ref) / ref)) <= 1e-9


@pytest.mark.parametrize("geometry", GEOMETRIES)
@pytest.mark.parametrize("rtol", [1e-3, 1e-6])
def test_the_error_estimate_bounds_the_error(geometry, rtol):
    """Against the same solve at rtol = 1e-12 (a tolerance 1e6 times tighter or more; at 1e-13 the batch's
    integration tolerance, rtol/√N, would go below solve_ivp's floor), over random points and the
    point where |ri(tol) − ri(10 tol)|/9 fell 9× short (the estimate now takes the integrator's tolerance
    as a floor: lasmp.inflation.current.with_integration_error)."""
    rng = np.random.default_rng(11)
    n, Ri = 24, 0.03
    kw = dict(T=10 ** rng.uniform(-1, 6, n), sigma0=10 ** rng.uniform(0, 7, n),
              Rbar_i=Ri * (1 + 10 ** rng.uniform(-6, 1, n)), mu2=10 ** rng.uniform(3, 9, n),
              Ro=Ri * (1 + 10 ** rng.uniform(-3, 1, n)))
    worst = dict(T=69231.86536258922, sigma0=877596.5035349639, Rbar_i=0.037874051261064384,
                 mu2=440314.6802833972, Ro=0.03495896187131602)  # (the ball's shortfall seen at rtol 1e-3)
    kw = {k: np.append(v, worst[k]) for k, v in kw.items()}
    res = temporary_radius_result(geometry, scene=COUPLED, rtol=rtol, **kw)
    ref = temporary_radius_result(geometry, scene=COUPLED, rtol=1e-12, **kw)
    ok = (res.status == 0) & (ref.status == 0)
    assert ok.sum() >= n - 2
    assert np.all(np.abs(res.displacement - ref.displacement)[ok] <= res.error[ok] + ref.error[ok])


@pytest.mark.parametrize("geometry", GEOMETRIES)
def test_a_second_stage_at_the_same_radius_continues_the_first(geometry):
    """The light of stage 2 sees the α stage 1 left: together they are one stage of the summed time."""
    Rbar_i = defaults(geometry)["Rbar_i"]
    two = temporary_radius_result(geometry, scene=COUPLED, program=[{"Rbar_i": Rbar_i, "T": 200.0},
                                                                    {"Rbar_i": Rbar_i, "T": 1800.0}])
    one = temporary_radius_result(geometry, scene=COUPLED, T=2000.0)
    assert float(two.displacement) == pytest.approx(float(one.displacement), rel=1e-9, abs=0)


def test_three_stages_at_one_radius_are_one_stage_of_the_summed_time():
    """Each stage forms its network from the groups the earlier ones left (f0 = 1 − Σα): only a third
    stage sees an f0 other than 1 − α_1, so two stages cannot test the free fraction's update."""
    Rbar_i = defaults("cylinder")["Rbar_i"]
    three = temporary_radius_result("cylinder", scene=COUPLED, program=[
        {"Rbar_i": Rbar_i, "T": 200.0}, {"Rbar_i": Rbar_i, "T": 300.0}, {"Rbar_i": Rbar_i, "T": 500.0}])
    one = temporary_radius_result("cylinder", scene=COUPLED, T=1000.0)
    assert three.status == 0 and one.status == 0
    assert float(three.displacement) == pytest.approx(float(one.displacement), rel=1e-10, abs=0)



def test_a_stage_of_no_time_forms_no_network_with_the_coupled_light():
    """A stage irradiated for T = 0 gets no fluence (Q = ∫ J dt = 0): it forms nothing, so a programme
    with such a stage after (or before) a stage of 600 s is that stage alone, at the same R̄i or another."""
    d = defaults("cylinder")
    one = temporary_radius_result("cylinder", scene=COUPLED, T=600.0)
    for program in ([{"Rbar_i": d["Rbar_i"], "T": 600.0}, {"Rbar_i": 0.5 * (d["Ri"] + d["Rbar_i"]), "T": 0.0}],
                    [{"Rbar_i": d["Rbar_i"], "T": 0.0}, {"Rbar_i": d["Rbar_i"], "T": 600.0}]):
        staged = temporary_radius_result("cylinder", scene=COUPLED, program=program)
        assert staged.status == 0 and one.status == 0
        assert float(staged.displacement) == pytest.approx(float(one.displacement), rel=1e-10, abs=0)

#: a strongly bleaching material: σ falls from 20100 to 100 1/m as it bonds, so its front runs deep
BLEACHING = {"eps_B": 0.0, "eps_UB": 200.0, "C0": 100.0, "A_matrix": 100.0, "T": 6000.0}


@pytest.mark.parametrize("light", ["temporary", "current"])
def test_a_strongly_bleaching_body_keeps_its_deep_network_while_it_recovers(light):
    """A nanosecond of cleaving light leaves the temporary shape (to ~1e-11 of its displacement).  The
    current light's panels ended where α would stop at the unreacted rate σ(0); the front, at σ(1),
    runs far deeper, and the network beyond was dropped: a 10 % "recovery" in 1 ns, with status 0."""
    res = recovered_radius_result("cylinder", T_recovery=1e-9, nodes=30, scene=COUPLED | {"recovery_light": light},
                                  **BLEACHING)
    assert res.status == 0 and res.temporary.status == 0
    Ri = defaults("cylinder")["Ri"]
    assert abs(float(res.x - res.temporary.x)) <= 1e-9 * float(res.temporary.x - Ri)


@pytest.mark.parametrize("light", ["temporary", "current"])
def test_a_temporary_radius_less_accurate_than_asked_makes_the_recovered_one_so(light):
    """At the default nodes the bleaching front is under-resolved: the temporary radius has status −5, and
    the recovered radius, which inherits its error, must say so too (it said 0 in the current light)."""
    res = recovered_radius_result("cylinder", T_recovery=np.array([1.0, 300.0, 3e4]),
                                  scene=COUPLED | {"recovery_light": light}, **BLEACHING)
    assert np.all(res.temporary.status == -5)
    assert np.all(res.status == -5) and np.all(res.error >= res.temporary.error)


def test_reacted_groups_are_conserved_with_the_coupled_light():
    from lasmp.inflation import coupled

    program = [{"Rbar_i": 0.09, "T": 1e5}, {"Rbar_i": 0.05, "T": 1e6}]
    body = set_up_body("cylinder", scene=COUPLED, params={}, program=program)
    breaks = coupled.breakpoints(body, 1e-10)
    table = coupled.tables(body, breaks, (7,), 1e-10)[7]
    total = table[0] + table[1]
    assert np.all((total >= 0) & (total <= 1.0)) and total.max() > 0.99


def test_slopes_reduce_to_the_homogeneous_rate():
    """ln Q falls at −σ of the material the light crosses: unreacted at zero dose, fully reacted at large."""
    su, a = 5000.0, -3000.0
    assert formation_log_fluence_slope(0.0, 1.0, su, a) == pytest.approx(-su)
    assert formation_log_fluence_slope(1e12, 1.0, su, a) == pytest.approx(-(su + a), rel=1e-9, abs=0)
    assert formation_log_fluence_slope(1e-12, 0.4, su, a) == pytest.approx(-(su + a * 0.6))
    assert cleavage_log_fluence_slope(0.0, 0.8, su, a) == pytest.approx(-(su + 0.8 * a))
    assert cleavage_log_fluence_slope(1e12, 0.8, su, a) == pytest.approx(-su, rel=1e-9, abs=0)


@pytest.mark.parametrize("name", ["eps_B", "eps_UB", "C0", "A_matrix"])
def test_negative_absorptivities_are_rejected_by_name(name):
    with pytest.raises(ValueError, match=rf"parameter '{name}' = -1 .*must be >= 0"):
        temporary_radius_result("ball", scene=COUPLED, **{name: -1.0})


def test_an_extinction_below_zero_is_rejected():
    with pytest.raises(ValueError, match=r"sigma = -1000 1/m < 0 .*sigma\(1\) = -1000"):
        coefficients({"eps_B": 0.0, "eps_UB": 40.0, "C0": 100.0, "A_matrix": -1000.0})


@pytest.mark.parametrize("scene", [{"photochemistry": "saturated"}, {"photochemistry": "uniform"},
                                   {"photochemistry": "saturated", "recovery_light": "current"},
                                   {"light_source": "none"}], ids=lambda s: ",".join(s.values()))
def test_recovery_through_the_coupled_extinction_whatever_made_the_network(scene):
    """A law that reads no light still has its network cleaved by the light through σ(α)."""
    res = recovered_radius_result("ball", T_recovery=np.array([0.0, 100.0, 1e14]), sigma0_recovery=300.0,
                                  scene=COUPLED | scene, C0=10.0, A_matrix=0.0)
    assert np.all(res.status == 0)
    assert res.x[0] == res.temporary.x[0] and res.x[2] - 0.03 <= 1e-9 * 0.03
    assert res.x[1] < res.x[0] or res.x[0] == 0.03  # (the dark scene formed nothing)


@pytest.mark.parametrize("call", [
    lambda: temporary_radius_result("cylinder", scene={"attenuation": "coupled"}, T=[]),
    lambda: pressure_difference("cylinder", [], scene={"attenuation": "coupled"}),
    lambda: alpha_profile("cylinder", [], scene={"attenuation": "coupled"}),
    lambda: recovered_radius_result("cylinder", scene={"recovery_light": "current"}, T_recovery=[]),
    lambda: recovered_radius_result("cylinder", scene={"attenuation": "coupled"}, T_recovery=[]),
    lambda: recovered_radius_result("ball", scene={"attenuation": "coupled", "recovery_light": "current"},
                                    T_recovery=[]),
])
def test_no_points_give_an_empty_result(call):
    # (the time integrators' reshapes inferred a length from no points: TypeError, ValueError)
    out = call()
    assert np.shape(getattr(out, "x", out)) == (0,)


@pytest.mark.parametrize("T1", [1e12, 1e14])
def test_a_stage_after_a_saturating_one_keeps_its_digits(T1):
    """The coupled light in its homogeneous limit (ε_B = 2 ε_UB, σ ≡ C0 ε_UB + A_matrix = 1 1/m) against the
    plain programme's reference: stage 1 at Ri leaves f = 1/(1 + d1) free (d1 = 2e9, 2e11), stage 2 at 0.05 m bonds
    it.  With f = f0 − α the displacement was 2.1× its estimate off (d1 = 2e9), and 2e-6 of itself (d1 = 2e11),
    both with status 0 at rtol 1e-10; now f from the stage's kinetics (photochem.stage_free)."""
    from lasmp.reference import cycle

    p = dict(Ri=0.03, Ro=0.04, mu1=1e6, mu2=1e6, A=2e-5, power=20.0)
    program = [(0.03, T1), (0.05, 10 * T1)]
    res = temporary_radius_result("cylinder", rtol=1e-10, scene=COUPLED, eps_B=80.0, eps_UB=40.0, C0=0.01,
                                  A_matrix=0.6, program=[{"Rbar_i": R, "T": T} for R, T in program], **p)
    _, ref = cycle.program_temporary_radius("cylinder", stages=program, dps=30, sigma0=1.0,
                                            guess=float(res.displacement), **p)
    error = abs(float(res.displacement) - float(ref))
    assert res.status == 0
    assert error <= float(res.error) and error <= 1e-10 * float(ref)


@pytest.mark.parametrize("geometry, p, T_recovery", [
    ("cylinder", dict(Ri=0.03, Ro=0.045, Rbar_i=0.09, mu1=1e6, mu2=1e9, power=1000.0), 1.45e10),
    ("ball", dict(Ri=0.03, Ro=0.12, Rbar_i=0.18, mu1=1e6, mu2=1e8, power=20.0), 1.37e10),
])
def test_recovery_in_the_temporary_light_follows_the_cleavage_layer(geometry, p, T_recovery):
    """The coupled light's recovery in its homogeneous limit (σ ≡ 5000 1/m) against the plain model's reference: a
    long recovery cleaves near or past the programming's cut-off, and what α is left lies beyond.  Its panels
    stopped at that cut-off (the plain path's were extended to the cleavage layer's reach, RecoveryLight.reach): the
    thick cylinder's displacement came out 15 % low, the ball's 8.5e-6 of itself, both with status 0."""
    from lasmp.reference import cycle

    kw = {"T_recovery": T_recovery, "B": 2e-5, "power_recovery": p["power"], "A": 2e-5, "T": 600.0}
    res = recovered_radius_result(geometry, rtol=1e-6, scene=COUPLED, **HOMOGENEOUS, **kw, **p)
    _, _, ref = cycle.recovered_radius(geometry, dps=30, sigma0=5000.0, sigma0_recovery=5000.0, **kw, **p)
    error = abs(float(res.displacement) - float(ref))
    assert res.status == 0
    assert error <= float(res.error) and error <= 1e-6 * float(ref)
