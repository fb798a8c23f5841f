"""The methods of the work-precision study and the references they are measured against.

``*_point`` gives a problem's parameters, ``*_reference`` the answer of a code path that is not
the method under test, ``*_methods`` the ``run(value) -> (answer, status)`` callables of
:func:`lasmp.bench.work_precision` (see :mod:`lasmp.accuracy`).
"""

from __future__ import annotations

import numpy as np

from lasmp.accuracy.problems import _INFLATION_NAMES, ORIGAMI_REFERENCE_OPTIONS, PATH_CONTROLS, AccuracyProblem
from lasmp.params.checks import check_choice
from lasmp.params.inflation import defaults

# --------------------------------------------------------------------------- inflation


def inflation_point(geometry: str, **overrides) -> dict:
    """All parameters of one inflation point (SI): thesis defaults with ``overrides``."""
    d = defaults(geometry)
    return {n: float(overrides.get(n, d[n])) for n in _INFLATION_NAMES}


def inflation_reference(geometry: str, point: dict):
    """(ri, ri − Ri) [m] as mpmath numbers (34 digits) from :mod:`lasmp.reference`.

    The fast solver's displacement is handed over as a *guess* only; the
    reference checks it brackets a sign change of its own ΔP, so the answer does
    not depend on it.
    """
    from lasmp import reference
    from lasmp.inflation import temporary_radius_result

    guess = temporary_radius_result(geometry, rtol=1e-12, **point).displacement
    return reference.temporary_radius(geometry, guess=float(guess), **point)


def mp_relative_error(value, ref) -> float:
    """|value − ref| / |ref| evaluated in mpmath, so errors below double rounding stay visible."""
    import mpmath as mp

    from lasmp import reference

    with mp.workdps(reference.DEFAULT_DPS):
        ref = mp.mpf(ref)
        return float(abs(mp.mpf(float(np.asarray(value))) - ref) / abs(ref))


#: the recovery light of the cycle's problems: the programming values, B = A (the library's defaults)
_RECOVERY_NAMES = ("B", "sigma0_recovery", "power_recovery")

#: the coupled extinction's parameters
_COUPLED_NAMES = ("eps_B", "eps_UB", "C0", "A_matrix")


def cycle_point(prob: AccuracyProblem) -> dict:
    """All parameters of a cycle problem (SI), explicit: thesis defaults, the problem's overrides, B = A."""
    d = defaults(prob.case)
    point = {n: float(prob.parameters.get(n, d[n])) for n in _INFLATION_NAMES}
    if prob.scene_options.get("attenuation") == "coupled":
        point.pop("sigma0")
        point.update({n: float(prob.parameters.get(n, d[n])) for n in _COUPLED_NAMES})
    if prob.quantity == "recovered":
        point["T_recovery"] = float(prob.parameters["T_recovery"])
        point.update(B=point["A"], sigma0_recovery=float(d["sigma0"]), power_recovery=point["power"])
    return point


def cycle_reference(prob: AccuracyProblem, point: dict):
    """(ri, ri − Ri) of a cycle problem from a reference that does not use the fast path, and its description."""
    from lasmp import reference
    from lasmp.reference import cycle, time_stepping

    light = prob.scene_options.get("recovery_light", "temporary")
    p = dict(point)
    if prob.quantity == "recovered" and light == "temporary" and "sigma0" in p:
        from lasmp.inflation import recovered_radius_result

        fast = recovered_radius_result(prob.case, rtol=1e-12, **p)
        _, ri, disp = cycle.recovered_radius(prob.case, guess=float(fast.displacement),
                                             guess_temporary=float(fast.temporary.displacement), **p)
        return (ri, disp), f"mpmath reference (lasmp.reference.cycle, {reference.DEFAULT_DPS} digits)"
    if prob.quantity == "recovered":
        _, ri, disp = time_stepping.recovered_radius(prob.case, light=light, **p)
        what = "fixed-step RK4 (Richardson) with a brentq root at every stage on a uniform grid"
    else:
        ri, disp = time_stepping.temporary_radius(prob.case, **p)
        what = "the method of lines in time on a uniform grid (solve_ivp at 1e-12)"
    return (ri, disp), f"lasmp.reference.time_stepping: {what}"


def cycle_methods(prob: AccuracyProblem, point: dict, displacements: dict | None = None) -> dict:
    """``run(value) -> (ri, status)`` of a cycle problem, ``value`` setting its knob (rtol, time_rtol, nodes)."""
    from lasmp.inflation import recovered_radius_result, temporary_radius_result

    solve = recovered_radius_result if prob.quantity == "recovered" else temporary_radius_result

    def run(value):
        options = ({"rtol": value} if prob.knob == "rtol" else {"rtol": 1e-12, "time_rtol": value}
                   if prob.knob == "time_rtol" else {"rtol": 1e-12, "time_rtol": 1e-12, "nodes": int(value)})
        res = solve(prob.case, scene=prob.scene_options or None, **options, **point)
        if displacements is not None:
            displacements[prob.methods[0], value] = float(res.displacement)
        # −5 (converged, estimate above 10 rtol ri) is what a loose time_rtol or few nodes must give
        # against the fixed rtol = 1e-12 of these knobs: the error is measured all the same
        status = int(res.status)
        return float(res.x), 0 if status == -5 and prob.knob != "rtol" else status

    return {prob.methods[0]: run}


def inflation_methods(geometry: str, point: dict, displacements: dict | None = None) -> dict:
    """``run(rtol) -> (ri, status)`` for each quadrature of :func:`lasmp.inflation.temporary_radius_result`.

    If ``displacements`` is given, each run also stores its ri − Ri [m] there
    under ``(quadrature, rtol)`` (the displacement is what a thin boundary
    layer makes hard: ri itself is then Ri to many digits).
    """

    from lasmp.inflation import QUADRATURES, temporary_radius_result

    def method(quadrature):
        def run(rtol):
            res = temporary_radius_result(geometry, quadrature=quadrature, rtol=rtol, **point)
            if displacements is not None:
                displacements[quadrature, rtol] = float(res.displacement)
            return float(res.x), int(res.status)

        return run

    return {q: method(q) for q in QUADRATURES}


# --------------------------------------------------------------------------- origami


def origami_reference(pattern: str, parameters: dict | None = None) -> np.ndarray:
    """Temporary-shape displacements [m] of a tight-tolerance MGDCM cycle (shape (n_nodes, 3))."""
    from lasmp.origami import patterns, shape_memory_cycle

    problem = getattr(patterns, pattern)(**(parameters or {}))
    r = shape_memory_cycle(problem, **ORIGAMI_REFERENCE_OPTIONS)
    if not r.ok:
        raise RuntimeError(f"the reference cycle of {pattern!r} failed: {r.message}")
    return r.nodes_temporary - problem.nodes


def origami_methods(pattern: str, knob: str, parameters: dict | None = None) -> dict:
    """``run(value) -> (displacements, status)`` per path control, ``value`` setting ``knob``."""
    from lasmp.origami import patterns, shape_memory_cycle

    check_choice("knob", knob, ("initial_step", "newton_rtol"))
    problem = getattr(patterns, pattern)(**(parameters or {}))

    def method(control):
        def run(value):
            if knob == "initial_step":
                options = {"initial_step": value}
            else:
                options = {"rtol_force": value, "rtol_displacement": value}
            r = shape_memory_cycle(problem, control=control, **options)
            return r.nodes_temporary - problem.nodes, r.status

        return run

    return {c: method(c) for c in PATH_CONTROLS}
