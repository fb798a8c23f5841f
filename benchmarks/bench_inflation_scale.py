"""Temporary radius at scale: µs per point and peak memory at 1e4, 1e6 and 1e7 points.

Run by hand:  .venv/bin/python benchmarks/bench_inflation_scale.py [--sizes 1e4 1e6 1e7]
                  [--previous COMMIT] [--previous-max 1e6] [--geometry cylinder]

Every size is solved in a fresh interpreter (``temporary_radius_result`` on a T × R̄i/Ri sweep,
σ0 = 5000 1/m, rtol = 1e-10, the sweep of benchmarks/bench_inflation.py made denser), which
reports its CPU and wall time, ``resource.getrusage`` max RSS, its RSS before the call (imports
and inputs) and the result's own size, so the working set is peak − before − outputs.  The same
child runs on this checkout and on ``--previous`` (a commit, checked out in a temporary
``git worktree``; default: ``main``) up to ``--previous-max`` points (the unblocked solver needs
about 2 KB a point: 1e7 points would need 20 GB).  The naive loop (``quadrature="quad"``,
scipy.integrate.quad + scipy.optimize.brentq at their default tolerances, per point) is timed in
the same run on a subsample of the 1e4 sweep.

Timings are CPU time of the solving process (wall time beside it): the machine is shared, and
CPU time is less disturbed by other processes than wall time (not immune: they share the caches).
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

CHILD = r"""
import json, os, resource, sys, time
import numpy as np
from lasmp.inflation import temporary_radius_result
from lasmp.params.inflation import RBAR_RATIO

geometry, size, naive = sys.argv[1], int(float(sys.argv[2])), int(sys.argv[3])
n_T = int(round(size ** 0.5)) if size <= 10**6 else 1000
T = np.logspace(0, 4, n_T)[:, None]
Rbar_i = 0.03 * np.linspace(1.2, RBAR_RATIO[geometry] * 1.5, size // n_T)[None, :]
kw = dict(rtol=1e-10, sigma0=5000.0)
if naive:
    Tf, Rf = (a.ravel() for a in np.broadcast_arrays(T, Rbar_i))
    sub = np.random.default_rng(1).choice(Tf.size, naive, replace=False)
    temporary_radius_result(geometry, quadrature="quad", rtol=None, T=Tf[sub[:2]], Rbar_i=Rf[sub[:2]], sigma0=5000.0)
    c0, w0 = time.process_time(), time.perf_counter()
    temporary_radius_result(geometry, quadrature="quad", rtol=None, T=Tf[sub], Rbar_i=Rf[sub], sigma0=5000.0)
    print(json.dumps({"cpu": time.process_time() - c0, "wall": time.perf_counter() - w0, "points": naive}))
    sys.exit()
temporary_radius_result(geometry, T=T[:3], Rbar_i=Rbar_i[:, :3], **kw)  # imports and caches warm
before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024  # MB (Linux: KB)
repeats = 5 if size <= 10**4 else 1
cpus, walls = [], []
for _ in range(repeats):
    c0, w0 = time.process_time(), time.perf_counter()
    res = temporary_radius_result(geometry, T=T, Rbar_i=Rbar_i, **kw)
    cpus.append(time.process_time() - c0)
    walls.append(time.perf_counter() - w0)
    if repeats > 1:
        del res  # (the next call's outputs would be allocated beside this one's)
        res = None
cpu, wall = float(np.median(cpus)), float(np.median(walls))  # (the larger sizes run once: a median is fairer)
peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
if res is None:
    res = temporary_radius_result(geometry, T=T, Rbar_i=Rbar_i, **kw)
outputs = sum(np.asarray(getattr(res, n)).nbytes for n in ("x", "displacement", "status", "error", "nfev", "neval", "nit"))
print(json.dumps({"cpu": cpu, "cpu_min": min(cpus), "wall": wall, "points": int(res.x.size), "peak_MB": peak, "before_MB": before,
                  "outputs_MB": outputs / 2**20, "bad": int(np.sum(res.status != 0)), "nfev": float(res.nfev.mean())}))
"""


def child(src: Path, geometry: str, size: float, naive: int = 0) -> dict:
    env = dict(os.environ, PYTHONPATH=str(src))
    proc = subprocess.run([sys.executable, "-c", CHILD, geometry, str(size), str(naive)], env=env,
                          capture_output=True, text=True)
    if proc.returncode:
        return {"failed": proc.stderr.strip().splitlines()[-1] if proc.stderr.strip() else f"rc {proc.returncode}"}
    return json.loads(proc.stdout.strip().splitlines()[-1])


def previous_checkout(commit: str, folder: Path) -> Path:
    subprocess.run(["git", "-C", str(ROOT), "worktree", "add", "--detach", str(folder), commit], check=True,
                   capture_output=True)
    return folder


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", nargs="+", type=float, default=[1e4, 1e6, 1e7])
    parser.add_argument("--previous", default="main", help="commit to compare with ('' for none)")
    parser.add_argument("--previous-max", type=float, default=1e6)
    parser.add_argument("--geometry", default="cylinder")
    parser.add_argument("--naive", type=int, default=20, help="points of the naive loop")
    args = parser.parse_args()
    load = os.getloadavg()
    print(__doc__.split("\n\n")[0])
    print(f"load average (1, 5, 15 min): {load[0]:.2f} {load[1]:.2f} {load[2]:.2f}; {os.cpu_count()} CPUs; "
          f"geometry {args.geometry}")
    with tempfile.TemporaryDirectory(prefix="lasmp-prev-") as tmp:
        prev = previous_checkout(args.previous, Path(tmp) / "prev") if args.previous else None
        try:
            rows = []
            naive = child(ROOT / "src", args.geometry, 1e4, args.naive)
            for size in args.sizes:
                new = child(ROOT / "src", args.geometry, size)
                old = child(prev / "src", args.geometry, size) if prev and size <= args.previous_max else None
                rows.append((size, new, old))
        finally:
            if prev:
                subprocess.run(["git", "-C", str(ROOT), "worktree", "remove", "--force", str(prev)], capture_output=True)
    us_naive = 1e6 * naive["cpu"] / naive["points"] if "cpu" in naive else float("nan")
    base = rows[0][1]["cpu"] / rows[0][1]["points"] if "cpu" in rows[0][1] else float("nan")
    print(f"\n{'points':>9} {'µs/pt':>7} {'(wall)':>7} {'vs 1e4':>7} {'peak MB':>8} {'before':>7} {'outputs':>8} "
          f"{'working':>8} {'bad':>4} | {'previous µs/pt':>14} {'peak MB':>8} | {'speed-up vs prev':>16} "
          f"{'vs naive':>9}")
    for size, new, old in rows:
        if "failed" in new:
            print(f"{size:9.0e} failed: {new['failed']}")
            continue
        us = 1e6 * new["cpu"] / new["points"]
        working = new["peak_MB"] - new["before_MB"] - new["outputs_MB"]
        prev_txt = "-".rjust(14) + " " + "-".rjust(8) + " | " + "-".rjust(16)
        if old and "cpu" in old:
            us_old = 1e6 * old["cpu"] / old["points"]
            prev_txt = f"{us_old:14.2f} {old['peak_MB']:8.0f} | {us_old / us:15.2f}×"
        elif old:
            prev_txt = f"{'failed':>14} {'':8} | {'':16}"
        print(f"{new['points']:9d} {us:7.2f} {1e6 * new['wall'] / new['points']:7.2f} "
              f"{us / (1e6 * base):6.2f}× {new['peak_MB']:8.0f} {new['before_MB']:7.0f} {new['outputs_MB']:8.0f} "
              f"{working:8.0f} {new['bad']:4d} | {prev_txt} {us_naive / us:8.0f}×")
    print(f"\nnaive quad + brentq loop: {us_naive:.0f} µs a point (CPU, {args.naive} points of the 1e4 sweep)")
    first = rows[0][1]
    if "cpu_min" in first:
        print(f"{first['points']} points: best of 5 {1e6 * first['cpu_min'] / first['points']:.2f} µs a point")
    print(f"µs/pt: CPU time of the call / points (1e4: median of 5); peak MB: max RSS of the process; before: its "
          f"max RSS before the call; working = peak − before − outputs. Load average now: {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
