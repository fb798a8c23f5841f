"""Study kind ``origami_cycle``: the shape-memory cycle of origami patterns (thesis ch. 3–4).

One job runs one cycle (load, irradiate, unload) of one (pattern, K*).  Stores the history
over ``step`` (``load_factor``, ``phase``, ``displacement``, ``fold_angle``, ``response``),
the original, irradiated (loaded) and temporary shapes, the triangles, and per cycle its
``status``, ``message`` and response at the loaded and temporary states.  Figures: shapes and
paths per pattern (Figs 4.2–4.8), or the temporary shape against K*.
"""

from __future__ import annotations

import itertools
import json
from collections.abc import Mapping

import numpy as np

from lasmp.params.vocabulary import check_value
from lasmp.studies import KINDS
from lasmp.studies._base import StudyKind, figure, figure_stem, provenance_attrs, study_line, thesis
from lasmp.sweep import Job, Study, category, job_hash, sweep_values


def pattern_names() -> tuple[str, ...]:
    """The registered origami patterns (:data:`lasmp.origami.patterns.PATTERNS`; no solver is imported)."""
    from lasmp.origami.patterns import PATTERNS

    return tuple(PATTERNS)


@KINDS.register
class OrigamiCycle(StudyKind):
    name = "origami_cycle"
    family = "origami"
    description = "the shape-memory cycle of an origami pattern: load, irradiate, unload (ch. 4)"
    keys = ("patterns",)
    categories = ("pattern",)

    def sweepable(self):
        return ["Kstar"]

    def plan(self, name, cfg, *, chunk_size=100, max_points=None):
        self.check_study(name, cfg)
        values = {p: sweep_values(p, spec) for p, spec in dict(cfg.get("sweep") or {}).items()}
        patterns = category("patterns", cfg.get("patterns", list(pattern_names())), pattern_names())
        if "Kstar" in values:
            check_value("Kstar", values["Kstar"])  # the vocabulary's range: >= 0, finite
        kstars = values["Kstar"].tolist() if "Kstar" in values else [None]
        dims = {"pattern": patterns, **({"Kstar": kstars} if "Kstar" in values else {})}
        study = Study(name, self.name, dict(cfg), dims, {}, categories=self.categories)
        for pattern, kstar in itertools.product(patterns, kstars):
            spec = {"kind": self.name, "pattern": pattern, "Kstar": kstar}
            label = f"{pattern}-{'default' if kstar is None else f'{kstar:.6g}'}-{job_hash(spec)}"
            study.jobs.append(Job(name, label, spec))
        return study

    def describe(self, spec: Mapping) -> str:
        kstar = "its default K*" if spec["Kstar"] is None else f"K* = {spec['Kstar']:g} N"
        return f"{self.name}: shape-memory cycle of pattern {spec['pattern']!r} with {kstar}"

    def run(self, spec: Mapping):
        """Run one shape-memory cycle of one (pattern, K*); return it as a Dataset.

        The Dataset holds the cycle's history over ``step`` (``load_factor``, ``phase``
        0 = loading the original structure, 1 = unloading the irradiated one,
        ``displacement``, ``fold_angle``, ``response``), the original, irradiated
        (loaded) and temporary node coordinates over (node, xyz), the triangulated
        panels, and the cycle's ``status``, ``message`` and response at the loaded and
        temporary states.
        """
        from lasmp.origami import patterns, shape_memory_cycle
        from lasmp.store import attrs_for

        problem = getattr(patterns, spec["pattern"])()
        result = shape_memory_cycle(problem, Kstar=spec["Kstar"])
        history = result.history
        response = history["response"]
        loaded = history["phase"].values == 0
        ds = history.drop_attrs(deep=False)
        ds["response"].attrs = {k: response.attrs[k] for k in ("units", "long_name") if k in response.attrs}
        xyz = ("node", "xyz")
        ds["nodes_original"] = (xyz, problem.nodes, {"units": "m", "long_name": "original (stress-free) shape"})
        ds["nodes_loaded"] = (xyz, result.nodes_loaded, {"units": "m", "long_name": "irradiated shape (loaded, eps = 1)"})
        ds["nodes_temporary"] = (xyz, result.nodes_temporary, {"units": "m", "long_name": "temporary shape"})
        ds["triangles"] = (("triangle", "corner"), np.asarray(problem.triangles, dtype=np.int64),
                           {"long_name": "node indices of the panels' triangles (-1 pads)"})
        ok = result.status == 0
        ds["response_loaded"] = ((), response.values[loaded][-1] if loaded.any() else np.nan, ds["response"].attrs)
        ds["response_temporary"] = ((), response.values[-1] if ok else np.nan, ds["response"].attrs)
        ds["response_name"] = ((), response.attrs.get("response_name", "response"))
        ds["response_units"] = ((), response.attrs.get("units", ""))
        ds["response_long_name"] = ((), response.attrs.get("long_name", "response"))
        ds["status"] = ((), result.status, attrs_for("status"))
        ds["message"] = ((), result.message)
        ds["n_increments"] = ((), result.n_increments, {"long_name": "converged increments of both phases"})
        ds["n_iterations"] = ((), result.n_iterations, {"long_name": "Newton iterations of both phases"})
        ds["irradiation_residual"] = ((), result.irradiation_residual,
                                      {"units": "N", "long_name": "out-of-balance force removed after irradiation"})
        coords = {"pattern": spec["pattern"], "triangle": np.arange(ds.sizes["triangle"]), "corner": np.arange(3),
                  "Kstar_used": ((), float(history.attrs["Kstar"]), attrs_for("Kstar")),
                  "KF_used": ((), float(problem.KF), attrs_for("KF"))}
        if spec["Kstar"] is not None:
            coords["Kstar"] = ((), float(spec["Kstar"]), attrs_for("Kstar"))
        return ds.assign_coords(coords).assign_attrs(job=json.dumps(dict(spec), sort_keys=True))

    def combine(self, plan, paths, out):
        from lasmp import store
        from lasmp.streaming import write_store

        parts = [store.open_store(p) for p in paths]
        dims = plan["dims"]
        ints = {v: -1 for p in parts for v in p.data_vars if p[v].dtype.kind in "iu" and p[v].ndim}
        ds = store.pad_concat(parts, list(dims), fill_value=ints)
        for d, values in dims.items():
            if ds[d].values.tolist() != list(values):
                raise ValueError(f"the cycles' {d!r} values {ds[d].values.tolist()} are not the plan's {list(values)}")
        ds = store.squeeze_constant(ds, ["KF_used"] + (["Kstar_used"] if "Kstar" in dims else []))
        ds.attrs = provenance_attrs(plan, scenes={})
        return write_store(store.label(ds), out, self.categories)

    def figures(self, study: Study):
        if "Kstar" in study.dims:
            return [figure(study.name, "lasmp.plots:kstar_sweep", {}, "Kstar", category="origami",
                           caption=("The temporary shape's response (fold angle, arm angle or relative height) "
                                    "against the light-made fold modulus K*, one panel per pattern, with the "
                                    "irradiated (loaded) shape's for reference." + thesis(None) + study_line(study)))]
        numbers = {"bird": "4.2", "beelze": "4.4", "beelze_n": "4.6", "kresling": "4.8"}
        return [figure(figure_stem(study, {"pattern": p}), "lasmp.plots:origami_cycle", {"pattern": p},
                       category="origami",
                       caption=(f"Shape-memory cycle of the {p} pattern: original, irradiated (loaded) and "
                                "temporary shapes, and the equilibrium paths of the original (loading) and "
                                "irradiated (unloading) structure." + thesis(numbers.get(p)) + study_line(study)))
                for p in study.dims["pattern"]]

    def schema(self):
        from lasmp.config_schema import names

        return {"patterns": names("origami patterns", pattern_names())}
