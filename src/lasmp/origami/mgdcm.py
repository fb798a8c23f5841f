"""Equilibrium path following for R(u, ε) = T(u) − ε f(u) = 0 (3.17).

Hand-written because no library offers it: the modified generalised displacement
control method (MGDCM) of Leon, Lopes, Paulino (2014), as used by MERLIN2's
``PathAnalysis``, plus plain load control and displacement control — strategy
objects of :mod:`lasmp.origami.controls`, selected by name from its registry
:data:`~lasmp.origami.controls.CONTROLS`.  Newton's shared pieces (residual,
convergence test, status codes, :func:`equilibrate`) are in
:mod:`lasmp.origami.equilibrium`.

One iteration solves the tangent K = ∂T/∂u − ε ∂f/∂u (a fresh ``splu`` for small
models; GMRES preconditioned by a reused LU for large ones, :mod:`lasmp.origami.linear`)
for two right-hand sides, δu_p = K⁻¹ f and δu_r = K⁻¹ R with the
out-of-balance force R = ε f − T.  The correction is δu = δε δu_p + δu_r with

* MGDCM, first iteration of increment k:  δε = ±Δε0 √|GSP|,
  GSP = (δu_p¹·δu_p¹) / (δu_p^(k−1)·δu_p^k) (generalised stiffness parameter; its
  sign flips the direction of loading after a limit point);
* MGDCM, later iterations:  δε = −(δu_p^k·δu_r) / (δu_p^k·δu_p), δu_p^k the first
  predictor of the increment — corrections orthogonal to it, which lets the path
  pass load limits (snap-through) and displacement limits (snap-back);
* load control: δε = Δε0 then 0 (cannot pass a load limit point);
* displacement control of one DOF c: δε = (Δū − δu_r[c]) / δu_p[c] then
  −δu_r[c] / δu_p[c].

An increment has converged when both ‖R‖ ≤ rtol_force·‖f‖ and
‖δu‖ ≤ rtol_displacement·‖Δu‖ (Δu the increment so far): relative, so
independent of the unit system; or when a correction falls below what the
coordinates can represent (the residual's round-off floor).  A failed increment
is retried from the last converged state with half the step (up to
``max_cutbacks`` times).  Under MGDCM a load step never exceeds Δε0, and the step
size grows again (doubling) while Newton converges within four iterations and
the load steps are below Δε0/2 — otherwise the GSP, which keeps the first
increment's arc length, lets the steps in ε vanish once the structure softens by
orders of magnitude.  The path
stops exactly on the target: once an increment steps over it, the last step is
recomputed under load (or displacement) control from the last converged state
onto the target.  Hinge angles are unwrapped against the last converged state, so
they may pass the 0/2π seam; an iterate that pushes a hinge angle out of (0, 2π)
(beyond the spring law's poles) is rejected like a diverged one.
"""

from __future__ import annotations

from dataclasses import dataclass

import logging

import numpy as np

from lasmp.origami.assembly import Model
from lasmp.origami.controls import (  # noqa: F401 (PATH_OPTIONS, check_path_options re-exported)
    CONTROLS, PATH_OPTIONS, Landing, PathControl, check_path_options,
)
from lasmp.origami.equilibrium import (  # noqa: F401  (re-exported: the path API)
    MAX_INCREMENTS, NON_FINITE, NOT_CONVERGED, OK, SINGULAR, STATUS_MESSAGES, EquilibriumResult, Failure,
    check_loaded, check_model, check_tangent, converged, equilibrate, factorize, force_scale, residual_state,
    start_state,
)
from lasmp.origami.linear import SingularTangent, make_solver

#: one line per converged increment and per finished path (INFO; WARNING when it failed): a job's log
#: shows a long cycle as it goes (workflow/scripts/job.py configures it), a library call prints nothing unless asked
log = logging.getLogger(__name__)


@dataclass
class PathResult:
    """Converged states along a path (the first one is the start).

    Attributes
    ----------
    u : ndarray, shape (n_steps, n_dofs)
        Node displacements (m), node-major.
    load_factor : ndarray, shape (n_steps,)
        ε (-).
    angles : ndarray, shape (n_steps, n_hinges)
        Hinge angles (rad, unwrapped).
    iterations : ndarray of int, shape (n_steps,)
        Newton iterations (tangent solves) of each increment, cut-back attempts
        included; 0 for the start.
    status : int
        0 = target reached; see :data:`STATUS_MESSAGES`.
    message : str
        What happened (and what failed at which increment).
    failed_increment : int or None
        Number of the increment that failed (1-based), else None.
    linear_solver : str
        The tangent solver used ("splu" or "gmres", :mod:`lasmp.origami.linear`).
    factorizations, krylov_iterations : int
        LU factorisations of the tangent and GMRES iterations along the path.
    """

    u: np.ndarray
    load_factor: np.ndarray
    angles: np.ndarray
    iterations: np.ndarray
    status: int
    message: str
    failed_increment: int | None = None
    linear_solver: str = "splu"
    factorizations: int = 0
    krylov_iterations: int = 0

    @property
    def ok(self) -> bool:
        return self.status == OK


def make_control(control, model: Model, control_dof=None) -> PathControl:
    """The path control named ``control`` (a key of :data:`CONTROLS`) for ``model``."""
    return CONTROLS[CONTROLS.check(control, "control")](model, control_dof)


class _Increments:
    """Newton's method for one increment at a time, counting state evaluations."""

    def __init__(self, model, max_iterations, rtol_force, rtol_displacement, linear_solver="auto"):
        self.model = model
        self.solver = make_solver(linear_solver, model.free.size)
        self.max_iterations = max_iterations
        self.rtol = (rtol_force, rtol_displacement)
        self.coordinate_scale = float(np.abs(model.structure.nodes).max())
        self.evaluations = 0  # Newton iterations (state evaluations), failed attempts included

    def residual_state(self, u, lam, reference):
        self.evaluations += 1
        return residual_state(self.model, u, lam, reference)

    def solve(self, st, R):
        """δu_p = K⁻¹ f and δu_r = K⁻¹ R at the state ``st``; raises :class:`Failure` (SINGULAR)."""
        try:
            return self.solver.solve(st.tangent, np.column_stack([st.load, R])).T
        except SingularTangent as err:
            raise Failure(SINGULAR, f"tangent stiffness singular ({err})") from None

    def newton(self, u_n, lam_n, reference, control, h=0.0, distance=0.0, predictor_du=None, start=None):
        """One increment from a converged state (whose state/residual may be given as
        ``start`` to save an evaluation); δε from ``control``'s predictor and corrector.

        Returns (u, ε, δu_p¹, angles, final state and residual); raises :class:`Failure`.
        """
        st, R = self.residual_state(u_n, lam_n, reference) if start is None else start
        dup, dur = self.solve(st, R)
        dup1 = dup
        dlam = control.predictor(dup, dur, h, distance)
        du = dlam * dup + dur if predictor_du is None else predictor_du
        Du, Dlam = du.copy(), dlam
        for it in range(1, self.max_iterations + 1):
            st, R = self.residual_state(u_n + Du, lam_n + Dlam, reference)
            f_norm = force_scale(st)
            if converged(R, f_norm, du, Du, it > 1, self.coordinate_scale + np.abs(u_n + Du).max(initial=0.0),
                         *self.rtol):
                return u_n + Du, lam_n + Dlam, dup1, st.angles, (st, R)
            if it == self.max_iterations:
                break
            dup, dur = self.solve(st, R)
            dlam = control.corrector(dup1, dup, dur)
            du = dlam * dup + dur
            if not np.all(np.isfinite(du)):
                raise Failure(NON_FINITE, "non-finite displacement correction")
            Du += du
            Dlam += dlam
        raise Failure(NOT_CONVERGED, f"no convergence in {self.max_iterations} iterations (‖R‖/‖f‖ = "
                      f"{np.linalg.norm(R) / max(f_norm, 1e-300):.2e}, ‖δu‖/‖Δu‖ = "
                      f"{np.linalg.norm(du) / max(np.linalg.norm(Du), 1e-300):.2e})")


def follow_path(
    model: Model,
    u0=None,
    load_factor0: float = 0.0,
    *,
    target: float = 1.0,
    control: str = "mgdcm",
    initial_step: float = 0.05,
    control_dof: int | None = None,
    reference_angles=None,
    max_increments: int = 400,
    max_iterations: int = 25,
    max_cutbacks: int = 10,
    rtol_force: float = 1e-9,
    rtol_displacement: float = 1e-9,
    linear_solver: str = "auto",
) -> PathResult:
    """Follow the equilibrium path from (u0, ε0) to a target.

    Parameters
    ----------
    model : Model
    u0 : array_like, shape (n_dofs,), optional
        Start displacements (m); default zero.  Should be an equilibrium at ε0.
    load_factor0 : float
        Start load factor ε0, |ε0| ≤ :data:`~lasmp.params.origami.MAX_LOAD_FACTOR` (10⁶).
    target : float
        Target load factor (``control`` "mgdcm" or "load"; |ε| ≤ MAX_LOAD_FACTOR), or target
        displacement of ``control_dof`` (m, |·| ≤ 10⁹ m) for "displacement".
    control : str
        Path control, a name in :data:`lasmp.origami.controls.CONTROLS`: "mgdcm",
        "load" or "displacement" (see module docstring).
    initial_step : float
        Δε0 in (0, 1] (mgdcm, load; the path starts towards the target) or the
        displacement increment of ``control_dof`` (m, > 0; displacement).
    control_dof : int, optional
        Global DOF index (3·node + axis) controlled in "displacement" mode; must be
        free.
    reference_angles : array_like, optional
        Hinge angles (rad) of the start state for unwrapping; default from u0.
    max_increments, max_iterations, max_cutbacks : int
        Limits per path, per increment, and step halvings per increment.
    rtol_force, rtol_displacement : float
        Relative convergence tolerances on ‖R‖/‖f‖ and ‖δu‖/‖Δu‖, each in [1e-15, 0.1].
    linear_solver : str
        How the tangent systems are solved (:mod:`lasmp.origami.linear`): "splu" (a fresh LU
        each iteration), "gmres" (GMRES preconditioned by a reused LU, for large models) or
        "auto" ("gmres" from :data:`lasmp.origami.linear.AUTO_THRESHOLD` free DOFs on).

    Returns
    -------
    PathResult
        Non-convergence is reported through ``status`` (no exception); the states
        up to the last converged increment are kept.

    Raises
    ------
    ValueError
        For a bad start, target or option (naming it), or a model with no load or with every
        force on a fixed DOF (:func:`~lasmp.origami.equilibrium.check_loaded`).
    """
    check_model(model)
    # the options as checked ("5" increments reached range() as text), with the start and the target (one finite
    # number each, of a bounded magnitude: a path cannot reach ±inf, and at 1e300 the load ε f overflowed)
    checked = check_path_options(control=control, initial_step=initial_step, max_increments=max_increments,
                                 max_iterations=max_iterations, max_cutbacks=max_cutbacks, rtol_force=rtol_force,
                                 rtol_displacement=rtol_displacement, linear_solver=linear_solver,
                                 load_factor0=load_factor0, target=target)
    initial_step, max_increments, max_iterations, max_cutbacks, rtol_force, rtol_displacement, load_factor0, target = (
        checked[k] for k in ("initial_step", "max_increments", "max_iterations", "max_cutbacks", "rtol_force",
                             "rtol_displacement", "load_factor0", "target"))
    if control_dof is not None and CONTROLS[control].ends_on_load_factor:
        raise ValueError(f"control_dof = {control_dof!r} is given but control = {control!r} follows the load factor: "
                         "control_dof is the DOF of control='displacement'")
    strategy = make_control(control, model, control_dof)
    free = model.free

    u_full, reference_angles = start_state(model, u0, reference_angles)
    check_loaded(model, u_full)
    u = u_full[free].copy()
    lam = float(load_factor0)
    ref = model.hinge_angles(u_full) if reference_angles is None else reference_angles
    # unwrapped against themselves: not a pure recomputation, (θ + π) − π rounds some angles by an ulp,
    # and dropping it changed the Kresling path in its last bits (np.array_equal)
    ref = model.hinge_angles(u_full, ref)

    hist_u, hist_lam, hist_th, hist_it = [model.expand(u)], [lam], [ref.copy()], [0]
    position = strategy.position
    strategy.start(u, lam, target, initial_step)
    step_size = strategy.step_size
    steps = _Increments(model, max_iterations, rtol_force, rtol_displacement, linear_solver)
    scale = 1.0
    status, message, failed = MAX_INCREMENTS, STATUS_MESSAGES[MAX_INCREMENTS], None
    start = None  # state and residual of the last converged point
    if position(u, lam) == target:
        status, message = OK, "target reached"
    for increment in range(1, max_increments + 1 if status != OK else 1):
        lam_n, u_n = lam, u
        distance = target - position(u_n, lam_n)
        cutbacks = 0
        steps.evaluations = 0
        while True:
            h = step_size * scale
            try:
                u_new, lam_new, dup1, angles, end = steps.newton(u_n, lam_n, ref, strategy, h, distance, start=start)
                break
            except Failure as fail:
                cutbacks += 1
                if cutbacks > max_cutbacks:
                    status, failed = fail.status, increment
                    message = (f"increment {increment} from ε = {lam_n:.6g} failed: {fail.what} "
                               f"({max_cutbacks} step halvings tried); history kept up to the last converged increment")
                    break
                scale *= 0.5
        if failed is not None:
            break
        strategy.accept(dup1)
        if cutbacks == 0 and steps.evaluations <= 6:
            # recover from cut-backs; under MGDCM also grow past the initial size
            # while Newton converges fast and the load step is below Δε0: the GSP
            # keeps the arc length of the first increment, which would make the
            # steps in ε vanish once the structure softens by orders of magnitude
            # (unloading from a fold next to the law's pole)
            grow = (strategy.grows_past_initial_step and steps.evaluations <= 4
                    and abs(lam_new - lam_n) < 0.5 * step_size)
            scale = 2.0 * scale if grow else min(1.0, 2.0 * scale)
        # stop exactly on the target: recompute the step that crosses it
        p_n, p_new = position(u_n, lam_n), position(u_new, lam_new)
        crossed = (p_new - target) * (p_n - target) <= 0 and p_new != p_n
        if crossed and strategy.lands_on_target:
            frac = (target - lam_n) / (lam_new - lam_n)
            u_guess = u_n + frac * (u_new - u_n)
            try:
                u_new, lam_new, _, angles, end = steps.newton(u_n, lam_n, ref, Landing(target - lam_n),
                                                              predictor_du=u_guess - u_n, start=start)
            except Failure:
                try:  # from the far side of the target instead
                    u_new, lam_new, _, angles, end = steps.newton(u_new, lam_new, angles, Landing(target - lam_new),
                                                                  start=end)
                except Failure as fail:
                    status, failed = fail.status, increment
                    message = (f"increment {increment}: stepping onto the target ε = {target:g} failed: {fail.what}; "
                               "history kept up to the last converged increment")
                    break
        ref = angles
        u, lam = u_new, lam_new
        start = end
        hist_u.append(model.expand(u))
        hist_lam.append(lam)
        hist_th.append(angles.copy())
        hist_it.append(steps.evaluations)
        log.info("increment %d (%s): ε = %.6g, at %.6g of the target %g, %d iterations, %d cut-backs",
                 increment, control, lam, position(u, lam), target, steps.evaluations, cutbacks)
        if crossed or abs(position(u, lam) - target) <= 1e-14 * max(1.0, abs(target)):
            status, message = OK, "target reached"
            break
    if status == MAX_INCREMENTS:
        message = f"{max_increments} increments done, ε = {lam:.6g} has not reached the target {target:g}"
    log.log(logging.INFO if status == OK else logging.WARNING, "path to %g (%s): %s after %d increments",
            target, control, message, len(hist_lam) - 1)
    return PathResult(
        u=np.array(hist_u),
        load_factor=np.array(hist_lam),
        angles=np.array(hist_th),
        iterations=np.array(hist_it, dtype=np.int64),
        status=status,
        message=message,
        failed_increment=failed,
        linear_solver=steps.solver.name,
        factorizations=steps.solver.factorizations,
        krylov_iterations=steps.solver.krylov_iterations,
    )
