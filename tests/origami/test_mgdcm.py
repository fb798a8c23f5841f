"""Path following: snap-through of a von Mises truss against its analytic path."""

import numpy as np
import pytest
from scipy.optimize import minimize_scalar

from lasmp.origami import NodalLoad, build_structure, follow_path
from lasmp.origami.assembly import Model
from lasmp.origami.bars import ogden_law

A_HALF, H, MU, AREA = 1.0, 0.2, 1e6, 1e-4  # half span (m), rise (m), Pa, m²
L0 = np.hypot(A_HALF, H)


def truss_load_factor(z, F):
    """Analytic equilibrium ε(z) of the two-bar truss with apex height z under a
    downward force εF: 2 N z/ℓ + ε F = 0, ℓ = √(a² + z²) = λ L0, with the bars' axial force
    N = dU/dℓ = A μ/2 (λ⁴ − 1) of the energy A L0 [μ/10 (λ⁵ − 1) − μ/2 (λ − 1)] (3.8, 4.2)
    (written out here, not the library's ogden_law)."""
    lam = np.hypot(A_HALF, z) / L0
    N = AREA * MU / 2 * (lam**4 - 1)
    return -2 * N * z / (lam * L0 * F)


def truss_limit_force():
    res = minimize_scalar(lambda z: -truss_load_factor(z, 1.0), bounds=(0, H), method="bounded",
                          options={"xatol": 1e-12})
    return -res.fun, res.x


def truss(F):
    nodes = [[-A_HALF, 0, 0], [A_HALF, 0, 0], [0, 0, H]]
    s = build_structure(nodes, [], [(0, 1, 1, 1), (1, 1, 1, 1), (2, 1, 1, 0)], mu=MU, area=AREA,
                        extra_bars=[(0, 2), (1, 2)])
    return Model(s, [NodalLoad([2], [0, 0, -F])])


def test_snap_through_followed_past_the_limit_point_to_the_stable_branch():
    f_limit, z_limit = truss_limit_force()
    F = 2.0 * f_limit  # the limit point sits at ε = 0.5 < 1: ε = 1 lies beyond the snap
    result = follow_path(truss(F), target=1.0, initial_step=0.05)
    assert result.ok, result.message
    z = H + result.u[:, 8]
    lam = result.load_factor
    # every converged point lies on the analytic path (measured: within 1.5e-14 in ε)
    assert np.allclose(lam, truss_load_factor(z, F), rtol=0, atol=1e-13)
    # through the limit point (ε max 0.5 at z_limit), down through the unstable
    # branch (ε < 0 between z = 0 and −H) and back up the inverted stable branch
    upper = lam[z > 0]
    assert upper.max() <= 0.5 + 1e-9 and upper.max() > 0.49
    assert np.any((lam < 0) & (z < 0) & (z > -H))
    assert lam[-1] == pytest.approx(1.0, abs=1e-12)
    assert z[-1] < -H
    # the load factor first rises, then falls after the limit point (sign change of the step)
    first_drop = np.argmax(np.diff(lam) < 0)
    assert z[first_drop] == pytest.approx(z_limit, abs=0.05 * H)


def test_displacement_control_follows_the_analytic_path():
    F = 2.0 * truss_limit_force()[0]
    dz = H / 10
    result = follow_path(truss(F), target=-2.5 * H, control="displacement", control_dof=8, initial_step=dz)
    assert result.ok, result.message
    z = H + result.u[:, 8]
    assert len(z) == 26 and z[-1] == pytest.approx(-1.5 * H, abs=1e-14)
    assert np.allclose(np.diff(z), -dz, atol=1e-12)
    assert np.allclose(result.load_factor, truss_load_factor(z, F), rtol=0, atol=1e-13)


def test_load_control_stops_at_the_target_and_checks_its_arguments():
    F = 0.5 * truss_limit_force()[0]  # limit at ε = 2: ε = 1 is on the first stable branch
    result = follow_path(truss(F), target=1.0, control="load", initial_step=0.3)
    assert result.ok
    assert np.allclose(result.load_factor, [0, 0.3, 0.6, 0.9, 1.0], atol=1e-15)
    z = H + result.u[:, 8]
    assert np.allclose(result.load_factor, truss_load_factor(z, F), rtol=0, atol=1e-13)
    with pytest.raises(ValueError, match=r"control_dof 6 must be a free DOF"):
        follow_path(truss(F), target=-0.1, control="displacement", control_dof=6)
    with pytest.raises(ValueError, match=r"control 'arclength' is not allowed"):
        follow_path(truss(F), control="arclength")


@pytest.mark.parametrize("kwargs, words", [
    ({"target": np.inf}, ["'target' = inf", "<= 1e+06"]),
    ({"target": np.nan}, ["'target' = nan"]),
    ({"load_factor0": np.nan}, ["'load_factor0' = nan"]),
    ({"u0": "nan"}, ["'u0'", "nan"]),
    ({"u0": np.zeros(2)}, ["'u0' has shape (2,)", "vector of"]),
    ({"reference_angles": [np.inf]}, ["'reference_angles'", "inf"]),
    ({"max_increments": 2.5}, ["'max_increments' = 2.5", "integer >= 1"]),
    ({"max_iterations": True}, ["'max_iterations' = True", "integer >= 1"]),
    ({"max_cutbacks": -1}, ["'max_cutbacks' = -1", "integer >= 0"]),
])
def test_a_bad_start_or_limit_names_the_parameter(kwargs, words):
    """Non-finite starts and targets, wrong lengths and non-integer limits are refused before any step
    (an infinite target was reported reached after one increment; NaN ones ran into status 3 or 4)."""
    from lasmp.origami import patterns

    model = patterns.bird().model()  # (one fold hinge)
    if isinstance(kwargs.get("u0"), str):
        kwargs = {"u0": np.full(model.n_dofs, np.nan)}
    with pytest.raises(ValueError) as info:
        follow_path(model, **kwargs)
    for w in words:
        assert w in str(info.value)


def test_equilibrate_checks_its_start():
    from lasmp.origami.mgdcm import equilibrate

    model = truss(0.5 * truss_limit_force()[0])
    with pytest.raises(ValueError, match=r"'u0' has shape \(2,\)"):
        equilibrate(model, np.zeros(2), 1.0)
    with pytest.raises(ValueError, match=r"'load_factor' = nan"):
        equilibrate(model, np.zeros(model.n_dofs), np.nan)


def test_non_convergence_is_reported_and_the_history_kept():
    F = 2.0 * truss_limit_force()[0]
    few = follow_path(truss(F), target=1.0, initial_step=0.05, max_increments=4)
    assert few.status == 3 and len(few.load_factor) == 5 and "has not reached the target" in few.message
    stuck = follow_path(truss(F), target=1.0, initial_step=0.05, max_iterations=1, max_cutbacks=2)
    assert stuck.status == 1 and stuck.failed_increment == 1 and len(stuck.load_factor) == 1
    assert "increment 1" in stuck.message and "2 step halvings" in stuck.message


def test_snap_back_through_a_soft_spring():
    # the truss loaded through a soft vertical bar (node 3 above the apex): the
    # loaded node's displacement reverses on the unstable branch (snap-back) when
    # the bar is softer than the truss's negative stiffness k_neg at z = 0
    from dataclasses import replace

    f_limit, _ = truss_limit_force()
    F = 2.0 * f_limit
    lam0 = A_HALF / L0
    k_neg = 2 * AREA * abs(ogden_law(lam0, MU)[1]) / L0
    Ls = 5.0
    area_spring = 0.5 * k_neg * Ls / (2 * MU)  # k_s = 2μA/L = k_neg/2
    nodes = [[-A_HALF, 0, 0], [A_HALF, 0, 0], [0, 0, H], [0, 0, H + Ls]]
    s = build_structure(nodes, [], [(0, 1, 1, 1), (1, 1, 1, 1), (2, 1, 1, 0), (3, 1, 1, 0)], mu=MU,
                        area=AREA, extra_bars=[(0, 2), (1, 2), (2, 3)])
    spring = [b for b, e in enumerate(s.bars.tolist()) if sorted(e) == [2, 3]][0]
    areas = s.bar_area.copy()
    areas[spring] = area_spring
    model = Model(replace(s, bar_area=areas), [NodalLoad([3], [0, 0, -F])])
    result = follow_path(model, target=1.0, initial_step=0.05, max_increments=1000)
    assert result.ok, result.message
    z = H + result.u[:, 8]
    z3 = H + Ls + result.u[:, 11]
    lam = result.load_factor
    lam_s = (z3 - z) / Ls
    assert np.allclose(lam, truss_load_factor(z, F), rtol=0, atol=1e-13)
    assert np.allclose(-area_spring * ogden_law(lam_s, MU)[1] * lam_s, lam * F, rtol=1e-8, atol=1e-10 * F)
    # both the load factor and the loaded node's displacement turn back
    dz3 = np.diff(z3)
    assert np.any(dz3 > 0) and dz3[0] < 0 and dz3[-1] < 0
    assert np.any(np.diff(lam) < 0)
    assert z[-1] < -H and lam[-1] == pytest.approx(1.0, abs=1e-12)


# The zero-load and tiny-fold cases (MGDCM's 0/0 stiffness parameter, Newton at the
# round-off floor) are tested once, in tests/hard_cases/test_origami_hard.py.


def test_a_start_with_reference_angles_measures_them_once(monkeypatch):
    """start_state measured every hinge angle only for the length of reference_angles, so a path or an
    equilibrium from a given state (each stage, unloading and recovery step of a cycle) measured them twice;
    its length is the model's n_angles.  (The results are the same to the bit: the first measure was
    thrown away.)"""
    from lasmp.origami import patterns
    from lasmp.origami.equilibrium import equilibrate

    model = patterns.beelze().model()
    path = follow_path(model, target=0.2, max_increments=3)
    calls = []
    measure = Model.hinge_angles
    monkeypatch.setattr(Model, "hinge_angles", lambda self, *a, **k: calls.append(a) or measure(self, *a, **k))
    again = follow_path(model, path.u[-1], path.load_factor[-1], target=0.0, reference_angles=path.angles[-1],
                        max_increments=3)
    assert len(calls) == 1 and again.angles.shape[1] == model.n_angles
    calls.clear()
    equilibrate(model, path.u[-1], path.load_factor[-1], reference_angles=path.angles[-1])
    assert len(calls) == 1
    with pytest.raises(ValueError, match=rf"'reference_angles' has shape \(3,\): must be a vector of {model.n_angles}"):
        follow_path(model, path.u[-1], reference_angles=np.zeros(3))
