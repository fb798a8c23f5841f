"""Figures of the inflation shape-memory cycle (study kind ``shape_memory_cycle``), drawn from its store.

Pure Dataset → matplotlib Figure, as :mod:`lasmp.plots`: every number drawn is read from the
store (results/<study>.h5) or its ``config`` attr (a program's stage radii).
"""

from __future__ import annotations

import json

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import xarray as xr  # noqa: E402

from lasmp.plots import _is_log, _map_axes, _mark_failures, _scene_dim, _style, _used, axis_label  # noqa: E402

#: at most this many recovery times are drawn as separate cycles
CYCLES = 5


def _middle(ds: xr.Dataset, keep) -> xr.Dataset:
    """The store at the middle value of every swept dimension not in ``keep``."""
    others = [d for d in ds["ri_rec"].dims if d not in keep and d != _scene_dim(ds)]
    return ds.isel({d: ds.sizes[d] // 2 for d in others})


def _stage_radii(ds: xr.Dataset) -> list:
    """R̄i of each stage [m]: the program's (a reference ``Rbar_i`` is the point's value), else R̄i."""
    program = json.loads(ds.attrs.get("config", "{}")).get("program")
    own = _used(ds, "Rbar_i")
    if not program:
        return [own]
    return [own if stage.get("Rbar_i", "Rbar_i") == "Rbar_i" else xr.full_like(own, float(stage["Rbar_i"]))
            for stage in program]


def cycle_path(ds: xr.Dataset, x: str | None = "T_recovery") -> plt.Figure:
    """ri/Ri through the cycle (original, irradiated, temporary, recovered) for a few T_recovery; and ri_rec(T_rec).

    ``ds``: one geometry of a shape_memory_cycle store.  Swept parameters other than
    ``T_recovery`` are taken at their middle value.
    """
    dim = _scene_dim(ds)
    one = _middle(ds, {"T_recovery"})
    Ri = _used(one, "Ri")
    stages = _stage_radii(one)
    labels = ["a) original"] + [f"b) irradiated{f' (stage {j + 1})' if len(stages) > 1 else ''}"
                                for j in range(len(stages))] + ["c) temporary", "d) recovered"]
    swept = "T_recovery" in one.dims
    fig, axes = plt.subplots(1, 2 if swept else 1, figsize=(11 if swept else 6, 4.2), squeeze=False)
    ax = axes[0, 0]
    times = one["T_recovery"].values if swept else [float(_used(one, "T_recovery"))]
    picks = np.unique(np.linspace(0, len(times) - 1, min(CYCLES, len(times))).round().astype(int))
    colours = plt.cm.viridis(np.linspace(0.1, 0.85, len(picks)))
    for i, name in enumerate(one[dim].values):
        s = one.sel({dim: name})
        for colour, t in zip(colours, picks):
            at = s.isel(T_recovery=t) if swept else s
            ri0 = float(_used(at, "Ri"))
            path = [1.0] + [float(r.sel({dim: name}) if dim in r.dims else r) / ri0 for r in stages]
            path += [float(at["ri_temp"]) / ri0, float(at["ri_rec"]) / ri0]
            ax.plot(range(len(path)), path, _style(str(name), i), color=colour, marker="o", ms=3,
                    label=f"T_rec = {times[t]:.3g} s" if i == 0 else None)  # colour: T_rec, style: scene
        ax.plot([], [], _style(str(name), i), color="k", label=f"{dim} {name}")
    ax.set_xticks(range(len(labels)), labels, rotation=20, fontsize="small")
    ax.set_ylabel(r"inner radius, $r_i/R_i$ (–)")
    ax.set_title(f"{ds['geometry'].item()}: the shape-memory cycle")
    ax.legend(fontsize="x-small")
    if swept:
        ax = axes[0, 1]
        for i, name in enumerate(one[dim].values):
            s = one.sel({dim: name})
            rel = s["ri_rec"] / Ri.sel({dim: name}) if dim in Ri.dims else s["ri_rec"] / Ri
            ax.plot(s["T_recovery"], rel, _style(str(name), i), label=f"{name}: recovered")
            _mark_failures(ax, s["T_recovery"].values, rel.values, s["status_rec"].values)
            ax.axhline(float(s["ri_temp"].isel(T_recovery=0) / (Ri if np.ndim(Ri) == 0 else Ri.sel({dim: name}))),
                       color="0.5", ls=":", lw=1)
        ax.axhline(1.0, color="k", lw=0.6)
        if _is_log(ds, "T_recovery"):
            ax.set_xscale("log")
        ax.set_xlabel(axis_label(one["T_recovery"], "T_recovery"))
        ax.set_ylabel(r"recovered inner radius, $r_{i,\mathrm{rec}}/R_i$ (–)")
        ax.set_title("recovery by cleaving light (dotted: temporary shape)")
        ax.legend(fontsize="x-small")
    fig.tight_layout()
    return fig


def ratio_maps(ds: xr.Dataset, x: str) -> plt.Figure:
    """Fixity and recovery as colour maps over ``x`` and the other swept parameter (one geometry and scene)."""
    dims = [d for d in ds["ri_rec"].dims]
    y = [d for d in dims if d != x][0]
    one = _middle(ds, {x, y})
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.4))
    statuses = [one[name].transpose(y, x).values for name in ("status", "status_rec")]
    for ax, name, label in ((axes[0], "fixity", "fixity"), (axes[1], "recovery", "recovery")):
        field = one[name].transpose(y, x)
        mesh = ax.pcolormesh(one[x], one[y], field, shading="nearest", cmap="magma", vmin=0.0, vmax=1.0)
        ax.contour(one[x], one[y], field, levels=[0.1, 0.5, 0.9], colors="w", linewidths=0.6)
        _map_axes(ax, ds, one, x, y, statuses, fontsize="small")
        fig.colorbar(mesh, ax=ax, label=f"{label} (–)")
    dim = _scene_dim(ds)
    fig.suptitle(f"{ds['geometry'].item()}, {ds[dim].item()}: shape fixity and recovery")
    fig.tight_layout()
    return fig
