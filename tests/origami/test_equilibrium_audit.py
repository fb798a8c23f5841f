"""Are the converged states equilibria?  The stored states against an independent internal force,
Newton's convergence rate, and small models with closed-form answers.

* Every state in the history of the registered patterns' cycles (loading with the original
  model, unloading with the irradiated one; folds, bars and bending hinges light-reactive) is
  balanced to the solver's tolerance by the internal force of :mod:`independent` (which shares
  no formula with the library), and one Newton step from it moves no node by more than
  1e-11 of the structure's size.  A path that fails keeps only such states; :func:`equilibrate`
  halves a step that would pass a pole (and then converges to the path's state), and one that
  fails returns its last good iterate, with its own angles and the reason.
* With the exact tangent (follower loads' stiffness included) Newton's method converges
  quadratically: from a perturbed equilibrium the error is squared at every step.
* A single fold with a linear hinge and extensible bars under a constant tip force has the
  equilibrium path ε(φ) in closed form up to one scalar root (mpmath, 30 digits).
* The Bird irradiated by the light: its temporary angle is θ̄ of (3.22) with K* from the
  photochemistry's closed form (2.5) averaged over the thickness.
"""

import functools

import mpmath as mp
import numpy as np
import pytest
from scipy.sparse.linalg import spsolve
from independent import internal_force
from test_light_dose import alpha_bar, bending

from lasmp.origami import NodalLoad, build_structure, follow_path, patterns, shape_memory_cycle
from lasmp.origami.assembly import Model
from lasmp.origami import equilibrium
from lasmp.origami.equilibrium import NON_FINITE, NOT_CONVERGED, equilibrate

PATTERNS = ["bird", "beelze", "beelze_n", "kresling", "miura"]
REACTIVE = {"folds": None, "all": {"light_reactive": ["folds", "bars", "bending"]}}


@functools.lru_cache(maxsize=None)
def cycle(name, reactive):
    p = getattr(patterns, name)()
    return p, shape_memory_cycle(p, scene=REACTIVE[reactive], check_intersections=False)


def independent_residual(problem, result, step):
    """‖ε f − T‖/‖f‖ on the free DOFs at history step ``step``, T from :func:`independent.internal_force`
    with the networks of the stages irradiated before it (history ``stage``; every stage must have given
    every reactive family a network)."""
    s, h = problem.structure, result.history
    lam = float(h.load_factor.values[step])
    x = s.nodes + h.displacement.values[step]
    reference = s.hinge_rest_angle.copy()
    reference[: s.n_folds] = h.fold_angle.values[step]
    networks = {name: nets[: int(h.stage.values[step])] for name, nets in result.networks.items()}
    T, theta = internal_force(s, x, networks, reference)
    np.testing.assert_allclose(theta[: s.n_folds], h.fold_angle.values[step], rtol=0, atol=1e-12)
    f = problem.model().load_vector(h.displacement.values[step].ravel())
    free = s.free_dofs
    return np.linalg.norm((lam * f - T)[free]) / np.linalg.norm(f[free])


@pytest.mark.parametrize("reactive", list(REACTIVE))
@pytest.mark.parametrize("name", PATTERNS)
def test_every_stored_state_of_a_cycle_is_an_equilibrium(name, reactive):
    # measured: ‖R‖/‖f‖ ≤ 4e-11 (Bird), 3e-12 (Beelze), ≤ 6e-13 (the others); the solver's test is 1e-9
    p, r = cycle(name, reactive)
    assert r.ok, r.message
    h = r.history
    assert set(h.phase.values.tolist()) == {0, 1}
    worst = max(independent_residual(p, r, k) for k in range(h.sizes["step"]))
    assert worst <= 1e-9


def test_the_states_between_and_after_two_irradiation_stages_are_equilibria():
    # the Kresling (6 N: no fold outside [θ1, θ2]) lit at ε = 0.5 and again at ε = 1, folds and bars reactive:
    # loading (phase 0), loading between the stages with the first networks (3), unloading with both (1)
    p = patterns.kresling(force=6.0)
    r = shape_memory_cycle(p, light={}, scene={"light_reactive": ["folds", "bars"]}, check_intersections=False,
                           stages=[{"load_factor": 0.5, "T": 200.0}, {"load_factor": 1.0, "T": 400.0}])
    assert r.ok, r.message
    assert all(len(nets) == 2 for nets in r.networks.values())
    h = r.history
    assert set(h.phase.values.tolist()) == {0, 1, 3}
    assert max(independent_residual(p, r, k) for k in range(h.sizes["step"])) <= 1e-9


@pytest.mark.parametrize("name", PATTERNS)
def test_one_newton_step_from_a_converged_state_moves_nothing(name):
    # the error of a stored state, estimated by the Newton correction K⁻¹ R it still has (the tangent is
    # tested against mpmath in test_element_energies.py): measured ≤ 1.3e-14 of the size (Kresling), ≤ 5e-16 the others
    p, r = cycle(name, "folds")
    model = p.model()
    h = r.history
    size = np.ptp(p.structure.nodes, axis=0).max()
    loading = np.flatnonzero(h.phase.values == 0)
    for k in loading:
        u = h.displacement.values[k].ravel()
        lam = float(h.load_factor.values[k])
        reference = np.concatenate([h.fold_angle.values[k], p.structure.hinge_rest_angle[p.structure.n_folds:]])
        st = model.state(u, lam, model.hinge_angles(u, reference))
        du = spsolve(st.tangent, lam * st.load - st.internal_force)
        assert np.abs(du).max() <= 1e-11 * size


def test_a_failing_path_keeps_only_equilibria_and_says_where_it_failed():
    # three Newton iterations are too few for the Kresling's later increments even after halvings
    p = patterns.kresling()
    model = p.model()
    path = follow_path(model, target=1.0, initial_step=0.1, max_iterations=3, max_cutbacks=2)
    assert path.status == NOT_CONVERGED and not path.ok
    k = path.failed_increment
    assert k is not None and len(path.load_factor) == k  # the start and the k − 1 converged increments
    assert f"increment {k} " in path.message and "2 step halvings" in path.message
    s = p.structure
    for u, lam, angles in zip(path.u, path.load_factor, path.angles):
        T, _ = internal_force(s, s.nodes + u.reshape(-1, 3), None, angles)
        f = model.load_vector(u)
        assert np.linalg.norm((lam * f - T)[s.free_dofs]) <= 1e-9 * np.linalg.norm(f[s.free_dofs])


def test_a_sheet_larger_than_the_element_blocks_solved_by_gmres_is_in_equilibrium():
    # Miura 12 × 12: 1776 bars, 1104 folds and 576 bends, each family over several blocks of CHUNK = 512
    # elements, and the tangent solved by GMRES on reused factors: measured ‖R‖/‖f‖ ≤ 2e-12
    from lasmp.origami.assembly import CHUNK

    p = patterns.miura(m=12, n=12)
    s = p.structure
    assert min(len(s.bars), s.n_folds) > 2 * CHUNK
    model = p.model()
    path = follow_path(model, target=0.5, linear_solver="gmres", **p.solver_options)
    assert path.ok and path.linear_solver == "gmres" and path.krylov_iterations > 0
    for u, lam, angles in zip(path.u, path.load_factor, path.angles):
        T, _ = internal_force(s, s.nodes + u.reshape(-1, 3), None, angles)
        f = model.load_vector(u)
        assert np.linalg.norm((lam * f - T)[s.free_dofs]) <= 1e-9 * np.linalg.norm(f[s.free_dofs])


def _bird_held_at_three():
    """The Bird folded 0.3 of the way to 170° (linear zone), with its model: the start of an equilibrium at ε = 3."""
    p = patterns.bird(offset=170.0)  # (its force closes the fold towards θ1)
    model = p.model()
    return p, model, follow_path(model, target=0.3, **p.solver_options)


def test_an_equilibrium_whose_newton_step_passes_a_pole_is_found_with_halved_steps():
    # held at ε = 3, Newton's whole step takes the fold past its pole at 0 (plain Newton gave up there after 16
    # steps, status 1); halved until the fold stays in (0, 2π), it converges to the equilibrium that the path
    # followed from the stress-free state reaches at ε = 3 (an independent route: arc-length increments in ε),
    # balanced by the independent internal force
    p, model, start = _bird_held_at_three()
    eq = equilibrate(model, start.u[-1], 3.0, reference_angles=start.angles[-1])
    assert eq.ok, eq.message
    path = follow_path(model, target=3.0, **p.solver_options)
    assert path.ok and path.load_factor[-1] == 3.0
    np.testing.assert_allclose(eq.u, path.u[-1], rtol=0, atol=1e-12 * np.abs(path.u[-1]).max())
    np.testing.assert_allclose(eq.angles, path.angles[-1], rtol=1e-9)
    assert 0 < eq.angles.min() < 0.01  # nearly closed, on the pole's side of the law
    s = p.structure
    T, _ = internal_force(s, s.nodes + eq.u.reshape(-1, 3), None, eq.angles)
    f = model.load_vector(eq.u)
    assert np.linalg.norm((3.0 * f - T)[s.free_dofs]) <= 1e-9 * np.linalg.norm(f[s.free_dofs])


def test_a_step_past_a_pole_that_halving_cannot_save_says_so_and_keeps_its_last_good_state(monkeypatch):
    # with no halving allowed, the same equilibrium fails as plain Newton did: no convergence (status 1, as in a
    # path), not a non-finite number (it was status 4), and the state returned is the last good iterate with its
    # own angles (they were the start's: 2.25 rad, for a u whose fold stood at 0.21 rad)
    monkeypatch.setattr(equilibrium, "MAX_STEP_HALVINGS", 0)
    _, model, start = _bird_held_at_three()
    eq = equilibrate(model, start.u[-1], 3.0, reference_angles=start.angles[-1])
    assert eq.status == NOT_CONVERGED and not eq.ok and eq.iterations == 16
    np.testing.assert_allclose(eq.angles, model.hinge_angles(eq.u, start.angles[-1]), rtol=0, atol=1e-14)
    assert np.all((eq.angles > 0) & (eq.angles < 2 * np.pi))


def _beelze_perturbed(scale=1e-3):
    """The Beelze's model, a state of its path to ε = 0.5 perturbed by ``scale`` of max |u| on the free DOFs, and the path."""
    p = patterns.beelze()
    model = p.model()
    path = follow_path(model, target=0.5, **p.solver_options)
    u0 = path.u[-1] + scale * np.abs(path.u[-1]).max() * np.cos(np.arange(model.n_dofs))
    u0[~np.isin(np.arange(model.n_dofs), model.free)] = 0.0
    return model, u0, path


def test_halving_leaves_an_equilibrium_whose_steps_are_admissible_as_plain_newton_finds_it(monkeypatch):
    # the Beelze re-equilibrated from a perturbed state of its path: every whole step admissible, so the iterates
    # with halving allowed are plain Newton's, bit for bit
    model, u0, path = _beelze_perturbed()
    halving = equilibrate(model, u0, 0.5, reference_angles=path.angles[-1])
    monkeypatch.setattr(equilibrium, "MAX_STEP_HALVINGS", 0)
    plain = equilibrate(model, u0, 0.5, reference_angles=path.angles[-1])
    assert halving.ok and plain.ok and halving.iterations == plain.iterations
    np.testing.assert_array_equal(halving.u, plain.u)


class _NonFiniteAt:
    """The model, whose internal force is NaN at its states number ``calls`` (counted from 0)."""

    def __init__(self, model, calls):
        self.model, self.calls, self.count = model, set(calls), 0

    def __getattr__(self, name):
        return getattr(self.model, name)

    def state(self, *args, **kwargs):
        st = self.model.state(*args, **kwargs)
        if self.count in self.calls:
            st.internal_force = np.full_like(st.internal_force, np.nan)
        self.count += 1
        return st


def test_a_step_to_a_non_finite_force_is_halved_and_one_that_stays_there_is_status_4(monkeypatch):
    # the Beelze re-equilibrated from a perturbed state of its path, in a model whose force is NaN at the first
    # two trial iterates (states 1 and 2; state 0 is the start): the first step is halved twice, and the iteration
    # converges to plain Newton's equilibrium; with no halving it stops at once, status 4, at its start
    model, u0, path = _beelze_perturbed()
    plain = equilibrate(model, u0, 0.5, reference_angles=path.angles[-1])
    halved = equilibrate(_NonFiniteAt(model, {1, 2}), u0, 0.5, reference_angles=path.angles[-1])
    assert plain.ok and halved.ok and halved.iterations > plain.iterations
    np.testing.assert_allclose(halved.u, plain.u, rtol=0, atol=1e-12 * np.abs(plain.u).max())
    monkeypatch.setattr(equilibrium, "MAX_STEP_HALVINGS", 0)
    stopped = equilibrate(_NonFiniteAt(model, {1}), u0, 0.5, reference_angles=path.angles[-1])
    assert stopped.status == NON_FINITE and stopped.iterations == 0
    np.testing.assert_array_equal(stopped.u, u0)


def test_max_iterations_is_the_number_of_newton_steps_and_the_last_one_is_checked():
    # equilibrate made max_iterations + 1 steps and returned the last one unchecked, counted as max_iterations:
    # max_iterations=0 moved the start.  Now k steps at most, each iterate tested
    model, u0, path = _beelze_perturbed(1e-4)
    none = equilibrate(model, u0, 0.5, reference_angles=path.angles[-1], max_iterations=0)
    assert none.status == NOT_CONVERGED and none.iterations == 0
    np.testing.assert_array_equal(none.u, u0)
    one = equilibrate(model, u0, 0.5, reference_angles=path.angles[-1], max_iterations=1)
    st = model.state(u0, 0.5, model.hinge_angles(u0, path.angles[-1]))
    step = spsolve(st.tangent, 0.5 * st.load - st.internal_force)
    assert one.status == NOT_CONVERGED and one.iterations == 1
    np.testing.assert_allclose(one.u[model.free], u0[model.free] + step, rtol=0, atol=1e-12 * np.abs(u0).max())
    done = equilibrate(model, u0, 0.5, reference_angles=path.angles[-1])
    assert done.ok and 2 <= done.iterations <= 6
    again = equilibrate(model, u0, 0.5, reference_angles=path.angles[-1], max_iterations=done.iterations)
    assert again.ok and again.iterations == done.iterations
    np.testing.assert_array_equal(again.u, done.u)


def newton_errors(model, u_star, lam, angles, perturbation, iterations=3):
    """max |u_k − u*| / max |u*| after k = 0 … iterations Newton steps of :func:`equilibrate` from u* + δ
    (``max_iterations=k``: k steps)."""
    exact = equilibrate(model, u_star, lam, reference_angles=angles, rtol_force=1e-15, rtol_displacement=1e-15)
    assert exact.ok
    delta = np.zeros(model.n_dofs)
    delta[model.free] = np.random.default_rng(0).uniform(-1, 1, model.free.size)
    scale = np.abs(exact.u).max()
    u0 = exact.u + perturbation * scale * delta
    errors = []
    for k in range(iterations + 1):
        e = equilibrate(model, u0, lam, reference_angles=angles, max_iterations=k, rtol_force=1e-15,
                        rtol_displacement=1e-15)
        errors.append(np.abs(e.u - exact.u).max() / scale)
    return np.array(errors)


@pytest.mark.parametrize("name", ["bird", "beelze", "beelze_n", "miura"])
def test_newton_converges_quadratically_with_the_exact_tangent(name):
    # measured from a 1e-4 perturbation at ε = 0.6, the errors after 1, 2, 3 steps: Bird 4.5e-5, 6.4e-8,
    # 7.7e-12; Beelze 2.2e-5, 1.1e-8, 6e-14; BeelzeN 1.2e-6, 8.5e-12; Miura 3.2e-7, 7e-14 — e_{k+1} ≤ C e_k²
    # with C ≤ 5.4e3.  With the follower loads' stiffness −ε ∂f/∂u left out of the tangent the Beelze's and
    # BeelzeN's convergence is linear (2.4e-6 and 3.8e-8 after three steps).
    p = getattr(patterns, name)()
    model = p.model()
    path = follow_path(model, target=0.6, **p.solver_options)
    e = newton_errors(model, path.u[-1], path.load_factor[-1], path.angles[-1], 1e-4)
    assert 5e-5 < e[0] <= 1e-4
    assert np.all(e[1:] <= 3e4 * e[:-1] ** 2 + 1e-14)
    assert e[3] <= 1e-10


# --------------------------------------------------------------------------- one fold, closed form

C_HALF, ARM, MU, AREA, KF, FORCE = 0.05, 0.08, 1e6, 1e-6, 0.02, 0.03  # m, m, Pa, m², N, N


def one_fold():
    """Hinge j = (−c, 0, 0), k = (c, 0, 0); node i = (0, −a, 0) fixed with them; the wing node l = (0, a, 0)
    free, joined to j and k by bars; a linear hinge (no tan zones); a constant force F along z on l."""
    nodes = [[-C_HALF, 0, 0], [C_HALF, 0, 0], [0, -ARM, 0], [0, ARM, 0]]
    s = build_structure(nodes, [(0, 1, 2), (1, 0, 3)], [(0, 1, 1, 1), (1, 1, 1, 1), (2, 1, 1, 1)], mu=MU, area=AREA,
                        KF=KF, theta1=0.0, theta2=2 * np.pi)
    return Model(s, [NodalLoad([3], [0, 0, FORCE])])


def closed_form(phi):
    """(ε, r) of the fold turned by φ: by symmetry l = (0, r cos φ, r sin φ); with ℓ = √(c² + r²) and the
    bars' axial force N = A μ/2 ((ℓ/L0)⁴ − 1), L0 = √(c² + a²), the energy
    2 A L0 W(ℓ/L0) + L K φ²/2 − ε F r sin φ (hinge length L = 2c) is stationary where
        ∂/∂φ:  L K φ = ε F r cos φ,        ∂/∂r:  2 N r/ℓ = ε F sin φ,
    so r solves 2 N(ℓ(r)) r²/ℓ = L K φ tan φ, and ε = L K φ/(F r cos φ)."""
    with mp.workdps(30):
        L, L0, phi = 2 * mp.mpf(C_HALF), mp.sqrt(mp.mpf(C_HALF) ** 2 + mp.mpf(ARM) ** 2), mp.mpf(phi)

        def balance(r):
            ell = mp.sqrt(mp.mpf(C_HALF) ** 2 + r**2)
            return 2 * AREA * MU / 2 * ((ell / L0) ** 4 - 1) * r**2 / ell - L * KF * phi * mp.tan(phi)

        r = mp.findroot(balance, mp.mpf(ARM))
        return float(L * KF * phi / (FORCE * r * mp.cos(phi))), float(r)


@pytest.mark.parametrize("control", ["mgdcm", "load"])
def test_a_single_fold_under_a_constant_tip_force_follows_its_closed_form(control):
    # measured: ε and r agree to ≤ 2e-15 relative at every state, φ up to 47° (the bars stretch by 0.9 %)
    model = one_fold()
    r = follow_path(model, target=1.0, control=control, initial_step=0.1)
    assert r.ok, r.message
    assert len(r.load_factor) == 11
    x = model.structure.nodes[3] + r.u[1:, 9:12]
    phi = np.arctan2(x[:, 2], x[:, 1])
    np.testing.assert_allclose(r.angles[1:, 0] - np.pi, phi, rtol=0, atol=1e-14)  # θ = π + φ
    assert np.all(np.abs(x[:, 0]) <= 1e-15) and phi[-1] > np.radians(45.0)
    for lam, xl, ph in zip(r.load_factor[1:], x, phi):
        eps, radius = closed_form(ph)
        assert lam == pytest.approx(eps, rel=1e-13, abs=0)
        assert np.hypot(xl[1], xl[2]) == pytest.approx(radius, rel=1e-13, abs=0)
    assert abs(np.hypot(*x[-1, 1:]) / ARM - 1) > 1e-4  # the bars' stretch is in the answer


# --------------------------------------------------------------------------- the light's rest angle


def test_the_lit_birds_temporary_angle_is_the_closed_form_rest_angle():
    # follower moment ε R f: θ* − π = R f/(L KF) (linear zone), K* = K2 ᾱ with ᾱ the bending average of
    # α = A I T/(1 + A I T) (2.5) through the attenuated thickness, and at ε = 0 the fold rests at
    # θ̄ = π + K* (θ* − π)/(KF + K*) (3.22)
    p = patterns.bird()
    r = shape_memory_cycle(p, light={}, check_intersections=False)
    assert r.ok, r.message
    R, L, f = (p.parameters[k] for k in ("R", "L", "force"))
    offset = R * f / (L * p.KF)  # |θ* − π| (rad)
    Kstar = p.Kstar * alpha_bar(bending, A=2e-5, I0=1000.0, T=600.0, sigma0=5000.0, t=5e-4)
    h = r.history
    loaded = h.fold_angle.values[h.phase.values == 0][-1, 0]
    assert abs(loaded - np.pi) == pytest.approx(offset, rel=1e-11, abs=0)
    assert abs(h.fold_angle.values[-1, 0] - np.pi) == pytest.approx(Kstar * offset / (p.KF + Kstar), rel=1e-10, abs=0)
