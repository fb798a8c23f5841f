"""Solve one batch of inflation points vectorised and store it (see lasmp.sweep)."""
import os
import sys

from lasmp.store import write_atomic
from lasmp.sweep import run_job

sys.stderr = open(snakemake.log[0], "w", buffering=1)  # tracebacks go to the log
# Snakemake bounds BLAS/OpenMP threads by the rule's threads; the log shows it.
print(f"threads={snakemake.threads} OMP_NUM_THREADS={os.environ.get('OMP_NUM_THREADS')} "
      f"OPENBLAS_NUM_THREADS={os.environ.get('OPENBLAS_NUM_THREADS')}", file=sys.stderr)
write_atomic(run_job(snakemake.params.spec), snakemake.output[0])
