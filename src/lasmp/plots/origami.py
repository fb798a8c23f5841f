"""Origami figures from the ``origami_cycle`` stores: the cycle's shapes and paths, and sweeps.

No physics here: every number drawn is read from a store (results/<study>.h5).  A cycle
whose panels pass through each other (``first_intersection_step`` ≥ 0, see
:mod:`lasmp.origami.intersections`) is flagged in red: in the title of its figure, on its
path, and on the sweep's points.
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import xarray as xr
from mpl_toolkits.mplot3d.art3d import Poly3DCollection

from lasmp.plots import _is_log, _mark_failures, axis_label

#: phases of an origami history: 0 = loading the original structure, 1 = unloading the irradiated one,
#: 2 = recovery under the cleaving light, 3 = loading between irradiation stages
PHASE_LABELS = ((0, "original structure (loading)", "-"), (1, "irradiated structure (unloading)", "--"),
                (2, "recovery (cleaving light, ε = 0)", ":"), (3, "between irradiation stages", "-."))
#: what a figure says about panels passing through each other
INTERSECTION_WARNING = "panels pass through each other"


def _draw_shape(ax, nodes: np.ndarray, triangles: np.ndarray, colour: str, title: str) -> None:
    """One shape as shaded triangles, on equal axes (NaN-padded nodes and -1 rows skipped)."""
    triangles = triangles[(triangles >= 0).all(axis=1)]
    keep = ~np.isnan(nodes).any(axis=1)
    ax.add_collection3d(Poly3DCollection(nodes[triangles], facecolor=colour, edgecolor="k", linewidths=0.3,
                                         alpha=0.7))
    pts = nodes[keep]
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    centre, half = (lo + hi) / 2, max(float((hi - lo).max()) / 2, 1e-9)
    for setter, c in zip((ax.set_xlim, ax.set_ylim, ax.set_zlim), centre):
        setter(c - half, c + half)
    for setter, name in zip((ax.set_xlabel, ax.set_ylabel, ax.set_zlabel), "xyz"):
        setter(f"{name} (m)", fontsize="x-small", labelpad=-2)
    ax.tick_params(labelsize="xx-small", pad=0)
    ax.locator_params(nbins=4)
    ax.set_title(title, fontsize="small")


def _response_label(ds: xr.Dataset) -> str:
    units = {"1": "–", "degree": "°"}.get(ds["response_units"].item(), ds["response_units"].item())
    return f"{ds['response_long_name'].item()} ({units})"


def _first_intersection(ds: xr.Dataset):
    """The first step with intersecting panels, or None (also for stores written before the check)."""
    if "first_intersection_step" not in ds:
        return None
    first = int(ds["first_intersection_step"])
    return first if first >= 0 else None


def origami_cycle(ds: xr.Dataset, x: str | None = None) -> plt.Figure:
    """Original, irradiated and temporary (and recovered) shapes in 3D beside the paths (Figs 4.2-4.8).

    ``ds`` is one pattern (and point of a sweep) of an origami store: ``nodes_original``,
    ``nodes_loaded`` (the irradiated shape), ``nodes_temporary`` (and ``nodes_recovered``
    when the cycle recovered) over (node, xyz), ``triangles``, and the history over
    ``step``: ``load_factor``, ``phase``, the pattern's ``response`` and
    ``intersecting_pairs``.
    """
    recovered = "phase" in ds and bool((ds["phase"] == 2).any()) and "nodes_recovered" in ds
    rows, cols = (2, 3) if recovered else (2, 2)
    fig = plt.figure(figsize=(14, 7.5) if recovered else (10, 7.5))
    triangles = ds["triangles"].transpose("triangle", "corner").values.astype(int)
    shapes = [("nodes_original", "original shape", "tab:blue"), ("nodes_loaded", "irradiated shape", "tab:orange"),
              ("nodes_temporary", "temporary shape", "tab:green")]
    if recovered:
        shapes.append(("nodes_recovered", "recovered shape", "tab:purple"))
    for k, (name, title, colour) in enumerate(shapes):
        ax = fig.add_subplot(rows, cols, k + 1, projection="3d")
        nodes = ds[name].transpose("node", "xyz").values
        if np.isnan(nodes).all():
            ax.set_title(f"{title}: not reached (status {int(ds['status'])})", fontsize="small")
            continue
        _draw_shape(ax, nodes, triangles, colour, title)
    ax = fig.add_subplot(rows, cols, rows * cols)
    for phase, text, style in PHASE_LABELS:
        on = (ds["phase"] == phase).values
        if on.any() or phase < 2:
            ax.plot(ds["response"].values[on], ds["load_factor"].values[on], style, label=text)
    first = _first_intersection(ds)
    if first is not None:
        hit = (ds["intersecting_pairs"] > 0).values
        ax.plot(ds["response"].values[hit], ds["load_factor"].values[hit], "rx", label=INTERSECTION_WARNING)
    ax.set_xlabel(_response_label(ds))
    ax.set_ylabel(r"load factor, $\varepsilon$ (–)")
    ax.legend(fontsize="small")
    ax.set_title("equilibrium paths", fontsize="small")
    fig.suptitle(f"{ds['pattern'].item()}: shape-memory cycle, K* = {float(ds['Kstar_used']):g} N")
    if first is not None:
        fig.text(0.5, 0.925, f"warning: {INTERSECTION_WARNING} from step {first} "
                 f"({int(ds['intersecting_pairs'].max())} pair(s) at most) — no contact in the model",
                 color="red", ha="center", fontsize="small")
    fig.subplots_adjust(left=0.04, right=0.97, bottom=0.08, top=0.88 if first is not None else 0.92, wspace=0.15,
                        hspace=0.2)
    return fig


def origami_sweep(ds: xr.Dataset, x: str = "Kstar") -> plt.Figure:
    """The temporary (and recovered) shape's response against a swept parameter, one panel per pattern.

    Points whose cycle let panels pass through each other are marked in red.
    """
    patterns = ds["pattern"].values
    fig, axes = plt.subplots(1, len(patterns), figsize=(3.8 * len(patterns), 3.8), squeeze=False)
    for ax, pattern in zip(axes[0], patterns):
        one = ds.sel(pattern=pattern)
        ax.plot(one[x], one["response_temporary"], "o-", label="temporary shape")
        ax.plot(one[x], one["response_loaded"], "k--", label="irradiated (loaded) shape")
        if "recovery" in one and np.any(np.nan_to_num(one["recovery"].values) != 0):
            ax.plot(one[x], one["response_recovered"], "s:", color="tab:purple", label="recovered shape")
        _mark_failures(ax, one[x].values, one["response_temporary"].values, one["status"].values)
        if "first_intersection_step" in one:
            hit = one["first_intersection_step"].values >= 0
            if hit.any():
                ax.plot(one[x].values[hit], one["response_temporary"].values[hit], "r^", label=INTERSECTION_WARNING)
        if _is_log(ds, x):
            ax.set_xscale("log")
        ax.set_xlabel(axis_label(ds[x], x))
        ax.set_ylabel(_response_label(one.isel({x: 0})), fontsize="small")
        ax.set_title(str(pattern))
        ax.legend(fontsize="x-small")
    fig.tight_layout()
    return fig


def kstar_sweep(ds: xr.Dataset, x: str = "Kstar") -> plt.Figure:
    """The temporary shape's response measure against K*, one panel per pattern (:func:`origami_sweep`)."""
    return origami_sweep(ds, x)
