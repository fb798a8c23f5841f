"""Start-up cost of the pipeline: what Snakemake's parse and each job import, against importing everything.

Run by hand:  .venv/bin/python benchmarks/bench_startup.py [--repeats 5]

Every Snakemake job is a fresh Python process, so what it imports before its first point is paid
once per job (issue: "no heavy imports at Snakefile parse or job start that the job does not
need; measure them"). Each row is a fresh interpreter (the minimum wall time of ``--repeats``
runs, so other work on the machine inflates it less) and lists which of the heavy packages it
loaded:

* ``plan`` — what the Snakefile imports to plan a run (``lasmp.pipeline``) and the plan itself;
* ``job start`` — what ``workflow/scripts/job.py`` imports before it solves (``lasmp.studies``);
* ``job: <kind>`` — job start plus one small job of that kind run to the end and its file written
  (its solver's imports, a first solve, the write), for the kinds of the default study; beside each,
  the baseline: the same job as it ran before (its Dataset made by xarray, written by h5netcdf);
* baseline ``everything`` — the same interpreter importing every lasmp subpackage eagerly (the
  solvers, the plots with matplotlib, mpmath), i.e. what a job would pay if lasmp's ``__init__``
  imported its submodules or the job script imported the whole package.

Measured (2026-12-17, evening, load 0.26, minimum of 3): a first grid job 0.32–0.52 s by kind (no scipy
either: the root search's logistic maps are written out, where scipy.special cost 0.2 s); job start
0.23 s; plan 0.69 s; the origami row is now a job of four cheap patterns (3.47 s; 3.08 s the same
job made by xarray and written by h5netcdf). Earlier that day (load 0.3, minimum of 3): empty interpreter 0.04 s; job start 0.23 s (no
xarray: a grid kind's job is a ``lasmp.jobfile.PointTable``, written by netCDF4 directly); a first
grid job (inflation, strip) run and written 0.44–0.81 s by kind against 1.01–1.52 s before (xarray and
pandas imported, the file written by h5netcdf); an origami job 1.51 against 2.09 s (it still makes
a Dataset; netCDF-C writes it); importing everything 1.50 s. Earlier (2026-12-16): hiding dask from
xarray took a first job from 0.84–1.21 s to 0.52–0.79 s (``xarray.namedarray.pycompat`` imports
dask.array, and scipy.sparse with it, to probe arrays); before this round's start-up work a first
job took 1.2–1.7 s (scipy.optimize and scipy.integrate at ``import lasmp.inflation``, and dask).
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
HEAVY = ("scipy", "xarray", "h5py", "h5netcdf", "netCDF4", "dask", "matplotlib", "mpmath", "pandas", "yaml", "lasmp.origami",
         "lasmp.inflation", "lasmp.strip", "lasmp.plots")

#: one small job per kind of the default study (the job's spec as the plan writes it)
PLAN = """
import yaml
from lasmp.pipeline import load_run
run = load_run(yaml.safe_load(open({config!r})))
"""
#: job.py's start: dask hidden from xarray, then its imports
JOB_START = ("import sys, tempfile\nsys.modules.setdefault('dask', None)  # as workflow/scripts/job.py\n"
             "from lasmp.studies import describe_job, job_outcome, solve_job, write_job\n")
#: a job run to the end as job.py runs it: solved and its file written
JOB_RUN = "result = solve_job({spec!r})\njob_outcome(result)\nwrite_job(result, tempfile.mktemp(suffix='.h5'))\n"
#: the baseline side by side: as a job ran before 2026-12-17 (dask hidden too): its Dataset made by
#: xarray and written by h5netcdf
BEFORE = ("import sys, tempfile\nsys.modules.setdefault('dask', None)\n"
          "from lasmp.store import checksummed\nfrom lasmp.studies import job_outcome, run_job\n"
          "ds = run_job({spec!r})\njob_outcome(ds)\n"
          "ds.to_netcdf(tempfile.mktemp(suffix='.h5'), engine='h5netcdf', encoding=checksummed(ds))\n")
EVERYTHING = ("import lasmp.inflation, lasmp.origami, lasmp.strip, lasmp.plots, lasmp.reference, lasmp.studies, "
              "lasmp.store, lasmp.streaming\nimport lasmp.origami.fold\n")


def first_jobs(config: Path) -> dict[str, dict]:
    """The first planned job of each study kind of the default study (its spec)."""
    import yaml

    from lasmp.pipeline import load_run

    run = load_run(yaml.safe_load(config.read_text()))
    out = {}
    for name in run.default_studies():
        for job in run.studies[name].jobs:
            out.setdefault(job.spec["kind"], job.spec)
            break
    return out


def fresh(code: str, repeats: int) -> tuple[float, list[str]]:
    """Minimum wall time (s) of ``code`` in a fresh interpreter, and the heavy packages it loaded."""
    probe = code + f"\nimport sys, json\nprint(json.dumps([m for m in {HEAVY!r} if sys.modules.get(m) is not None]))\n"
    best, loaded = float("inf"), []
    for _ in range(repeats):
        start = time.perf_counter()
        proc = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, cwd=ROOT)
        best = min(best, time.perf_counter() - start)
        if proc.returncode:
            raise RuntimeError(proc.stderr[-2000:])
        loaded = json.loads(proc.stdout.strip().splitlines()[-1])
    return best, loaded


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()
    config = ROOT / "config" / "config.yaml"
    rows = [("python (empty interpreter)", "pass\n"), ("plan (Snakefile's imports + plan)", PLAN.format(config=str(config))),
            ("job start (job.py's imports)", JOB_START)]
    for kind, spec in first_jobs(config).items():
        rows.append((f"job: {kind} (first job, run and written)", JOB_START + JOB_RUN.format(spec=spec)))
        rows.append(("  before: a Dataset, written by h5netcdf", BEFORE.format(spec=spec)))
    rows.append(("baseline: everything imported", EVERYTHING))
    print(f"fresh interpreters, minimum of {args.repeats} runs each; load {open('/proc/loadavg').read().split()[0]}")
    print(f"{'what':48s} {'wall s':>7s}  heavy packages loaded")
    for label, code in rows:
        wall, loaded = fresh(code, args.repeats)
        print(f"{label:48s} {wall:7.2f}  {', '.join(loaded) or '-'}")


if __name__ == "__main__":
    main()
