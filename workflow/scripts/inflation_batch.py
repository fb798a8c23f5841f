"""Solve one batch of inflation points vectorised and store it (see lasmp.sweep)."""
import sys

from lasmp.store import write_atomic
from lasmp.sweep import run_job

with open(snakemake.log[0], "w") as sys.stderr:
    write_atomic(run_job(snakemake.params.spec), snakemake.output[0])
