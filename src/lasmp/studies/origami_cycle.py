"""Study kind ``origami_cycle``: the shape-memory cycle of origami patterns (thesis ch. 3–4).

A job runs a few cycles (load, irradiate, unload, and recover if the study asks for it) of
one pattern at one point of the study's sweep: K* given directly (``sweep.Kstar``), or the
light that makes it (``T``, ``sigma0``, ``I0``, ``t_hinge``, ``K2``, ``A``: the cycle's
``light=``), and the cleaving light (``T_recovery``, ``I_recovery``, ``B``: ``recovery=``);
the study's ``fixed`` holds any of them at another value, ``scene`` gives the scene's
options (``light_reactive``, ``photochemistry``, ``attenuation``) and ``stages`` a
sequential irradiation.  Stores the history over ``step`` (``load_factor``, ``phase``,
``stage``, ``displacement``, ``fold_angle``, ``response``, ``intersecting_pairs``), the
original, irradiated (loaded), temporary and recovered shapes, the triangles, and per cycle
its ``status``, ``message``, response at the loaded, temporary and recovered states,
``fixity``, ``recovery`` and ``first_intersection_step`` (-1: none), with ``Kstar_used``,
``KF_used`` and, in a study that gives the light, the light's parameters it did not sweep as
``<name>_used`` (:func:`used_light`).  Figures: shapes and
paths per pattern (Figs 4.2–4.8) with an animated GIF of each cycle, or the temporary shape
against the swept parameter.

A pattern is a registered name or a FOLD file with its supports, loads and light
(``pattern: {fold: ..., supports: ..., loads: ..., light: ...}``, see
:mod:`lasmp.origami.fold.config`); its path is relative to the working directory (where
Snakemake runs, beside ``config/``), and the job's spec carries the resolved path and the
file's SHA-256, so that editing the file reruns its jobs (:mod:`lasmp.studies._origami_patterns`).
Every cycle is also written as a FOLD file with its frames (:meth:`OrigamiCycle.exports`, by the
figure stage from the store).
"""

from __future__ import annotations

import functools
import itertools
import json
from collections.abc import Mapping

import numpy as np

from lasmp.params.checks import check_choice
from lasmp.params.vocabulary import check_value
from lasmp.studies import KINDS
from lasmp.studies._base import StudyKind, figure, figure_stem, provenance_attrs, study_line, thesis
from lasmp.studies._inflation import check_corner_doses
from lasmp.studies._origami_patterns import (  # noqa: F401  (pattern_names: where tests and the schema look)
    _plain, fold_schema, pattern_names, patterns_schema, problem_of, study_patterns,
)
from lasmp.sweep import JOB_SECONDS, Job, Study, check_keys, job_hash, real, sweep_values

#: seconds one cycle costs on the project's 2-core machine (benchmarks/bench_origami.py, with margin):
#: jobs are filled with cycles up to job_seconds of work
CYCLE_SECONDS = {"bird": 0.15, "beelze": 0.25, "beelze_n": 0.3, "kresling": 0.4}
DEFAULT_CYCLE_SECONDS = 1.0  # a pattern without an estimate (miura, a FOLD file)

#: values of a study's ``animate`` (the first the default): a GIF for each unswept cycle figure, also
#: one per cycle of a swept study (1-2 s of drawing each, so not by default), or none
ANIMATE = ("figures", "cycles", "none")

#: parameters of the cycle's light= and recovery= a study may sweep or fix
#: (lasmp.origami.irradiation.LIGHT_PARAMETERS and RECOVERY_PARAMETERS, listed here so that
#: planning does not import the solver)
LIGHT = ("T", "sigma0", "I0", "t_hinge", "K2", "A")
RECOVERY = ("T_recovery", "I_recovery", "B")
#: a pattern's name in the store, its jobs' and figures' file names
#: Fig. numbers of the thesis drawn by the cycle figures of the registered patterns
THESIS_FIGURES = {"bird": "4.2", "beelze": "4.4", "beelze_n": "4.6", "kresling": "4.8"}


def used_light(spec: Mapping, result) -> dict:
    """The light parameters a cycle of a lit study used (``<name>_used``), except those the study swept.

    A study that gives the light (or the cleaving light) records, per cycle, every parameter of
    both that it did not sweep: the value the cycle read (the study's ``fixed`` or the
    vocabulary's default) or NaN where the cycle read none (:attr:`CycleResult.light_used`).  A
    study with K* given directly and no recovery records none (``Kstar_used`` says it all).
    """
    if not (spec.get("light") or spec.get("recovery")):
        return {}
    swept = set(dict(spec.get("point") or {}))
    return {p: v for p, v in result.light_used.items() if p not in swept}


def check_cycle_spec(study: str, spec: Mapping) -> None:
    """A cycle's spec checked as its job would run it (:func:`lasmp.origami.cycle.check_cycle`), without solving.

    Raises
    ------
    ValueError
        ``study '<study>': pattern '<pattern>': <what shape_memory_cycle would say>``.
    """
    from lasmp.origami.cycle import check_cycle

    problem, stages = problem_of(spec)
    try:
        check_cycle(problem, Kstar=spec["Kstar"], light=spec.get("light"), recovery=spec.get("recovery"),
                    scene=spec.get("scene"), stages=stages)
    except ValueError as error:
        raise ValueError(f"study {study!r}: pattern {spec['pattern']!r}: {error}") from None


def check_doses(scene, stages, point: Mapping) -> None:
    """The photo-dose of a cycle's light at one ``point`` (name → number: the light's parameters given), as
    the cycle checks it (:func:`lasmp.origami.irradiation.check_light_dose`): the study's ``scene`` (its
    photochemistry) and ``stages`` (each stage's T and I0, else the point's), the vocabulary's defaults
    for the rest.  Imports numpy and the library's checks only (no solver)."""
    from lasmp.origami.irradiation import check_light_dose
    from lasmp.origami.lighting import Stage, origami_defaults
    from lasmp.photochem import LAWS
    from lasmp.scene import Scene

    values = {**origami_defaults(("T", "I0", "A")), **point}
    law = LAWS[(Scene() if scene is None else Scene.coerce(dict(scene)))["photochemistry"]]()
    filled = [Stage(1.0, values["T"] if stage.T is None else float(stage.T), None,
                    values["I0"] if stage.I0 is None else float(stage.I0))
              for stage in map(Stage.coerce, stages or [{}])]
    check_light_dose(law, values["A"], filled)


def _points(at: Mapping) -> list[dict]:
    """The points of ``at`` (name → number or array over the points) one by one, as Python floats."""
    n = max((np.size(v) for v in at.values()), default=1)
    return [{p: float(np.ravel(v)[i if np.size(v) > 1 else 0]) for p, v in at.items()} for i in range(n)]


def cycle_batches(cycles: list, folds: Mapping, chunk_size: int | None, budget: float) -> list[list]:
    """The study's cycles (pattern-major, as planned) cut into jobs, in order.

    A pattern's cycles stay in one job where they can (they share its problem and first loading
    path, :func:`lasmp.origami.cycle.shared_loading`): a registered pattern whose cycles cost at most
    ``budget`` seconds (:data:`CYCLE_SECONDS`) joins the job before it while the job stays within
    the budget, so that cheap patterns pay a job's start-up (about a second) once; a dearer pattern
    is cut into jobs of about ``budget`` seconds, or of ``chunk_size`` cycles if the study fixes
    that (then every pattern has jobs of its own). A FOLD file's cycles never share a job with
    another pattern's, so editing the file reruns its cycles only.
    """
    batches, merged, merged_cost = [], [], 0.0
    for pattern, group in itertools.groupby(cycles, key=lambda spec: spec["pattern"]):
        group = list(group)
        each = CYCLE_SECONDS.get(pattern, DEFAULT_CYCLE_SECONDS)
        whole = each * len(group)
        shares = chunk_size is None and pattern not in folds and whole <= budget
        if merged and (not shares or merged_cost + whole > budget):  # the shared job is full, or ends here
            batches.append(merged)
            merged, merged_cost = [], 0.0
        if shares:
            merged, merged_cost = merged + group, merged_cost + whole
            continue
        batch, cost = [], 0.0
        for spec in group:  # jobs of chunk_size cycles, or closed once they reach the budget
            batch.append(spec)
            cost += each
            if len(batch) >= chunk_size if chunk_size else cost >= budget:
                batches.append(batch)
                batch, cost = [], 0.0
        batches += [batch] if batch else []
    return batches + ([merged] if merged else [])


@KINDS.register
class OrigamiCycle(StudyKind):
    name = "origami_cycle"
    store_variables = ("load_factor", "displacement", "response", "status")
    family = "origami"
    description = "the shape-memory cycle of an origami pattern: load, irradiate, unload (ch. 4)"
    keys = ("patterns", "pattern", "fixed", "scene", "stages", "animate")
    categories = ("pattern",)
    priority = 1  # a cycle takes seconds and its figures are animated: start these first
    run_imports = ("lasmp.store", "lasmp.origami.cycle", "netCDF4")  # (lasmp.store: xarray; netCDF4: its engine)

    def sweepable(self):
        return ["Kstar", *LIGHT, *RECOVERY]

    def plan(self, name, cfg, *, chunk_size=None, max_points=None):
        self.check_study(name, cfg)
        values = {p: sweep_values(p, spec) for p, spec in dict(cfg.get("sweep") or {}).items()}
        patterns, folds = study_patterns(name, cfg)
        check_keys(f"study {name!r}: fixed", dict(cfg.get("fixed") or {}), self.sweepable())
        check_choice(f"study {name!r}: animate", cfg.get("animate", ANIMATE[0]), ANIMATE)
        fixed = {p: real(f"fixed.{p}", v) for p, v in dict(cfg.get("fixed") or {}).items()}
        both = set(fixed) & set(values)
        if both:
            raise ValueError(f"study {name!r}: {sorted(both)[0]!r} is both swept and fixed; keep one")
        for p, v in {**values, **{k: np.asarray([x]) for k, x in fixed.items()}}.items():
            check_value(p, v)  # the vocabulary's range (Kstar: >= 0, finite)
        given = set(values) | set(fixed)
        if "Kstar" in given and given & set(LIGHT):
            raise ValueError(f"study {name!r}: Kstar (given directly) and the light that makes it "
                             f"({', '.join(sorted(given & set(LIGHT)))}) exclude each other; keep one")
        extra = {}
        if cfg.get("scene") is not None:
            from lasmp.scene import Scene

            try:
                Scene.coerce(dict(cfg["scene"]) if isinstance(cfg["scene"], Mapping) else cfg["scene"])
            except ValueError as error:
                raise ValueError(f"study {name!r}: scene: {error}") from None
            extra["scene"] = _plain(cfg["scene"])
        if cfg.get("stages") is not None:
            extra["stages"] = _plain(cfg["stages"])
        swept = list(values)
        dims = {"pattern": patterns, **{p: values[p].tolist() for p in swept}}
        study = Study(name, self.name, dict(cfg), dims, fixed, categories=self.categories)
        cycles = []
        for pattern, *point in itertools.product(patterns, *(dims[p] for p in swept)):
            at = {**fixed, **dict(zip(swept, point))}
            spec = {"pattern": pattern, "Kstar": at.get("Kstar")}
            if pattern in folds:
                spec["fold"] = folds[pattern]
            light = {p: at[p] for p in LIGHT if p in at}
            recovery = {p: at[p] for p in RECOVERY if p in at}
            spec.update({k: v for k, v in (("light", light), ("recovery", recovery)) if v})
            spec.update(extra)
            if swept:
                spec["point"] = dict(zip(swept, point))
            spec["label"] = "-".join([pattern, *(f"{v:.6g}" for v in point)] if swept else [pattern, "default"])
            cycles.append(spec)
        if cfg.get("stages") is not None:  # checked before any job runs: their keys and masks need each problem
            for pattern in patterns:  # (only then: it imports the solver, which planning otherwise does not)
                check_cycle_spec(name, next(c for c in cycles if c["pattern"] == pattern))
        if given & set(LIGHT):  # the light makes K*: its photo-doses at the grid's corners, as every cycle checks them
            try:
                check_corner_doses(lambda at: [check_doses(cfg.get("scene"), cfg.get("stages"), point)
                                               for point in _points(at)],
                                   fixed, {p: v for p, v in values.items() if p in LIGHT})
            except ValueError as error:
                raise ValueError(f"study {name!r}: {error}") from None
        for batch in cycle_batches(cycles, folds, cfg.get("chunk_size", chunk_size),
                                   self.settings.get("job_seconds") or JOB_SECONDS):
            job = {"kind": self.name, "cycles": batch}
            label = batch[0]["label"] + (f"+{len(batch) - 1}" if len(batch) > 1 else "")
            study.jobs.append(Job(name, f"{label}-{job_hash(job)}", job))
        return study

    @staticmethod
    def cycles(study: Study):
        """Every cycle's spec of the study, in the grid's order (each job holds a few)."""
        return [c for job in study.jobs for c in job.spec["cycles"]]

    def describe(self, spec: Mapping) -> str:
        def one(c):
            kstar = "its default K*" if c["Kstar"] is None else f"K* = {c['Kstar']:g} N"
            source = f" (FOLD file {c['fold']['fold']})" if "fold" in c else ""
            point = ", ".join(f"{k} = {v:g}" for k, v in dict(c.get("point") or {}).items() if k != "Kstar")
            return f"{c['pattern']!r}{source} with {kstar}" + (f", {point}" if point else "")

        cycles = spec["cycles"]
        listed = "; ".join(one(c) for c in cycles[:4]) + (f"; … ({len(cycles) - 4} more)" if len(cycles) > 4 else "")
        return f"{self.name}: {len(cycles)} shape-memory cycle(s): {listed}"

    def run(self, spec: Mapping):
        """Run a job's cycles; return them stacked along ``cycle`` (padded, as the combined store is).

        The cycles of one pattern share their first loading path (:func:`lasmp.origami.cycle.shared_loading`).
        """
        from lasmp import store
        from lasmp.origami.cycle import shared_loading

        problems = {}  # a pattern's cycles share its problem, and so their first loading path (a sweep of T, K*, ...)
        with shared_loading():
            parts = [self.run_cycle(c, problems).assign_coords(cycle=i) for i, c in enumerate(spec["cycles"])]
        ints = {v: -1 for p in parts for v in p.data_vars if p[v].dtype.kind in "iu" and p[v].ndim}
        return store.pad_concat(parts, "cycle", fill_value=ints).assign_attrs(
            job=json.dumps(dict(spec), sort_keys=True))

    def run_cycle(self, spec: Mapping, problems: dict | None = None):
        """Run one shape-memory cycle of one pattern at one point; return it as a Dataset.

        ``problems``: a dict in which the cycles of one job keep the (problem, stages) of each pattern
        (by what makes them: the pattern, its FOLD entry, the stages and the scene), so that they share
        one problem object; None builds it for this cycle alone.

        The Dataset holds the cycle's history over ``step`` (``load_factor``, ``phase``
        0 = loading the original structure, 1 = unloading the irradiated one, 2 = recovery,
        3 = loading between stages; ``stage``, ``displacement``, ``fold_angle``,
        ``response``, ``intersecting_pairs``), the original, irradiated (loaded), temporary
        and recovered node coordinates over (node, xyz), the triangulated panels, and the
        cycle's ``status``, ``message``, response at the loaded, temporary and recovered
        states, ``fixity``, ``recovery`` and ``first_intersection_step``.
        """
        from lasmp.origami import shape_memory_cycle
        from lasmp.store import attrs_for

        made_of = json.dumps({k: spec.get(k) for k in ("pattern", "fold", "stages", "scene")}, sort_keys=True)
        problems = {} if problems is None else problems
        if made_of not in problems:
            problems[made_of] = problem_of(spec)
        problem, stages = problems[made_of]
        result = shape_memory_cycle(problem, Kstar=spec["Kstar"], light=spec.get("light"),
                                    recovery=spec.get("recovery"), scene=spec.get("scene"), stages=stages)
        history = result.history
        response = history["response"]
        loaded = history["phase"].values == 0
        ds = history.drop_attrs(deep=False)
        ds["response"].attrs = {k: response.attrs[k] for k in ("units", "long_name") if k in response.attrs}
        xyz = ("node", "xyz")
        r_attrs = ds["response"].attrs
        ok = result.status == 0
        unloaded = np.flatnonzero(history["phase"].values == 1)
        first = result.first_intersection_step
        ds = ds.assign({  # (one merge: assigned one by one, the 19 variables cost 40 ms a cycle)
            "nodes_original": (xyz, problem.nodes, {"units": "m", "long_name": "original (stress-free) shape"}),
            "nodes_loaded": (xyz, result.nodes_loaded,
                             {"units": "m", "long_name": "irradiated shape (loaded, eps = 1)"}),
            "nodes_temporary": (xyz, result.nodes_temporary, {"units": "m", "long_name": "temporary shape"}),
            "nodes_recovered": (xyz, result.nodes_recovered,
                                {"units": "m", "long_name": "shape after the cleaving light (recovery)"}),
            "triangles": (("triangle", "corner"), np.asarray(problem.triangles, dtype=np.int64),
                          {"long_name": "node indices of the panels' triangles (-1 pads)"}),
            "response_loaded": ((), response.values[loaded][-1] if loaded.any() else np.nan, r_attrs),
            "response_temporary": ((), response.values[unloaded[-1]] if ok else np.nan, r_attrs),
            "response_recovered": ((), response.values[-1] if ok else np.nan, r_attrs),
            "response_name": ((), response.attrs.get("response_name", "response")),
            "response_units": ((), response.attrs.get("units", "")),
            "response_long_name": ((), response.attrs.get("long_name", "response")),
            "status": ((), result.status, attrs_for("status")),
            "message": ((), result.message),
            "n_increments": ((), result.n_increments, {"long_name": "converged increments of both phases"}),
            "n_iterations": ((), result.n_iterations, {"long_name": "Newton iterations of both phases"}),
            "irradiation_residual": ((), result.irradiation_residual,
                                     {"units": "N", "long_name": "out-of-balance force removed after irradiation"}),
            "fixity": ((), result.fixity, attrs_for("fixity")),
            "recovery": ((), result.recovery, attrs_for("recovery")),
            "first_intersection_step": ((), -1 if first is None else first, attrs_for("first_intersection_step")),
        })
        coords = {"pattern": spec["pattern"], "triangle": np.arange(ds.sizes["triangle"]), "corner": np.arange(3),
                  "Kstar_used": ((), float(history.attrs["Kstar"]), attrs_for("Kstar")),
                  "KF_used": ((), float(problem.KF), attrs_for("KF"))}
        if spec["Kstar"] is not None:
            coords["Kstar"] = ((), float(spec["Kstar"]), attrs_for("Kstar"))
        point = dict(spec.get("point") or {})
        for p, v in point.items():
            coords[p] = ((), float(v), attrs_for(p))
        coords.update({f"{p}_used": ((), v, attrs_for(p)) for p, v in used_light(spec, result).items()})
        return ds.assign_coords(coords).assign_attrs(job=json.dumps(dict(spec), sort_keys=True))

    def combine(self, plan, paths, out):
        from lasmp import store
        from lasmp.streaming import write_store

        parts = [job.isel(cycle=i).drop_vars("cycle") for job in map(store.open_store, paths)
                 for i in range(job.sizes["cycle"])]
        dims = plan["dims"]
        ints = {v: -1 for p in parts for v in p.data_vars if p[v].dtype.kind in "iu" and p[v].ndim}
        ds = store.pad_concat(parts, list(dims), fill_value=ints)
        for d, values in dims.items():
            if ds[d].values.tolist() != list(values):
                raise ValueError(f"the cycles' {d!r} values {ds[d].values.tolist()} are not the plan's {list(values)}")
        used = [c for c in ds.coords if c.endswith("_used") and c[:-5] in (*LIGHT, *RECOVERY)]
        ds = store.squeeze_constant(ds, ["KF_used", *used] + (["Kstar_used"] if "Kstar" in dims else []))
        ds.attrs = provenance_attrs(plan, scenes={})
        return write_store(store.label(ds), out, self.categories)

    def figures(self, study: Study):
        swept = study.sweep_dims
        caption = ("The temporary shape's response (fold angle, arm angle or relative height) against "
                   "{x}, one panel per pattern, with the irradiated (loaded) shape's for reference; red marks "
                   "cycles whose panels pass through each other." + thesis(None) + study_line(study))
        if len(swept) == 1:
            return [figure(study.name, "lasmp.plots:kstar_sweep" if swept == ["Kstar"] else "lasmp.plots:origami_sweep",
                           {}, swept[0], category="origami", caption=caption.format(x=f"``{swept[0]}``"))]
        if len(swept) > 1:  # one figure per value of the other swept parameters would be many: against the first
            return [figure(f"{study.name}_{p}", "lasmp.plots:origami_sweep",
                           {q: study.dims[q][0] for q in swept if q != p}, p, category="origami",
                           caption=caption.format(x=f"``{p}`` (the other swept parameters at their first values)"))
                    for p in swept]
        return [self._cycle_figure(study, p) for p in study.dims["pattern"]]

    def _cycle_figure(self, study: Study, pattern: str) -> dict:
        """The figure of one pattern's cycle, with its animation (a GIF, see :mod:`lasmp.pipeline`)."""
        fold = any(c["pattern"] == pattern and "fold" in c for c in self.cycles(study))
        what = f"the FOLD pattern {pattern}" if fold else f"the {pattern} pattern"
        thesis_line = thesis(None if fold else THESIS_FIGURES.get(pattern))
        out = figure(figure_stem(study, {"pattern": pattern}), "lasmp.plots:origami_cycle", {"pattern": pattern},
                     category="origami",
                     caption=(f"Shape-memory cycle of {what}: original, irradiated (loaded) and "
                              "temporary shapes, and the equilibrium paths of the original (loading) and "
                              "irradiated (unloading) structure; a warning where panels pass through each other."
                              + thesis_line + study_line(study)))
        if study.config.get("animate", ANIMATE[0]) == "none":
            return out
        out["animation"] = {
            "plot": "lasmp.plots.origami:cycle_animation",
            "caption": (f"Animation of the shape-memory cycle of {what}: the shape at each converged "
                        "state of loading, irradiation, unloading (and recovery), with the phase and the load "
                        "factor on each frame, beside the equilibrium path (response against load factor) "
                        "traced so far." + study_line(study))}
        return out

    def exports(self, study: Study) -> list[dict]:
        """One FOLD file per cycle, ``results/<study>/fold/<pattern>-<point>.fold`` (the job's name
        without its hash), written from the store by :func:`write_fold`; with ``animate: cycles``
        in a swept study also one GIF per cycle, ``results/figures/<study>/<pattern>-<point>.gif``
        (:func:`write_animation`; an unswept study's cycle figures have theirs already)."""
        out = []
        every = study.config.get("animate", ANIMATE[0]) == "cycles" and bool(study.sweep_dims)
        for spec in self.cycles(study):
            sel = {"pattern": spec["pattern"], **dict(spec.get("point") or {})}
            out.append({"path": f"results/{study.name}/fold/{spec['label']}.fold", "study": study.name,
                        "write": "lasmp.studies.origami_cycle:write_fold", "sel": sel, "spec": spec})
            if every:
                out.append({"path": f"results/figures/{study.name}/{spec['label']}.gif", "study": study.name,
                            "write": "lasmp.studies.origami_cycle:write_animation", "sel": sel, "spec": spec})
        return out

    def schema(self):
        from lasmp.scene import OPTIONS

        families = list(OPTIONS["light_reactive"])
        return {
            "patterns": patterns_schema(),
            "pattern": {"description": "one pattern: a registered name or a FOLD file with its supports, loads "
                                       "and light (instead of patterns)",
                        "if": {"type": "object"}, "then": fold_schema(), "else": {"enum": list(pattern_names())}},
            "fixed": {"description": "light, photochemistry and recovery parameters held at a value other than the "
                                     "default", "type": "object", "propertyNames": {"enum": self.sweepable()},
                      "additionalProperties": {"$ref": "#/$defs/real"}},
            "scene": {"description": "scene options of the cycle: light_reactive (one of "
                                     f"{', '.join(families)} or a list), photochemistry, attenuation",
                      "type": "object"},
            "stages": {"description": "sequential irradiation: a list of {load_factor, T, mask, I0}",
                       "type": "array", "items": {"type": "object"}},
            "animate": {"description": "animated GIFs: figures (default; each unswept cycle figure's), cycles "
                                   "(also one per cycle of a swept study, results/figures/<study>/), none",
                        "enum": list(ANIMATE)},
        }


def write_animation(ds, spec: Mapping, path) -> None:
    """Write one stored cycle (``ds``: the store at one pattern and point) as an animated GIF
    (:func:`lasmp.plots.origami.cycle_animation`)."""
    from lasmp.plots.origami import cycle_animation

    cycle_animation(ds).save(path)


def write_fold(ds, spec: Mapping, path) -> None:
    """Write one stored cycle (``ds``: the store at one pattern and point) as a FOLD file with its
    frames (:func:`lasmp.origami.fold.write`), the problem rebuilt from the job's ``spec``."""
    from lasmp.origami.fold import write
    from lasmp.origami.fold.stored import stored_cycle

    problem = _pattern_problem(json.dumps({k: spec[k] for k in ("pattern", "fold") if k in spec}, sort_keys=True))
    write(path, problem, stored_cycle(ds, problem))


@functools.lru_cache(maxsize=16)
def _pattern_problem(pattern: str):
    """The problem of a pattern (``pattern``: JSON of its name and FOLD entry), built once per draw job: a swept
    study exports a FOLD file per cycle, and the cycles of a pattern share its problem (their parameters, K*
    and the light, are the cycle's, not the problem's). Building it again for each of the default study's 44
    cycles of origami_T took 1 s of its draw job. Only read here (exports), never solved."""
    return problem_of(json.loads(pattern))[0]
