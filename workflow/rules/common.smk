# Config validation and the plan: which studies, which jobs, which figures.
# Everything here runs before any job: a bad key or value stops the run with a message that
# names the file, the study and the key (Snakemake's `validate` of the config's own keys, then
# lasmp.pipeline: each study against the schema generated from lasmp's registries, then the
# study kind's checks of values and ranges).
import re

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
