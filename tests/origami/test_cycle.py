"""Shape-memory cycles of the thesis's patterns against analytic solutions and symmetry."""

import numpy as np
import pytest
from scipy.optimize import brentq

from lasmp.origami import ArmFollowerLoad, OrigamiProblem, build_structure, check_supports, patterns, shape_memory_cycle
from lasmp.origami.cycle import irradiated_fold_law
from lasmp.origami.hinges import enhanced_linear_law
from lasmp.scene import Scene

T1, T2 = np.radians(15.0), np.radians(345.0)


@pytest.fixture(scope="module")
def bird_cycle():
    return patterns.bird(), shape_memory_cycle(patterns.bird())


def test_bird_against_the_analytic_solution(bird_cycle):
    # (4.3): ε R f = L KF (θ − θ0) loading, ε R f = L K̄ (θ − θ̄) unloading, with
    # f = L KF (3π/4)/R, K̄ = 3 N, θ̄ − θ0 = 90°: offset = 135° ε, then 90° + 45° ε.  Measured: every state
    # within 7e-14° (the follower force is normal to the wing, so the stiff bars carry nothing; tested to 0.01°
    # before)
    problem, r = bird_cycle
    assert r.ok and r.status == 0, r.message
    h = r.history
    load = h.phase.values == 0
    eps, offset = h.load_factor.values, h.response.values
    assert h.response.attrs["units"] == "degree"
    assert abs(offset[load][-1] - 135.0) <= 1e-11 and eps[load][-1] == pytest.approx(1.0, abs=1e-12)
    assert np.all(np.abs(offset[load] - 135.0 * eps[load]) <= 1e-11)  # linear path
    assert np.all(np.abs(offset[~load] - (90.0 + 45.0 * eps[~load])) <= 1e-11)
    assert abs(offset[-1] - 90.0) <= 1e-11 and eps[-1] == pytest.approx(0.0, abs=1e-12)
    assert len(eps[load]) > 5 and len(eps[~load]) > 5
    # the coordinates say the same: node 0 rotated about the hinge (the y axis) by 90°
    R = problem.parameters["R"]
    x0 = r.nodes_temporary[0]
    assert np.degrees(np.arctan2(abs(x0[2]), x0[0])) == pytest.approx(90.0, abs=1e-11)
    assert np.hypot(x0[0], x0[2]) == pytest.approx(R, rel=1e-14, abs=0)
    assert r.folds_outside.size == 0 and r.irradiation_residual <= 1e-9


def test_bird_without_light_returns_to_flat():
    r = shape_memory_cycle(patterns.bird(), Kstar=0.0)
    assert r.ok and abs(r.history.response.values[-1]) <= 1e-12
    np.testing.assert_allclose(r.nodes_temporary, patterns.bird().nodes, rtol=0, atol=1e-15)


def test_bird_irradiated_in_the_tangent_zone():
    # a force that folds past θ2 − π = 165°: θ* lies in the stiffening zone, the
    # irradiated law does not hold M(θ*), equilibrium is restored at ε = 1 —
    # all three states against root-finding on the scalar law (4.3 with 3.15, 3.23)
    p = patterns.bird(offset=170.0)
    R, L, KF, Kstar = (p.parameters[k] for k in ("R", "L", "KF", "Kstar"))
    f = p.parameters["force"]
    sigma = p.response.sign

    def moment(phi, K, theta0):  # moment driving the offset φ, θ = π + σφ
        return sigma * enhanced_linear_law(np.pi + sigma * phi, theta0, K, L, T1, T2)[1]

    phi_star = brentq(lambda ph: moment(ph, KF, np.pi) - R * f, 0.1, np.pi - 1e-9, xtol=1e-14)
    assert np.degrees(phi_star) > 165.0
    K_bar, theta_bar = irradiated_fold_law(KF, Kstar, np.pi, np.pi + sigma * phi_star)
    phi_irr = brentq(lambda ph: moment(ph, K_bar, theta_bar) - R * f, 0.1, np.pi - 1e-9, xtol=1e-14)
    phi_temp = brentq(lambda ph: moment(ph, K_bar, theta_bar), 0.1, np.pi - 1e-9, xtol=1e-14)

    r = shape_memory_cycle(p)
    assert r.ok, r.message
    h = r.history
    unload = h.phase.values == 1
    # measured: within 6e-14° of the brentq roots, the removed force within 3e-14 relative
    assert h.response.values[~unload][-1] == pytest.approx(np.degrees(phi_star), abs=1e-11)
    assert h.response.values[unload][0] == pytest.approx(np.degrees(phi_irr), abs=1e-11)
    assert h.response.values[-1] == pytest.approx(np.degrees(phi_temp), abs=1e-11)
    assert r.folds_outside.tolist() == [0] and "outside [θ1, θ2]" in r.message
    # the removed out-of-balance force: the moment jump over the lever arm R
    jump = moment(phi_star, K_bar, theta_bar) - moment(phi_star, KF, np.pi)
    assert r.irradiation_residual == pytest.approx(abs(jump) / R, rel=1e-12, abs=0)


def beelze_mirror_defect(x):
    """Largest violation of the kite's mirror symmetry (m): distances from the
    mirror-plane nodes 0, 1, 2 to the R3 tips 3 and 4 must agree, and nodes 0, 1,
    2 must lie in the plane normal to x4 − x3 through the midpoint of 3 and 4."""
    n = (x[4] - x[3]) / np.linalg.norm(x[4] - x[3])
    mid = 0.5 * (x[3] + x[4])
    d = [abs(np.linalg.norm(x[a] - x[3]) - np.linalg.norm(x[a] - x[4])) for a in (0, 1, 2)]
    d += [abs(np.dot(x[a] - mid, n)) for a in (0, 1, 2)]
    return max(d)


def test_beelze_keeps_its_mirror_symmetry_and_folds_the_arms():
    p = patterns.beelze()
    r = shape_memory_cycle(p)
    assert r.ok, r.message
    u = r.history.displacement.values
    defects = [beelze_mirror_defect(p.nodes + ui) for ui in u]
    assert max(defects) <= 1e-10
    # the R3 spokes (folds 1 and 3) fold alike; the R1–R2 angle really opens
    theta = r.history.fold_angle.values
    assert np.allclose(theta[:, 1], theta[:, 3], atol=1e-10)
    offset = r.history.response.values
    load = r.history.phase.values == 0
    assert offset[load][-1] > 100.0 and np.all(np.diff(offset[load]) > 0)
    # convex path: the load factor per degree grows (stiffening beyond 100°)
    eps = r.history.load_factor.values[load]
    slope = np.diff(eps) / np.diff(offset[load])
    assert slope[-1] > 3 * slope[0]
    assert 0 < offset[-1] < offset[load][-1]


def test_beelze_n_cells_stay_alike_and_mirror_symmetric():
    p = patterns.beelze_n(N=7)  # fewer cells keep the test quick; same construction
    N = 7
    r = shape_memory_cycle(p)
    assert r.ok, r.message
    phi = 2 * np.pi * np.arange(N) / N
    for ui in r.history.displacement.values[:: 4]:
        x = p.nodes + ui
        # cyclic symmetry: rotating cell 0 by 2πi/N gives cell i
        for i in range(1, N):
            c, s = np.cos(phi[i]), np.sin(phi[i])
            Q = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])
            for a, b in ((0, i), (2 * N, 2 * N + i)):
                assert np.allclose(x[b], Q @ x[a], atol=1e-10)
        # mirror symmetry of each cell about its radial plane: the outer node stays
        # in it; the R3 nodes on either side are mirror images
        for i in range(N):
            t = np.array([-np.sin(phi[i]), np.cos(phi[i]), 0.0])
            assert abs(np.dot(x[i], t)) <= 1e-10
            left, right = x[2 * N + (i - 1) % N], x[2 * N + i]
            mirrored = left - 2 * np.dot(left, t) * t
            assert np.allclose(mirrored, right, atol=1e-10)
    load = r.history.phase.values == 0
    assert r.history.response.values[load][-1] > 30.0


def test_kresling_cycle_and_its_history():
    p = patterns.kresling()
    r = shape_memory_cycle(p)
    assert r.ok, r.message
    assert p.nodes.shape == (48, 3) and r.nodes_loaded.shape == (48, 3)
    h = r.history
    assert set(h.dims) == {"step", "node", "xyz", "fold"}
    assert h.displacement.shape == (h.sizes["step"], 48, 3) and h.fold_angle.shape[1] == p.folds.shape[0]
    assert h.phase.attrs["flag_meanings"] == "loading unloading"
    for var, units in (("load_factor", "1"), ("displacement", "m"), ("fold_angle", "rad"), ("response", "1")):
        assert h[var].attrs["units"] == units and h[var].attrs["long_name"]
    eta = h.response.values
    assert eta[0] == pytest.approx(1.0, abs=1e-14)
    load = h.phase.values == 0
    assert 0 < eta[load][-1] < 1 and eta[load][-1] < eta[-1] < 1  # compressed, partly recovered
    # η from the coordinates
    top = p.nodes[36:, 2].mean()
    assert eta[-1] == pytest.approx((r.nodes_temporary[36:, 2].mean() - 0.0) / top, rel=1e-12, abs=0)
    # the bottom ring never moves; the top carries 12 × 11 N at ε = 1
    assert np.all(h.displacement.values[:, :12] == 0)
    # folds that close past θ1/θ2 under the load are reported with the residual removed
    outside = r.folds_outside
    th = r.fold_angle_irradiated
    assert np.array_equal(outside, np.flatnonzero((th < T1) | (th > T2)))
    assert (outside.size == 0) == (r.irradiation_residual < 1e-6)


@pytest.mark.parametrize("name", ["kresling", "beelze"])
def test_results_do_not_depend_on_the_initial_load_step(name):
    # measured: the loaded and temporary shapes for Δε0 = 0.05, 0.1, 0.2 agree to
    # ~1e-16 m (round-off; the Newton tolerances 1e-9 bound it by ~1e-10 m)
    runs = [shape_memory_cycle(getattr(patterns, name)(initial_step=s)) for s in (0.05, 0.1, 0.2)]
    assert all(r.ok for r in runs)
    assert len({r.n_increments for r in runs}) == 3
    for r in runs[1:]:
        assert np.abs(r.nodes_loaded - runs[0].nodes_loaded).max() <= 1e-10
        assert np.abs(r.nodes_temporary - runs[0].nodes_temporary).max() <= 1e-10


def test_non_convergence_keeps_the_history():
    p = patterns.kresling()
    r = shape_memory_cycle(p, max_increments=5)
    assert r.status == 3 and not r.ok and r.failed_phase == "loading"
    assert r.history.sizes["step"] == 6 and np.all(r.history.phase.values == 0)
    assert np.all(np.isnan(r.nodes_loaded)) and np.all(np.isnan(r.nodes_temporary))
    assert "loading" in r.message and r.history.attrs["status"] == 3
    stuck = shape_memory_cycle(patterns.bird(), max_iterations=2, max_cutbacks=1)
    assert stuck.status == 1 and stuck.failed_increment == 1 and stuck.history.sizes["step"] == 1


def test_scene_selects_light_reactive_folds():
    p = patterns.bird()
    r = shape_memory_cycle(p, scene=Scene({"light_reactive": "folds"}))
    assert r.ok and abs(r.history.response.values[-1] - 90.0) <= 0.01


@pytest.mark.parametrize("length, force", [(1e3, 1.0), (1.0, 1e-3), (1e-1, 1e2)])
def test_convergence_criteria_do_not_depend_on_units(length, force):
    # the same Beelze in other units (lengths × c, forces × k): every increment and
    # iteration must repeat, because the criteria are relative (units within the declared ranges:
    # c = 1e-2, k = 1e4 made μ = 2.5e18 Pa, above lasmp.params.origami.MAX_MODULUS)
    base = patterns.beelze()
    scaled = patterns.beelze(R1=0.04 * length, R2=0.05 * length, R3=0.045 * length, force=25.0 * force,
                             mu=25e9 * force / length**2, area=1e-6 * length**2, KF=1.0 * force,
                             Kstar=1.0 * force)
    r0, r1 = shape_memory_cycle(base), shape_memory_cycle(scaled)
    assert r0.ok and r1.ok
    assert (r1.n_increments, r1.n_iterations) == (r0.n_increments, r0.n_iterations)
    assert np.allclose(r1.history.response, r0.history.response, atol=1e-8)
    assert np.allclose(r1.nodes_temporary / length, r0.nodes_temporary, atol=1e-11)


def test_load_control_and_mgdcm_reach_the_same_shapes():
    # the Kresling path has no limit point: plain load control must land on the
    # same loaded and temporary shapes as MGDCM
    p = patterns.kresling()
    a, b = shape_memory_cycle(p), shape_memory_cycle(p, control="load")
    assert a.ok and b.ok
    assert np.abs(a.nodes_loaded - b.nodes_loaded).max() <= 1e-10
    assert np.abs(a.nodes_temporary - b.nodes_temporary).max() <= 1e-10


def test_beelze_supports_reconstruction():
    # the thesis's supports (common node and R2 tip fixed) leave the rotation
    # about arm R2 (the y axis) free ...
    p = patterns.beelze()
    m = p.parameters
    thesis = build_structure(p.nodes, p.panels, [(0, 1, 1, 1), (2, 1, 1, 1)], mu=m["mu"])
    with pytest.raises(ValueError, match=r"rotation about y"):
        check_supports(thesis)
    # ... and supports that only fix a mirror-symmetric frame let the load drive the
    # book fold about the straight spine: the spine folds, the R1–R2 angle stays flat
    frame = build_structure(p.nodes, p.panels, [(0, 1, 1, 1), (3, 0, 0, 1), (4, 0, 0, 1), (1, 1, 0, 0), (2, 1, 0, 0)],
                            mu=m["mu"], KF=m["KF"])
    load = ArmFollowerLoad([0], [1], [1.0, 0.0, 0.0], [25.0], p.nodes, [0.0, 0.0, -1.0])
    book = OrigamiProblem("beelze_frame", frame, (load,), m["KF"], m["Kstar"], p.response, p.solver_options)
    r = shape_memory_cycle(book)
    assert r.ok
    spine = r.fold_angle_irradiated[[0, 2]]
    assert np.all(np.abs(spine - np.pi) > np.radians(60)) and r.history.response.values.max() < 1.0


def test_mgdcm_unloads_a_fold_pressed_against_the_pole():
    # ten times the force that folds a linear spring by 100°: θ* ends within a
    # fraction of a degree of the pole at 0; the unloading path starts ~1e5 times
    # stiffer than it ends, and must still reach ε = 0 on θ̄ of (3.22)
    p = patterns.bird(offset=1000.0)
    R, L, KF, Kstar, f = (p.parameters[k] for k in ("R", "L", "KF", "Kstar", "force"))
    theta_star = brentq(lambda th: -enhanced_linear_law(th, np.pi, KF, L, T1, T2)[1] - R * f, 1e-12, np.pi,
                        xtol=1e-15)
    r = shape_memory_cycle(p)
    assert r.ok, r.message
    assert theta_star < np.radians(0.2)
    assert r.fold_angle_irradiated[0] == pytest.approx(theta_star, abs=1e-9)
    theta_bar = irradiated_fold_law(KF, Kstar, np.pi, theta_star)[1]
    assert r.history.fold_angle.values[-1, 0] == pytest.approx(theta_bar, abs=1e-9)


def test_a_cycle_logs_its_phases_and_every_increment_as_it_goes(caplog):
    # issue 9 item 4: a long cycle is seen in its job's log while it runs
    with caplog.at_level("INFO", logger="lasmp.origami"):
        r = shape_memory_cycle(patterns.bird())
    messages = [rec.getMessage() for rec in caplog.records]
    increments = [m for m in messages if m.startswith("increment ")]
    assert len(increments) == r.n_increments > 5
    n_paths = sum(1 for m in messages if m.startswith("path to "))
    assert n_paths == 2  # loading and unloading, each announced at its end
    assert any(m.startswith("stage 1 of 1: loading to ε = 1") for m in messages)
    assert any(m.startswith("unloading from ε = 1") for m in messages)
    assert all(rec.levelname == "INFO" for rec in caplog.records)
    # the last increment of the loading reaches the target
    loading = messages[: next(i for i, m in enumerate(messages) if m.startswith("path to 1"))]
    assert "ε = 1," in [m for m in loading if m.startswith("increment ")][-1]


def test_a_failed_path_logs_a_warning(caplog):
    with caplog.at_level("INFO", logger="lasmp.origami"):
        r = shape_memory_cycle(patterns.bird(), max_increments=2)
    assert not r.ok
    warnings = [rec.getMessage() for rec in caplog.records if rec.levelname == "WARNING"]
    assert len(warnings) == 1 and "has not reached the target" in warnings[0]
