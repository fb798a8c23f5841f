# Config validation and the plan: which studies, which jobs, which figures.
# Everything here runs before any job: a bad key or value stops the run with a message that
# names the file, the study and the key (Snakemake's `validate` of the config's own keys, then
# lasmp.pipeline: each study against the schema generated from lasmp's registries, then the
# study kind's checks of values and ranges).
import re
from pathlib import Path

from snakemake.exceptions import WorkflowError
from snakemake.utils import validate

from lasmp.pipeline import load_run


validate(config, "../schemas/config.schema.yaml")

try:
    RUN = load_run(config)
except ValueError as error:
    raise WorkflowError(f"bad study config: {error}") from None

JOBS = RUN.jobs


# Only planned studies match {study}.
wildcard_constraints:
    study="|".join(re.escape(name) for name in RUN.studies) or "(?!)",
    job=r"[A-Za-z0-9][A-Za-z0-9_.+-]*",


def job_spec(wildcards):
    """The plan of one job (plain data, see lasmp.studies)."""
    return JOBS[(wildcards.study, wildcards.job)].spec


def study_jobs(wildcards):
    """The per-job files of one study."""
    return [job.path for job in RUN.studies[wildcards.study].jobs]


def study_plan(wildcards):
    """What the combiner needs: kind, dims with their values, config and scenes."""
    return RUN.studies[wildcards.study].plan()


def figure_files(study):
    """PNG and SVG of every figure of one study."""
    return [f"results/figures/{stem}.{ext}" for stem in RUN.figures_of(study) for ext in ("png", "svg")]


def report_caption(stem):
    """Path of a figure's caption file (reStructuredText) for `snakemake --report`.

    Written here, when the workflow is parsed, from the study kind's caption (lasmp.studies), into
    .snakemake/lasmp/captions/ (only when its text changed): Snakemake's report reads a caption
    from a file, one per output, and ours are known only once the studies are planned.
    """
    from lasmp.pipeline import write_caption

    return write_caption(Path(".snakemake/lasmp/captions"), stem, RUN.figures[stem])


def figure_outputs(study):
    """A study's figure files, each marked for the report with its caption and category."""
    out = []
    for stem in RUN.figures_of(study):
        spec = RUN.figures[stem]
        for ext in ("png", "svg"):
            path = f"results/figures/{stem}.{ext}"
            out.append(report(path, caption=report_caption(stem), category=spec.get("category", "other"),
                              subcategory=study) if ext == "png" else path)
    return out


def print_summary():
    """The summary of every study whose store exists (lasmp.summary), to the run's output."""
    from lasmp import summary

    table = summary.run_summary(RUN)
    if table:
        print(summary.format_table(table))
