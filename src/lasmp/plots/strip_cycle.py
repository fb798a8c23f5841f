"""Figures of the strip's shape-memory cycle (study kind ``strip_cycle``), drawn from its store.

Pure Dataset → matplotlib Figure, as :mod:`lasmp.plots`: every number drawn is read from the
store or its ``config`` attr (a programme's stage stretches); the shapes are the flexures the
store describes (:func:`lasmp.plots.strip.sector`), not recomputed physics.
"""

from __future__ import annotations

import json

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import xarray as xr  # noqa: E402

from lasmp.plots import _is_log, _mark_failures, _scene_dim, _style, _used, axis_label  # noqa: E402
from lasmp.plots.strip import FACE, _picks, sector  # noqa: E402

#: at most this many recovery times are drawn as separate cycles
CYCLES = 5


def _middle(ds: xr.Dataset, keep) -> xr.Dataset:
    """The store at the middle value of every swept dimension not in ``keep`` (nor the model/scene)."""
    others = [d for d in ds["curvature_rec"].dims if d not in keep and d != _scene_dim(ds)]
    return ds.isel({d: ds.sizes[d] // 2 for d in others})


def _stage_stretches(ds: xr.Dataset) -> list[float]:
    """λ̄ of each stage: the programme's numbers (a reference or a key left out: the point's stretch)."""
    program = json.loads(ds.attrs.get("config", "{}")).get("program")
    own = float(np.ravel(_used(ds, "stretch").values)[0])
    if not program:
        return [own]
    return [own if isinstance(stage.get("stretch", "stretch"), str) else float(stage["stretch"]) for stage in program]


def cycle_curves(ds: xr.Dataset, x: str | None = "T_recovery") -> plt.Figure:
    """Curvature and stretch through the cycle for a few T_recovery; beside them the ratios against T_recovery.

    ``ds``: one geometry of a strip_cycle store.  Swept parameters other than ``T_recovery``
    are taken at their middle value.  Phases: a) original (flat, stretch 1), b) held at each
    stage's stretch and irradiated (flat), c) released (temporary), d) recovered.
    """
    dim = _scene_dim(ds)
    one = _middle(ds, {"T_recovery"})
    swept = "T_recovery" in one.dims
    stages = _stage_stretches(one)
    labels = ["a) original"] + [f"b) irradiated{f' ({j + 1})' if len(stages) > 1 else ''}" for j in range(len(stages))]
    labels += ["c) temporary", "d) recovered"]
    fig, axes = plt.subplots(1, 3 if swept else 2, figsize=(15 if swept else 10, 4.2), squeeze=False)
    curv_ax, stretch_ax = axes[0, 0], axes[0, 1]
    times = one["T_recovery"].values if swept else [float(_used(one, "T_recovery"))]
    picks = np.unique(np.linspace(0, len(times) - 1, min(CYCLES, len(times))).round().astype(int))
    colours = plt.cm.viridis(np.linspace(0.1, 0.85, len(picks)))
    steps = range(len(labels))
    for i, name in enumerate(one[dim].values):
        s = one.sel({dim: name})
        for colour, t in zip(colours, picks):
            at = s.isel(T_recovery=t) if swept else s
            curv = [0.0] * (1 + len(stages)) + [float(at["curvature"]), float(at["curvature_rec"])]
            lam = [1.0, *stages, float(at["stretch_mid"]), float(at["stretch_mid_rec"])]
            label = f"T_rec = {times[t]:.3g} s" if i == 0 else None
            curv_ax.plot(steps, curv, _style(str(name), i), color=colour, marker="o", ms=3, label=label)
            stretch_ax.plot(steps, lam, _style(str(name), i), color=colour, marker="o", ms=3)
        curv_ax.plot([], [], _style(str(name), i), color="k", label=f"{dim} {name}")
    for ax in (curv_ax, stretch_ax):
        ax.set_xticks(list(steps), labels, rotation=20, fontsize="small")
    curv_ax.axhline(0.0, color="0.7", lw=0.6)
    curv_ax.set_ylabel(r"curvature of the mid-surface, $1/r_m$ (1/m)")
    stretch_ax.set_ylabel(r"stretch of the mid-surface, $\lambda_m$ (–)")
    curv_ax.set_title(f"{ds['geometry'].item()}: curvature over the cycle (> 0: face X = 0 convex)", fontsize="small")
    stretch_ax.set_title("stretch over the cycle", fontsize="small")
    curv_ax.legend(fontsize="x-small")
    if swept:
        ax = axes[0, 2]
        for i, name in enumerate(one[dim].values):
            s = one.sel({dim: name})
            style = _style(str(name), i)
            ax.plot(s["T_recovery"], s["recovery"], style, color="tab:blue", label=f"{name}: recovery of the stretch")
            if np.isfinite(s["recovery_curvature"].values).any():  # none where the strip was fixed flat
                ax.plot(s["T_recovery"], s["recovery_curvature"], style, color="tab:red",
                        label=f"{name}: recovery of the curvature")
            ax.plot(s["T_recovery"], s["fixity"], style, color="0.4", lw=1, label=f"{name}: fixity of the stretch")
            _mark_failures(ax, s["T_recovery"].values, s["recovery"].values, s["status"].values, s["status_rec"].values)
        ax.axhline(1.0, color="k", lw=0.6)
        ax.axhline(0.0, color="0.7", lw=0.6)
        if _is_log(ds, "T_recovery"):
            ax.set_xscale("log")
        ax.set_xlabel(axis_label(one["T_recovery"], "T_recovery"))
        ax.set_ylabel("ratio (–)")
        ax.set_title("fixity and recovery (> 1: curls the other way)", fontsize="small")
        ax.legend(fontsize="x-small")
    fig.tight_layout()
    return fig


def _outline(one: xr.Dataset, suffix: str, length: float):
    return sector(float(one[f"angle_per_length{suffix}"]), float(one[f"stretch_front{suffix}"]),
                  float(one[f"stretch_back{suffix}"]), float(one[f"stretch_mid{suffix}"]),
                  float(one[f"thickness{suffix}"]), length)


def recovery_shapes(ds: xr.Dataset, x: str = "T_recovery", length: float = 0.02, at=()) -> plt.Figure:
    """The temporary strip (top) and the recovered strips for a few T_recovery (bottom), to scale.

    ``ds``: a strip_cycle store with geometry and model/scene selected, swept over ``x``
    (T_recovery; other swept parameters at their middle value); ``length``: the original length
    drawn [m]; ``at``: the values of ``x`` to draw (nearest points; default five over the sweep).
    """
    one = _middle(ds, {x})
    picks = _picks(one[x].values, at)
    temp = one.isel({x: picks[0]})
    shapes = [_outline(temp, "", length)] + [_outline(one.isel({x: i}), "_rec", length) for i in picks]
    width = max(np.ptp(np.concatenate([f[0], b[0]])) for f, b in shapes)
    height = max(np.ptp(np.concatenate([f[1], b[1]])) for f, b in shapes)
    step, drop = 1.15 * width, 1.1 * height + 0.5 * width  # a row of shapes, and room for the labels below it
    fig, ax = plt.subplots(figsize=(2.6 * len(picks) + 1.5, 5.5))
    places = [(0.5 * step * (len(picks) - 1), 0.0)] + [(j * step, -drop) for j in range(len(picks))]
    texts = ["released (temporary shape)"] + [f"{x} = {float(one[x][i]):.4g} s" for i in picks]
    status = [int(temp["status"])] + [int(one.isel({x: i})["status_rec"]) for i in picks]
    values = [(float(temp["curvature"]), float(temp["stretch_mid"]))]
    values += [(float(one.isel({x: i})["curvature_rec"]), float(one.isel({x: i})["stretch_mid_rec"])) for i in picks]
    low_all, high_all = np.inf, -np.inf
    for (front, back), (dx, dy), text, code, (c, lam) in zip(shapes, places, texts, status, values):
        outline = np.concatenate([front, back[:, ::-1]], axis=1)
        ax.fill((outline[0] + dx) * 1e3, (outline[1] + dy) * 1e3, color="0.85", ec="0.3", lw=0.6)
        ax.plot((front[0] + dx) * 1e3, (front[1] + dy) * 1e3, color=FACE, lw=2.0)
        low = min(front[1].min(), back[1].min()) + dy
        low_all, high_all = min(low_all, low), max(high_all, max(front[1].max(), back[1].max()) + dy)
        label = f"{text}\ncurvature {c:.3g} 1/m\nstretch {lam:.4g}" + (f"\n(status {code})" if code else "")
        ax.text(dx * 1e3, (low - 0.05 * width) * 1e3, label, ha="center", va="top", fontsize="small")
    bottom, top = low_all - 0.45 * width, high_all + 0.1 * width
    ax.set_ylim(bottom * 1e3, top * 1e3)
    ax.set_xlim(-0.6 * step * 1e3, (len(picks) - 0.4) * step * 1e3)
    wide = fig.get_size_inches()[0]
    fig.set_size_inches(wide, max(3.0, 0.85 * wide * (top - bottom) / (len(picks) * step) + 1.3))  # to the data
    ax.set_aspect("equal")
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("y (mm)")
    face = json.loads(ds.attrs.get("config", "{}")).get("face", "front")
    ax.set_title(f"{ds['geometry'].item()}, {ds[_scene_dim(ds)].item()}: a strip {length * 1e3:g} mm long before "
                 f"and after recovery through its {face} face (to scale; orange: the face X = 0)", fontsize="small")
    fig.tight_layout()
    return fig
