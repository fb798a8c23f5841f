# Config validation and the plan: which studies, which jobs, which figures.
# Everything here runs before any job: a bad key or value stops the run with a message that
# names the file, the study and the key (Snakemake's `validate` of the config's own keys, then
# lasmp.pipeline: each study against the schema generated from lasmp's registries, then the
# study kind's checks of values and ranges).
import re
from pathlib import Path

from snakemake.exceptions import WorkflowError
from snakemake.persistence import FileBackupMixin, PersistenceBase
from snakemake.utils import validate

from lasmp.pipeline import figure_paths, keep_stores_by_link, load_run, rule_identifier, serialize_params_without_pandas


validate(config, "../schemas/config.schema.yaml")

try:
    RUN = load_run(config, config_files=workflow.configfiles)
except ValueError as error:
    raise WorkflowError(f"bad study config: {error}") from None

JOBS = RUN.jobs

# Snakemake copies an `update` output (a combine's store) whole before its job, to put it back if the
# job fails; the stores are only ever replaced by a rename, so a hard link keeps the old one as well,
# in no time and no space (lasmp.pipeline.keep_stores_by_link).
keep_stores_by_link(FileBackupMixin, [study.path for study in RUN.studies.values()])

# Snakemake imports pandas (0.35 s) to record params that are never pandas objects here: plain repr instead, the
# same text (lasmp.pipeline.serialize_params_without_pandas).
serialize_params_without_pandas(PersistenceBase)


# Only planned studies match {study}.
wildcard_constraints:
    study="|".join(re.escape(name) for name in RUN.studies) or "(?!)",
    job=r"[A-Za-z0-9][A-Za-z0-9_.+-]*",


def job_spec(wildcards):
    """The plan of one job (plain data, see lasmp.studies)."""
    return JOBS[(wildcards.study, wildcards.job)].spec


def study_priority(study):
    """Snakemake's priority of a study's jobs: its kind's (the longest work first, lasmp.studies)."""
    from lasmp.studies import kind

    return kind(RUN.studies[study].kind).priority


def combine_rule(study):
    """Name of the rule that combines ``study`` into its store (a rule name is an identifier; load_run
    refuses two studies whose names give the same one)."""
    return f"combine_{rule_identifier(study)}"


def draw_rule(study):
    """Name of the rule that draws ``study``'s figures and writes its exports from its store."""
    return f"draw_{rule_identifier(study)}"


def figure_files(study):
    """PNG and SVG of every figure of one study (GIF of an animated one), and its exports."""
    return [p for stem in RUN.figures_of(study) for p in figure_paths(stem, RUN.figures[stem])] + RUN.exports_of(
        study
    )


def report_caption(stem, animation=False):
    """Path of a figure's (or its animation's) caption file (reStructuredText) for `snakemake --report`.

    Written here, when the workflow is parsed, from the study kind's caption (lasmp.studies), into
    .snakemake/lasmp/captions/ (only when its text changed): Snakemake's report reads a caption
    from a file, one per output, and ours are known only once the studies are planned.
    """
    from lasmp.pipeline import write_caption

    spec = RUN.figures[stem]
    if animation:
        return write_caption(Path(".snakemake/lasmp/captions"), f"{stem}.animation", {**spec, **spec["animation"]})
    return write_caption(Path(".snakemake/lasmp/captions"), stem, spec)


def figure_outputs(study):
    """A study's figure files (PNG and GIF marked for the report with caption and category), then its exports."""
    out = []
    for stem in RUN.figures_of(study):
        spec = RUN.figures[stem]
        for path in figure_paths(stem, spec):
            if path.endswith((".png", ".gif")):
                path = report(path, caption=report_caption(stem, path.endswith(".gif")),
                              category=spec.get("category", "other"), subcategory=study)
            out.append(path)
    return out + RUN.exports_of(study)


def figure_params(study):
    """What the figure stage draws: each figure's spec with its files, each export's with its path."""
    figures = [{**RUN.figures[stem], "paths": figure_paths(stem, RUN.figures[stem])} for stem in RUN.figures_of(study)]
    return {"figures": figures, "exports": [{**RUN.exports[p], "path": p} for p in RUN.exports_of(study)]}


def print_summary():
    """The summary of every study whose store exists (lasmp.summary), to the run's output."""
    from lasmp import summary

    try:
        table = summary.run_summary(RUN)
    except ValueError as error:  # a store that cannot be read, named (lasmp.store.CorruptFiles)
        print(f"lasmp run summary: {error}")
        return
    if table:
        print(summary.format_table(table))
