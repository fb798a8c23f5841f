"""Combining 10,000 job files: the stream's memory does not grow with the number of files.

The same 200,000-point grid study is cut into 100 and into 10,000 job files; each is combined
by :func:`lasmp.streaming.combine_grid` in its own process, whose peak RSS is read back. The
bound stated: 10,000 files cost at most 40 MB more than 100 files (the stream holds one job
file at a time; keeping the parts as Datasets, as a combine that opens them all would, costs
~50 kB a file, 500 MB here). Both stores must hold every value where it belongs.
"""

import json
import subprocess
import sys
import textwrap

import h5py
import numpy as np
import xarray as xr

from lasmp import store

DIMS = {"geometry": ["cylinder", "ball"], "model": ["general"], "T": np.geomspace(1.0, 1e6, 200).tolist(),
        "sigma0": np.geomspace(1.0, 1e5, 500).tolist()}
SHAPE = tuple(len(v) for v in DIMS.values())
TOTAL = int(np.prod(SHAPE))


def write_jobs(folder, n):
    """``n`` job files covering the grid: the first written as a job writes it (xarray), the others
    with h5py (the same datasets; the combine reads them with h5py), which is quicker to make."""
    folder.mkdir(parents=True)
    size = TOTAL // n
    grid = {d: np.asarray(v) for d, v in DIMS.items()}
    paths = []
    for k in range(n):
        idx = np.arange(k * size, (k + 1) * size)
        columns = {d: grid[d][i] for d, i in zip(DIMS, np.unravel_index(idx, SHAPE))}
        path = folder / f"{k:05d}.h5"
        if k == 0:
            ds = xr.Dataset({"ri_temp": ("point", 1e-3 * idx), "status": ("point", idx % 7)},
                            coords={"point": idx, **{d: ("point", v) for d, v in columns.items()}})
            store.write_atomic(store.label(ds), path)
        else:
            with h5py.File(path, "w") as f:
                f["point"], f["ri_temp"], f["status"] = idx, 1e-3 * idx, idx % 7
                for d, v in columns.items():
                    f[d] = v.astype(object).astype(h5py.string_dtype()) if v.dtype.kind == "U" else v
        paths.append(str(path))
    return paths


def combine_in_a_process(paths, out):
    plan = out.with_suffix(".json")
    plan.write_text(json.dumps({"paths": paths, "dims": DIMS}))
    code = textwrap.dedent(f"""
        import json, resource
        from lasmp import streaming
        from lasmp.streaming import combine_grid
        streaming.IN_MEMORY_BYTES = 0  # through the skeleton file, as a large study
        plan = json.loads(open({str(plan)!r}).read())
        combine_grid(plan["paths"], plan["dims"], {str(out)!r}, categories=("geometry", "model"))
        print(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss)
    """)
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=600, check=True)
    return int(proc.stdout.split()[-1]) / 1024  # MB


def test_combining_10000_job_files_streams_in_bounded_memory(tmp_path):
    peaks = {}
    for n in (100, 10_000):
        out = tmp_path / f"study_{n}.h5"
        peaks[n] = combine_in_a_process(write_jobs(tmp_path / f"jobs_{n}", n), out)
        with xr.open_dataset(out, engine="h5netcdf") as ds:
            assert ds["ri_temp"].dims == tuple(DIMS) and ds["ri_temp"].shape == SHAPE
            np.testing.assert_array_equal(ds["ri_temp"].values.ravel(), 1e-3 * np.arange(TOTAL))
            np.testing.assert_array_equal(ds["status"].values.ravel(), np.arange(TOTAL) % 7)
            assert ds["geometry"].values.tolist() == DIMS["geometry"]
            assert ds["ri_temp"].encoding["zlib"] and ds["ri_temp"].encoding["chunksizes"][0] == 1
    assert peaks[10_000] - peaks[100] < 40, peaks
