"""The default study end to end through Snakemake, against many small jobs.

Run by hand:  .venv/bin/python benchmarks/bench_pipeline.py [--quick]

Each configuration runs in a fresh temporary directory with this checkout's
Snakefile and the workflow profile (2 cores):

1. the default study (config/config.yaml + config/sweeps/*.yaml), chunk_size as
   configured: every figure of chapters 2 and 4, the K* sweep and the T x sigma0 map;
2. the same again: a rerun with nothing to do;
3. the baseline: the same inflation studies with chunk_size = 50 (many small jobs),
   and the default jobs sized by their cost (``job_seconds`` of config/config.yaml) on the
   same inflation studies side by side, to show what batching saves.

--quick runs only the inflation part (3). Wall and CPU (of snakemake and its jobs)
are printed; the machine may be shared with other work, so read them as noisy.
"""

from __future__ import annotations

import resource
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import yaml

REPO = Path(__file__).resolve().parents[1]


def run(workdir: Path, *args: str) -> tuple[float, float, str]:
    """Wall and CPU time (s) of one snakemake invocation, and its last line of output."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    proc = subprocess.run(
        [sys.executable, "-m", "snakemake", "--snakefile", str(REPO / "Snakefile"), "--directory", str(workdir),
         "--cores", "2", *args],
        capture_output=True, text=True,
    )
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if proc.returncode != 0:
        sys.exit(proc.stdout[-3000:] + proc.stderr[-3000:])
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu, (proc.stdout + proc.stderr).strip().splitlines()[-1]


def jobs(workdir: Path) -> int:
    out = subprocess.run(
        [sys.executable, "-m", "snakemake", "--snakefile", str(REPO / "Snakefile"), "--directory", str(workdir),
         "-n", "--quiet", "rules"], capture_output=True, text=True,
    ).stdout
    table = out.split("Job stats:", 1)[1]  # a dry run prints the table twice
    for line in table.splitlines():
        if line.startswith("total"):
            return int(line.split()[-1])
    raise RuntimeError(out)


def setup(workdir: Path, *, inflation_only: bool = False, chunk_size: int | None = None) -> None:
    shutil.copytree(REPO / "config", workdir / "config")
    if inflation_only or chunk_size:
        config = yaml.safe_load((workdir / "config" / "config.yaml").read_text())
        if inflation_only:
            config["studies"] = {n: s for n, s in config["studies"].items() if s["kind"] != "origami_cycle"}
            for f in (workdir / "config" / "sweeps").glob("*.yaml"):
                f.unlink()
        if chunk_size:
            config["chunk_size"] = chunk_size
        (workdir / "config" / "config.yaml").write_text(yaml.safe_dump(config, sort_keys=False))


def main() -> None:
    quick = "--quick" in sys.argv
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        if not quick:
            default = tmp / "default"
            setup(default)
            n = jobs(default)
            rows.append(("default study, full run", n, *run(default)[:2]))
            rows.append(("default study, rerun (nothing to do)", 0, *run(default)[:2]))
        seconds = yaml.safe_load((REPO / "config" / "config.yaml").read_text())["job_seconds"]
        for label, size in ((f"inflation studies, jobs of {seconds} s (default)", None),
                            ("inflation studies, chunk_size 50 (baseline)", 50)):
            work = tmp / f"inflation-{size}"
            setup(work, inflation_only=True, chunk_size=size)
            n = jobs(work)
            rows.append((label, n, *run(work)[:2]))
    print(f"{'configuration':45s} {'jobs':>5s} {'wall (s)':>9s} {'CPU (s)':>8s}")
    for label, n, wall, cpu in rows:
        print(f"{label:45s} {n:5d} {wall:9.1f} {cpu:8.1f}")


if __name__ == "__main__":
    main()
