"""Draw jobs: the default study's figures drawn from its stores, this checkout against a revision, side by side.

Run by hand, after a run of the default study (``make run``):
``.venv/bin/python benchmarks/bench_draw.py --against REV [--results results] [--repeat N]``

For each study of the default run that has figures, what its draw job does (workflow/scripts/draw.py:
a fresh interpreter, dask hidden, ``lasmp.pipeline.draw_figures`` of its figures and exports from
``results/<study>.h5``, into a temporary folder) is run ``--repeat`` times (default 3) by this
checkout's ``src/`` and by REV's (exported with ``git archive``; the same .venv), alternating, each in
a fresh process. Printed per study: the best wall and CPU seconds of each (the process whole, its
imports included) and their ratio; then the totals. The machine may be shared: read the CPU times,
and compare only within one run.
"""

from __future__ import annotations

import argparse
import resource
import subprocess
import sys
import tarfile
import tempfile
import time
from pathlib import Path

import yaml

REPO = Path(__file__).resolve().parents[1]

#: one draw job, as workflow/scripts/draw.py runs it (argv: study, store, output folder)
DRAW = """
import sys
sys.modules.setdefault("dask", None)
from pathlib import Path
import yaml
try:  # the script's imports frozen out of the collector's way (a revision before lasmp.gcfreeze: not)
    from lasmp.gcfreeze import frozen_imports
except ImportError:
    from contextlib import nullcontext as frozen_imports
with frozen_imports():  # (in the job, the params are unpickled before the script's imports)
    import netCDF4
    import lasmp.plots
    from lasmp.pipeline import draw_figures, figure_paths, load_run
    study, store, out = sys.argv[1], sys.argv[2], Path(sys.argv[3])
    run = load_run(yaml.safe_load(open("config/config.yaml")), config_files=["config/config.yaml"])
    figures = [{**run.figures[s], "paths": [str(out / p) for p in figure_paths(s, run.figures[s])]}
               for s in run.figures_of(study)]
    exports = [{**run.exports[p], "path": str(out / p)} for p in run.exports_of(study)]
for path in [p for f in figures for p in f["paths"]] + [e["path"] for e in exports]:
    Path(path).parent.mkdir(parents=True, exist_ok=True)
draw_figures(store, figures, exports, in_memory=True)
"""


def export(rev: str, into: Path) -> Path:
    """``src/`` and ``config/`` of git revision ``rev`` below ``into``."""
    archive = into / "rev.tar"
    subprocess.run(["git", "-C", str(REPO), "archive", "-o", str(archive), rev, "src", "config"], check=True)
    with tarfile.open(archive) as tar:
        tar.extractall(into / "rev", filter="data")
    return into / "rev"


def draw(tree: Path, study: str, store: Path, out: Path) -> tuple[float, float]:
    """Wall and CPU seconds of one draw job run by the lasmp of ``tree``."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    subprocess.run([sys.executable, "-c", DRAW, study, str(store), str(out)], cwd=tree, check=True,
                   env={"PYTHONPATH": str(tree / "src"), "PATH": "/usr/bin:/bin", "MPLBACKEND": "Agg"})
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return wall, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--against", required=True, help="the baseline git revision")
    parser.add_argument("--results", default=REPO / "results", type=Path)
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()
    sys.path.insert(0, str(REPO / "src"))
    from lasmp.pipeline import load_run

    run = load_run(yaml.safe_load((REPO / "config" / "config.yaml").read_text()),
                   config_files=[str(REPO / "config" / "config.yaml")])
    studies = [s for s in run.default_studies() if run.figures_of(s) and (args.results / f"{s}.h5").exists()]
    if not studies:
        sys.exit(f"no store with figures in {args.results}: run the default study first (make run)")
    best = {}
    with tempfile.TemporaryDirectory() as tmp:
        trees = {"this": REPO, args.against: export(args.against, Path(tmp))}
        for _ in range(args.repeat):
            for study in studies:
                for name, tree in trees.items():
                    wall, cpu = draw(tree, study, (args.results / f"{study}.h5").resolve(), Path(tmp) / name)
                    old = best.get((study, name), (float("inf"), float("inf")))
                    best[study, name] = (min(old[0], wall), min(old[1], cpu))
    print(f"draw jobs, best of {args.repeat} (seconds; the process whole, imports included)")
    print(f"{'study':22s} {'this wall':>10s} {'cpu':>6s} | {args.against[:10] + ' wall':>16s} {'cpu':>6s} | cpu ratio")
    totals = {name: [0.0, 0.0] for name in trees}
    for study in studies:
        row = {name: best[study, name] for name in trees}
        for name in trees:
            totals[name][0] += row[name][0]
            totals[name][1] += row[name][1]
        this, base = row["this"], row[args.against]
        print(f"{study:22s} {this[0]:10.2f} {this[1]:6.2f} | {base[0]:16.2f} {base[1]:6.2f} | {this[1] / base[1]:9.2f}")
    this, base = totals["this"], totals[args.against]
    print(f"{'total':22s} {this[0]:10.2f} {this[1]:6.2f} | {base[0]:16.2f} {base[1]:6.2f} | {this[1] / base[1]:9.2f}")


if __name__ == "__main__":
    main()
