"""Planning cost: the size guard on a 1e7-point study, a 1e7-point plan, and `snakemake -n` start-up.

Run by hand: ``.venv/bin/python benchmarks/bench_plan.py [--baseline REV]``.

* a 1e7-point study under the default ``max_points`` is refused (time to the error);
* the same study with ``max_points`` raised is planned (time, jobs);
* ``snakemake -n`` on the default config: parse, validate and plan every study (median of
  5), for this checkout and — with ``--baseline REV`` (default 1c70d75, before the plug-in
  redesign) — for that commit in a temporary git worktree, side by side in the same run.
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))

BIG = {"kind": "temporary_radius", "geometry": ["cylinder", "ball"],
       "sweep": {"T": {"start": 1.0, "stop": 1e6, "num": 1000, "spacing": "log"},
                 "sigma0": {"start": 1e2, "stop": 1e5, "num": 5000, "spacing": "log"}}}


def timed(fn, repeats=3):
    best, out = float("inf"), None
    for _ in range(repeats):
        start = time.perf_counter()
        try:
            out = fn()
        except ValueError as error:
            out = error
        best = min(best, time.perf_counter() - start)
    return best, out


def dry_run(checkout: Path, repeats=5) -> float:
    env = {**os.environ, "PYTHONPATH": str(checkout / "src")}
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        subprocess.run([sys.executable, "-m", "snakemake", "-n", "--quiet", "--cores", "1"], cwd=checkout, env=env,
                       capture_output=True, check=True, timeout=300)
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--baseline", default="1c70d75", help="commit to compare `snakemake -n` with ('' = none)")
    args = parser.parse_args()
    from lasmp.pipeline import load_run

    print(f"load average: {os.getloadavg()[0]:.2f}")
    t, out = timed(lambda: load_run({"studies": {}}, {"big": ("big.yaml", BIG)}))
    print(f"1e7-point study, default max_points: refused in {t:.3f} s: {str(out)[:110]}...")
    t, run = timed(lambda: load_run({"studies": {}}, {"big": ("big.yaml", {**BIG, "max_points": 10**7,
                                                                             "chunk_size": 250_000})}))
    print(f"1e7-point study, max_points 1e7: planned in {t:.3f} s, {len(run.studies['big'].jobs)} jobs")
    print(f"snakemake -n, default config (median of 5): this checkout {dry_run(ROOT):.2f} s", end="")
    if args.baseline:
        with tempfile.TemporaryDirectory() as tmp:
            base = Path(tmp) / "baseline"
            subprocess.run(["git", "worktree", "add", "--detach", str(base), args.baseline], cwd=ROOT, check=True,
                           capture_output=True)
            try:
                print(f", {args.baseline} {dry_run(base):.2f} s")
            finally:
                subprocess.run(["git", "worktree", "remove", "--force", str(base)], cwd=ROOT, capture_output=True)
    else:
        print()
    print(f"load average: {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
