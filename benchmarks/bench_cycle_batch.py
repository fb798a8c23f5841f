"""The origami jobs of the default study: this checkout against a git revision, side by side.

Run by hand:  .venv/bin/python benchmarks/bench_cycle_batch.py [--against REV] [--repeat N] [--studies ...]

Every job of the default study's swept origami studies (``origami_T``: the four patterns over 11
irradiation times; ``origami_Kstar``: over 11 values of K*) is run by ``lasmp.studies.run_job`` in a
fresh process of each revision (REV's ``src/`` exported with ``git archive``, its bytecode compiled as
``make`` does), alternating, ``--repeat`` times each (default 2). Printed per job: its cycles and each
revision's best seconds (the solve only, not the imports), then the totals and whether the two
revisions' job datasets are identical (``xarray.Dataset.identical``). ``--against`` defaults to
10bfaaf, the commit before a job's cycles of one pattern shared their problem and first loading path
(:func:`lasmp.origami.cycle.shared_loading`).
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

from bench_pipeline import REPO, compile_as_make_does, export  # (benchmarks/ is the script's folder)

#: in the fresh process: run each job of the plan, keep the best time of each, write the last datasets
RUN_JOBS = """
import json, sys, time
import xarray as xr
from lasmp.studies import run_job
plan = json.loads(open(sys.argv[1]).read())
out = {}
for k, spec in enumerate(plan["jobs"]):
    start = time.perf_counter()
    ds = run_job(spec)
    out[k] = time.perf_counter() - start
    ds.to_netcdf(f"{plan['out']}/{k}.h5", engine="h5netcdf")
print(json.dumps(out))
"""


def planned_jobs(studies) -> list[dict]:
    """The specs of every job of ``studies`` in the default study's configuration (this checkout's plan)."""
    import yaml

    from lasmp.pipeline import load_run

    cwd = os.getcwd()
    os.chdir(REPO)
    try:
        run = load_run(yaml.safe_load((REPO / "config" / "config.yaml").read_text()),
                       config_files=[REPO / "config" / "config.yaml"])
    finally:
        os.chdir(cwd)
    return [{"study": s, "name": job.path.split("/")[-1], "spec": job.spec} for s in studies
            for job in run.studies[s].jobs]


def run_with(src: Path, jobs: list[dict], out: Path, work: Path) -> list[float]:
    """Seconds of each job solved by the lasmp of ``src`` in a fresh process; its datasets in ``out``."""
    out.mkdir(parents=True, exist_ok=True)
    plan = work / "plan.json"
    plan.write_text(json.dumps({"jobs": [j["spec"] for j in jobs], "out": str(out)}))
    proc = subprocess.run([sys.executable, "-c", RUN_JOBS, str(plan)], capture_output=True, text=True,
                          env={**os.environ, "PYTHONPATH": str(src), "OPENBLAS_NUM_THREADS": "1"})
    if proc.returncode != 0:
        sys.exit(proc.stderr[-3000:])
    times = json.loads(proc.stdout.splitlines()[-1])
    return [times[str(k)] for k in range(len(jobs))]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--against", default="10bfaaf", metavar="REV", help="the baseline revision (default 10bfaaf)")
    parser.add_argument("--repeat", type=int, default=2, help="runs of each revision, alternating (default 2)")
    parser.add_argument("--studies", nargs="+", default=["origami_T", "origami_Kstar"])
    args = parser.parse_args()
    import xarray as xr

    jobs = planned_jobs(args.studies)
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        base = export(args.against, work / "base")
        compile_as_make_does(base)
        compile_as_make_does(REPO)
        sides = {"this checkout": REPO / "src", args.against: base / "src"}
        outs = {name: work / f"out-{k}" for k, name in enumerate(sides)}
        best = {name: [float("inf")] * len(jobs) for name in sides}
        for _ in range(args.repeat):
            for name, src in sides.items():
                best[name] = [min(a, b) for a, b in zip(best[name], run_with(src, jobs, outs[name], work))]
        new, old = best["this checkout"], best[args.against]
        print(f"{'job':42s} {'cycles':>6s} {args.against + ' s':>12s} {'this s':>8s} {'speed-up':>9s}")
        for k, job in enumerate(jobs):
            print(f"{job['study'] + '/' + job['name']:42s} {len(job['spec']['cycles']):6d} {old[k]:12.2f} "
                  f"{new[k]:8.2f} {old[k] / new[k]:8.2f}x")
        a, b = outs.values()
        same = all(xr.open_dataset(a / f"{k}.h5", engine="h5netcdf").load().identical(
            xr.open_dataset(b / f"{k}.h5", engine="h5netcdf").load()) for k in range(len(jobs)))
        print(f"{'all':42s} {sum(len(j['spec']['cycles']) for j in jobs):6d} {sum(old):12.2f} {sum(new):8.2f} "
              f"{sum(old) / sum(new):8.2f}x; the job datasets are {'identical' if same else 'DIFFERENT'}")


if __name__ == "__main__":
    main()
