"""Work-precision figures: error against time, one line per method, one point per tolerance.

Pure Dataset → matplotlib Figure (nothing is computed here but what is drawn): the
Dataset is results/accuracy.h5 (:func:`lasmp.accuracy.combine`) or one problem's
part of it.  Failed points (status ≠ 0, error NaN) are drawn as red crosses at
their time on the top edge; errors below :data:`ERROR_FLOOR` (exact to double
precision) are drawn on the floor, so the log axis keeps them.
"""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import xarray as xr  # noqa: E402

from lasmp.accuracy import KNOBS, STATUS_NOT_MEASURED  # noqa: E402

#: smallest relative error drawn (a result equal to the reference in double precision)
ERROR_FLOOR = 1e-17

_MARKERS = ("o", "s", "^", "D", "v", "P")


def work_precision_figure(ds: xr.Dataset, problem: str | None = None, error: str = "error") -> plt.Figure:
    """Log–log error against minimum wall time for one problem.

    Parameters
    ----------
    ds : xarray.Dataset
        Dims ``problem``, ``method``, ``tolerance``; variables ``error`` (1),
        ``time`` (s), ``status``; optionally ``knob`` and ``description`` along
        ``problem``.
    problem : str, optional
        Which problem to draw; may be omitted if ``ds`` holds one.
    error : str
        The error variable on the vertical axis (e.g. ``"error_displacement"``).

    Returns
    -------
    matplotlib.figure.Figure
    """
    if problem is None:
        if ds.sizes["problem"] != 1:
            raise ValueError(f"parameter 'problem' is needed: the Dataset holds {ds.sizes['problem']} problems "
                             f"({', '.join(map(str, ds['problem'].values))})")
        problem = str(ds["problem"].values[0])
    if problem not in ds["problem"].values:
        raise ValueError(f"parameter 'problem' = {problem!r} is not in the Dataset; it holds "
                         f"{', '.join(map(str, ds['problem'].values))}")
    if error not in ds:
        raise ValueError(f"parameter 'error' = {error!r} is not a variable of the Dataset")
    one = ds.sel(problem=problem)
    knob = str(one["knob"].values) if "knob" in one else "tolerance"
    fig, ax = plt.subplots(figsize=(6.4, 4.6), layout="constrained")
    failed_label = "failed (status ≠ 0)"
    for i, method in enumerate(one["method"].values):
        m = one.sel({"method": method})
        keep = m["status"].values != STATUS_NOT_MEASURED
        if not keep.any():
            continue
        tol, t, err, st = (m[v].values[keep] for v in ("tolerance", "time", error, "status"))
        order = np.argsort(tol)[::-1]  # loose → tight
        tol, t, err, st = tol[order], t[order], err[order], st[order]
        ok = (st == 0) & np.isfinite(err)
        line, = ax.loglog(t[ok], np.maximum(err[ok], ERROR_FLOOR), marker=_MARKERS[i % len(_MARKERS)],
                          label=str(method))
        for j in np.flatnonzero(ok)[[0, -1]] if ok.any() else ():
            ax.annotate(f"{tol[j]:g}", (t[j], max(err[j], ERROR_FLOOR)), textcoords="offset points",
                        xytext=(4, 4), fontsize=7, color=line.get_color())
        bad = ~ok & np.isfinite(t)
        if bad.any():
            ax.plot(t[bad], np.ones(bad.sum()), "x", color="red", ms=8, transform=ax.get_xaxis_transform(),
                    clip_on=False, label=failed_label)
            failed_label = None
    ax.axhline(ERROR_FLOOR, color="0.7", lw=0.8, ls=":")
    ax.set_xlabel("minimum wall time over repeats (s)")
    ax.set_ylabel(f"{one[error].attrs.get('long_name', error)} (–)")
    title = str(one["description"].values) if "description" in one else problem
    if error != "error":  # the description names the quantity of `error`; say which error this is
        title = f"{title.split(':')[0]}: {one[error].attrs.get('long_name', error)} against {KNOBS.get(knob, knob)}"
    ax.set_title(title, fontsize=8, wrap=True)
    ax.legend(title=f"method (points: {knob})", fontsize=8, title_fontsize=8)
    ax.grid(True, which="major", alpha=0.3)
    return fig
