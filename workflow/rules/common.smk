# Config validation and the plan: which studies, which jobs, which figures.
# Everything here runs before any job: a bad key or value stops the run with a
# message that names it (Snakemake's `validate` against workflow/schemas, then
# lasmp.sweep's checks of what a schema cannot say).
import glob
import re

import yaml
from snakemake.exceptions import WorkflowError
from snakemake.utils import validate

from lasmp.sweep import figure_specs, plan


validate(config, "../schemas/config.schema.yaml")


def load_sweeps(pattern):
    """Study name (the file's stem) -> validated study, for each file matching pattern."""
    sweeps = {}
    for path in sorted(glob.glob(pattern)):
        with open(path) as handle:
            study = yaml.safe_load(handle)
        try:
            validate(study, "../schemas/study.schema.yaml")
        except WorkflowError as error:
            raise WorkflowError(f"{path}: {error}") from None
        sweeps[Path(path).stem] = study
    return sweeps


try:
    STUDIES = plan(config, load_sweeps(config["sweeps"]))
    FIGURES = figure_specs(STUDIES)
except ValueError as error:
    raise WorkflowError(f"bad study config: {error}") from None

JOBS = {(job.study, job.name): job for study in STUDIES.values() for job in study.jobs}
FIGURES_BY_STUDY = {}
for _stem, _figure in FIGURES.items():
    FIGURES_BY_STUDY.setdefault(_figure["study"], []).append(_stem)


# Only planned studies match {study}: results/accuracy.h5 and the like stay other rules'.
wildcard_constraints:
    study="|".join(re.escape(name) for name in STUDIES) or "(?!)",
    job=r"[A-Za-z0-9][A-Za-z0-9_.+-]*",


def job_spec(wildcards):
    """The plan of one solver job (plain data, see lasmp.sweep)."""
    return JOBS[(wildcards.study, wildcards.job)].spec


def study_jobs(wildcards):
    """The per-job files of one study."""
    return [job.path for job in STUDIES[wildcards.study].jobs]


def study_plan(wildcards):
    """What the combiner needs: kind, dims with their values, config and scenes."""
    study = STUDIES[wildcards.study]
    return {
        "name": study.name,
        "kind": study.kind,
        "dims": study.dims,
        "fixed": study.fixed,
        "config": study.config,
        "scenes": study.scenes,
    }
