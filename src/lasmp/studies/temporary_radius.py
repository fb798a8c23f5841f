"""Study kind ``temporary_radius``: the temporary inner radius ri of (2.28, 2.52) at each point.

Stores ``ri_temp`` with its solver ``status``, ``error`` estimate and ``nfev``.  Figures: ri
against one swept parameter per geometry (Figs 2.4–2.6, 2.9–2.11), or a map over two swept
parameters per geometry and model/scene.
"""

from __future__ import annotations

import numpy as np

from lasmp.studies import KINDS
from lasmp.studies._base import THESIS_CURVES, figure, figure_stem, study_line, thesis
from lasmp.studies._inflation import InflationStudy


def temporary_radius_columns(geometry, scene, params, rtol, n, settings=None) -> dict:
    """ri_temp, status, error, nfev of ``n`` points, each distinct parameter set solved once.

    ``settings``: further solver keywords (``nodes``, ``time_rtol``).
    """
    from lasmp import inflation

    rows = np.stack([params[p] for p in params], axis=-1) if params else np.zeros((n, 0))
    unique, inverse = np.unique(rows, axis=0, return_inverse=True) if params else (rows[:1], np.zeros(n, int))
    res = inflation.temporary_radius_result(geometry, rtol=rtol, **(settings or {}), **scene,
                                            **{p: unique[:, i] for i, p in enumerate(params)})
    out = {}
    for name, value in (("ri_temp", res.x), ("status", res.status), ("error", res.error), ("nfev", res.nfev)):
        out[name] = np.broadcast_to(np.asarray(value), unique.shape[:1])[inverse.reshape(-1)]
    return out


@KINDS.register
class TemporaryRadius(InflationStudy):
    name = "temporary_radius"
    store_variables = ("ri_temp", "status", "error", "nfev")
    description = "the temporary inner radius ri in the unloaded, stress-free shape (2.28, 2.52)"
    seconds_per_point = 1e-5  # ~7 µs a point at rtol 1e-10 (benchmarks/bench_inflation.py), with margin
    solver_keys = ("nodes", "time_rtol")
    keys = InflationStudy.keys + solver_keys

    def solve(self, geometry, scene, x, params, rtol, n):
        data = temporary_radius_columns(geometry, scene, params, rtol, n, getattr(self, "_settings", None))
        return {k: np.broadcast_to(v, (n,)) for k, v in data.items()}

    def figures(self, study):
        scene_dim = study.category_dims[1]
        swept = study.sweep_dims
        out = []
        for g in study.dims["geometry"]:
            if len(swept) == 1:
                caption = (f"Temporary inner radius ri/Ri of the {g} after irradiation and unloading, against "
                           f"``{swept[0]}``; one line per {scene_dim} (general solid, simple dashed); red crosses "
                           "mark points whose solver did not converge."
                           + thesis(THESIS_CURVES.get(swept[0], {}).get(g)) + study_line(study))
                out.append(figure(figure_stem(study, {"geometry": g}), "lasmp.plots:temporary_radius_curve",
                                  {"geometry": g}, swept[0], caption=caption, category="inflation"))
            elif len(swept) == 2:
                for s in study.dims[scene_dim]:
                    sel = {"geometry": g, scene_dim: s}
                    caption = (f"Temporary inner radius ri/Ri of the {g} ({scene_dim} {s}) over ``{swept[0]}`` x "
                               f"``{swept[1]}``, colour and contours; red crosses mark points that did not "
                               "converge." + thesis(None) + study_line(study))
                    out.append(figure(figure_stem(study, sel), "lasmp.plots:temporary_radius_map", sel, swept[0],
                                      caption=caption, category="inflation"))
        return out
