"""Work-precision measurement: what each digit of accuracy costs in time.

A *method* is a callable ``run(tolerance) -> (value, status)``; the study runs it
for every tolerance, times it (minimum over ``repeats`` runs after ``warmup``
untimed runs, as ``timeit`` advises: the minimum is the least disturbed by other
load on the machine), and compares its value with a reference.  Failures do not
stop the study: an exception, a non-zero status or a non-finite value gives
``error = NaN`` with the status kept, so the figure shows where a method breaks.

The result is a labelled :class:`xarray.Dataset` with dimensions ``problem``,
``method`` and ``tolerance`` and data variables ``error`` (relative, 1),
``time`` (s) and ``status``.  ``method`` and ``tolerance`` are also keyword
arguments of ``.sel()``, so select them with a dict:
``ds.sel({"method": "tanhsinh", "tolerance": 1e-8})``.
"""

from __future__ import annotations

import time as _time
from collections.abc import Callable, Mapping, Sequence

import numpy as np
import xarray as xr

#: status recorded when a method raised instead of returning
STATUS_EXCEPTION = -100


def quick_option(doc: str, module: str) -> bool:
    """A benchmark script's ``--quick`` flag; ``--help`` prints its docstring ``doc`` and exits.

    ``module``: the script's ``__name__``; imported (not run), it reads no command line.
    """
    import argparse
    import sys

    parser = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--quick", action="store_true", help="a smaller run, for a first look")
    return parser.parse_args(sys.argv[1:] if module == "__main__" else []).quick


def relative_error(value, reference) -> float:
    """Max-norm relative error ``max|value - reference| / max|reference|`` (1).

    For a scalar this is ``|v - r| / |r|``; for node coordinates it is the largest
    coordinate deviation relative to the largest coordinate.  A zero reference
    falls back to the absolute error.
    """
    v = np.asarray(value, dtype=float)
    r = np.asarray(reference, dtype=float)
    scale = float(np.max(np.abs(r))) if r.size else 0.0
    diff = float(np.max(np.abs(v - r))) if r.size else 0.0
    return diff / scale if scale > 0.0 else diff


def time_call(fn: Callable[[], object], *, repeats: int = 5, warmup: int = 1):
    """Run ``fn`` ``warmup`` times untimed, then ``repeats`` times timed.

    Returns
    -------
    (object, float)
        The last return value and the minimum wall time of the timed runs (s).
    """
    if repeats < 1:
        raise ValueError(f"parameter 'repeats' = {repeats} is out of range: must be >= 1")
    if warmup < 0:
        raise ValueError(f"parameter 'warmup' = {warmup} is out of range: must be >= 0")
    out = None
    for _ in range(warmup):
        out = fn()
    best = np.inf
    for _ in range(repeats):
        t0 = _time.perf_counter()
        out = fn()
        best = min(best, _time.perf_counter() - t0)
    return out, best


def work_precision(
    problem: str,
    methods: Mapping[str, Callable[[float], tuple[object, int]]],
    tolerances: Sequence[float],
    reference,
    *,
    repeats: int = 5,
    warmup: int = 1,
    error: Callable[[object, object], float] = relative_error,
) -> xr.Dataset:
    """Measure error against time for each method and tolerance of one problem.

    Parameters
    ----------
    problem : str
        Label of the problem (becomes the ``problem`` coordinate).
    methods : mapping of str to callable
        ``run(tolerance) -> (value, status)``; status 0 means converged.
    tolerances : sequence of float
        Tolerances handed to every method (its meaning is the method's, e.g. the
        relative tolerance of a root finder or the Newton tolerance).
    reference : array_like
        The value to compare against (a high-precision or tight-tolerance run).
    repeats, warmup : int
        Timed and untimed runs per point.
    error : callable
        ``error(value, reference) -> float``; default :func:`relative_error`.

    Returns
    -------
    xarray.Dataset
        Dimensions ``problem`` (1), ``method``, ``tolerance``; variables
        ``error`` (1), ``time`` (s), ``status`` (int; 0 ok,
        ``STATUS_EXCEPTION`` if the method raised) and ``message`` (str).
    """
    names = list(methods)
    tols = np.asarray(tolerances, dtype=float)
    err = np.full((len(names), tols.size), np.nan)
    wall = np.full_like(err, np.nan)
    status = np.zeros(err.shape, dtype=np.int64)
    message = np.full(err.shape, "", dtype=object)
    for i, name in enumerate(names):
        for j, tol in enumerate(tols):
            try:
                (value, st), t = time_call(lambda: methods[name](float(tol)), repeats=repeats, warmup=warmup)
            except Exception as exc:  # a failed point is data, not a crash
                status[i, j] = STATUS_EXCEPTION
                message[i, j] = f"{type(exc).__name__}: {exc}"
                continue
            status[i, j] = int(np.max(st)) if np.ndim(st) else int(st)
            wall[i, j] = t
            e = error(value, reference)
            if status[i, j] == 0 and np.isfinite(e):
                err[i, j] = e
            elif status[i, j] == 0:
                status[i, j] = STATUS_EXCEPTION
                message[i, j] = "non-finite value"
    ds = xr.Dataset(
        {
            "error": (("method", "tolerance"), err, {"units": "1", "long_name": "relative error against the reference"}),
            "time": (("method", "tolerance"), wall, {"units": "s", "long_name": "minimum wall time over repeats"}),
            "status": (("method", "tolerance"), status, {"long_name": "solver status (0 = converged)"}),
            "message": (("method", "tolerance"), message.astype(str), {"long_name": "what failed"}),
        },
        coords={
            "method": ("method", names, {"long_name": "method"}),
            "tolerance": ("tolerance", tols, {"units": "1", "long_name": "requested tolerance"}),
        },
        attrs={"repeats": repeats, "warmup": warmup},
    )
    return ds.expand_dims(problem=[problem])
