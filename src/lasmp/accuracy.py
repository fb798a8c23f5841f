"""The work-precision study: what each digit of accuracy costs, for both solvers.

Built on :func:`lasmp.bench.work_precision`.  Each *problem* fixes one physical
case and one knob; its *methods* are run for every value of the knob (the
``tolerance`` coordinate) and compared with a reference that does not come from
the method under test:

* inflation — the temporary inner radius ri of (2.28, 2.52) for rtol = 1e-3 …
  1e-13, once per quadrature the solver offers (``gauss_legendre``: fixed
  composite rule; ``tanhsinh``: scipy's adaptive routine on the same panels;
  ``quad``: the naive per-point scipy quad + brentq loop), against the 34-digit
  mpmath reference (:mod:`lasmp.reference`, an independent code path), for the
  cylinder and the ball at the thesis defaults and at the thin boundary layer
  σ0 = 1e6 1/m.  The error of ri is ``error``; that of the displacement ri − Ri
  (what a thin boundary layer makes hard, as ri is then Ri to many digits) is
  ``error_displacement``;
* the shape-memory cycle (also ``solver = "inflation"``, ``quantity`` says which radius) — the
  radius after recovery by cleaving light in the temporary light (over rtol, against the 34-digit
  mpmath reference :mod:`lasmp.reference.cycle`) and in the current light, and the temporary
  radius with the extinction coupled to α, over the time (or depth) integrator's tolerance
  ``time_rtol`` and over the depth resolution (Gauss–Legendre ``nodes`` per panel), against
  :mod:`lasmp.reference.time_stepping` (fixed-step RK4 with a brentq root at every stage, or
  the method of lines in time, on a uniform grid: a different method, at a tighter accuracy);
* origami — the temporary shape (node displacements after the full
  shape-memory cycle, §3.5) of the Bird and Kresling patterns, over the initial
  load step Δε0 and over the Newton tolerance (``rtol_force`` =
  ``rtol_displacement``), once per path control (``mgdcm``, ``load``), against a
  tight-tolerance MGDCM run (:data:`ORIGAMI_REFERENCE_OPTIONS`).

The combined Dataset (:func:`combine`) has dimensions ``problem``, ``method`` and
``tolerance``; a (problem, method, tolerance) that a problem does not measure has
status :data:`STATUS_NOT_MEASURED`, while a measured point that failed keeps its
solver status with ``error = NaN`` (and its time).  The variable ``knob`` (along
``problem``) says what ``tolerance`` means there.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field

import numpy as np

from lasmp.params.checks import check_choice, check_range
from lasmp.params.inflation import defaults
from lasmp.scene import scene_for_model

# The problems' declarations below are read when the pipeline plans (the Snakefile), which must
# not import the solvers, mpmath or xarray: those are imported inside the functions that run.

#: what the ``tolerance`` coordinate means for each knob
KNOBS = {
    "rtol": "relative tolerance rtol of the temporary radius (root search and quadrature)",
    "time_rtol": "tolerance time_rtol of the time (or depth) integrator, quadrature at rtol = 1e-12",
    "nodes": "depth resolution: Gauss-Legendre nodes per panel, integrators at 1e-12",
    "initial_step": "initial load-factor increment Δε0 of the path follower",
    "newton_rtol": "Newton tolerance rtol_force = rtol_displacement of every increment",
}

#: knob values (written as literals so equal values of two knobs are equal floats)
TOLERANCES = {
    "rtol": (1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11, 1e-12, 1e-13),
    "time_rtol": (1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11, 1e-12),
    "nodes": (3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 10.0, 12.0, 16.0),
    "initial_step": (0.5, 0.2, 0.1, 0.05),
    "newton_rtol": (1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10),
}

#: the tight run the origami methods are compared with (default Δε0 of the pattern)
ORIGAMI_REFERENCE_OPTIONS = {"control": "mgdcm", "rtol_force": 1e-12, "rtol_displacement": 1e-11}

#: path controls compared in the origami problems
PATH_CONTROLS = ("mgdcm", "load")

#: the hard case of the inflation study (thin boundary layer), 1/m
HARD_SIGMA0 = 1e6

#: status of a (problem, method, tolerance) the problem does not measure
STATUS_NOT_MEASURED = -200

#: inflation parameters the reference needs (all explicit)
_INFLATION_NAMES = ("Ri", "Ro", "Rbar_i", "mu1", "mu2", "sigma0", "A", "power", "T")


@dataclass(frozen=True)
class AccuracyProblem:
    """One problem of the study.

    Attributes
    ----------
    name : str
        Label (the ``problem`` coordinate and the figure's file name).
    solver : {"inflation", "origami"}
    case : str
        Geometry ("cylinder", "ball") or pattern ("bird", "kresling").
    knob : str
        Key of :data:`KNOBS`: what the tolerance coordinate means.
    parameters : dict
        Overrides of the physical defaults (inflation: thesis Tables 2.1–2.3;
        origami: Table 4.1 and the pattern's own defaults).
    repeats, warmup : int
        Timed and untimed runs per point: 5 for the inflation (a run costs 2–700 ms,
        and the machine is shared, so the minimum needs several), 2 for the origami
        (a cycle costs 0.1–5 s).
    scene_options : dict
        Options of the scene every run includes (default: the thesis's general scene).
    quantity : {"temporary", "recovered"}
        Inflation: which radius is measured — the temporary one, or the one after recovery
        (``T_recovery`` and the recovery light's parameters in ``parameters``).
    """

    name: str
    solver: str
    case: str
    knob: str
    parameters: dict = field(default_factory=dict)
    repeats: int = 5
    warmup: int = 1
    scene_options: dict = field(default_factory=dict)
    quantity: str = "temporary"

    @property
    def tolerances(self) -> tuple:
        return TOLERANCES[self.knob]

    @property
    def thesis_case(self) -> bool:
        """The thesis's temporary radius over rtol, which every quadrature solves."""
        return self.solver == "inflation" and self.quantity == "temporary" and not self.scene_options

    @property
    def methods(self) -> tuple:
        if self.thesis_case and self.knob == "rtol":
            from lasmp.inflation import QUADRATURES

            return tuple(QUADRATURES)
        if self.solver == "inflation":  # the cycle's solvers integrate on their own rule
            return ("dop853",) if self.knob == "time_rtol" else ("gauss_legendre",)
        return PATH_CONTROLS

    @property
    def scene(self) -> dict:
        """The effects every run includes (default: the thesis's general scene, the solvers' default)."""
        from lasmp.scene import Scene

        return Scene(self.scene_options).to_dict() if self.scene_options else scene_for_model("general").to_dict()

    @property
    def description(self) -> str:
        what = ("temporary shape (node displacements)" if self.solver == "origami" else
                "inner radius after recovery ri_rec" if self.quantity == "recovered" else "temporary inner radius ri")
        extra = ", ".join(f"{k} = {v:g}" for k, v in self.parameters.items()) or "defaults"
        effects = ", ".join(f"{k}: {v}" for k, v in self.scene_options.items())
        return f"{self.case}, {extra}{f' ({effects})' if effects else ''}: {what} against {KNOBS[self.knob]}"


def _problems() -> dict[str, AccuracyProblem]:
    out = []
    for geometry in ("cylinder", "ball"):
        out.append(AccuracyProblem(f"inflation_{geometry}_defaults", "inflation", geometry, "rtol"))
        out.append(AccuracyProblem(f"inflation_{geometry}_sigma0_1e6", "inflation", geometry, "rtol",
                                   {"sigma0": HARD_SIGMA0}))
    for pattern in ("bird", "kresling"):
        for knob in ("initial_step", "newton_rtol"):
            out.append(AccuracyProblem(f"origami_{pattern}_{knob}", "origami", pattern, knob, repeats=2))
    out += cycle_problems()
    return {p.name: p for p in out}


#: recovery times of the cycle's problems [s]: the temporary light's, and the current light's (shorter:
#: its reference takes fixed steps)
RECOVERY_TIMES = {"temporary": 1000.0, "current": 300.0}


def cycle_problems() -> list[AccuracyProblem]:
    """The shape-memory cycle's problems: recovery (temporary, current light) and the coupled extinction."""
    out = []
    for geometry in ("cylinder", "ball"):
        out.append(AccuracyProblem(f"recovery_{geometry}_temporary", "inflation", geometry, "rtol",
                                   {"T_recovery": RECOVERY_TIMES["temporary"]}, repeats=3, quantity="recovered"))
    current = {"T_recovery": RECOVERY_TIMES["current"]}
    for knob in ("time_rtol", "nodes"):
        out.append(AccuracyProblem(f"recovery_cylinder_current_{knob}", "inflation", "cylinder", knob, current,
                                   repeats=2, scene_options={"recovery_light": "current"}, quantity="recovered"))
        out.append(AccuracyProblem(f"coupled_cylinder_{knob}", "inflation", "cylinder", knob, repeats=3,
                                   scene_options={"attenuation": "coupled"}))
    out.append(AccuracyProblem("coupled_cylinder_current_time_rtol", "inflation", "cylinder", "time_rtol", current,
                               repeats=2, scene_options={"attenuation": "coupled", "recovery_light": "current"},
                               quantity="recovered"))
    return out


#: every problem of the study, by name
PROBLEMS = _problems()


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
        _, ri = time_stepping.recovered_radius(prob.case, light=light, **p)
        what = "fixed-step RK4 (Richardson) with a brentq root at every stage on a uniform grid"
    else:
        ri = time_stepping.temporary_radius(prob.case, **p)
        what = "the method of lines in time on a uniform grid (solve_ivp at 1e-12)"
    return (ri, ri - p["Ri"]), f"lasmp.reference.time_stepping: {what}"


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


# --------------------------------------------------------------------------- the study


def measure(name: str, *, repeats: int | None = None, warmup: int | None = None,
            tolerances=None, methods=None) -> "xr.Dataset":
    """Work-precision Dataset of one problem of :data:`PROBLEMS`.

    Parameters
    ----------
    name : str
        Problem name.
    repeats, warmup : int, optional
        Override the problem's timed and untimed runs per point.
    tolerances : sequence of float, optional
        A subset of knob values (default: all of :data:`TOLERANCES` for the knob).
    methods : sequence of str, optional
        A subset of the problem's methods.

    Returns
    -------
    xarray.Dataset
        As :func:`lasmp.bench.work_precision` (dims ``problem`` (1), ``method``,
        ``tolerance``; ``error`` (1, of ri for the inflation, of the node
        displacements for the origami), ``time`` (s), ``status``, ``message``),
        plus ``error_displacement`` (1, inflation: of ri − Ri; NaN for origami)
        and ``knob``, ``description``, ``reference`` along ``problem``.
    """
    import mpmath as mp

    from lasmp import bench, reference

    check_choice("problem", name, PROBLEMS)
    prob = PROBLEMS[name]
    repeats = prob.repeats if repeats is None else repeats
    warmup = prob.warmup if warmup is None else warmup
    tols = prob.tolerances if tolerances is None else tuple(tolerances)
    for t in tols:
        check_range("tolerances", t, lower=0.0, lower_inclusive=False)
    displacements = {}
    if prob.solver == "inflation" and not prob.thesis_case:
        point = cycle_point(prob)
        runs = cycle_methods(prob, point, displacements)
        (ref, ref_displacement), what = cycle_reference(prob, point)
        error = mp_relative_error
        ref_text = f"{what}: ri = {float(ref):.17g} m, ri - Ri = {float(ref_displacement):.17g} m"
    elif prob.solver == "inflation":
        point = inflation_point(prob.case, **prob.parameters)
        runs = inflation_methods(prob.case, point, displacements)
        (ref, ref_displacement), error = inflation_reference(prob.case, point), mp_relative_error
        ref_text = (f"mpmath reference (lasmp.reference, {reference.DEFAULT_DPS} digits): ri = {mp.nstr(ref, 20)} m, "
                    f"ri - Ri = {mp.nstr(ref_displacement, 20)} m")
    else:
        runs = origami_methods(prob.case, prob.knob, prob.parameters)
        ref, error = origami_reference(prob.case, prob.parameters), bench.relative_error
        ref_text = f"tight-tolerance cycle {json.dumps(ORIGAMI_REFERENCE_OPTIONS)}"
    if methods is not None:
        for m in methods:
            check_choice("methods", m, prob.methods)
        runs = {m: runs[m] for m in methods}
    ds = bench.work_precision(name, runs, tols, ref, repeats=repeats, warmup=warmup, error=error)
    err_d = np.full(ds["error"].shape, np.nan)  # (problem, method, tolerance)
    if displacements:
        for i, m in enumerate(ds["method"].values):
            for j, t in enumerate(ds["tolerance"].values):
                if np.isfinite(ds["error"].values[0, i, j]):  # converged points only, like error
                    err_d[0, i, j] = mp_relative_error(displacements[str(m), float(t)], ref_displacement)
    ds = ds.assign(
        error_displacement=(("problem", "method", "tolerance"), err_d, {
            "units": "1", "long_name": "relative error of the displacement ri - Ri",
            "comment": "inflation problems only (NaN for the origami)"}),
        knob=("problem", [prob.knob], {"long_name": "what the tolerance coordinate means", "flag_meanings":
                                       json.dumps(KNOBS)}),
        description=("problem", [prob.description], {"long_name": "problem"}),
        reference=("problem", [ref_text], {"long_name": "what the error is measured against"}),
    )
    ds["tolerance"].attrs["long_name"] = "requested tolerance or step (see knob)"
    return ds


def combine(parts) -> "xr.Dataset":
    """One Dataset over the union of the problems' methods and tolerances.

    Points a problem does not measure get ``error = time = NaN`` and status
    :data:`STATUS_NOT_MEASURED` (message "not measured"), so they are never
    mistaken for failures.
    """
    import xarray as xr

    parts = list(parts)
    if not parts:
        raise ValueError("parameter 'parts' is empty: give at least one measured problem")
    # strings as objects: concatenating fixed-width strings of different widths truncates them
    parts = [p.assign_coords(problem=p["problem"].astype(object), method=p["method"].astype(object))
             for p in parts]
    parts = [p.assign({v: p[v].astype(object) for v in p.data_vars if p[v].dtype.kind in "UO"}) for p in parts]
    fill = {"error": np.nan, "error_displacement": np.nan, "time": np.nan, "status": STATUS_NOT_MEASURED, "message": "not measured"}
    ds = xr.concat(parts, dim="problem", join="outer", fill_value=fill, data_vars="all", coords="minimal",
                   combine_attrs="override")
    ds["status"] = ds["status"].astype(np.int64)
    order = list(dict.fromkeys(str(m) for p in parts for m in p["method"].values))  # as measured, not sorted
    ds = ds.sel({"method": order}).sortby("tolerance", ascending=False)
    ds.attrs = {"repeats": json.dumps({str(p.problem.item()): int(p.attrs["repeats"]) for p in parts}),
                "warmup": json.dumps({str(p.problem.item()): int(p.attrs["warmup"]) for p in parts})}
    return ds


def measured(ds: "xr.Dataset") -> "xr.DataArray":
    """Boolean mask: the points a problem measured (whether or not they converged)."""
    return ds["status"] != STATUS_NOT_MEASURED
