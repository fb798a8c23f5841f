"""Study kind ``pressure_map``: ΔP over (ri, one swept parameter), drawn as a filled contour.

The pressure difference ΔP = Pi − Po that holds the irradiated body at inner radius ri
(2.27, 2.51), mapped over ri and one other parameter (T, σ0, μ2, …): where ΔP > 0 the body
must be pushed out to stay there, where ΔP < 0 held in, and the zero contour is the
temporary shape ri(parameter) — the unloaded body's radius (2.28, 2.52), which the study
also stores (``ri_temp``, one per value of the parameter).

Needs ``sweep.ri`` and exactly one other swept parameter; stores ``dP_original``,
``dP_second``, ``dP_total`` over (geometry, model/scene, ri, parameter) as ``pressure_path``
does.  Figure per geometry and model/scene: ΔP/μ1 as filled contours over (parameter, ri),
the zero contour and the solver's temporary radius on top.
"""

from __future__ import annotations

from lasmp.studies import KINDS
from lasmp.studies._base import figure, figure_stem, study_line, thesis
from lasmp.studies.pressure_path import PressurePath


@KINDS.register
class PressureMap(PressurePath):
    name = "pressure_map"
    description = "the pressure difference Delta P over (ri, one swept parameter) (2.27, 2.51)"

    def plan(self, name, cfg, *, chunk_size=None, max_points=None):
        others = [p for p in (cfg.get("sweep") or {}) if p != "ri"]
        if len(others) != 1 and "ri" in (cfg.get("sweep") or {}):
            raise ValueError(f"study {name!r}: kind 'pressure_map' needs sweep.ri and exactly one other swept "
                             f"parameter; got {others or 'none'}")
        study = super().plan(name, cfg, chunk_size=chunk_size, max_points=max_points)
        for p in ["ri", *others]:
            if len(study.dims[p]) < 2:
                raise ValueError(f"study {name!r}: kind 'pressure_map' maps over ri and {others[0]!r}: sweep.{p} "
                                 f"needs two values or more; got {study.dims[p]} (for one value of "
                                 f"{others[0]!r}, fix it and use kind 'pressure_path')")
        return study

    def figures(self, study):
        (x,) = [d for d in study.sweep_dims if d != "ri"]
        scene_dim = study.category_dims[1]
        return [figure(figure_stem(study, sel), "lasmp.studies.pressure_map:draw", sel, x, category="inflation",
                       caption=(f"Pressure difference dP/mu1 that holds the irradiated {sel['geometry']} "
                                f"({scene_dim} {sel[scene_dim]}) at inner radius ri, over ``{x}`` and ri; the zero "
                                "contour is the temporary shape (dashed: the solver's)." + thesis(None)
                                + study_line(study)))
                for g in study.dims["geometry"] for s in study.dims[scene_dim]
                for sel in ({"geometry": g, scene_dim: s},)]


def draw(ds, x: str):
    """Filled contours of ΔP/μ1 over (``x``, ri) for one geometry and model/scene.

    ``ds``: a pressure_map store with the geometry and model/scene selected.  Returns a
    matplotlib Figure.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    from lasmp.plots import _is_log, _used, axis_label

    mu1 = float(_used(ds, "mu1").max())
    field = (ds["dP_total"] / mu1).transpose("ri", x)
    bound = float(np.nanmax(np.abs(field.values))) or 1.0
    fig, ax = plt.subplots(figsize=(6, 4.5))
    filled = ax.contourf(ds[x], ds["ri"], field, levels=np.linspace(-bound, bound, 21), cmap="RdBu_r", extend="both")
    ax.contour(ds[x], ds["ri"], field, levels=[0.0], colors="k", linewidths=1.0)
    ax.plot(ds[x], ds["ri_temp"], "w--", lw=1.2, label="temporary shape ri (solver), the zero contour")
    fig.colorbar(filled, ax=ax, label=r"pressure difference, $\Delta P/\mu_1$ (–)")
    if _is_log(ds, x):
        ax.set_xscale("log")
    ax.set_xlabel(axis_label(ds[x], x))
    ax.set_ylabel(axis_label(ds["ri"], "ri"))
    dim = "model" if "model" in ds.coords else "scene"
    ax.set_title(f"{ds['geometry'].item()}, {ds[dim].item()}: pressure to hold the irradiated body")
    ax.legend(fontsize="small", loc="upper right")
    fig.tight_layout()
    return fig
