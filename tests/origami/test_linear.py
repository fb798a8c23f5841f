"""The tangent solvers of lasmp.origami.linear: GMRES on reused factors against a fresh splu."""

import numpy as np
import pytest
from scipy.sparse.linalg import splu

from lasmp.origami import linear, patterns, shape_memory_cycle
from lasmp.origami.mgdcm import SINGULAR, follow_path
from lasmp.origami.equilibrium import equilibrate


@pytest.fixture(scope="module")
def tower():
    """A 30-layer Kresling tower (1044 free DOFs) and two nearby deformed states."""
    model = patterns.kresling(layers=30).model()
    rng = np.random.default_rng(1)
    states = []
    u = np.zeros(model.n_dofs)
    u[model.free] = 1e-4 * rng.normal(size=model.free.size)
    for step in (0.0, 1e-6):  # the second like a next Newton iterate
        v = u.copy()
        v[model.free] += step * rng.normal(size=model.free.size)
        states.append(model.state(v, 0.5, model.hinge_angles(v)))
    return model, states


def _rhs(st):
    return np.column_stack([st.load, st.load - st.internal_force])


def _relative(a, b):
    return np.abs(a - b).max() / np.abs(b).max()


def test_tangent_is_symmetric_without_follower_loads(tower):
    _, (st, _) = tower
    K = st.tangent
    assert abs(K - K.T).max() <= 1e-14 * abs(K).max()


def test_gmres_gives_splu_corrections(tower):
    """Fresh factors, then the factors of the other state (reused): splu's δu_p and δu_r."""
    _, (st0, st1) = tower
    solver = linear.ReusedFactorizationSolver()
    for st in (st0, st1):
        exact = splu(st.tangent).solve(_rhs(st))
        assert _relative(solver.solve(st.tangent, _rhs(st)), exact) <= 1e-10  # measured ~1e-11
    assert solver.factorizations == 1 and solver.krylov_iterations > 0  # the second solve reused the factors


def test_direct_solver_is_todays_splu(tower):
    _, (st, _) = tower
    np.testing.assert_array_equal(linear.DirectSolver().solve(st.tangent, _rhs(st)), splu(st.tangent).solve(_rhs(st)))


def test_refactorises_when_gmres_fails(tower, monkeypatch):
    """An injected GMRES failure: the tangent is refactorised at once and solved exactly."""
    _, (st0, st1) = tower
    solver = linear.ReusedFactorizationSolver()
    solver.solve(st0.tangent, _rhs(st0))

    def failing(A, b, x0=None, **kwargs):
        return x0, 1

    monkeypatch.setattr(linear, "gmres", failing)
    x = solver.solve(st1.tangent, _rhs(st1))
    assert solver.factorizations == 2
    assert _relative(x, splu(st1.tangent).solve(_rhs(st1))) <= 1e-9


def test_backs_off_after_gmres_iterated_in_vain(tower, monkeypatch):
    """GMRES iterates and fails: refactorised now, and the next solve factorises without trying."""
    _, (st0, st1) = tower
    solver = linear.ReusedFactorizationSolver()
    solver.solve(st0.tangent, _rhs(st0))

    def stalling(A, b, x0=None, callback=None, **kwargs):
        for _ in range(3):
            callback(0.5)
        return x0, 1

    monkeypatch.setattr(linear, "gmres", stalling)
    solver.solve(st1.tangent, _rhs(st1))
    assert solver.factorizations == 2 and solver.skip == 1 and solver.krylov_iterations == 3
    solver.solve(st1.tangent, _rhs(st1))
    assert solver.factorizations == 3 and solver.krylov_iterations == 3  # not tried
    monkeypatch.undo()
    solver.solve(st0.tangent, _rhs(st0))  # tried again, and it works: the penalty is reset
    assert solver.factorizations == 3 and solver.penalty == 1


def test_refactorises_when_iterations_grow(tower):
    """More GMRES iterations than ``refactor_after``: stale, the next solve refactorises."""
    _, (st0, st1) = tower
    solver = linear.ReusedFactorizationSolver(refactor_after=0)
    solver.solve(st0.tangent, _rhs(st0))
    solver.solve(st1.tangent, _rhs(st1))
    assert solver.factorizations == 1 and solver.stale
    solver.solve(st0.tangent, _rhs(st0))
    assert solver.factorizations == 2


def test_misfit_factors_are_not_tried(tower):
    """Factors of a very different tangent: refactorised without GMRES iterations."""
    _, (st0, st1) = tower
    solver = linear.ReusedFactorizationSolver()
    solver.solve(2.0 * st0.tangent, _rhs(st0))  # x0 = K⁻¹b / 2: residual ‖b‖/2 … and more on st1
    solver.max_misfit = 0.1
    x = solver.solve(st1.tangent, _rhs(st1))
    assert solver.factorizations == 2 and solver.krylov_iterations == 0
    assert _relative(x, splu(st1.tangent).solve(_rhs(st1))) <= 1e-9


def test_auto_chooses_by_size():
    assert linear.make_solver("auto", linear.AUTO_THRESHOLD - 1).name == "splu"
    assert linear.make_solver("auto", linear.AUTO_THRESHOLD).name == "gmres"
    with pytest.raises(ValueError, match="linear_solver"):
        linear.make_solver("cholesky", 10)


def test_registered_patterns_keep_splu():
    """The default problems (and so the default study) stay on today's exact path."""
    for name in patterns.PATTERNS:
        assert getattr(patterns, name)().structure.free_dofs.size < linear.AUTO_THRESHOLD, name


def test_same_path_on_a_30_layer_tower(tower):
    model, _ = tower
    paths = {name: follow_path(model, target=0.3, initial_step=0.1, linear_solver=name) for name in ("splu", "gmres")}
    a, b = paths["splu"], paths["gmres"]
    assert a.ok and b.ok and (a.linear_solver, b.linear_solver) == ("splu", "gmres")
    np.testing.assert_array_equal(a.iterations, b.iterations)
    assert b.factorizations < a.factorizations
    assert _relative(b.u, a.u) <= 1e-9
    np.testing.assert_allclose(b.load_factor, a.load_factor, rtol=0, atol=1e-10)


def test_same_cycle_result():
    """A Miura sheet's whole shape-memory cycle with either solver on its paths."""
    problem = patterns.miura(6, 6)
    a, b = (shape_memory_cycle(problem, check_intersections=False, linear_solver=name) for name in ("splu", "gmres"))
    assert a.ok and b.ok and a.n_iterations == b.n_iterations
    assert _relative(b.nodes_temporary, a.nodes_temporary) <= 1e-11
    assert _relative(b.history.displacement.values, a.history.displacement.values) <= 1e-9


class _SingularAfter:
    """The model, whose tangent loses a column (exactly singular) after ``calls`` states."""

    def __init__(self, model, calls):
        self.model, self.calls = model, calls

    def __getattr__(self, name):
        return getattr(self.model, name)

    def state(self, *args, **kwargs):
        st = self.model.state(*args, **kwargs)
        self.calls -= 1
        if self.calls < 0:
            K = st.tangent.tolil()
            K[:, 0] = 0.0
            st.tangent = K.tocsc()
        return st


@pytest.mark.parametrize("solver", ["splu", "gmres"])
def test_singular_tangent_is_status_2(solver):
    model = patterns.kresling(layers=8).model()
    path = follow_path(_SingularAfter(model, 12), target=1.0, initial_step=0.1, max_cutbacks=2, linear_solver=solver)
    assert path.status == SINGULAR and "singular" in path.message and len(path.load_factor) >= 2
    eq = equilibrate(_SingularAfter(model, 0), np.zeros(model.n_dofs), 0.5, linear_solver=solver)
    assert eq.status == SINGULAR



@pytest.fixture(scope="module")
def sheet():
    """A 10 × 10 Miura sheet (1089 free DOFs): its problem and model."""
    problem = patterns.miura(10, 10)
    return problem, problem.model()


def test_gmres_on_tangents_along_a_real_path(sheet):
    """The factors of a converged state's tangent reused 5 % into the next increment (like a
    Newton iterate): splu's solution to 1e-10 of its largest entry."""
    problem, model = sheet
    path = follow_path(model, target=1.0, max_increments=2, linear_solver="splu", **problem.solver_options)
    (u0, u1), (lam0, lam1) = path.u[1:3], path.load_factor[1:3]
    states = [model.state(u0 + s * (u1 - u0), lam0 + s * (lam1 - lam0), path.angles[1]) for s in (0.0, 0.05)]
    solver = linear.ReusedFactorizationSolver()
    for st in states:
        K, rhs = st.tangent, _rhs(st)
        assert _relative(solver.solve(K, rhs), splu(K).solve(rhs)) <= 1e-10
    assert solver.factorizations == 1 and solver.krylov_iterations > 0


def test_same_path_on_a_miura_sheet(sheet):
    problem, model = sheet
    a, b = (follow_path(model, target=1.0, max_increments=3, linear_solver=name, **problem.solver_options)
            for name in ("splu", "gmres"))
    assert a.status == b.status and len(a.load_factor) == 4  # three increments, no failure
    np.testing.assert_array_equal(a.iterations, b.iterations)
    assert b.factorizations < a.factorizations
    assert _relative(b.u, a.u) <= 1e-11
    np.testing.assert_allclose(b.load_factor, a.load_factor, rtol=0, atol=1e-12)


def test_auto_in_follow_path(monkeypatch):
    """``auto`` follows AUTO_THRESHOLD, read when the path starts."""
    model = patterns.kresling(layers=8).model()
    assert follow_path(model, target=0.1, max_increments=1, linear_solver="auto").linear_solver == "splu"
    monkeypatch.setattr(linear, "AUTO_THRESHOLD", model.free.size)
    assert follow_path(model, target=0.1, max_increments=1, linear_solver="auto").linear_solver == "gmres"
    monkeypatch.setattr(linear, "AUTO_THRESHOLD", model.free.size + 1)
    assert follow_path(model, target=0.1, max_increments=1, linear_solver="auto").linear_solver == "splu"


@pytest.mark.parametrize("call", ["make_solver", "follow_path", "equilibrate"])
def test_bad_linear_solver_names_parameter_value_and_choices(call):
    model = patterns.kresling(layers=4).model()
    calls = {"make_solver": lambda: linear.make_solver("cholesky", 10),
             "follow_path": lambda: follow_path(model, target=0.1, linear_solver="cholesky"),
             "equilibrate": lambda: equilibrate(model, np.zeros(model.n_dofs), 0.1, linear_solver="cholesky")}
    with pytest.raises(ValueError) as err:
        calls[call]()
    message = str(err.value)
    assert "linear_solver" in message and "'cholesky'" in message
    assert all(f"'{name}'" in message for name in linear.SOLVERS)
