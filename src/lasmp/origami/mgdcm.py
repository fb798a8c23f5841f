"""Equilibrium path following for R(u, ε) = T(u) − ε f(u) = 0 (3.17).

Hand-written because no library offers it: the modified generalised displacement
control method (MGDCM) of Leon, Lopes, Paulino (2014), as used by MERLIN2's
``PathAnalysis``, plus plain load control and displacement control.

One iteration factorises the tangent K = ∂T/∂u − ε ∂f/∂u once (``splu``) and
solves it for two right-hand sides, δu_p = K⁻¹ f and δu_r = K⁻¹ R with the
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

import numpy as np
from scipy.sparse.linalg import splu

from lasmp.origami.assembly import Model
from lasmp.params.checks import check_choice, check_range

CONTROLS = ("mgdcm", "load", "displacement")
#: keywords of :func:`follow_path` that a problem or a cycle may set for its paths
PATH_OPTIONS = ("initial_step", "control", "max_increments", "max_iterations", "max_cutbacks",
                "rtol_force", "rtol_displacement")

#: status codes of :class:`PathResult`
OK, NOT_CONVERGED, SINGULAR, MAX_INCREMENTS, NON_FINITE = 0, 1, 2, 3, 4
STATUS_MESSAGES = {
    OK: "target reached",
    NOT_CONVERGED: "Newton iterations did not converge within max_iterations, even after max_cutbacks step halvings",
    SINGULAR: "tangent stiffness singular (factorisation failed)",
    MAX_INCREMENTS: "max_increments reached before the target",
    NON_FINITE: "non-finite residual or displacement",
}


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
        Newton iterations (factorisations) of each increment, cut-back attempts
        included; 0 for the start.
    status : int
        0 = target reached; see :data:`STATUS_MESSAGES`.
    message : str
        What happened (and what failed at which increment).
    failed_increment : int or None
        Number of the increment that failed (1-based), else None.
    """

    u: np.ndarray
    load_factor: np.ndarray
    angles: np.ndarray
    iterations: np.ndarray
    status: int
    message: str
    failed_increment: int | None = None

    @property
    def ok(self) -> bool:
        return self.status == OK


class _Failure(Exception):
    def __init__(self, status, what):
        super().__init__(what)
        self.status = status
        self.what = what


def _factorize(K):
    try:
        return splu(K)
    except RuntimeError as err:  # "Factor is exactly singular"
        raise _Failure(SINGULAR, f"tangent stiffness singular ({err})") from None


def check_tangent(model: Model, u=None, load_factor=0.0) -> None:
    """Raise ValueError if the tangent at (u, ε) is singular, naming the free DOFs.

    Used before a path starts: a singular initial stiffness means the supports or
    the elements leave a mechanism without any stiffness (e.g. a rigid-body mode).
    The test is the LU factorisation itself (failure, or a pivot below 1e-12 of
    the largest); the zero-stiffness mode is then named from a dense eigen-
    decomposition when the model is small enough (≤ 3000 free DOFs).
    """
    u = np.zeros(model.n_dofs) if u is None else u
    K = model.state(u, load_factor).tangent
    try:
        pivots = np.abs(splu(K).U.diagonal())
        if pivots.size == 0 or pivots.min() > 1e-12 * pivots.max():
            return
    except RuntimeError:
        pass
    where = ""
    if K.shape[0] <= 3000:
        dense = K.toarray()
        eig, vec = np.linalg.eigh(0.5 * (dense + dense.T))
        mode = vec[:, np.argmin(np.abs(eig))]
        dofs = model.free[np.abs(mode) > 0.1 * np.abs(mode).max()]
        names = [f"node {d // 3} {'xyz'[d % 3]}" for d in dofs[:8]]
        where = f"; the zero-stiffness mode moves {', '.join(names)}{' …' if dofs.size > 8 else ''}"
    raise ValueError(
        f"the tangent stiffness is singular{where} — add supports or elements that restrain it"
    )


def _force_scale(state):
    """‖f‖, or ‖T‖ without a load: the reference of the relative force criterion."""
    return float(np.linalg.norm(state.load) or np.linalg.norm(state.internal_force))


def _converged(R, f_norm, du, Du, corrected, coordinate_scale, rtol_force, rtol_displacement):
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


def _mgdcm_corrector(dup1, dup, dur):
    """δε of an MGDCM corrector: δu orthogonal to the increment's first predictor."""
    denominator = np.dot(dup1, dup)
    return -np.dot(dup1, dur) / denominator if denominator != 0 else 0.0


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
) -> PathResult:
    """Follow the equilibrium path from (u0, ε0) to a target.

    Parameters
    ----------
    model : Model
    u0 : array_like, shape (n_dofs,), optional
        Start displacements (m); default zero.  Should be an equilibrium at ε0.
    load_factor0 : float
        Start load factor ε0.
    target : float
        Target load factor (``control`` "mgdcm" or "load"), or target displacement
        of ``control_dof`` (m) for "displacement".
    control : {"mgdcm", "load", "displacement"}
        Path-following method (see module docstring).
    initial_step : float
        Δε0 (mgdcm, load; sign ignored — the path starts towards the target) or
        the displacement increment of ``control_dof`` (m, displacement).
    control_dof : int, optional
        Global DOF index (3·node + axis) controlled in "displacement" mode; must be
        free.
    reference_angles : array_like, optional
        Hinge angles (rad) of the start state for unwrapping; default from u0.
    max_increments, max_iterations, max_cutbacks : int
        Limits per path, per increment, and step halvings per increment.
    rtol_force, rtol_displacement : float
        Relative convergence tolerances on ‖R‖/‖f‖ and ‖δu‖/‖Δu‖.

    Returns
    -------
    PathResult
        Non-convergence is reported through ``status`` (no exception); the states
        up to the last converged increment are kept.
    """
    check_choice("control", control, CONTROLS)
    check_range("initial_step", abs(initial_step), lower=0.0, lower_inclusive=False)
    check_range("rtol_force", rtol_force, lower=0.0, lower_inclusive=False)
    check_range("rtol_displacement", rtol_displacement, lower=0.0, lower_inclusive=False)
    for name, value in (("max_increments", max_increments), ("max_iterations", max_iterations)):
        check_range(name, value, lower=1)
    check_range("max_cutbacks", max_cutbacks, lower=0)
    free = model.free
    c = None
    if control == "displacement":
        if control_dof is None or int(control_dof) not in set(free.tolist()):
            raise ValueError(
                f"control_dof {control_dof!r} must be a free DOF index (3·node + axis) for control='displacement'"
            )
        c = int(np.searchsorted(free, int(control_dof)))

    u_full = np.zeros(model.n_dofs) if u0 is None else np.array(u0, dtype=float)
    u = u_full[free].copy()
    lam = float(load_factor0)
    ref = model.hinge_angles(u_full) if reference_angles is None else np.asarray(reference_angles, float)
    ref = model.hinge_angles(u_full, ref)

    hist_u, hist_lam, hist_th, hist_it = [model.expand(u)], [lam], [ref.copy()], [0]
    position = (lambda uu, ll: uu[c]) if c is not None else (lambda uu, ll: ll)
    direction = 1.0 if target >= position(u, lam) else -1.0
    step_size = abs(float(initial_step))

    evaluations = 0  # Newton iterations (state evaluations), failed attempts included

    def residual_state(uu, ll, reference):
        nonlocal evaluations
        evaluations += 1
        st = model.state(model.expand(uu), ll, reference)
        if np.any(st.angles <= 0.0) or np.any(st.angles >= 2.0 * np.pi):
            raise _Failure(NOT_CONVERGED, "a hinge angle left (0, 2π), beyond the spring law's poles")
        R = ll * st.load - st.internal_force
        if not (np.all(np.isfinite(R)) and np.all(np.isfinite(st.tangent.data))):
            raise _Failure(NON_FINITE, "non-finite internal force or tangent")
        return st, R

    coordinate_scale = float(np.abs(model.structure.nodes).max())

    def converged(R, f_norm, du, Du, u_total, corrected):
        return _converged(R, f_norm, du, Du, corrected, coordinate_scale + np.abs(u_total).max(initial=0.0),
                          rtol_force, rtol_displacement)

    def newton(u_n, lam_n, reference, first_dlam, corrector, predictor_du=None, start=None):
        """One increment from a converged state (whose state/residual may be given
        as ``start`` to save an evaluation); returns (u, ε, δu_p¹, angles, final
        state and residual)."""
        st, R = residual_state(u_n, lam_n, reference) if start is None else start
        lu = _factorize(st.tangent)
        dup, dur = lu.solve(np.column_stack([st.load, R])).T
        dup1 = dup
        dlam = first_dlam(dup, dur)
        du = dlam * dup + dur if predictor_du is None else predictor_du
        Du, Dlam = du.copy(), dlam
        for it in range(1, max_iterations + 1):
            st, R = residual_state(u_n + Du, lam_n + Dlam, reference)
            f_norm = _force_scale(st)
            if converged(R, f_norm, du, Du, u_n + Du, it > 1):
                return u_n + Du, lam_n + Dlam, dup1, st.angles, (st, R)
            if it == max_iterations:
                break
            lu = _factorize(st.tangent)
            dup, dur = lu.solve(np.column_stack([st.load, R])).T
            dlam = corrector(dup1, dup, dur)
            du = dlam * dup + dur
            if not np.all(np.isfinite(du)):
                raise _Failure(NON_FINITE, "non-finite displacement correction")
            Du += du
            Dlam += dlam
        raise _Failure(NOT_CONVERGED, f"no convergence in {max_iterations} iterations (‖R‖/‖f‖ = "
                       f"{np.linalg.norm(R) / max(f_norm, 1e-300):.2e}, ‖δu‖/‖Δu‖ = "
                       f"{np.linalg.norm(du) / max(np.linalg.norm(Du), 1e-300):.2e})")

    fixed_load = lambda dup1, dup, dur: 0.0  # noqa: E731
    if control == "mgdcm":
        corrector = _mgdcm_corrector
    elif control == "load":
        corrector = fixed_load
    else:
        corrector = lambda dup1, dup, dur: -dur[c] / dup[c]  # noqa: E731

    def predictor_load_step(dup, dur, h, distance):
        """δε of an increment's first iteration (h: current step size)."""
        if control == "mgdcm":
            cross = None if gsp_first is None else np.dot(dup_prev, dup)  # GSP = gsp_first / cross
            if not cross or not gsp_first:  # first increment, or no load (δu_p = 0): plain step
                return direction * h
            dlam = np.sign(cross) * direction * h * np.sqrt(gsp_first / abs(cross))
            return float(np.clip(dlam, -step_size, step_size))  # never coarser than Δε0
        if control == "load":
            return direction * min(h, abs(distance))
        return (direction * min(h, abs(distance)) - dur[c]) / dup[c]

    gsp_first = None  # δu_p¹·δu_p¹ of the first increment
    dup_prev = None
    scale = 1.0
    status, message, failed = MAX_INCREMENTS, STATUS_MESSAGES[MAX_INCREMENTS], None
    start = None  # state and residual of the last converged point
    if position(u, lam) == target:
        status, message = OK, STATUS_MESSAGES[OK]
    for increment in range(1, max_increments + 1 if status != OK else 1):
        lam_n, u_n = lam, u
        distance = target - position(u_n, lam_n)
        cutbacks = 0
        evaluations = 0
        while True:
            h = step_size * scale
            try:
                u_new, lam_new, dup1, angles, end = newton(
                    u_n, lam_n, ref, lambda dup, dur: predictor_load_step(dup, dur, h, distance), corrector,
                    start=start,
                )
                break
            except _Failure as fail:
                cutbacks += 1
                if cutbacks > max_cutbacks:
                    status, failed = fail.status, increment
                    message = (f"increment {increment} from ε = {lam_n:.6g} failed: {fail.what} "
                               f"({max_cutbacks} step halvings tried); history kept up to the last converged increment")
                    break
                scale *= 0.5
        if failed is not None:
            break
        if control == "mgdcm":
            if gsp_first is None:
                gsp_first = float(np.dot(dup1, dup1))
            elif np.dot(dup_prev, dup1) < 0:
                direction = -direction  # a limit point was passed
            dup_prev = dup1
        if cutbacks == 0 and evaluations <= 6:
            # recover from cut-backs; under MGDCM also grow past the initial size
            # while Newton converges fast and the load step is below Δε0: the GSP
            # keeps the arc length of the first increment, which would make the
            # steps in ε vanish once the structure softens by orders of magnitude
            # (unloading from a fold next to the law's pole)
            grow = control == "mgdcm" and evaluations <= 4 and abs(lam_new - lam_n) < 0.5 * step_size
            scale = 2.0 * scale if grow else min(1.0, 2.0 * scale)
        # stop exactly on the target: recompute the step that crosses it
        p_n, p_new = position(u_n, lam_n), position(u_new, lam_new)
        crossed = (p_new - target) * (p_n - target) <= 0 and p_new != p_n
        if crossed and control == "mgdcm":
            frac = (target - lam_n) / (lam_new - lam_n)
            u_guess = u_n + frac * (u_new - u_n)
            try:
                u_new, lam_new, _, angles, end = newton(
                    u_n, lam_n, ref, lambda dup, dur: target - lam_n, fixed_load, predictor_du=u_guess - u_n,
                    start=start,
                )
            except _Failure:
                try:  # from the far side of the target instead
                    u_new, lam_new, _, angles, end = newton(
                        u_new, lam_new, angles, lambda dup, dur: target - lam_new, fixed_load, start=end
                    )
                except _Failure as fail:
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
        hist_it.append(evaluations)
        if crossed or abs(position(u, lam) - target) <= 1e-14 * max(1.0, abs(target)):
            status, message = OK, STATUS_MESSAGES[OK]
            break
    if status == MAX_INCREMENTS:
        message = f"{max_increments} increments done, ε = {lam:.6g} has not reached the target {target:g}"
    return PathResult(
        u=np.array(hist_u),
        load_factor=np.array(hist_lam),
        angles=np.array(hist_th),
        iterations=np.array(hist_it, dtype=np.int64),
        status=status,
        message=message,
        failed_increment=failed,
    )


def equilibrate(model: Model, u0, load_factor, *, reference_angles=None, max_iterations=50,
                rtol_force=1e-9, rtol_displacement=1e-9):
    """Restore equilibrium at a fixed load factor by Newton's method.

    Returns
    -------
    u : ndarray, shape (n_dofs,)
        Equilibrium displacements (m).
    angles : ndarray
        Hinge angles (rad, unwrapped against ``reference_angles``).
    initial_residual : float
        ‖R(u0)‖ on the free DOFs (N) — the out-of-balance force removed.
    iterations : int
    status : int
        0 = converged.
    """
    free = model.free
    u = np.asarray(u0, dtype=float)[free].copy()
    ref = model.hinge_angles(model.expand(u), reference_angles)
    st = model.state(model.expand(u), load_factor, ref)
    R = load_factor * st.load - st.internal_force
    r0 = float(np.linalg.norm(R))
    coordinate_scale = float(np.abs(model.structure.nodes).max())
    Du = np.zeros_like(u)
    du = np.zeros_like(u)
    for it in range(max_iterations + 1):
        if _converged(R, _force_scale(st), du, Du, it > 0, coordinate_scale + np.abs(u).max(initial=0.0),
                      rtol_force, rtol_displacement):
            return model.expand(u), st.angles, r0, it, OK
        try:
            du = splu(st.tangent).solve(R)
        except RuntimeError:
            return model.expand(u), st.angles, r0, it, SINGULAR
        u = u + du
        Du += du
        st = model.state(model.expand(u), load_factor, ref)
        R = load_factor * st.load - st.internal_force
        if not np.all(np.isfinite(R)) or np.any(st.angles <= 0.0) or np.any(st.angles >= 2.0 * np.pi):
            return model.expand(u - du), ref, r0, it, NON_FINITE
    return model.expand(u), st.angles, r0, max_iterations, NOT_CONVERGED
