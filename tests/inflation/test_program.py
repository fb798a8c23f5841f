"""Multi-stage programming (lasmp.inflation.program): N networks, their kinetics and equilibrium.

Checked against the thesis's model (one stage), against itself where the kinetics say two stages
compose (a second stage at the first stage's radius is one stage of the summed time), against
the independent mpmath reference for genuine programs (lasmp.reference.cycle), and for the
conservation of the reacted groups.
"""

import numpy as np
import pytest

from lasmp.inflation import pressure_difference, recovered_radius_result, temporary_radius, temporary_radius_result
from lasmp.inflation.program import set_up_body
from lasmp.params.inflation import defaults
from lasmp.reference import cycle

GEOMETRIES = ("cylinder", "ball")


def point(geometry):
    d = defaults(geometry)
    return {k: d[k] for k in ("Ri", "Ro", "mu1", "mu2", "sigma0", "A", "power")}


@pytest.mark.parametrize("geometry", GEOMETRIES)
@pytest.mark.parametrize("model", ["general", "simple"])
def test_one_stage_is_the_thesis_model_exactly(geometry, model):
    d = defaults(geometry)
    one = temporary_radius_result(geometry, model=model, program=[{"Rbar_i": d["Rbar_i"], "T": 600.0}])
    plain = temporary_radius_result(geometry, model=model)
    assert one.x == plain.x and one.error == plain.error and one.nfev == plain.nfev


@pytest.mark.parametrize("geometry", GEOMETRIES)
@pytest.mark.parametrize("scene", [{}, {"photochemistry": "kinetics"}])
def test_second_stage_at_the_same_radius_is_one_stage_of_the_summed_time(geometry, scene):
    Rbar_i = defaults(geometry)["Rbar_i"]
    T1 = np.array([1.0, 100.0, 600.0])
    T2 = np.array([[10.0], [1000.0]])
    two = temporary_radius_result(geometry, scene=scene, program=[{"Rbar_i": Rbar_i, "T": T1},
                                                                   {"Rbar_i": Rbar_i, "T": T2}])
    one = temporary_radius_result(geometry, scene=scene, T=T1 + T2)
    assert two.x.shape == (2, 3) and np.all(two.status == 0)
    np.testing.assert_allclose(two.displacement, one.displacement, rtol=1e-10)


@pytest.mark.parametrize("geometry", GEOMETRIES)
@pytest.mark.parametrize("stages", [((1.0, 600.0), (0.6, 3000.0)), ((0.5, 100.0), (1.0, 300.0), (0.7, 1e4))],
                         ids=["two", "three"])
def test_programs_match_the_mpmath_reference(geometry, stages):
    p = point(geometry)
    Rbar_i = defaults(geometry)["Rbar_i"]
    # radii between Ri and the default irradiation radius (fractions of the way)
    program = [(p["Ri"] + f * (Rbar_i - p["Ri"]), T) for f, T in stages]
    res = temporary_radius_result(geometry, program=[{"Rbar_i": R, "T": T} for R, T in program], **p)
    ri, disp = cycle.program_temporary_radius(geometry, stages=program, guess=float(res.displacement), **p)
    assert res.status == 0
    assert abs(float((res.displacement - disp) / disp)) <= 1e-9
    assert abs(float(res.x - ri)) <= 100 * float(res.error)
    # and ΔP vanishes there, with the program's networks in the pressure
    dp = pressure_difference(geometry, res.x, program=[{"Rbar_i": R, "T": T} for R, T in program], **p)
    dp1 = pressure_difference(geometry, res.x, network="original", **p)
    assert abs(dp) <= 1e-9 * abs(dp1)


def test_a_later_stage_s_cut_off_lies_beyond_the_earlier_stages_fronts():
    """Stage 1 at Ri bonds every group to the depth x = ln(4e7) = 17.5 (in σ0 units); stage 2, lit at R̄i = 0.0484 m
    with a dose of 1, forms its network only beyond that front — 7 of its own depth units in, where its tail bound
    assumed its layer to start at the surface.  With the cut-off L past stage 2's own centre alone the displacement
    came out 9.2e-6 of itself off at rtol 1e-6, 67× its estimate, with status 0 (Body.earlier_centres)."""
    p = dict(Ri=0.03, Ro=0.04, mu1=1e6, mu2=5e6, sigma0=5000.0, A=2e-5, power=1000.0)
    program = [(0.03, 3.6e8), (0.0484, 15.0)]
    res = temporary_radius_result("cylinder", rtol=1e-6, program=[{"Rbar_i": R, "T": T} for R, T in program], **p)
    _, disp = cycle.program_temporary_radius("cylinder", stages=program, dps=30, guess=float(res.displacement), **p)
    error = abs(float(res.displacement - disp))
    assert res.status == 0
    assert error <= float(res.error) and error <= 1e-6 * float(disp)


def test_a_programme_the_bracketed_search_finishes_gets_an_estimate_above_its_error():
    """Newton does not converge in its 12 steps here (four networks, the root just inside the first stage's
    stress-free radius) and find_root finishes: its bracket ended at the root's side, and |f|/chord slope
    came out 1.00001× below the error (6.0896e-12 against 6.0897e-12 in u) with status 0."""
    p = dict(Ri=0.03, Ro=0.030829056630097194, mu1=1e6, mu2=58526958.16508545, sigma0=423.1218141521788, A=2e-5,
             power=1191.750149474993)
    program = [(0.030446304521956607, 202065.11639588844), (0.08505205783932465, 5400.768648962499),
               (0.031907171943260676, 706.9099056827057), (0.030031465773119617, 40352.209418638326)]
    stages = [{"Rbar_i": R, "T": T} for R, T in program]
    _, disp = cycle.program_temporary_radius("cylinder", stages=program, dps=30,
                                             guess=float(temporary_radius_result("cylinder", program=stages,
                                                                                 **p).displacement), **p)
    for rtol in (1e-4, 1e-6):
        res = temporary_radius_result("cylinder", rtol=rtol, program=stages, **p)
        error = abs(float(res.displacement - disp))
        assert res.status == 0 and res.nfev > 12  # (the bracketed search's)
        assert error <= float(res.error) and error <= rtol * float(disp)


def test_reacted_groups_are_conserved():
    """Σ_j α_j ≤ 1 everywhere, also after long stages that bond nearly every group."""
    program = [{"Rbar_i": 0.09, "T": 1e6}, {"Rbar_i": 0.05, "T": 1e7}, {"Rbar_i": 0.07, "T": 1e8}]
    body = set_up_body("cylinder", params={"sigma0": 100.0}, program=program)
    Z = np.linspace(0.0, body.prob.p["W"][0], 2001)[None, :]
    total = sum(body.alpha(j, Z, np.array([0])) for j in range(3))
    assert np.all(total <= 1.0) and np.all(total >= 0.0)
    assert total.max() > 1 - 1e-6  # nearly everything reacted near the light
    alphas = [body.alpha(j, Z, np.array([0])) for j in range(3)]
    assert alphas[1].max() < 1e-3 and alphas[2].max() < 1e-3  # little left for the later stages


def test_stage_values_broadcast_and_a_stage_takes_the_call_parameters():
    T2 = np.array([0.0, 100.0, 1e4])
    ri = temporary_radius("ball", program=[{"T": 600.0}, {"Rbar_i": 0.04, "T": T2}])
    assert ri.shape == (3,)
    assert ri[0] == pytest.approx(float(temporary_radius("ball")), rel=1e-10, abs=0)  # an empty second stage
    assert np.all(np.diff(ri) < 0)  # network 2, stress-free at 0.04, pulls the body in


@pytest.mark.parametrize("light", ["temporary", "current"])
def test_a_program_recovers_too(light):
    program = [{"Rbar_i": 0.09, "T": 600.0}, {"Rbar_i": 0.06, "T": 600.0}]
    res = recovered_radius_result("cylinder", T_recovery=np.array([0.0, 1e3, 1e14]), sigma0_recovery=300.0,
                                  program=program, scene={"recovery_light": light})
    assert np.all(res.status == 0)
    assert res.x[0] == res.temporary.x[0] and res.x[1] < res.x[0]
    assert res.x[2] - 0.03 < 1e-9 * 0.03
    assert np.all(res.loaded == 0.06)  # unloaded from the last stage


@pytest.mark.parametrize("program, words", [
    ([], ["'program' is empty"]),
    ({"Rbar_i": 0.09, "T": 600.0}, ["'program'", "ordered sequence"]),
    ({0.09, 600.0}, ["'program'", "ordered sequence"]),
    ("0.09, 600", ["'program'", "ordered sequence"]),
    ([{"Rbar_i": 0.09, "T": 600.0}, {"Rbar_i": 0.02, "T": 60.0}], ["stage 2", "'Rbar_i'", "0.02", ">= Ri (0.03 m)"]),
    ([{"Rbar_i": 0.09, "T": 600.0}, {"Rbar_i": 0.06, "T": -1.0}], ["stage 2", "'T'", "-1", ">= 0"]),
    ([{"Rbar": 0.09, "T": 600.0}], ["stage 1", "unknown key 'Rbar'", "did you mean 'Rbar_i'"]),
    ([{"Rbar_i": 0.09}, 600.0], ["stage 2", "not a mapping"]),
    ([{"Rbar_i": "big"}], ["stage 1", "Rbar_i", "not a number"]),
])
def test_bad_programs_name_the_stage_the_value_and_what_is_allowed(program, words):
    with pytest.raises(ValueError) as info:
        temporary_radius_result("cylinder", program=program)
    for w in words:
        assert w in str(info.value)


def test_a_program_needs_a_law_that_makes_networks_stage_by_stage():
    two = [{"T": 600.0}, {"Rbar_i": 0.05, "T": 60.0}]
    with pytest.raises(ValueError, match=r"program= with 2 stages.*'uniform'"):
        temporary_radius_result("cylinder", scene={"photochemistry": "uniform"}, program=two)
    with pytest.raises(ValueError, match=r"'kinetics' with a schedule"):
        temporary_radius_result("cylinder", scene={"photochemistry": "kinetics"}, program=two,
                                schedule=[{"duration": 600.0}])
    with pytest.raises(ValueError, match=r"quadrature 'tanhsinh' is not available with program="):
        temporary_radius_result("cylinder", program=two, quadrature="tanhsinh")
    # saturated: stage 1 bonds everything, so later stages change nothing
    sat = temporary_radius_result("cylinder", model="simple", program=two)
    assert sat.x == pytest.approx(float(temporary_radius_result("cylinder", model="simple").x), rel=1e-11, abs=0)


def test_distinct_bodies_groups_points_equal_in_every_parameter_read():
    """Body.distinct: equal bit for bit in every flat parameter and stage value but those ignored."""
    body = set_up_body("cylinder", params={"Rbar_i": np.array([0.04, 0.05, 0.04, 0.04]),
                                           "T": np.array([600.0, 600.0, 600.0, 300.0]),
                                           "T_recovery": np.array([1.0, 2.0, 3.0, 4.0])})
    first, group = body.distinct()
    assert first.size == 4  # T_recovery tells them apart
    first, group = body.distinct(ignore={"T_recovery"})
    assert first.size == 3 and group[0] == group[2] and len({group[0], group[1], group[3]}) == 3
    assert np.array_equal(body.prob.p["Rbar_i"][first[group]], body.prob.p["Rbar_i"])
    assert np.array_equal(body.prob.p["T"][first[group]], body.prob.p["T"])
    # a stage's own values count, and the sub-body carries every flat array of its points
    staged = set_up_body("cylinder", params={"Rbar_i": 0.04},
                         program=[{"T": 300.0}, {"Rbar_i": np.array([0.05, 0.05, 0.06]), "T": 100.0}])
    first, group = staged.distinct()
    assert first.size == 2 and group[0] == group[1] != group[2]
    part = staged.take(first)
    assert part.size == 2 and part.prob.shape == (2,)
    assert np.array_equal(part.stages[1]["Rbar_i"], staged.stages[1]["Rbar_i"][first])
    assert np.array_equal(part.stages[1]["ubar"], staged.stages[1]["ubar"][first])
    # one point, no points
    assert [a.tolist() for a in set_up_body("ball").distinct()] == [[0], [0]]
    empty = set_up_body("ball", params={"T": np.zeros(0)})
    assert [a.size for a in empty.distinct()] == [0, 0]


@pytest.mark.parametrize("T1, T2, rtol", [(1e12, 1e13, 1e-10), (1e14, 1e15, 1e-10), (1e10, 1e11, 1e-6)])
def test_a_stage_after_a_saturating_one_keeps_its_digits(T1, T2, rtol):
    """Stage 1 at Ri with a dose of 2e7…2e11 leaves f = 1/(1 + d1) free; stage 2 at 0.05 m bonds nearly all of it,
    and the stiff network 1 (stress-free at Ri) leaves the displacement to network 2 alone.  With f = 1 − α1 (ε
    absolute, so ~ε d1 relative) the displacement came out 9.6e-9 of itself off at rtol 1e-10 (2.1× its estimate)
    for d1 = 2e9, 2e-6 off for d1 = 2e11, 1.6× its estimate at rtol 1e-6 for d1 = 2e7, all with status 0; from the
    stage's own kinetics f = f0/(1 + f0 d) (photochem.stage_free) within the estimate and near rounding."""
    p = dict(Ri=0.03, Ro=0.04, mu1=1e6, mu2=1e6, sigma0=1.0, A=2e-5, power=20.0)
    program = [(0.03, T1), (0.05, T2)]
    res = temporary_radius_result("cylinder", rtol=rtol, program=[{"Rbar_i": R, "T": T} for R, T in program], **p)
    _, disp = cycle.program_temporary_radius("cylinder", stages=program, dps=30, guess=float(res.displacement), **p)
    error = abs(float(res.displacement) - float(disp))
    assert res.status == 0
    assert error <= float(res.error)
    assert error <= 1e-12 * abs(float(disp))


def test_stage_free_is_the_stage_kinetics_to_rounding():
    """f = f0/(1 + f0 d) against mpmath, where f0 − α_j keeps only ε f0 absolute (d = 1e11: 8e-8 relative)."""
    import mpmath

    from lasmp.photochem import stage_extent, stage_free

    mpmath.mp.dps = 40
    for f0, d in [(1.0, 1e11), (0.3, 1e15), (1e-7, 1e3), (0.5, 0.0), (1.0, 1e-20)]:
        exact = mpmath.mpf(f0) / (1 + mpmath.mpf(f0) * mpmath.mpf(d))
        assert abs(float(stage_free(f0, d)) - exact) <= 4e-16 * exact
        assert float(stage_extent(f0, d)) + float(stage_free(f0, d)) == pytest.approx(f0, rel=1e-15)
    assert abs(float(1.0 - stage_extent(1.0, 1e11)) - 1 / (1 + mpmath.mpf(1e11))) > 1e-8 / (1 + 1e11)
