"""A 10-million-point study end to end: plan, solve, combine, store size, open and slice.

Run by hand: ``.venv/bin/python benchmarks/bench_scale.py [--points 1e7] [--keep DIR]``.

The study: the temporary radius of the ball over T × σ0 (1,000 × points/2,000 values, both
log-spaced; two geometries... one geometry here, the ball), planned and run by the repository's
Snakefile in a temporary directory with ``--cores 2``. Reported, each with its wall time and
peak memory (max RSS, from Snakemake's ``benchmark:`` files for the jobs):

* planning (``snakemake -n``);
* solving (all jobs; the slowest job's peak memory);
* combining (streaming the job files into one chunked, compressed store);
* the store's size on disk;
* opening it with ``lasmp.open_study`` and selecting a 1-D slice (over T at one σ0), in a
  fresh process (its peak RSS).
"""

from __future__ import annotations

import argparse
import csv
import os
import subprocess
import sys
import tempfile
import textwrap
import time
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]


def snakemake(workdir, *args):
    start = time.perf_counter()
    proc = subprocess.run([sys.executable, "-m", "snakemake", "--snakefile", str(ROOT / "Snakefile"), "--directory",
                           str(workdir), *args], capture_output=True, text=True)
    if proc.returncode:
        raise RuntimeError(proc.stdout[-3000:] + proc.stderr[-3000:])
    return time.perf_counter() - start


def benchmarks(folder, name="*"):
    """The rows of the Snakemake benchmark files ``<name>.benchmark.tsv`` in ``folder``."""
    rows = []
    for path in sorted(Path(folder).glob(f"{name}.benchmark.tsv")):
        with open(path) as handle:
            rows.extend(csv.DictReader(handle, delimiter="\t"))
    return rows


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--points", type=float, default=1e7)
    parser.add_argument("--keep", help="run in this directory and keep it")
    args = parser.parse_args()
    n_sigma = int(args.points) // 1000
    study = {"kind": "temporary_radius", "geometry": "ball", "model": "general", "max_points": int(args.points),
             "sweep": {"T": {"start": 1.0, "stop": 1e6, "num": 1000, "spacing": "log"},
                       "sigma0": {"start": 1e2, "stop": 1e5, "num": n_sigma, "spacing": "log"}}}
    work = Path(args.keep) if args.keep else Path(tempfile.mkdtemp(prefix="lasmp-scale-"))
    (work / "config" / "sweeps").mkdir(parents=True, exist_ok=True)
    (work / "config" / "config.yaml").write_text(yaml.safe_dump({"threads": 1, "studies": {"big": study}}))
    print(f"load average {os.getloadavg()[0]:.2f}; {int(args.points):,} points; in {work}")
    t_plan = snakemake(work, "-n", "--quiet", "--cores", "1")
    print(f"plan (snakemake -n): {t_plan:.1f} s")
    t_run = snakemake(work, "--cores", "2", "--quiet")
    jobs = benchmarks(work / "logs" / "big" / "jobs")
    # (the study's combine and draw jobs each write one in logs/big/: <rule>.benchmark.tsv)
    (combine,) = benchmarks(work / "logs" / "big", "combine")
    solve_s = sum(float(r["s"]) for r in jobs)
    print(f"run (snakemake --cores 2, {len(jobs)} jobs): {t_run:.1f} s wall; solving {solve_s:.1f} s of job time "
          f"({solve_s / args.points * 1e6:.2f} µs a point on one core), job peak RSS "
          f"{max(float(r['max_rss']) for r in jobs):.0f} MB")
    print(f"combine: {float(combine['s']):.1f} s, peak RSS {float(combine['max_rss']):.0f} MB")
    for draw in benchmarks(work / "logs" / "big", "draw"):  # (the study's figure, a thinned map)
        print(f"draw: {float(draw['s']):.1f} s, peak RSS {float(draw['max_rss']):.0f} MB")
    store = work / "results" / "big.h5"
    print(f"store: {store.stat().st_size / 1e6:.1f} MB on disk ({store.stat().st_size / args.points:.1f} bytes a point)")
    code = textwrap.dedent(f"""
        import resource, time
        start = time.perf_counter()
        import lasmp
        ds = lasmp.open_study({str(store)!r})
        opened = time.perf_counter()
        line = ds["ri_temp"].sel(geometry="ball", model="general").isel(sigma0=ds.sizes["sigma0"] // 2).load()
        done = time.perf_counter()
        print(opened - start, done - opened, line.size, resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024)
    """)
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.split()
    print(f"open_study: {float(out[0]):.2f} s (import included); 1-D slice of {out[2]} values: {float(out[1]):.3f} s; "
          f"peak RSS {float(out[3]):.0f} MB")
    print(f"load average {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
