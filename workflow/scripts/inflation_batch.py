"""Solve one batch of inflation points vectorised and store it (see lasmp.sweep)."""
import sys

from lasmp.store import write_atomic
from lasmp.sweep import run_job

sys.stderr = open(snakemake.log[0], "w", buffering=1)  # tracebacks go to the log
write_atomic(run_job(snakemake.params.spec), snakemake.output[0])
