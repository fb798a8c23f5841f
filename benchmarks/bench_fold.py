"""FOLD exports of a swept origami study: this checkout against a git revision, side by side.

Run by hand:  .venv/bin/python benchmarks/bench_fold.py [--against REV] [--repeat N]

A study of the Kresling and Beelze patterns over 11 values of K* (22 cycles) is solved and combined
once, by this checkout, into a store in a temporary directory. Then each revision exports every cycle
as a FOLD file (``lasmp.studies.origami_cycle.write_fold``, as a draw job does) in a fresh process
with its own ``src/`` (REV's exported with ``git archive``), alternating, ``--repeat`` times each
(default 3). Printed: seconds per export of each revision, and whether the two revisions' files are
byte for byte the same. ``--against`` defaults to f820dc6, the commit before the exports took the
history's arrays out of xarray once and built a pattern's problem once per draw job.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
STUDY = {"kind": "origami_cycle", "patterns": ["kresling", "beelze"],
         "sweep": {"Kstar": {"start": 0.5, "stop": 8.0, "num": 11, "spacing": "log"}}}

EXPORT = """
import json, sys, time
from pathlib import Path
from lasmp import open_study
from lasmp.studies.origami_cycle import write_fold
plan = json.loads(Path(sys.argv[1]).read_text())
store = open_study(plan["store"], lazy=False)
selected = [(store.sel(e["sel"]).load(), e["spec"], Path(plan["out"]) / e["name"]) for e in plan["exports"]]
start = time.perf_counter()
for ds, spec, path in selected:
    write_fold(ds, spec, path)
print(time.perf_counter() - start)
"""


def make_store(work: Path) -> dict:
    """Solve and combine the study with this checkout; return the export plan (store, selections, specs)."""
    from lasmp.pipeline import load_run
    from lasmp.store import write_atomic
    from lasmp.studies import combine_study, run_job

    cwd = os.getcwd()
    os.chdir(work)  # the plan's paths (results/...) are relative
    try:
        run = load_run({"studies": {"fold_bench": STUDY}})
        study = run.studies["fold_bench"]
        for job in study.jobs:
            Path(job.path).parent.mkdir(parents=True, exist_ok=True)
            write_atomic(run_job(job.spec), job.path)
        combine_study(study.plan(), [job.path for job in study.jobs], study.path)
        exports = [{"sel": run.exports[p].get("sel") or {}, "spec": run.exports[p]["spec"], "name": Path(p).name}
                   for p in run.exports_of("fold_bench")]
        return {"store": str(work / study.path), "exports": exports}
    finally:
        os.chdir(cwd)


def export_with(src: Path, plan: dict, out: Path, work: Path) -> float:
    """Seconds to export every cycle of ``plan`` with the lasmp of ``src``, in a fresh process."""
    out.mkdir(parents=True, exist_ok=True)
    path = work / "plan.json"
    path.write_text(json.dumps({**plan, "out": str(out)}))
    proc = subprocess.run([sys.executable, "-c", EXPORT, str(path)], capture_output=True, text=True,
                          env={**os.environ, "PYTHONPATH": str(src)})
    if proc.returncode != 0:
        sys.exit(proc.stderr[-3000:])
    return float(proc.stdout.split()[-1])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--against", default="f820dc6", metavar="REV", help="the baseline revision (default f820dc6)")
    parser.add_argument("--repeat", type=int, default=3, help="runs of each revision, alternating (default 3)")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        t0 = time.perf_counter()
        plan = make_store(work)
        print(f"{len(plan['exports'])} cycles solved and combined in {time.perf_counter() - t0:.1f} s")
        base = work / "base"
        base.mkdir()
        archive = subprocess.run(["git", "archive", args.against, "src"], cwd=REPO, capture_output=True,
                                 check=True).stdout
        subprocess.run(["tar", "-x", "-C", str(base)], input=archive, check=True)
        sides = {"this checkout": REPO / "src", args.against: base / "src"}
        outs = {name: work / f"out-{k}" for k, name in enumerate(sides)}  # each side's FOLD files
        times = {name: [] for name in sides}
        for _ in range(args.repeat):
            for name, src in sides.items():
                times[name].append(export_with(src, plan, outs[name], work))
        n = len(plan["exports"])
        print(f"{'revision':16s} {'s per export (each run)':40s} best")
        for name, ts in times.items():
            print(f"{name:16s} {' '.join(f'{t / n:.4f}' for t in ts):40s} {min(ts) / n:.4f}")
        a, b = outs.values()
        same = all((a / f.name).read_bytes() == f.read_bytes() for f in b.iterdir())
        print(f"speed-up (best against best): {min(times[args.against]) / min(times['this checkout']):.2f}x; "
              f"the files are {'byte for byte the same' if same else 'DIFFERENT'}")


if __name__ == "__main__":
    main()
