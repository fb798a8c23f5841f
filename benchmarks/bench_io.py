"""Writing and reading job files and stores: xarray's netcdf4 engine (netCDF-C) against h5netcdf, side by side.

Run by hand, after a run of the default study (``make run``):
``.venv/bin/python benchmarks/bench_io.py [--results results] [--repeat N]``

Each file of ``results/`` (every study's store ``<study>.h5`` and its job files ``<study>/jobs/*.h5``)
is, by each engine in turn, ``--repeat`` times (default 3, alternating):

* **written**: the file's Dataset, read whole, written again with the encoding lasmp wrote it with
  (its chunks, compression and Fletcher-32 checksums: ``lasmp.store.write_atomic`` and
  ``lasmp.streaming.write_store``), into a temporary folder;
* **read** whole as ``lasmp.store.open_store`` does (``open_dataset(...).load().drop_encoding()``).

Printed per kind of file (the origami job files, the other job files, the origami stores, the other
stores): the files, their variables, each engine's best milliseconds a file for each, and whether the
two engines agree: the Datasets read of every file identical (``xarray.Dataset.identical``), and the
files the two wrote read back identical, with the same storage encoding. h5netcdf is what lasmp wrote
and read with before ``lasmp.store.ENGINE`` (read whole since 63030c7, written since this benchmark).
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

sys.modules.setdefault("dask", None)  # (as a combine or draw job of a small study: read whole, no dask)

import xarray as xr  # noqa: E402

ENGINES = ("h5netcdf", "netcdf4")
#: the storage encodings lasmp writes (compared between the two engines' files)
STORAGE = ("chunksizes", "zlib", "complevel", "shuffle", "fletcher32", "dtype")


def read(path: Path, engine: str) -> xr.Dataset:
    with xr.open_dataset(path, engine=engine) as ds:
        return ds.load().drop_encoding()


def storage(path: Path) -> dict:
    """Each variable's storage encoding, as xarray reads it."""
    with xr.open_dataset(path, engine="netcdf4") as ds:
        return {name: {k: v.encoding.get(k) for k in STORAGE} for name, v in ds.variables.items()}


def write(ds: xr.Dataset, encoding: dict, path: Path, engine: str) -> None:
    ds.to_netcdf(path, engine=engine, encoding=encoding)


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
    data = {f: read(f, "netcdf4") for f in files}
    # what lasmp wrote: the on-disk storage of each variable (the in-memory dtype is xarray's own)
    encodings = {f: {name: {k: v for k, v in enc.items() if v is not None and k != "dtype"}
                     for name, enc in storage(f).items()} for f in files}
    reads = {(f, e): float("inf") for f in files for e in ENGINES}
    writes = dict(reads)
    with tempfile.TemporaryDirectory() as tmp:
        written = {(f, e): Path(tmp) / f"{i}-{e}.h5" for i, f in enumerate(files) for e in ENGINES}
        for _ in range(args.repeat):
            for engine in ENGINES:
                for f in files:
                    start = time.perf_counter()
                    write(data[f], encodings[f], written[f, engine], engine)
                    writes[f, engine] = min(writes[f, engine], time.perf_counter() - start)
                    start = time.perf_counter()
                    read(f, engine)
                    reads[f, engine] = min(reads[f, engine], time.perf_counter() - start)
        groups: dict[str, list[Path]] = {}
        for f in files:
            groups.setdefault(kind_of(f, results), []).append(f)
        print(f"{'files':18s} {'n':>4s} {'variables':>9s} | {'write ms: h5netcdf':>18s} {'netcdf4':>8s} {'speed-up':>9s} "
              f"| {'read ms: h5netcdf':>17s} {'netcdf4':>8s} {'speed-up':>9s} | same")
        for name, members in sorted(groups.items()):
            same_read = all(read(f, "h5netcdf").identical(read(f, "netcdf4")) for f in members)
            same_written = all(read(written[f, "h5netcdf"], "netcdf4").identical(read(written[f, "netcdf4"], "netcdf4"))
                               and storage(written[f, "h5netcdf"]) == storage(written[f, "netcdf4"]) for f in members)
            variables = sum(len(data[f].variables) for f in members) / len(members)
            w_old, w_new, r_old, r_new = (sum(table[f, e] for f in members) / len(members)
                                          for table in (writes, reads) for e in ENGINES)
            print(f"{name:18s} {len(members):4d} {variables:9.0f} | {1e3 * w_old:18.1f} {1e3 * w_new:8.1f} "
                  f"{w_old / w_new:8.1f}x | {1e3 * r_old:17.1f} {1e3 * r_new:8.1f} {r_old / r_new:8.1f}x | "
                  f"read {'identical' if same_read else 'DIFFERENT'}, written {'identical' if same_written else 'DIFFERENT'}")


if __name__ == "__main__":
    main()
