"""Combine a study's per-job files into results/<study>.h5 (lasmp.studies.combine_study)."""
import sys

from lasmp.store import write_atomic
from lasmp.studies import combine_study

sys.stderr = open(snakemake.log[0], "w", buffering=1)  # tracebacks go to the log
write_atomic(combine_study(snakemake.params.plan, snakemake.input), snakemake.output[0])
