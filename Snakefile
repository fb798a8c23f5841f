# lasmp pipeline: sweep configs -> solver jobs -> one labelled HDF5 store per study -> figures.
# The flow, the study kinds and the data conventions: docs/architecture.md. Run
# `snakemake --cores 2` (the workflow profile profiles/default is picked up automatically) or
# `make run`; `snakemake --cores 2 <study>` computes one study (e.g. `accuracy`).
from snakemake.utils import min_version

min_version("9.0")


configfile: "config/config.yaml"


# Validation and the plan of every study (functions and tables the rules use).
include: "workflow/rules/common.smk"
# The steps, the same for every study kind: solve a job; combine a study and draw it.
include: "workflow/rules/studies.smk"
include: "workflow/rules/summary.smk"


# `snakemake --report results/report.html` (or `make report`): every figure with its caption,
# in categories, and the run's summary.
report: "workflow/report/workflow.rst"


localrules:
    all,


rule all:
    default_target: True
    input:
        [RUN.studies[name].path for name in RUN.default_studies()],
        [figure_files(name) for name in RUN.default_studies()],
        "results/summary.json",


# Everything the parse made (Snakemake's modules, the plan of every study, the rules) lives as long
# as this process: frozen out of the cyclic collector's full collections, which building the DAG
# and scheduling the jobs would otherwise repeat over all of it (lasmp/gcfreeze.py; the no-op
# rerun measured 1.50-1.83 s against 1.70-2.06 s, alternating).
import gc

gc.freeze()
