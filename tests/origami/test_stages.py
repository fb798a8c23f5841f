"""Sequential irradiation: stages of (load factor, mask, time) against the kinetics and the Bird's
closed form; recovery by the cleaving light."""

import numpy as np
import pytest
from test_light_dose import closed_form

from lasmp.origami import patterns, shape_memory_cycle

CLEAR = {"attenuation": "none"}  # α uniform over the thickness: K* = K2 α exactly
A, I0 = 2e-5, 1000.0


@pytest.mark.parametrize("name, reactive, options", [("bird", ["folds"], {}), ("beelze_n", ["folds", "bars"], {}),
                                                      ("kresling", ["folds", "bars"], {"force": 6.0})])
def test_two_stages_at_one_load_factor_are_one_stage_of_the_summed_time(name, reactive, options):
    # exactly so while the first stage leaves the structure in balance: every fold inside
    # [θ1, θ2] (the Kresling under its Table 4.1 load has folds outside, which the first
    # stage's networks move before the second forms; at 6 N none are)
    p = getattr(patterns, name)(**options)
    scene = {"photochemistry": "kinetics", "light_reactive": reactive}
    one = shape_memory_cycle(p, light={}, scene=scene, stages=[{"load_factor": 1.0, "T": 100.0}])
    two = shape_memory_cycle(p, light={}, scene=scene, stages=[{"load_factor": 1.0, "T": 40.0},
                                                               {"load_factor": 1.0, "T": 60.0}])
    assert one.ok and two.ok, two.message
    assert two.folds_outside.size == 0 and two.irradiation_residual < 1e-9
    assert len(two.networks["folds"]) == 2 and two.history["stage"].values.max() == 2
    np.testing.assert_allclose(two.Kstar, one.Kstar, rtol=1e-12)
    scale = np.abs(p.nodes).max()
    np.testing.assert_allclose(two.nodes_temporary, one.nodes_temporary, rtol=0, atol=1e-10 * scale)
    assert two.history.response.values[-1] == pytest.approx(one.history.response.values[-1], rel=1e-9, abs=1e-9)


def test_the_bird_irradiated_at_half_and_full_load_has_the_closed_form():
    # The one hinge's moment balance (4.3) with every network a spring (K*_j, θ_j) (3.22 applied
    # twice), in the offset φ = θ − θ0 from flat, M = ε R f:
    #   stage 1 at ε = 1/2:  φ1 = R f/(2 L KF)
    #   loading on to ε = 1: L [KF φ + K*1 (φ − φ1)] = R f       →  φ2 = (R f/L + K*1 φ1)/(KF + K*1)
    #   unloaded:            KF φ + K*1 (φ − φ1) + K*2 (φ − φ2) = 0  →  φt = (K*1 φ1 + K*2 φ2)/(KF + K*1 + K*2)
    # with K*1 = K2 α(T1), K*2 = K2 [α(T1 + T2) − α(T1)] (formation light only adds, (2.5) in the total time);
    # measured: every angle within 4e-14° (was tested to 1e-7°)
    p = patterns.bird()
    R, L, KF, K2, f = (p.parameters[k] for k in ("R", "L", "KF", "Kstar", "force"))
    T1, T2 = 50.0, 300.0
    K1 = K2 * closed_form(A, I0, T1)
    Kb = K2 * (closed_form(A, I0, T1 + T2) - closed_form(A, I0, T1))
    phi1 = R * f / (2 * L * KF)
    phi2 = (R * f / L + K1 * phi1) / (KF + K1)
    phit = (K1 * phi1 + Kb * phi2) / (KF + K1 + Kb)
    r = shape_memory_cycle(p, light={}, scene=CLEAR, stages=[{"load_factor": 0.5, "T": T1},
                                                             {"load_factor": 1.0, "T": T2}])
    assert r.ok, r.message
    h = r.history
    assert [net.modulus[0] for net in r.networks["folds"]] == pytest.approx([K1, Kb], rel=1e-13, abs=0)
    assert np.degrees(r.networks["folds"][0].memory[0] - np.pi) * p.response.sign == pytest.approx(np.degrees(phi1),
                                                                                                   abs=1e-11)
    assert h.response.values[h.phase.values == 3][-1] == pytest.approx(np.degrees(phi2), abs=1e-11)
    assert h.response.values[-1] == pytest.approx(np.degrees(phit), abs=1e-11)
    assert h.phase.attrs["flag_meanings"] == "loading unloading loading_between_stages"
    assert r.Kstar[0] == pytest.approx(K1 + Kb, rel=1e-13, abs=0)


def test_stages_light_the_groups_of_their_masks():
    p = patterns.beelze()
    r = shape_memory_cycle(p, light={}, stages=[{"load_factor": 0.6, "mask": {"folds": [0, 1]}},
                                                {"load_factor": 1.0, "mask": {"folds": [2, 3]}, "T": 1200.0}])
    assert r.ok, r.message
    first, second = r.networks["folds"]
    assert np.all(first.modulus[:2] > 0) and np.all(first.modulus[2:] == 0)
    assert np.all(second.modulus[:2] == 0) and np.all(second.modulus[2:] > first.modulus[0])  # twice the time
    # a stage that lights nothing of a family adds no network to it
    same = shape_memory_cycle(p, light={}, stages=[{"load_factor": 1.0}, {"load_factor": 1.0, "I0": 0.0}])
    assert len(same.networks["folds"]) == 1
    np.testing.assert_array_equal(same.nodes_temporary, shape_memory_cycle(p, light={}).nodes_temporary)


# --- recovery -------------------------------------------------------------------------------


PATTERNS = ["bird", "beelze", "beelze_n", "kresling", "miura"]


@pytest.mark.parametrize("name", PATTERNS)
def test_no_cleaving_time_changes_nothing(name):
    p = getattr(patterns, name)()
    r = shape_memory_cycle(p, recovery=0.0)
    assert r.ok and not (r.history.phase.values == 2).any()
    np.testing.assert_array_equal(r.nodes_recovered, r.nodes_temporary)
    assert r.recovery == 0.0
    np.testing.assert_array_equal(r.nodes_temporary, shape_memory_cycle(p).nodes_temporary)


@pytest.mark.parametrize("name", PATTERNS)
def test_complete_cleavage_returns_the_original_shape(name):
    p = getattr(patterns, name)()
    r = shape_memory_cycle(p, recovery=np.inf, scene={"light_reactive": ["folds", "bars"]})
    assert r.ok, r.message
    scale = np.abs(p.nodes).max()
    np.testing.assert_allclose(r.nodes_recovered, p.nodes, rtol=0, atol=1e-9 * scale)
    assert r.recovery == pytest.approx(1.0, abs=1e-6) and 0 < r.fixity < 1
    assert (r.history.phase.values == 2).sum() >= 10  # followed through the fading networks


def test_partial_recovery_of_the_bird_follows_the_cleavage_kinetics():
    # α(t) = α e^{−B I t} (1.22 with formation off): K*(t) = K* e^{−B I t}, and the temporary fold
    # φ = K* φ*/(KF + K*) (3.22 with the loaded φ* = 135°) relaxes with it
    p = patterns.bird()
    B, I, t = 2e-5, 1000.0, 30.0
    K = 2.0 * np.exp(-B * I * t)
    r = shape_memory_cycle(p, recovery={"T_recovery": t, "I_recovery": I, "B": B}, scene=CLEAR)
    assert r.ok and r.fixity == pytest.approx(2.0 / 3.0, rel=1e-9, abs=0)  # K*/(KF + K*)
    phi = K * 135.0 / (1.0 + K)
    assert r.history.response.values[-1] == pytest.approx(phi, abs=1e-11)
    assert r.recovery == pytest.approx((90.0 - phi) / 90.0, rel=1e-7, abs=0)


def test_the_recovery_steps_are_equal_steps_of_the_fraction_left():
    """The recovery's equilibria sit at equal steps of φ = e^{−B I t} from 1 to e^{−B I T_rec} (Recovery.steps):
    for the Bird with α uniform each is the closed form of the partial recovery above at its own φ,
    K* = 2 φ and the fold K* 135°/(KF + K*)."""
    p = patterns.bird()
    B, I, t, steps = 2e-5, 1000.0, 30.0, 3
    r = shape_memory_cycle(p, recovery={"T_recovery": t, "I_recovery": I, "B": B, "steps": steps}, scene=CLEAR)
    assert r.ok
    end = np.exp(-B * I * t)
    K = 2.0 * (1.0 - np.arange(1, steps + 1) * (1.0 - end) / steps)
    recovering = r.history.response.values[r.history.phase.values == 2]
    np.testing.assert_allclose(recovering, K * 135.0 / (1.0 + K), rtol=0, atol=1e-11)  # measured 4e-14°
