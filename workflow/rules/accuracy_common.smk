# Functions and tables of the work-precision study (accuracy.smk); Snakemake's lint wants
# functions apart from rules, and the Snakefile includes *common.smk files first.
from dataclasses import asdict

from lasmp.accuracy import PROBLEMS as ACCURACY_PROBLEMS


def accuracy_spec(wildcards):
    """What a problem's job measures (plain data: a change reruns the job)."""
    p = ACCURACY_PROBLEMS[wildcards.problem]
    return {**asdict(p), "tolerances": list(p.tolerances), "methods": list(p.methods)}


#: figure name -> (problem, error variable): every problem's error; for the inflation also
#: the error of the displacement ri - Ri
ACCURACY_FIGURES = {name: (name, "error") for name in ACCURACY_PROBLEMS} | {
    f"{name}_displacement": (name, "error_displacement")
    for name, p in ACCURACY_PROBLEMS.items()
    if p.solver == "inflation"
}
