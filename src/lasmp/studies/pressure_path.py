"""Study kind ``pressure_path``: ΔP against the current inner radius ri, per network (2.27, 2.51).

Sweeps ``ri``; stores ``dP_original``, ``dP_second``, ``dP_total`` and the temporary radius
(one per path: it does not depend on ri).  Figure: the path a) → b) → c)/d) of the
shape-memory cycle per geometry (Figs 2.3, 2.8).
"""

from __future__ import annotations

import numpy as np

from lasmp.params.inflation import check_ri
from lasmp.studies import KINDS
from lasmp.studies._base import figure, figure_stem, study_line, thesis
from lasmp.studies._inflation import DEFAULTS, InflationStudy
from lasmp.studies.temporary_radius import temporary_radius_columns
from lasmp.sweep import real

NETWORKS = ("original", "second", "total")


def one_temporary_radius_per_path(ds, rtol: float):
    """Drop ``ri`` from a path study's temporary radius, status, error and nfev.

    The temporary shape does not depend on the path's ri, but each batch holding part
    of a path solved it again; the batches agree within the solver's tolerance
    (checked).  The solve kept is the first along ri that did not converge, if any
    (a failure is never hidden), else the first.
    """
    ri_temp = ds["ri_temp"]
    first = ri_temp.isel(ri=0)
    ok = (ds["status"] == 0) & (ds["status"].isel(ri=0) == 0)
    spread = (abs(ri_temp - first) / abs(first)).where(ok)
    if float(spread.max(skipna=True).fillna(0.0)) > 10 * rtol:
        raise ValueError(f"the batches' temporary radii of one path differ by more than 10 rtol ({rtol:g})")
    pick = (ds["status"] != 0).argmax("ri").compute()  # (over the other dimensions only: small)
    for name in ("ri_temp", "status", "error", "nfev"):
        ds[name] = ds[name].isel(ri=pick, drop=True)
    return ds


@KINDS.register
class PressurePath(InflationStudy):
    name = "pressure_path"
    store_variables = ("dP_original", "dP_second", "dP_total", "ri_temp", "status")
    description = "the pressure difference Delta P against the current inner radius ri (2.27, 2.51)"
    seconds_per_point = 3e-5  # three pressure differences (~8 µs) and a temporary radius a point, with margin
    axis = "ri"

    def check_axis(self, values):
        check_ri("sweep.ri", values)

    def solve(self, geometry, scene, x, params, rtol, n):
        from lasmp import inflation

        data = {f"dP_{network}": inflation.pressure_difference(geometry, x, network=network, **scene, **params)
                for network in NETWORKS}
        data.update(temporary_radius_columns(geometry, scene, params, rtol, n))
        return {k: np.broadcast_to(v, (n,)) for k, v in data.items()}

    def finish(self, ds, plan):
        return one_temporary_radius_per_path(ds, real("rtol", plan["config"].get("rtol", DEFAULTS["rtol"])))

    def figures(self, study):
        if len(study.sweep_dims) != 1:
            return []
        return [figure(figure_stem(study, {"geometry": g}), "lasmp.plots:pressure_path", {"geometry": g},
                       study.sweep_dims[0], category="inflation",
                       caption=(f"The {g}'s shape-memory cycle in the pressure difference dP/mu1 against ri/Ri: "
                                "a) stress-free, b) inflated and irradiated at Rbar_i, then the irradiated body's "
                                "curve to its temporary shape c) (general) or d) (simple)."
                                + thesis({"cylinder": "2.3", "ball": "2.8"}.get(g)) + study_line(study)))
                for g in study.dims["geometry"]]
