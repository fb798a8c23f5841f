"""One problem of the work-precision study measured (:func:`measure`), and the study combined (:func:`combine`)."""

from __future__ import annotations

import json

import numpy as np

from lasmp.accuracy.methods import (
    cycle_methods, cycle_point, cycle_reference, inflation_methods, inflation_point, inflation_reference,
    mp_relative_error, origami_methods, origami_reference,
)
from lasmp.accuracy.problems import KNOBS, ORIGAMI_REFERENCE_OPTIONS, PROBLEMS, STATUS_NOT_MEASURED
from lasmp.params.checks import check_choice, check_count, check_range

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
    repeats = prob.repeats if repeats is None else check_count("repeats", repeats, 1)
    warmup = prob.warmup if warmup is None else check_count("warmup", warmup, 0)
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
