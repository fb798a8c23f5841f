"""Study kind ``work_precision``: what each digit of accuracy costs, for both solvers.

One job per problem of :data:`lasmp.accuracy.PROBLEMS` measures every method at every
tolerance against its reference (:func:`lasmp.accuracy.measure`); the store has dimensions
``problem``, ``method`` and ``tolerance`` (:func:`lasmp.accuracy.combine`).  It times things,
so it is not part of the default run: ``snakemake --cores 2 accuracy`` computes the study
named ``accuracy`` in config/config.yaml.  Figures: error against time per problem (and, for
the inflation problems, the error of the displacement ri − Ri), in results/figures/<study>/.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import asdict

from lasmp.studies import KINDS
from lasmp.studies._base import StudyKind, figure, provenance_attrs, study_line
from lasmp.sweep import Job, Study, category, job_hash


@KINDS.register
class WorkPrecision(StudyKind):
    name = "work_precision"
    store_variables = ("error", "time", "status")
    family = "benchmark"
    description = "error against time of every solver option (the work-precision study)"
    keys = ("problems",)
    categories = ("problem",)
    run_imports = ("lasmp.accuracy", "lasmp.store")
    default_target = False  # it times things: run on its own, by name

    def plan(self, name, cfg, *, chunk_size=None, max_points=None):
        from lasmp.accuracy import PROBLEMS

        self.check_study(name, cfg)
        problems = category("problems", cfg.get("problems", list(PROBLEMS)), list(PROBLEMS))
        study = Study(name, self.name, dict(cfg), {"problem": problems}, categories=self.categories)
        for problem in problems:
            p = PROBLEMS[problem]
            spec = {"kind": self.name, **asdict(p), "tolerances": list(p.tolerances)}
            study.jobs.append(Job(name, f"{problem}-{job_hash(spec)}", spec))
        return study

    def describe(self, spec: Mapping) -> str:
        return (f"{self.name}: problem {spec['name']!r}, {len(spec['tolerances'])} tolerances, "
                f"{spec['repeats']} timed runs each")

    def run(self, spec: Mapping):
        from lasmp.accuracy import PROBLEMS, measure
        from lasmp.store import provenance

        ds = measure(spec["name"], repeats=spec["repeats"], warmup=spec["warmup"], tolerances=spec["tolerances"])
        ds.attrs.update(provenance({k: v for k, v in spec.items() if k != "kind"},
                                   scenes={spec["name"]: PROBLEMS[spec["name"]].scene}))
        return ds

    def combine(self, plan, paths, out):
        import json

        from lasmp.accuracy import combine
        from lasmp.store import open_store
        from lasmp.streaming import write_store

        parts = [open_store(path) for path in paths]
        ds = combine(parts)
        # (the study and its kind too: open_study refuses a store without them, so the figures did)
        ds.attrs.update(provenance_attrs(plan, config={"study": plan["name"],
                                                       "problems": [json.loads(p.attrs["config"]) for p in parts]},
                                         scenes={k: v for p in parts for k, v in json.loads(p.attrs["scene"]).items()}))
        return write_store(ds, out)

    def figures(self, study):
        from lasmp.accuracy import PROBLEMS

        out = []
        for name in study.dims["problem"]:
            out.append(figure(f"{study.name}/{name}", "lasmp.plots.accuracy:work_precision_figure",
                              problem=name, error="error", category="accuracy",
                              caption=(f"Work-precision of problem ``{name}`` ({PROBLEMS[name].description}): "
                                       "relative error against the minimum wall time, one line per method, one "
                                       "point per tolerance; crosses mark failures." + study_line(study))))
        for name in study.dims["problem"]:
            if PROBLEMS[name].solver == "inflation":
                out.append(figure(f"{study.name}/{name}_displacement",
                                  "lasmp.plots.accuracy:work_precision_figure", problem=name,
                                  error="error_displacement", category="accuracy",
                                  caption=(f"Work-precision of problem ``{name}``: the relative error of the "
                                           "displacement ri - Ri (what a thin boundary layer makes hard) against "
                                           "the minimum wall time." + study_line(study))))
        return out

    def schema(self):
        from lasmp.accuracy import PROBLEMS
        from lasmp.config_schema import names

        return {"problems": names("problems of the work-precision study (default: all)", PROBLEMS)}
