"""Run one job of any study kind and store it (lasmp.studies.run_job; written atomically)."""
import os
import sys

from lasmp.store import write_atomic
from lasmp.studies import run_job

sys.stderr = open(snakemake.log[0], "w", buffering=1)  # tracebacks go to the log
# Snakemake bounds BLAS/OpenMP threads by the rule's threads; the log shows it.
print(f"threads={snakemake.threads} OMP_NUM_THREADS={os.environ.get('OMP_NUM_THREADS')} "
      f"OPENBLAS_NUM_THREADS={os.environ.get('OPENBLAS_NUM_THREADS')}", file=sys.stderr)
write_atomic(run_job(snakemake.params.spec), snakemake.output[0])
