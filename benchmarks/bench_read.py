"""Reading job files and stores whole: xarray's netcdf4 engine (netCDF-C) against h5netcdf, side by side.

Run by hand, after a run of the default study (``make run``):
``.venv/bin/python benchmarks/bench_read.py [--results results] [--repeat N]``

Each file of ``results/`` (every study's store ``<study>.h5`` and its job files ``<study>/jobs/*.h5``)
is read whole as ``lasmp.store.open_store`` does (``open_dataset(...).load().drop_encoding()``), by
each engine in turn, ``--repeat`` times (default 3, alternating); printed per kind of file (the origami
job files, the other job files, the origami stores, the other stores): the files, their variables,
each engine's best milliseconds a file and whether the two Datasets of every file are identical
(``xarray.Dataset.identical``). h5netcdf is what lasmp read with before ``lasmp.store.READ_ENGINE``.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

sys.modules.setdefault("dask", None)  # (as a combine or draw job of a small study: read whole, no dask)

import xarray as xr  # noqa: E402

ENGINES = ("h5netcdf", "netcdf4")


def read(path: Path, engine: str) -> xr.Dataset:
    with xr.open_dataset(path, engine=engine) as ds:
        return ds.load().drop_encoding()


def kind_of(path: Path, results: Path) -> str:
    origami = "origami" in path.relative_to(results).parts[0] or "miura" in path.relative_to(results).parts[0]
    return f"{'origami' if origami else 'other'} {'job files' if 'jobs' in path.parts else 'stores'}"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--results", default="results", type=Path)
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()
    results = args.results
    files = sorted(results.glob("*.h5")) + sorted(results.glob("*/jobs/*.h5"))
    if not files:
        sys.exit(f"no .h5 files in {results}: run the default study first (make run)")
    best = {(f, e): float("inf") for f in files for e in ENGINES}
    for _ in range(args.repeat):
        for engine in ENGINES:
            for f in files:
                start = time.perf_counter()
                read(f, engine)
                best[f, engine] = min(best[f, engine], time.perf_counter() - start)
    groups: dict[str, list[Path]] = {}
    for f in files:
        groups.setdefault(kind_of(f, results), []).append(f)
    print(f"{'files':18s} {'n':>4s} {'variables':>9s} {'h5netcdf ms':>12s} {'netcdf4 ms':>11s} {'speed-up':>9s}  same")
    for name, members in sorted(groups.items()):
        pairs = [(read(f, "h5netcdf"), read(f, "netcdf4")) for f in members]
        same = all(a.identical(b) for a, b in pairs)
        variables = sum(len(b.variables) for _, b in pairs) / len(members)
        old = sum(best[f, "h5netcdf"] for f in members) / len(members)
        new = sum(best[f, "netcdf4"] for f in members) / len(members)
        print(f"{name:18s} {len(members):4d} {variables:9.0f} {1e3 * old:12.1f} {1e3 * new:11.1f} {old / new:8.1f}x  "
              f"{'identical' if same else 'DIFFERENT'}")


if __name__ == "__main__":
    main()
