"""Run one job of any study kind and store it (lasmp.studies.solve_job, write_job; written atomically).

The log says what the job solves, how long it took and how its solves ended; the same line
goes to the run's output, so a point or cycle that did not converge is seen as it happens.
"""
import importlib
import logging
import os
import sys
import time

# A solve job computes and writes NumPy arrays, never a dask array: hide dask from xarray, which
# would otherwise import dask.array (with scipy.sparse: 0.4 s of each job's start-up) only to check
# whether an array is one (xarray.namedarray.pycompat; a module set to None counts as not
# installed). Before xarray is imported; benchmarks/bench_startup.py measures it.
sys.modules.setdefault("dask", None)
sys.stderr = open(snakemake.log[0], "w", buffering=1)  # tracebacks go to the log (an import's too)

# A grid kind's job (inflation, strip) is solved and written without xarray at all (lasmp.jobfile: xarray
# and pandas cost such a job about 0.7 s to import); the other kinds' return a Dataset, written by xarray.
from lasmp.gcfreeze import frozen_imports  # noqa: E402

with frozen_imports():  # the imports kept out of the collector's way while the job works
    from lasmp.studies import describe_job, job_outcome, kind, solve_job, write_job  # noqa: E402

    for module in kind(snakemake.params.spec["kind"]).run_imports:
        importlib.import_module(module)

logging.basicConfig(stream=sys.stderr, level=logging.INFO, format="%(asctime)s %(name)s: %(message)s")
# Snakemake bounds BLAS/OpenMP threads by the rule's threads; the log shows it.
print(f"threads={snakemake.threads} OMP_NUM_THREADS={os.environ.get('OMP_NUM_THREADS')} "
      f"OPENBLAS_NUM_THREADS={os.environ.get('OPENBLAS_NUM_THREADS')}", file=sys.stderr)
spec = snakemake.params.spec
label = f"[{snakemake.wildcards.study} {snakemake.wildcards.job}]"
print(f"{label} {describe_job(spec)}", file=sys.stderr)
start = time.perf_counter()
result = solve_job(spec)
line = f"{label} {job_outcome(result)} in {time.perf_counter() - start:.2f} s"
print(line, file=sys.stderr)
print(line, file=sys.__stderr__)
write_job(result, snakemake.output[0])
