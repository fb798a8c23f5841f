"""The default study end to end through Snakemake, against many small jobs.

Run by hand:  .venv/bin/python benchmarks/bench_pipeline.py [--quick] [--against REV]

Each configuration runs in a fresh temporary directory with this checkout's
Snakefile and the workflow profile (2 cores):

1. the default study (config/config.yaml + config/sweeps/*.yaml), chunk_size as
   configured: every figure of chapters 2 and 4, the K* sweep and the T x sigma0 map;
2. the same again: a rerun with nothing to do;
3. the baseline: the same inflation studies with chunk_size = 50 (many small jobs),
   and the default jobs sized by their cost (``job_seconds`` of config/config.yaml) on the
   same inflation studies side by side, to show what batching saves.

--quick runs only the inflation part (3). ``--against REV`` adds the default study fresh from
the git revision REV (its Snakefile and src/, exported with ``git archive``, run with this
.venv), alternating with this checkout's, twice each: the baseline side by side in the same run.
Wall and CPU (of snakemake and its jobs) are printed; the machine may be shared with other work,
so read them as noisy.
"""

from __future__ import annotations

import argparse

import os
import resource
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import yaml

REPO = Path(__file__).resolve().parents[1]


def snakemake(workdir: Path, *args: str, repo: Path = REPO) -> subprocess.CompletedProcess:
    """One snakemake invocation of ``repo``'s workflow in ``workdir``, with ``repo``'s lasmp (also in its jobs)."""
    return subprocess.run(
        [sys.executable, "-m", "snakemake", "--snakefile", str(repo / "Snakefile"), "--directory", str(workdir), *args],
        capture_output=True, text=True, env={**os.environ, "PYTHONPATH": str(repo / "src")},
    )


def run(workdir: Path, *args: str, repo: Path = REPO) -> tuple[float, float, str]:
    """Wall and CPU time (s) of one snakemake run of ``repo``'s workflow on 2 cores, and its last line of output."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    proc = snakemake(workdir, "--cores", "2", *args, repo=repo)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if proc.returncode != 0:
        sys.exit(proc.stdout[-3000:] + proc.stderr[-3000:])
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu, (proc.stdout + proc.stderr).strip().splitlines()[-1]


def jobs(workdir: Path, repo: Path = REPO) -> int:
    out = snakemake(workdir, "-n", "--quiet", "rules", repo=repo).stdout
    table = out.split("Job stats:", 1)[1]  # a dry run prints the table twice
    for line in table.splitlines():
        if line.startswith("total"):
            return int(line.split()[-1])
    raise RuntimeError(out)


def setup(workdir: Path, *, repo: Path = REPO, inflation_only: bool = False, chunk_size: int | None = None) -> None:
    """``repo``'s study config in ``workdir`` (each revision its own), optionally cut down or re-chunked."""
    shutil.copytree(repo / "config", workdir / "config")
    if inflation_only or chunk_size:
        config = yaml.safe_load((workdir / "config" / "config.yaml").read_text())
        if inflation_only:
            config["studies"] = {n: s for n, s in config["studies"].items() if s["kind"] != "origami_cycle"}
            for f in (workdir / "config" / "sweeps").glob("*.yaml"):
                f.unlink()
        if chunk_size:
            config["chunk_size"] = chunk_size
        (workdir / "config" / "config.yaml").write_text(yaml.safe_dump(config, sort_keys=False))


def export(rev: str, where: Path) -> Path:
    """The files of git revision ``rev`` of this repository, in ``where``."""
    where.mkdir()
    archive = subprocess.run(["git", "archive", rev], cwd=REPO, capture_output=True, check=True).stdout
    subprocess.run(["tar", "-x", "-C", str(where)], input=archive, check=True)
    return where


def compile_as_make_does(repo: Path) -> None:
    """Compile ``repo``'s lasmp bytecode if its Makefile does before a run (``compileall``): where
    PYTHONDONTWRITEBYTECODE is set, as on this project's machines, each side then runs as its ``make run``
    would (a revision before that Makefile rule compiled lasmp again in every process)."""
    if "compileall" in (repo / "Makefile").read_text():
        subprocess.run([sys.executable, "-m", "compileall", "-q", str(repo / "src")], check=True)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--quick", action="store_true", help="only the inflation part (3)")
    parser.add_argument("--against", metavar="REV", help="also the default study fresh from this git revision")
    args = parser.parse_args()
    quick, against = args.quick, args.against
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        compile_as_make_does(REPO)
        if against:
            base = export(against, tmp / "baseline")
            compile_as_make_does(base)
            for turn in (1, 2):
                for label, repo in ((f"default study at {against}", base), ("default study, this checkout", REPO)):
                    work = tmp / f"against-{turn}-{repo == REPO}"
                    setup(work, repo=repo)
                    rows.append((f"{label} (turn {turn})", jobs(work, repo), *run(work, repo=repo)[:2]))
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
    print(f"{'configuration':52s} {'jobs':>5s} {'wall (s)':>9s} {'CPU (s)':>8s}")
    for label, n, wall, cpu in rows:
        print(f"{label:52s} {n:5d} {wall:9.1f} {cpu:8.1f}")


if __name__ == "__main__":
    main()
