# lasmp pipeline: sweep configs -> solver jobs -> one labelled HDF5 store per study -> figures.
# Layout and data conventions: DESIGN.md sections 1 and 3. Run `snakemake --cores 2` (the
# workflow profile profiles/default is picked up automatically) or `make run`.
from pathlib import Path

from snakemake.utils import min_version

min_version("9.0")


configfile: "config/config.yaml"


# Validation, the plan of every study and the lookups the rules use.
include: "workflow/rules/common.smk"


# Every other rule file (accuracy.smk, and any added later), helpers first: a file named
# *common.smk holds functions (Snakemake's lint wants them apart from rules) that the
# other files' rules use.
_RULES = sorted(Path(workflow.basedir, "workflow", "rules").glob("*.smk"))
for _rules in sorted(_RULES, key=lambda path: (not path.name.endswith("common.smk"), path.name)):
    if _rules.name != "common.smk":

        include: str(_rules)


localrules:
    all,


rule all:
    default_target: True
    input:
        [study.path for study in STUDIES.values()],
        expand("results/figures/{figure}.{ext}", figure=FIGURES, ext=("png", "svg")),
