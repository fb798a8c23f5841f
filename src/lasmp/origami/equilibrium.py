"""Newton's method on R(u, ε) = ε f(u) − T(u) = 0 (3.17): what every path step shares.

* the status codes, from the project's one table :mod:`lasmp.status` (origami: 1–4);
* :func:`residual_state` — state and out-of-balance force at (u, ε), rejecting iterates
  beyond the spring law's poles and non-finite ones;
* :func:`converged` — the relative convergence test (and the round-off floor);
* :func:`check_tangent` — a singular initial stiffness named by its free DOFs;
* :func:`check_loaded` — a path needs a load that acts on a free DOF;
* :func:`equilibrate` — equilibrium at a fixed load factor, returned as an
  :class:`EquilibriumResult` (the shape-memory cycle restores equilibrium with it after
  irradiation).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
from scipy.sparse.linalg import splu

from lasmp import status as _status
from lasmp.origami.controls import check_path_options
from lasmp.origami.linear import SingularTangent, make_solver
from lasmp.params.checks import check_count, check_finite_vector, check_number

#: status codes of the origami solvers (:mod:`lasmp.status`)
OK = _status.CONVERGED
NOT_CONVERGED = _status.code("origami", "not_converged")
SINGULAR = _status.code("origami", "singular")
MAX_INCREMENTS = _status.code("origami", "max_increments")
NON_FINITE = _status.code("origami", "non_finite")
#: code → message, from :func:`lasmp.status.messages`
STATUS_MESSAGES = _status.messages("origami")

#: halvings of a Newton step of :func:`equilibrate` whose iterate is inadmissible (a hinge angle past a pole of
#: its law, or a non-finite force or tangent) before the equilibrium is given up: down to 2^−30 ≈ 1e-9 of the step
MAX_STEP_HALVINGS = 30


class Failure(Exception):
    """A failed Newton iteration: its status code and what failed."""

    def __init__(self, status, what):
        super().__init__(what)
        self.status = status
        self.what = what


def factorize(K):
    """``splu(K)``, or :class:`Failure` (SINGULAR) if the factorisation fails."""
    try:
        return splu(K)
    except RuntimeError as err:  # "Factor is exactly singular"
        raise Failure(SINGULAR, f"tangent stiffness singular ({err})") from None


def residual_state(model, u_free, load_factor, reference):
    """State and out-of-balance force R = ε f − T at (u, ε) (free DOFs).

    Raises
    ------
    Failure
        NOT_CONVERGED if a hinge angle left (0, 2π) (beyond the law's poles),
        NON_FINITE for a non-finite force or tangent.
    """
    st = model.state(model.expand(u_free), load_factor, reference)
    if model.beyond_poles(st.angles):
        raise Failure(NOT_CONVERGED, "a hinge angle left (0, 2π), beyond the spring law's poles")
    R = load_factor * st.load - st.internal_force
    if not (np.all(np.isfinite(R)) and np.all(np.isfinite(st.tangent.data))):
        raise Failure(NON_FINITE, "non-finite internal force or tangent")
    return st, R


def force_scale(state):
    """‖f‖, or ‖T‖ without a load: the reference of the relative force criterion."""
    return float(np.linalg.norm(state.load) or np.linalg.norm(state.internal_force))


def converged(R, f_norm, du, Du, corrected, coordinate_scale, rtol_force, rtol_displacement):
    """Convergence of a Newton iterate.

    Either both relative criteria hold, ‖R‖ ≤ rtol_force·‖f‖ and
    ‖δu‖ ≤ rtol_displacement·‖Δu‖, or — after a corrector step — the correction
    has fallen below what the coordinates can represent (|δu| ≤ 4 eps·max|x|):
    then the residual is at its round-off floor (e.g. a fold within 1e-8 rad of
    flat, whose angle is known to ~eps·π only) and further iterations cannot
    change u.
    """
    balanced = np.linalg.norm(R) <= rtol_force * f_norm and np.linalg.norm(du) <= rtol_displacement * np.linalg.norm(Du)
    at_roundoff = corrected and np.abs(du).max(initial=0.0) <= 4.0 * np.finfo(float).eps * coordinate_scale
    return bool(balanced or at_roundoff)


def check_tangent(model, u=None, load_factor=0.0) -> None:
    """Raise ValueError if the tangent at (u, ε) is singular, naming the free DOFs.

    Used before a path starts: a singular initial stiffness means the supports or
    the elements leave a mechanism without any stiffness (e.g. a rigid-body mode).
    A DOF whose own stiffness |K_ii| is at most eps times the largest has none (it cannot be
    told from zero); otherwise
    the test is the LU factorisation of the tangent scaled to a unit diagonal,
    D^(−1/2) K D^(−1/2) with D = |diag K| (failure, or a pivot below 1e-12 of the
    largest).  Scaled, the pivots measure how far the DOFs' stiffnesses depend on each
    other, not how different they are: unscaled, a 25 GPa bar beside a fold of
    K = 1e-7 N (the Bird) gave pivots 1e-12 apart and was refused as singular, though
    its path is exact to 1e-13°.  The zero-stiffness mode is named from a dense
    eigendecomposition of the scaled tangent when the model is small enough (≤ 3000
    free DOFs).
    """
    u = np.zeros(model.n_dofs) if u is None else u
    K = model.state(u, load_factor).tangent
    if K.shape[0] == 0:
        return
    diag = np.abs(K.diagonal())
    limp = ~(diag > np.finfo(float).eps * diag.max())  # (NaN: no stiffness either)
    if not limp.any():
        scale = sp.diags(1.0 / np.sqrt(diag))
        K = (scale @ K @ scale).tocsc()
        try:
            pivots = np.abs(splu(K).U.diagonal())
            if pivots.min() > 1e-12 * pivots.max():
                return
        except RuntimeError:
            pass
    where, dofs = "", None
    if limp.any():
        dofs = model.free[limp]
    elif K.shape[0] <= 3000:
        dense = K.toarray()
        eig, vec = np.linalg.eigh(0.5 * (dense + dense.T))
        mode = vec[:, np.argmin(np.abs(eig))]
        dofs = model.free[np.abs(mode) > 0.1 * np.abs(mode).max()]
    if dofs is not None:
        names = [f"node {d // 3} {'xyz'[d % 3]}" for d in dofs[:8]]
        where = f"; the zero-stiffness mode moves {', '.join(names)}{' …' if dofs.size > 8 else ''}"
    raise ValueError(
        f"the tangent stiffness is singular{where} — add supports or elements that restrain it{_moduli(model)}"
    )


def _moduli(model) -> str:
    """The structure's moduli, for the singular tangent's message: a modulus given as zero or as a tiny number (μ =
    1e-300 Pa) leaves its elements without stiffness, and only the moduli say which parameter that was."""
    s = model.structure
    parts = []
    for what, values, unit in (("the bars' μ", s.bar_mu, "Pa"), ("the folds' K", s.hinge_modulus[: s.n_folds], "N"),
                               ("the bending hinges' K", s.hinge_modulus[s.n_folds :], "N")):
        if values.size:
            lo, hi = float(values.min()), float(values.max())
            parts.append(f"{what} = {lo:.3g} {unit}" if lo == hi else f"{what} {lo:.3g} to {hi:.3g} {unit}")
    return (f", or check the moduli ({', '.join(parts)}): a modulus of zero, or one far below the others, leaves its "
            "elements without stiffness") if parts else ""


def check_loaded(model, u=None) -> None:
    """Raise ValueError if the model has nothing for a load factor ε to scale.

    A path in ε needs a load: without any, or with every force on a fixed degree of freedom
    (taken by the supports), ``follow_path`` reported "target reached" at status 0 with the
    structure unmoved.  Loads whose forces are all zero (a load of magnitude 0) are allowed: the
    structure stays where it is, which is the answer.  A model without loads is still a model
    (element checks, :func:`equilibrate`); only a path refuses it.

    Raises
    ------
    ValueError
        Naming the loaded fixed degrees of freedom and what to do.
    """
    if not model.loads:
        raise ValueError("the model has no loads: a path in the load factor needs at least one load family "
                         "(lasmp.origami.loads, e.g. NodalLoad(nodes, forces)); equilibrate finds an equilibrium "
                         "without one")
    f = model.load_vector(np.zeros(model.n_dofs) if u is None else u)
    if np.any(f != 0) and not np.any(f[model.free] != 0):
        dofs = np.flatnonzero(f)
        names = ", ".join(f"node {d // 3} {'xyz'[d % 3]}" for d in dofs[:8]) + (" …" if dofs.size > 8 else "")
        raise ValueError(f"every load acts on fixed degrees of freedom ({names}): the supports take it all and the "
                         "structure would not move; load a free degree of freedom")


@dataclass
class EquilibriumResult:
    """Outcome of :func:`equilibrate`.

    Attributes
    ----------
    u : ndarray, shape (n_dofs,)
        Equilibrium displacements (m) (the last good iterate on failure).
    angles : ndarray, shape (n_angles,)
        Hinge angles (rad, unwrapped against the reference angles).
    initial_residual : float
        ‖R(u0)‖ on the free DOFs (N) — the out-of-balance force removed.
    iterations : int
        Newton iterations (tangent solves).
    status : int
        0 = converged, else a :data:`STATUS_MESSAGES` code.
    """

    u: np.ndarray
    angles: np.ndarray
    initial_residual: float
    iterations: int
    status: int

    @property
    def ok(self) -> bool:
        return self.status == OK

    @property
    def message(self) -> str:
        return STATUS_MESSAGES[self.status]


def check_model(model) -> None:
    """Refuse what has not a model's interface (``free``, ``state``, ``expand``): an ``OrigamiProblem`` or a
    pattern's name was an AttributeError deep in the solve."""
    if not all(hasattr(model, a) for a in ("free", "state", "expand")):
        hint = " (an OrigamiProblem: pass problem.model())" if hasattr(model, "structure") else ""
        raise ValueError(f"model is a {type(model).__name__}, not a Model{hint}: build one with "
                         "lasmp.origami.Model(structure, loads)")


def start_state(model, u0, reference_angles):
    """The start of a solve, checked: displacements (n_dofs,) [m] (zero if ``u0`` is None) and the
    reference hinge angles [rad] as floats (None if not given).

    Both must have the right length and be finite.
    """
    u_full = np.zeros(model.n_dofs) if u0 is None else check_finite_vector("u0", u0, model.n_dofs, "m").copy()
    if reference_angles is not None:  # (one per hinge: the model's n_angles, not its angles computed for their size)
        reference_angles = check_finite_vector("reference_angles", reference_angles, model.n_angles, "rad")
    return u_full, reference_angles


def equilibrate(model, u0, load_factor, *, reference_angles=None, max_iterations=50,
                rtol_force=1e-9, rtol_displacement=1e-9, linear_solver="auto") -> EquilibriumResult:
    """Restore equilibrium at a fixed load factor by Newton's method, its steps kept admissible.

    A Newton step whose iterate would take a hinge angle past a pole of its law (0 or 2π), or
    give a non-finite force or tangent, is halved until its iterate is admissible (at most
    :data:`MAX_STEP_HALVINGS` times); a step that is admissible is taken whole, so where plain
    Newton converges the iterates are its own.  A law with poles stiffens without bound as a fold
    closes, so the equilibrium exists, but from a state far from it (the cycle's re-equilibration
    after irradiation or cleavage, a large change of ε) the full step can overshoot the pole: the
    Bird folded to ε = 0.3, then held at ε = 3, failed after 16 steps with its fold past 0, and
    with halving converges in 27 to the state :func:`lasmp.origami.mgdcm.follow_path` reaches
    at ε = 3 (tests/origami/test_equilibrium_audit.py).  A halved step is no correction for the
    round-off floor of :func:`converged` (being small, it would look converged): after one, only
    both relative criteria end the iteration.

    Parameters
    ----------
    model : Model
    u0 : array_like, shape (n_dofs,)
        Start displacements (m).
    load_factor : float
        ε, held fixed.
    reference_angles : array_like, optional
        Hinge angles (rad) for unwrapping; default from u0.
    max_iterations : int
        Newton steps (tangent solves) at most, ≥ 0; 0 only tests the start.
    rtol_force, rtol_displacement : float
        Relative tolerances in [1e-15, 0.1], as in :func:`lasmp.origami.mgdcm.follow_path`.
    linear_solver : str
        "auto", "splu" or "gmres" (:mod:`lasmp.origami.linear`), as in ``follow_path``.

    Returns
    -------
    EquilibriumResult
        ``status`` 0 (converged), NOT_CONVERGED (1: ``max_iterations`` used up, or a step whose
        iterate took a hinge angle past a pole of its law however often it was halved), SINGULAR (2)
        or NON_FINITE (4: a non-finite force or tangent, likewise).  On failure ``u`` and ``angles`` are the last good
        iterate's (the start if the first iterate failed), not the rejected one's.

    Raises
    ------
    ValueError
        For a bad start, load factor, iteration limit, tolerance or solver name, naming it
        (:func:`lasmp.origami.controls.check_path_options`).
    """
    check_model(model)
    load_factor = check_number("load_factor", load_factor)  # (one number: a list was a TypeError in the product)
    max_iterations = check_count("max_iterations", max_iterations, 0)
    check_path_options(rtol_force=rtol_force, rtol_displacement=rtol_displacement, linear_solver=linear_solver)
    free = model.free
    u_full, reference_angles = start_state(model, u0, reference_angles)
    u = u_full[free].copy()
    ref = model.hinge_angles(model.expand(u), reference_angles)
    st = model.state(model.expand(u), load_factor, ref)
    R = load_factor * st.load - st.internal_force
    r0 = float(np.linalg.norm(R))
    coordinate_scale = float(np.abs(model.structure.nodes).max())
    Du = np.zeros_like(u)
    du = np.zeros_like(u)
    whole = False  # whether the last step was Newton's whole (undamped) correction
    solver = make_solver(linear_solver, free.size)
    for it in range(max_iterations + 1):
        if converged(R, force_scale(st), du, Du, it > 0 and whole, coordinate_scale + np.abs(u).max(initial=0.0),
                     rtol_force, rtol_displacement):
            return EquilibriumResult(model.expand(u), st.angles, r0, it, OK)
        if it == max_iterations:  # (the last iterate is checked, not stepped on unchecked)
            break
        try:
            du = solver.solve(st.tangent, R)
        except SingularTangent:
            return EquilibriumResult(model.expand(u), st.angles, r0, it, SINGULAR)
        # the step halved while its iterate is inadmissible (hand-written: scipy's line searches minimise a
        # merit function; this only keeps Newton inside the law's domain, and leaves its admissible steps alone)
        for halvings in range(MAX_STEP_HALVINGS + 1):
            try:  # (an angle past a pole of the law is not a non-finite number: the failure says which it was)
                trial, R_trial = residual_state(model, u + du, load_factor, ref)
                break
            except Failure as failure:
                failed = failure.status
                du = 0.5 * du
        else:  # a failed iterate is not kept: the result is the last good one, with its own angles
            return EquilibriumResult(model.expand(u), st.angles, r0, it, failed)
        whole = halvings == 0
        u, st, R = u + du, trial, R_trial
        Du += du
    return EquilibriumResult(model.expand(u), st.angles, r0, max_iterations, NOT_CONVERGED)
