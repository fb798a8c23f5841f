"""Study kind ``alpha_profile``: the extent α of the second network against normalised depth d.

Sweeps ``depth`` = d of (2.29) ∈ [0, 1] in the irradiation configuration, with any other
parameters; stores ``alpha``.  Figure: α against d per geometry (Figs 2.2, 2.7).
"""

from __future__ import annotations

import numpy as np

from lasmp.params.checks import check_range
from lasmp.studies import KINDS
from lasmp.studies._base import figure, figure_stem, study_line, thesis
from lasmp.studies._inflation import InflationStudy


@KINDS.register
class AlphaProfile(InflationStudy):
    name = "alpha_profile"
    store_variables = ("alpha",)
    description = "the extent alpha of the light-made network against normalised depth (2.23, 2.29)"
    seconds_per_point = 1e-6  # α is a closed form: ~0.1 µs a point, with margin
    axis = "depth"

    def check_axis(self, values):
        check_range("sweep.depth", values, lower=0.0, upper=1.0)

    def solve(self, geometry, scene, x, params, rtol, n):
        from lasmp import inflation

        return {"alpha": np.broadcast_to(inflation.alpha_profile(geometry, x, **scene, **params), (n,))}

    def figures(self, study):
        if len(study.sweep_dims) != 1:
            return []
        default = study.sweep_dims == ["depth"]
        return [figure(figure_stem(study, {"geometry": g}), "lasmp.plots:alpha_profile", {"geometry": g},
                       study.sweep_dims[0], category="inflation",
                       caption=(f"Extent alpha of the light-made network through the {g}'s wall against the normalised "
                                "depth d in the irradiation configuration (2.29); one line per model or scene."
                                + thesis({"cylinder": "2.2", "ball": "2.7"}.get(g) if default else None)
                                + study_line(study)))
                for g in study.dims["geometry"]]
