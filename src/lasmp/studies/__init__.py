"""Study kinds: what a study computes, as plug-ins (one module each).

A study (an entry of ``studies:`` in config/config.yaml, or a file config/sweeps/<name>.yaml)
names its ``kind``; the kind — a module of this package, registered in :data:`KINDS` —
says which parameters it sweeps, how it cuts the study into jobs, how one job runs, how the
jobs combine into ``results/<study>.h5`` and which figures it draws
(:class:`~lasmp.studies._base.StudyKind`).  The Snakemake workflow is generic: one job rule
and one script serve every kind.

=====================  ==================================================================
kind                   each point
=====================  ==================================================================
``temporary_radius``   the temporary inner radius ri (2.28, 2.52)
``alpha_profile``      α against normalised depth (needs ``sweep.depth``)
``pressure_path``      ΔP against ri per network (needs ``sweep.ri``)
``origami_cycle``      the shape-memory cycle of an origami pattern
``work_precision``     error against time of every solver option (not in the default run)
=====================  ==================================================================

A new kind is one new module here (docs/architecture.md, "Extending lasmp").

Functions: :func:`plan` (config → validated studies and their jobs, before any job runs),
:func:`check_names` (which names a run's studies may have, :mod:`lasmp.studies._names`),
:func:`run_job`, :func:`combine_study`, :func:`figure_specs`.
"""

from __future__ import annotations

from collections.abc import Mapping

from lasmp.params.checks import check_count, check_range
from lasmp.registry import Registry
from lasmp.studies._names import check_names, rule_identifier  # noqa: F401  (the package's API)

#: kind name → StudyKind subclass (modules register theirs with ``@KINDS.register``)
KINDS: Registry = Registry("kind", package="lasmp.studies",
                           order=("temporary_radius", "alpha_profile", "pressure_path", "origami_cycle"))


def kind(name, label: str = "kind"):
    """An instance of the kind registered as ``name`` (ValueError listing the kinds otherwise)."""
    return KINDS[KINDS.check(name, label)]()


def plan_study(name: str, cfg: Mapping, *, chunk_size: int | None = None, max_points: int | None = None,
               job_seconds: float | None = None):
    """Check one study and cut it into jobs (:class:`lasmp.sweep.Study`).

    Parameters
    ----------
    name : str
        Study name; the combined store is ``results/<name>.h5``.
    cfg : mapping
        The study as in the config.
    chunk_size : int, optional
        Parameter points per job (the study's own ``chunk_size`` wins); default: sized by cost,
        ``job_seconds`` of work per job.
    max_points : int, optional
        Largest grid allowed (the study's own ``max_points`` wins; default
        :data:`lasmp.sweep.MAX_POINTS`).
    job_seconds : float, optional
        Seconds of work per job when no chunk size is given (default :data:`lasmp.sweep.JOB_SECONDS`).

    Raises
    ------
    ValueError
        Naming the key, its value and what is allowed.
    """
    if not isinstance(cfg, Mapping):
        raise ValueError(f"study {name!r} is {type(cfg).__name__} {cfg!r}, not a mapping of keys (kind, sweep, ...)")
    if chunk_size is not None:  # (the study's own chunk_size and max_points are checked with its keys)
        chunk_size = check_count("chunk_size", chunk_size, 1)
    if max_points is not None:
        max_points = check_count("max_points", max_points, 1)
    if job_seconds is not None:
        job_seconds = float(check_range("job_seconds", job_seconds, lower=0.0, lower_inclusive=False, unit="s"))
    the_kind = kind(cfg.get("kind"), f"study {name!r}: kind")
    the_kind.settings = {"job_seconds": job_seconds}
    study = the_kind.plan(name, cfg, chunk_size=chunk_size, max_points=max_points)
    study.settings = {"chunk_size": chunk_size, "max_points": max_points, "job_seconds": job_seconds}
    return study


def plan(config: Mapping, sweeps: Mapping[str, Mapping] = ()) -> dict:
    """All studies of a run: ``config["studies"]`` plus one per sweep file.

    Parameters
    ----------
    config : mapping
        The Snakemake config (config/config.yaml, merged with any ``--configfile``).
    sweeps : mapping of str to mapping
        Study name (the file's stem) to its contents, from config/sweeps/*.yaml.

    Raises
    ------
    ValueError
        Naming the key, its value and what is allowed; or, before any study is planned, a study
        defined twice, a name that is not allowed or two names that cannot be in one run
        (:func:`check_names`: the same rule names, names that differ only in case), naming both.
    """
    settings = {k: config.get(k) for k in ("chunk_size", "max_points", "job_seconds")}
    studies = dict(config.get("studies") or {})
    sources = {name: "config" for name in studies}
    for sname in sweeps:
        if sname in studies:
            raise ValueError(f"study {sname!r} is defined twice: in the config and in config/sweeps/{sname}.yaml")
        sources[sname] = f"config/sweeps/{sname}.yaml"
    check_names(sources)
    studies.update(sweeps)
    return {n: plan_study(n, s, **settings) for n, s in studies.items()}


def run_job(spec: Mapping):
    """Run one planned job; return its Dataset."""
    from lasmp.jobfile import PointTable

    result = solve_job(spec)
    return result.to_dataset() if isinstance(result, PointTable) else result


def solve_job(spec: Mapping):
    """Run one planned job; return what its kind returns: a :class:`lasmp.jobfile.PointTable` (a grid
    kind's points, made without importing xarray) or a Dataset. :func:`write_job` writes either."""
    return kind(spec["kind"]).run(spec)


def write_job(result, path):
    """Write a job's result (:func:`solve_job`) as its job file ``path``, atomically; return the path.

    A :class:`lasmp.jobfile.PointTable` is written without xarray, the same file as
    ``lasmp.store.write_atomic`` writes of its Dataset.
    """
    from lasmp.jobfile import PointTable

    if isinstance(result, PointTable):
        return result.write(path)
    from lasmp.store import write_atomic

    return write_atomic(result, path)


def describe_job(spec: Mapping) -> str:
    """One line: what a job computes (its kind's :meth:`~lasmp.studies._base.StudyKind.describe`)."""
    return kind(spec["kind"]).describe(spec)


def job_outcome(ds) -> str:
    """One line: how a job's solves ended (from its ``status``, with the codes' messages)."""
    import numpy as np

    from lasmp import status as codes
    from lasmp.summary import NOT_FAILURES

    if "status" not in ds:
        return "done (no solver status: closed form or fixed quadrature)"
    values, counts = np.unique(np.asarray(ds["status"]), return_counts=True)  # (a Dataset or a PointTable)
    total = int(counts.sum())
    bad = [(int(v), int(c)) for v, c in zip(values, counts) if int(v) not in NOT_FAILURES]
    if not bad:
        return f"all {total} solve(s) converged"
    return (f"{sum(c for _, c in bad)} of {total} solve(s) did not converge: "
            + "; ".join(f"status {v} x {c} ({codes.describe(v)})" for v, c in bad))


def combine_study(study_plan: Mapping, paths, out):
    """Write a study's labelled store ``out`` from its per-job files (``study_plan``: ``Study.plan()``).

    Chunked along the swept dimensions and compressed; a grid study is streamed, one job file
    at a time (:mod:`lasmp.streaming`).
    """
    return kind(study_plan["kind"]).combine(study_plan, paths, out)


def compute(study, folder):
    """Compute a planned study in this process, as the pipeline does without Snakemake.

    Each job of ``study`` (:func:`plan_study`) is run and written atomically to
    ``folder/<job.path>``, then the jobs are combined into ``folder/<study.path>``
    (``results/<study>.h5`` below ``folder``); returns that path.  For a small study in a
    script or a test; a large one belongs to ``snakemake`` (jobs in parallel, reruns of the
    missing ones only).
    """
    from pathlib import Path

    folder = Path(folder)
    paths = [write_job(solve_job(job.spec), folder / job.path) for job in study.jobs]
    combine_study(study.plan(), paths, folder / study.path)
    return folder / study.path


def heal(study_plan: Mapping, paths, log=None) -> list[str]:
    """Recompute the study's job files among ``paths`` that cannot be read back.

    Each damaged file (:func:`lasmp.store.verify`) is removed and its job run again from the
    study's plan (its spec follows from the config); returns the paths recomputed.

    Raises
    ------
    lasmp.store.CorruptFiles
        If a recomputed file still cannot be read.
    """
    from pathlib import Path

    from lasmp import store

    try:
        store.verify(paths)
        return []
    except store.CorruptFiles as bad:
        damaged = bad.problems
    jobs = {job.name: job for job in
            plan_study(study_plan["name"], study_plan["config"], **study_plan.get("settings", {})).jobs}
    strangers = [p for p in damaged if Path(p).stem not in jobs]
    if strangers:  # (checked before anything is removed: such a file is no job of this study to recompute)
        raise ValueError(f"{strangers[0]!r} cannot be read ({damaged[strangers[0]]}) and is not a job file of study "
                         f"{study_plan['name']!r}: remove it, or combine the study's own job files")
    for path, why in damaged.items():
        if log:
            log(f"job file {path} cannot be read ({why}); removed and recomputed")
        Path(path).unlink(missing_ok=True)
        write_job(solve_job(jobs[Path(path).stem].spec), path)
    store.verify(damaged)
    return list(damaged)


def figure_specs(studies: Mapping) -> dict[str, dict]:
    """Figure file stem → ``{study, plot, sel, x, options}`` for every figure of the studies.

    Raises
    ------
    ValueError
        If two studies would write a figure of the same name, or of names that differ only in case
        (``a_Ball`` and ``a_ball``: one file on a case-insensitive file system, macOS and Windows).
    """
    figures = {}
    folded = {}  # stem casefolded → stem
    for study in studies.values():
        for spec in kind(study.kind).figures(study):
            stem = spec.pop("stem")
            if study.single_dims:  # a parameter swept over one value: selected, like a fixed one
                spec["sel"] = {**study.single_dims, **(spec.get("sel") or {})}
            other = folded.setdefault(stem.casefold(), stem)
            if other == stem and stem in figures:
                raise ValueError(f"figure name {stem!r} of study {study.name!r} is also a figure of study "
                                 f"{figures[stem]['study']!r}; rename one of the studies")
            if other != stem:
                raise ValueError(f"figure name {stem!r} of study {study.name!r} and figure {other!r} of study "
                                 f"{figures[other]['study']!r} differ only in case: on a case-insensitive file "
                                 f"system (macOS, Windows) results/figures/{stem}.png and "
                                 f"results/figures/{other}.png are one file; rename one of the studies")
            figures[stem] = {"study": study.name, **spec}
    return figures
