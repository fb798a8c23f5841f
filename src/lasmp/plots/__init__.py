"""Figures from the combined stores: functions that take a Dataset and return a Figure.

No physics here: every number drawn is read from a store written by the pipeline
(results/<study>.h5).  General and simple (or any models/scenes) share the axes —
general solid, simple dashed — as do original and irradiated structures.
:func:`draw` dispatches a figure spec of :func:`lasmp.studies.figure_specs`.
Work-precision figures of the accuracy study are in :mod:`lasmp.plots.accuracy`, the
origami figures in :mod:`lasmp.plots.origami` (re-exported here).
"""

from __future__ import annotations

import json
import os
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import xarray as xr  # noqa: E402

from lasmp import status as codes  # noqa: E402
from lasmp.params import vocabulary  # noqa: E402
from lasmp.store import atomic_path  # noqa: E402

LINESTYLES = {"general": "-", "simple": "--"}


def axis_label(da: xr.DataArray, name: str | None = None) -> str:
    """``long_name, symbol (units)`` from a variable's CF attrs and the vocabulary's symbol."""
    return vocabulary.axis_label(name or da.name, da.attrs)


#: a list of values whose largest is this many times its smallest (all > 0) is drawn on a log axis
LOG_SPAN = 30.0


def _is_log(ds: xr.Dataset, dim: str) -> bool:
    """Whether ``dim`` is drawn on a log axis: the study swept it with log spacing, or gave it as a
    list of positive values spanning more than ``LOG_SPAN`` (e.g. T: [60, 600, 3600])."""
    config = json.loads(ds.attrs.get("config", "{}"))
    spec = config.get("sweep", {}).get(dim)
    if isinstance(spec, dict):
        return spec.get("spacing") == "log"
    if isinstance(spec, list) and len(spec) > 1:
        values = np.asarray(spec, dtype=float)
        return bool(np.all(values > 0) and values.max() >= LOG_SPAN * values.min())
    return False


def _scene_dim(ds: xr.Dataset) -> str:
    """``model`` or ``scene``: the store's model/scene coordinate (a dimension or selected)."""
    return "model" if "model" in ds.coords else "scene"


def _style(name: str, i: int) -> str:
    return LINESTYLES.get(name, ["-", "--", ":", "-."][i % 4])


def _used(ds: xr.Dataset, name: str) -> xr.DataArray:
    """A parameter's value at each point: the swept coordinate (or its value where one was selected:
    a scalar coordinate) or the stored ``<name>_used``."""
    return ds[name] if name in ds.dims or name in ds.coords else ds[f"{name}_used"]


#: the legend entries of points that failed and of points kept less accurately than asked (status −5)
FAILED_LABEL = "not converged"
ROUGH_LABEL = "less accurate than rtol (status −5)"


def _failed_and_rough(*statuses) -> tuple[np.ndarray, np.ndarray]:
    """Where a point failed (some status other than 0 and −5), and where it is kept but less accurate
    than asked (every status 0 or −5, one −5: the value stands, its estimate above 10 rtol)."""
    kept = np.logical_and.reduce([codes.kept(s) for s in statuses])
    rough = kept & np.logical_or.reduce([np.asarray(s) == codes.INACCURATE for s in statuses])
    return ~kept, rough


def _map_axes(ax, ds: xr.Dataset, grid: xr.Dataset, x: str, y: str, statuses, **legend) -> None:
    """Dress a map over (x, y): red crosses where a point failed and orange circles where it is
    kept less accurately than asked (``statuses``: status arrays of shape (y, x), :func:`_failed_and_rough`),
    with a legend, log axes where the study swept log-spaced, axis labels from ``grid``'s coordinates."""
    failed, rough = _failed_and_rough(*statuses)
    if failed.any() or rough.any():
        xx, yy = np.meshgrid(grid[x], grid[y])
        _plot_marks(ax, xx, yy, failed, rough, ms=4)
        ax.legend(**legend)
    for d, setter in ((x, ax.set_xscale), (y, ax.set_yscale)):
        if _is_log(ds, d):
            setter("log")
    ax.set_xlabel(axis_label(grid[x], x))
    ax.set_ylabel(axis_label(grid[y], y))


def _plot_marks(ax, x, y, failed, rough, **style) -> None:
    if failed.any():
        ax.plot(x[failed], y[failed], "rx", label=FAILED_LABEL, **style)
    if rough.any():
        ax.plot(x[rough], y[rough], "o", mfc="none", color="tab:orange", label=ROUGH_LABEL, **style)


def _mark_failures(ax, x, y, *statuses) -> None:
    """Mark the points of a curve that failed or are less accurate than asked (:func:`_failed_and_rough`)."""
    _plot_marks(ax, np.asarray(x), np.asarray(y), *_failed_and_rough(*statuses))


def alpha_profile(ds: xr.Dataset, x: str = "depth") -> plt.Figure:
    """Extent of the second network against normalised depth (Figs 2.2, 2.7); one geometry."""
    fig, ax = plt.subplots(figsize=(5.5, 4))
    dim = _scene_dim(ds)
    for i, name in enumerate(ds[dim].values):
        ax.plot(ds[x], ds["alpha"].sel({dim: name}), _style(name, i), label=f"{name}")
    ax.set_xlabel(axis_label(ds[x], x))
    ax.set_ylabel(axis_label(ds["alpha"]))
    ax.set_ylim(-0.02, 1.05)
    ax.set_title(f"{ds['geometry'].item()}: light-activated network after irradiation")
    ax.legend(title=dim)
    fig.tight_layout()
    return fig


def pressure_path(ds: xr.Dataset, x: str = "ri") -> plt.Figure:
    """The Delta P - ri path a) -> b) -> c)/d) (Figs 2.3, 2.8); one geometry.

    The original network's curve (dash-dotted) from a) (ri = Ri) to b) (ri = R̄i),
    then the irradiated body's curve back to its stress-free temporary shape: c) for
    the general model, d) for the simple one.
    """
    dim = _scene_dim(ds)
    Ri, Rbar_i, mu1 = (float(_used(ds, p)) for p in ("Ri", "Rbar_i", "mu1"))
    ri = ds[x].values
    inside = ri <= Rbar_i * (1 + 1e-12)
    fig, ax = plt.subplots(figsize=(5.5, 4))
    first = ds.isel({dim: 0})
    ax.plot(ri[inside] / Ri, first["dP_original"].values[inside] / mu1, "k-.", label="original network")
    for i, name in enumerate(ds[dim].values):
        ax.plot(ri[inside] / Ri, ds["dP_total"].sel({dim: name}).values[inside] / mu1, _style(name, i),
                label=f"irradiated body, {name}")
    b = np.interp(Rbar_i, ri, first["dP_original"].values) / mu1
    points = [("a)", 1.0, 0.0), ("b)", Rbar_i / Ri, b)]
    for label_, name in zip(("c)", "d)", "e)", "f)"), ds[dim].values):
        points.append((label_, float(ds["ri_temp"].sel({dim: name})) / Ri, 0.0))
    for text, px, py in points:
        ax.plot(px, py, "ko", ms=4)
        ax.annotate(text, (px, py), textcoords="offset points", xytext=(4, 6))
    ax.axhline(0.0, color="0.7", lw=0.6)
    top = float(np.nanmax(first["dP_original"].values[inside])) / mu1
    ax.set_ylim(-1.2 * top, 1.4 * top)  # the cycle's scale; the irradiated curves dive below
    ax.set_xlabel(r"current inner radius, $r_i/R_i$ (–)")
    ax.set_ylabel(r"pressure difference, $\Delta P/\mu_1$ (–)")
    ax.set_title(f"{ds['geometry'].item()}: path of the shape-memory cycle")
    ax.legend(fontsize="small")
    fig.tight_layout()
    return fig


def temporary_radius_curve(ds: xr.Dataset, x: str) -> plt.Figure:
    """Temporary inner radius against one swept parameter (Figs 2.4-2.6, 2.9-2.11)."""
    dim = _scene_dim(ds)
    fig, ax = plt.subplots(figsize=(5.5, 4))
    # the irradiation radius relative to the stress-free one, as in Figs 2.4, 2.9
    relative = x == "Rbar_i" and "Ri_used" in ds.coords and ds["Ri_used"].ndim == 0
    scale = float(ds["Ri_used"]) if relative else 1.0
    for i, name in enumerate(ds[dim].values):
        one = ds.sel({dim: name})
        y = (one["ri_temp"] / _used(one, "Ri")).values
        ax.plot(one[x] / scale, y, _style(name, i), label=str(name))
        _mark_failures(ax, one[x].values / scale, y, one["status"].values)
    if _is_log(ds, x):
        ax.set_xscale("log")
    ax.set_xlabel(r"inner radius during irradiation, $\bar R_i/R_i$ (–)" if relative else axis_label(ds[x], x))
    ax.set_ylabel(r"temporary inner radius, $r_i/R_i$ (–)")
    ax.set_title(f"{ds['geometry'].item()}: temporary shape")
    ax.legend(title=dim)
    fig.tight_layout()
    return fig


#: largest number of values a map draws along each axis (a denser store is drawn at every k-th value)
MAP_RESOLUTION = 400


def temporary_radius_map(ds: xr.Dataset, x: str) -> plt.Figure:
    """Temporary inner radius over two swept parameters as a colour map.

    A store denser than :data:`MAP_RESOLUTION` values along an axis is drawn at every k-th
    value (said in the title), read lazily: a map of a 10-million-point study stays a figure.
    """
    dims = [d for d in ds["ri_temp"].dims]
    y = [d for d in dims if d != x][0]
    steps = {d: max(1, -(-ds.sizes[d] // MAP_RESOLUTION)) for d in (x, y)}
    ds = ds.isel({d: slice(None, None, k) for d, k in steps.items()}).load()
    field = (ds["ri_temp"] / _used(ds, "Ri")).transpose(y, x)
    fig, ax = plt.subplots(figsize=(6, 4.5))
    mesh = ax.pcolormesh(ds[x], ds[y], field, shading="nearest", cmap="viridis", rasterized=True)
    ax.contour(ds[x], ds[y], field, colors="w", linewidths=0.6)
    _map_axes(ax, ds, ds, x, y, [ds["status"].transpose(y, x).values])
    fig.colorbar(mesh, ax=ax, label=r"temporary inner radius, $r_i/R_i$ (–)")
    dim = _scene_dim(ds)
    thinned = (" (drawn: one in " + ", one in ".join(f"{k} {d}" for d, k in steps.items() if k > 1) + ")"
               if max(steps.values()) > 1 else "")
    ax.set_title(f"{ds['geometry'].item()}, {ds[dim].item()}: temporary shape{thinned}", fontsize="medium")
    fig.tight_layout()
    return fig


def draw(ds: xr.Dataset, spec) -> plt.Figure:
    """The figure of a spec ``{plot, sel, x, options}`` (see :func:`lasmp.studies.figure_specs`).

    ``plot`` is ``"module:function"``; the function gets the store with ``sel`` selected,
    ``x=`` (if the spec has one) and the spec's ``options`` as keywords.
    """
    import importlib

    module, function = spec["plot"].split(":")
    plot = getattr(importlib.import_module(module), function)
    x = {"x": spec["x"]} if spec.get("x") is not None else {}
    # a lazily opened store: read the selection this figure draws, unless it is large (a map of a
    # big study thins it out itself)
    selection = ds.sel(spec.get("sel") or {})
    if selection.nbytes < 2**28:
        selection = selection.load()
    return plot(selection, **x, **spec.get("options", {}))


def save(fig: plt.Figure, *paths: str | os.PathLike) -> None:
    """Save ``fig`` to each path (format from the suffix) atomically, then close it."""
    for path in map(Path, paths):
        with atomic_path(path) as tmp:
            fig.savefig(tmp, format=path.suffix.lstrip("."), dpi=150)
    plt.close(fig)


# the origami figures (after the helpers they use)
from lasmp.plots.origami import PHASE_LABELS, kstar_sweep, origami_cycle, origami_sweep  # noqa: E402, F401
