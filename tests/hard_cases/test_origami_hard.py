"""Hard cases of the origami solver: tan-stiffening zones, the 0/2π seam, flat states,
a snap-through and Table 4.1's stiffness ratio — each against an independent value.

The independent values:

* a single hinge's moment balance.  The Bird's follower force f on the wing tip
  (distance R from the hinge, perpendicular to the wing) exerts the moment ε R f
  whatever the fold angle, so every state of its cycle solves one scalar equation
  of the enhanced-linear law (3.15), written out again here (:func:`moment`) and
  solved with brentq: the loaded angle θ*, the irradiated equilibrium at ε = 1
  and the temporary angle θ̄ = (KF θ0 + K* θ*)/(KF + K*) (3.22) when it lies in
  the linear zone;
* for the snap-through, which has no closed form: three path methods (MGDCM,
  load and displacement control) that must reach the one stable equilibrium at
  ε = 1, plus the equilibrium residual evaluated afresh.

Three cases here first failed and were fixed in lasmp.origami (zero load, tiny folds
about flat, MGDCM unloading from next to the pole); each test names the commit.
"""

import dataclasses
import functools

import numpy as np
import pytest
from scipy.optimize import brentq

from lasmp.origami import NodalLoad, PanelFollowerLoad, build_structure, check_tangent, follow_path, patterns
from lasmp.origami import shape_memory_cycle
from lasmp.origami.assembly import Model

THETA1, THETA2 = np.radians(15.0), np.radians(345.0)  # §4.1


def moment(theta, theta0, K, L):
    """Moment of the enhanced-linear spring law (3.15) (N·m), written out zone by zone."""
    if theta < THETA1:
        return L * (K * (THETA1 - theta0) + 2 * K * THETA1 / np.pi * np.tan(np.pi * (theta - THETA1) / (2 * THETA1)))
    if theta > THETA2:
        w = 2 * np.pi - THETA2
        return L * (K * (THETA2 - theta0) + 2 * K * w / np.pi * np.tan(np.pi * (theta - THETA2) / (2 * w)))
    return L * K * (theta - theta0)


def bird(offset, towards, **kw):
    """The Bird (§4.2) loaded so its fold closes towards θ1 (``towards="theta1"``) or θ2.

    The pattern's force on node 0 starts along +z, which (with its node order)
    lowers the fold angle; the same force starting along −z raises it.
    """
    p = patterns.bird(offset=offset, **kw)
    if towards == "theta2":
        f = p.parameters["force"]
        p = dataclasses.replace(p, loads=(PanelFollowerLoad([0], [(0, 1, 3)], [f], p.nodes, [0.0, 0.0, -1.0]),))
    return p


def bird_analytic(p, towards):
    """θ*, the irradiated angle at ε = 1 and the temporary angle, from the moment balance alone."""
    R, L, KF, Kstar, f = (p.parameters[k] for k in ("R", "L", "KF", "Kstar", "force"))
    sign = -1.0 if towards == "theta1" else 1.0  # direction the fold angle moves
    lo, hi = (1e-12, np.pi) if towards == "theta1" else (np.pi, 2 * np.pi - 1e-12)

    def root(K, theta0, M):
        return brentq(lambda th: moment(th, theta0, K, L) - M, lo, hi, xtol=1e-15, rtol=1e-15, maxiter=500)

    theta_star = root(KF, np.pi, sign * R * f)
    K_bar, theta_bar = KF + Kstar, (KF * np.pi + Kstar * theta_star) / (KF + Kstar)  # (3.22)
    theta_irr = root(K_bar, theta_bar, sign * R * f)
    theta_temp = root(K_bar, theta_bar, 0.0)
    return theta_star, theta_irr, theta_temp


@functools.lru_cache(maxsize=None)
def bird_cycle(offset, towards, **options):
    p = bird(offset, towards)
    return p, shape_memory_cycle(p, **options)


TANGENT_ZONE_CASES = [(170.0, "theta1"), (300.0, "theta1"), (170.0, "theta2"), (300.0, "theta2")]


@pytest.mark.parametrize("offset, towards", TANGENT_ZONE_CASES, ids=lambda v: str(v))
def test_folds_driven_into_the_tan_stiffening_zones(offset, towards):
    # offset 170°: θ* a few degrees inside the zone; 300° would put a linear spring past the
    # seam, the tan law keeps θ* within a degree of the pole at 0 or 2π
    p, r = bird_cycle(offset, towards)
    assert r.ok, r.message
    theta_star, theta_irr, theta_temp = bird_analytic(p, towards)
    assert (theta_star < THETA1) if towards == "theta1" else (theta_star > THETA2)
    # measured: every angle of these Bird cases within 5.3e-15 rad of the brentq root (was tested to 1e-9)
    assert r.fold_angle_irradiated[0] == pytest.approx(theta_star, abs=1e-12)
    assert r.folds_outside.tolist() == [0] and r.irradiation_residual > 0.0
    h = r.history
    angles = h.fold_angle.values[:, 0]
    assert np.all(np.isfinite(angles)) and np.all((angles > 0) & (angles < 2 * np.pi))
    # the irradiated state at ε = 1 (start of unloading) and the temporary angle θ̄
    unloading = h.phase.values == 1
    assert angles[unloading][0] == pytest.approx(theta_irr, abs=1e-12)
    assert angles[-1] == pytest.approx(theta_temp, abs=1e-12)
    assert THETA1 < theta_temp < THETA2
    # the coordinates say the same: the wing tip has turned by |θ_temp − π| about the hinge
    x0 = r.nodes_temporary[0]
    assert np.arctan2(abs(x0[2]), x0[0]) == pytest.approx(abs(theta_temp - np.pi), abs=1e-12)


@pytest.mark.parametrize("initial_step", [1.0, 0.1])
def test_a_fold_pushed_at_the_seam_stops_short_of_it(initial_step):
    # f ten times what would fold a linear spring by 100°: a linear law would cross the 0/2π
    # seam (panels through each other).  Under load control — even in one step from flat,
    # whose first Newton iterates overshoot the seam and must be rejected, not wrapped — the
    # fold ends within 0.2° of 2π, on the analytic root, never wrapped to small angles.
    p, r = bird_cycle(1000.0, "theta2", control="load", initial_step=initial_step)
    assert r.ok, r.message
    theta_star, theta_irr, theta_temp = bird_analytic(p, "theta2")
    assert 2 * np.pi - np.radians(0.2) < theta_star < 2 * np.pi
    assert r.fold_angle_irradiated[0] == pytest.approx(theta_star, abs=1e-12)
    angles = r.history.fold_angle.values[:, 0]
    assert np.all((angles >= np.pi - 1e-12) & (angles < 2 * np.pi))
    assert angles[-1] == pytest.approx(theta_temp, abs=1e-12)


def test_a_fold_at_the_seam_under_mgdcm_reaches_the_analytic_temporary_shape():
    p, r = bird_cycle(1000.0, "theta2")
    theta_star, _, theta_temp = bird_analytic(p, "theta2")
    # MGDCM scales its load step with the stiffness (GSP): the unloading starts next to the
    # pole, where the hinge is ~1e5 times stiffer than in the linear zone, so the steps in ε
    # start tiny and must grow again (before 09d079f it ran out of increments at ε ≈ 0.14)
    assert r.ok, r.message
    assert r.fold_angle_irradiated[0] == pytest.approx(theta_star, abs=1e-12)
    assert r.history.fold_angle.values[-1, 0] == pytest.approx(theta_temp, abs=1e-12)


# --------------------------------------------------------------------------- flat states


def test_the_exactly_flat_start_is_a_clean_equilibrium():
    p = patterns.bird()
    model = p.model()
    st = model.state(np.zeros(model.n_dofs), 0.0)
    assert np.all(np.abs(st.angles - np.pi) <= 1e-15)  # π exactly (up to rounding of π)
    assert np.all(st.internal_force == 0.0)
    assert np.all(np.isfinite(st.tangent.data))
    check_tangent(model)  # non-singular: raises otherwise


def test_zero_load_keeps_the_bird_exactly_flat():
    # no load: δu_p = 0, so MGDCM's stiffness parameter would be 0/0 (fixed in e135ca7)
    r = shape_memory_cycle(patterns.bird(force=0.0))
    assert r.ok, r.message
    np.testing.assert_array_equal(r.nodes_temporary, patterns.bird().nodes)


@pytest.mark.parametrize("control", ["load", "mgdcm"])
@pytest.mark.parametrize("offset", [1e-6, 1e-2])
def test_a_small_load_gives_the_linear_response_about_flat(offset, control):
    # tiny folds about flat: Newton's corrections reach the round-off of the coordinates
    # before the relative criteria (stalled before e135ca7)
    p = patterns.bird(offset=offset)
    r = follow_path(p.model(), target=1.0, control=control, initial_step=0.25, max_increments=40)
    assert r.ok, r.message
    # (4.3) in the linear zone: the fold turns by exactly the offset
    assert abs(r.angles[-1][0] - np.pi) == pytest.approx(np.radians(offset), rel=1e-6, abs=0)


# --------------------------------------------------------------------------- snap-through

A_HALF, WIDTH, RISE = 1.0, 0.5, 0.2  # half span, panel width, ridge height (m)


@functools.lru_cache(maxsize=None)
def tent(force=2.0):
    """A shallow tent of two quadrilateral panels (N4B5), base edges fixed, pushed down at the
    ridge: a von Mises arch made of panels.  Soft bars (μ = 1 MPa, A = 1 cm²) let it snap;
    the ridge fold turns from 180° + 2·atan(H/a) through exactly flat to the inverted side."""
    nodes = [[0, -WIDTH / 2, RISE], [0, WIDTH / 2, RISE], [-A_HALF, -WIDTH / 2, 0], [-A_HALF, WIDTH / 2, 0],
             [A_HALF, -WIDTH / 2, 0], [A_HALF, WIDTH / 2, 0]]
    s = build_structure(nodes, [(2, 0, 1, 3), (0, 4, 5, 1)], [(i, 1, 1, 1) for i in (2, 3, 4, 5)],
                        mu=1e6, area=1e-4, KF=1.0, scheme="N4B5")
    return Model(s, [NodalLoad([0, 1], [0.0, 0.0, -force])])


def ridge_height(u_full):
    return RISE + 0.5 * (u_full[2] + u_full[5])


def residual(model, u_full, load_factor):
    st = model.state(u_full, load_factor)
    return np.linalg.norm(load_factor * st.load - st.internal_force) / np.linalg.norm(st.load)


def test_snap_through_of_a_panel_tent_three_path_methods_agree():
    model = tent()
    mg = follow_path(model, target=1.0, initial_step=0.05)
    assert mg.ok, mg.message
    lam, z = mg.load_factor, np.array([ridge_height(u) for u in mg.u])
    # through the limit point: ε rises to a maximum below 1, falls (negative on the unstable
    # branch), rises again on the inverted branch to exactly 1
    assert np.any(np.diff(lam) < 0)
    peak = int(np.argmax(np.diff(lam) < 0))  # the first local maximum: the limit point
    assert 0.1 < lam[peak] < 0.9 and peak > 0
    assert lam.min() < 0.0 and lam[-1] == pytest.approx(1.0, abs=1e-12)
    assert z[peak] > 0.0 and z[-1] < 0.0  # the ridge ends below the supports
    # the ridge fold passes through exactly flat (π) and ends mirrored
    folds = mg.angles[:, : model.structure.n_folds]
    assert folds[0, 0] > np.pi and folds[-1, 0] < np.pi
    assert np.all(np.isfinite(mg.u))
    assert residual(model, mg.u[-1], 1.0) <= 1e-8
    # the one stable equilibrium at ε = 1: load control (which jumps the snap) and displacement
    # control of the ridge to MGDCM's final height find the same state
    load = follow_path(model, target=1.0, initial_step=0.05, control="load")
    assert load.ok, load.message
    np.testing.assert_allclose(load.u[-1], mg.u[-1], atol=1e-9 * np.abs(mg.u[-1]).max())
    disp = follow_path(model, target=mg.u[-1][2], control="displacement", control_dof=2, initial_step=0.02)
    assert disp.ok, disp.message
    assert disp.load_factor[-1] == pytest.approx(1.0, abs=1e-6)
    # and displacement control, which samples the same path in z, sees the same limit load
    disp_peak = int(np.argmax(np.diff(disp.load_factor) < 0))
    assert disp.load_factor[disp_peak] == pytest.approx(lam[peak], rel=0.05, abs=0)


# --------------------------------------------------------------------------- stiffness ratio


@pytest.mark.parametrize("KF", [1.0, 1e-3])
def test_table_4_1_stiffness_ratio_and_beyond(KF):
    # μ = 25 GPa bars against K = 1 N folds (Table 4.1, Bird), and 1000 times softer folds:
    # the bars stay rigid to the strain f/(2μA) and the fold follows (4.3): 135° loaded,
    # then 90° + 45° ε back to the temporary 90° (K* = 2 KF, θ̄ − θ0 = 90°)
    p = patterns.bird(mu=25e9, KF=KF, Kstar=2 * KF)
    r = shape_memory_cycle(p)
    assert r.ok, r.message
    h = r.history
    load = h.phase.values == 0
    eps, offset = h.load_factor.values, h.response.values
    assert np.all(np.isfinite(offset))
    assert np.all(np.abs(offset[load] - 135.0 * eps[load]) <= 1e-6)
    assert np.all(np.abs(offset[~load] - (90.0 + 45.0 * eps[~load])) <= 1e-6)
    s = p.structure
    bars = s.bars
    for x in (r.nodes_loaded, r.nodes_temporary):
        strain = np.linalg.norm(x[bars[:, 0]] - x[bars[:, 1]], axis=1) / s.bar_length - 1.0
        assert np.max(np.abs(strain)) <= 10 * p.parameters["force"] / (2 * 25e9 * 1e-6) + 1e-12


def test_kresling_folded_almost_flat_under_ten_times_its_load_does_not_pass_through_itself():
    # 10 × Table 4.1's force: the tower ends at η < 1 % of its height, its layers stacked a
    # hair apart; panels nearly coplanar with a gap are contact, not an intersection
    r = shape_memory_cycle(patterns.kresling(force=110.0))
    assert r.ok, r.message
    h = r.history
    assert h.response.values[h.phase.values == 0][-1] < 0.01
    assert r.first_intersection_step is None and np.all(h.intersecting_pairs.values == 0)
    # and the same under the light, with the bars reactive and a complete recovery
    lit = shape_memory_cycle(patterns.kresling(force=110.0), light={}, recovery=np.inf,
                             scene={"light_reactive": ["folds", "bars"]})
    assert lit.ok, lit.message
    assert lit.first_intersection_step is None
    np.testing.assert_allclose(lit.nodes_recovered, patterns.kresling().nodes, atol=1e-10)
