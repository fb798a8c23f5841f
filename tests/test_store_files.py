"""Files that are not what they should be: what ``lasmp.open_study`` makes of a missing file, one that
is no HDF5 file or no study store; a chunk damaged after it was written (every array carries a
Fletcher-32 checksum); a writer killed (SIGKILL) while it writes."""

import json
import signal
import subprocess
import sys

import h5py
import numpy as np
import pytest
import xarray as xr

import lasmp
from lasmp import store

SWEEP = {"T": [60.0, 600.0, 6000.0]}


def grid_store(path, *, drop=(), attrs=None, config=None):
    """A minimal temporary_radius store, as the combine writes one (variables ``drop``ped, attrs changed)."""
    n = len(SWEEP["T"])
    ds = xr.Dataset({"ri_temp": ("T", np.linspace(0.04, 0.05, n)), "status": ("T", np.zeros(n, int)),
                     "error": ("T", np.full(n, 1e-16)), "nfev": ("T", np.full(n, 7))}, coords=SWEEP,
                    attrs={**store.provenance(config or {"kind": "temporary_radius", "sweep": SWEEP}),
                           "study": json.dumps(path.stem), "kind": '"temporary_radius"', **(attrs or {})})
    return store.write_atomic(ds.drop_vars(list(drop)), path)


def damage(path, variable):
    """Flip a byte in the middle of the first stored chunk of ``variable`` (as a bad disk block would)."""
    with h5py.File(path, "r") as f:
        info = f[variable].id.get_chunk_info(0)
    data = bytearray(path.read_bytes())
    data[info.byte_offset + info.size // 2] ^= 0xFF
    path.write_bytes(bytes(data))


# -- open_study: what the file is, and what it lacks ---------------------------------------------------------
def test_a_missing_store_given_by_name_lists_the_stores_there(tmp_path):
    results = tmp_path / "results"
    results.mkdir()
    with pytest.raises(ValueError, match=r"no study store .*ri_vs_T\.h5.*: run the study first .*'[^']*results' "
                                         r"holds no store"):
        lasmp.open_study("ri_vs_T", results=results)
    grid_store(results / "ri_vs_sigma0.h5")
    grid_store(results / "alpha.h5")
    with pytest.raises(ValueError, match=r"no study store .*ri_vs_T\.h5.*the stores in '[^']*results': alpha, "
                                         r"ri_vs_sigma0$"):
        lasmp.open_study("ri_vs_T", results=results)
    with pytest.raises(ValueError, match=r"there is no folder '[^']*elsewhere'"):
        lasmp.open_study("ri_vs_T", results=tmp_path / "elsewhere")
    with pytest.raises(ValueError, match=r"no study store '[^']*nothing\.h5': run the study first"):
        lasmp.open_study(tmp_path / "nothing.h5")  # (a path, not a name: no listing)


def test_a_file_that_is_no_hdf5_file_is_named_as_such(tmp_path):
    path = tmp_path / "notes.h5"
    path.write_text("ri_temp,T\n0.04,60\n")
    with pytest.raises(ValueError, match=r"notes\.h5' is no HDF5 file \(it does not begin as one\)"):
        lasmp.open_study(path)


def test_a_truncated_store_is_named_with_what_to_do(tmp_path):
    good = grid_store(tmp_path / "good.h5")
    half = tmp_path / "half.h5"
    half.write_bytes(good.read_bytes()[:3000])
    with pytest.raises(ValueError, match=r"half\.h5' is not a complete study store \(a damaged or truncated HDF5 "
                                         r"file: .*\); delete it and rerun the study"):
        lasmp.open_study(half)


@pytest.mark.parametrize("change, words", [
    # the defect: any file with the version attribute passed for a store
    ({"attrs": store.provenance({})}, r"lacks the attribute\(s\) 'study', 'kind' \(every store the combine writes has "
                                      r"'lasmp_version', 'git_commit', 'config', 'scene', 'study', 'kind'\)"),
    ({"attrs": {"study": '"x"', "kind": '"temporary_radius"'}}, r"lacks the attribute\(s\) 'lasmp_version', "
                                                                r"'git_commit', 'config', 'scene'"),
    ({"attrs": {"job": "{}"}}, r"is a job file of a study \(results/<study>/jobs/\), not a study's store: open the "
                               r"study's store, results/<study>.h5"),
    ({"point": True}, r"is a job file of a study"),
    ({"kind": "no_such_kind"}, r"its kind 'no_such_kind' is none of the study kinds 'temporary_radius', "),
    ({"kind": "not json"}, r"its attribute 'kind' = 'not json' is not JSON text"),
    ({"drop": ("status", "nfev")}, r"is not a complete temporary_radius store: it lacks the variable\(s\) 'status', "
                                   r"'nfev' \(a temporary_radius store holds ri_temp, status, error, nfev\)"),
    ({"config": {"kind": "temporary_radius", "sweep": {"T": SWEEP["T"], "sigma0": [1.0]}}},
     r"lacks the dimension\(s\) 'sigma0' \(one per parameter its config sweeps\)"),
])
def test_an_hdf5_file_that_is_no_study_store_is_named_with_what_it_lacks(tmp_path, change, words):
    path = tmp_path / "grid.h5"
    if "attrs" in change and "job" not in change["attrs"]:
        ds = xr.Dataset({"ri_temp": ("T", [0.04, 0.05, 0.06])}, coords=SWEEP, attrs=change["attrs"])
        store.write_atomic(ds, path)
    elif "point" in change:  # a job file's layout: values over the flat grid index
        store.write_atomic(xr.Dataset({"ri_temp": ("point", [0.04])}, attrs=store.provenance({})), path)
    elif "kind" in change:
        text = change["kind"] if change["kind"] == "not json" else json.dumps(change["kind"])
        grid_store(path, attrs={"kind": text})
    else:
        grid_store(path, **change)
    with pytest.raises(ValueError, match=words) as info:
        lasmp.open_study(path)
    assert str(path) in str(info.value)


def test_a_work_precision_job_file_is_no_store_of_the_older_kind():
    """A work-precision store combined before the kinds wrote study/kind is still opened (test_store.py); a job
    file of the study has the same provenance, dimensions and variables, but one number of repeats."""
    ds = xr.Dataset({v: (("problem", "method", "tolerance"), np.ones((1, 1, 2))) for v in ("error", "time", "status")},
                    coords={"problem": ["p"], "method": ["m"], "tolerance": [1e-2, 1e-4]},
                    attrs={**store.provenance({"name": "p"}), "repeats": 3})
    with pytest.raises(ValueError, match=r"no lasmp study store: it lacks the attribute\(s\) 'study', 'kind'"):
        store.check_study_store(ds, "results/accuracy/jobs/p.h5")


# -- a chunk damaged after it was written ----------------------------------------------------------------------
def test_every_store_array_is_checksummed(tmp_path):
    from lasmp.streaming import write_store

    ds = xr.Dataset({"ri_temp": (("T", "sigma0"), np.ones((3, 4))), "status": (("T", "sigma0"), np.zeros((3, 4), int))},
                    coords={"T": [1.0, 2.0, 3.0], "sigma0": [1.0, 2.0, 3.0, 4.0]})
    for path in (store.write_atomic(ds, tmp_path / "job.h5"), write_store(ds, tmp_path / "store.h5")):
        with h5py.File(path, "r") as f:
            assert all(f[v].fletcher32 for v in ("ri_temp", "status", "T", "sigma0")), path


def test_a_damaged_chunk_is_found_and_named_where_lasmp_reads_it(tmp_path):
    """HDF5 verifies a chunk's checksum as it reads it, so a flipped byte is never read as a wrong number.
    Read lazily (dask, h5netcdf), the error is HDF5's own OSError, raised when the chunk is computed and naming
    no file (README, "Querying results"); read whole by lasmp (netCDF-C, whose error is "RuntimeError: NetCDF: HDF
    error"), the error names the file and what to do."""
    path = grid_store(tmp_path / "grid.h5")
    damage(path, "ri_temp")
    with lasmp.open_study(path) as ds:  # opens: the damage is in the data, read only when needed
        np.testing.assert_array_equal(ds["status"].values, 0)
        with pytest.raises(OSError):
            ds["ri_temp"].values
    with pytest.raises(store.CorruptFiles, match=r"1 file\(s\) cannot be read: [^:]*grid\.h5: RuntimeError: NetCDF: "
                                                 r"HDF error\. The file is damaged .*Fletcher-32.*: delete it and rerun "
                                                 r"the study"):
        lasmp.open_study(path, lazy=False)
    with pytest.raises(store.CorruptFiles, match=r"grid\.h5: RuntimeError: NetCDF: HDF error"):
        store.open_store(path)
    with pytest.raises(store.CorruptFiles, match=r"grid\.h5"):
        store.verify([path])


# -- a writer killed while it writes --------------------------------------------------------------------------
KILLED_WRITER = """
import os, signal, sys
import numpy as np, xarray as xr
from xarray.backends.netCDF4_ import NetCDF4DataStore
from lasmp import store

assert store.ENGINE == "netcdf4"  # (the writer whose close is replaced below)
where = sys.argv[2]
def kill(*args, **kwargs):
    os.kill(os.getpid(), signal.SIGKILL)
if where == "while writing":  # the file is open and partly written: its arrays not yet flushed
    NetCDF4DataStore.close = kill
else:  # the file is written and closed, not yet renamed
    store.os.replace = kill
store.write_atomic(xr.Dataset({"x": ("i", np.arange(1e5))}), sys.argv[1])
"""


@pytest.mark.parametrize("where, existing", [("while writing", False), ("before the rename", True)])
def test_a_writer_killed_leaves_no_file_or_the_old_one_whole(tmp_path, where, existing):
    """A job killed (SIGKILL: no exception handler runs) while it writes its file leaves the destination as it
    was, absent or the previous file: the file is written as <name>.tmp and renamed onto it (os.replace) only
    when complete."""
    path = tmp_path / "job.h5"
    old = xr.Dataset({"x": ("i", [1.0, 2.0])})
    if existing:
        store.write_atomic(old, path)
    proc = subprocess.run([sys.executable, "-c", KILLED_WRITER, str(path), where], capture_output=True, timeout=120)
    assert proc.returncode == -signal.SIGKILL, proc.stderr.decode()[-2000:]
    if existing:
        xr.testing.assert_identical(store.open_store(path), old)
    else:
        assert not path.exists()
    assert (tmp_path / "job.h5.tmp").exists()  # what a kill leaves: never mistaken for a result
    store.write_atomic(old, path)  # and the rerun writes over it
    assert sorted(p.name for p in tmp_path.iterdir()) == ["job.h5"]



def test_a_store_is_written_with_a_small_chunk_cache_and_the_process_setting_is_put_back(tmp_path, monkeypatch):
    """netCDF-C's default chunk cache is 64 MiB a variable; a store is written with a few stored chunks'
    worth (lasmp.streaming.WRITE_CHUNK_CACHE), and the process's own setting is as it was afterwards,
    after an error too."""
    from contextlib import contextmanager

    import netCDF4

    from lasmp import streaming

    before = netCDF4.get_chunk_cache()
    with streaming.chunk_cache(streaming.WRITE_CHUNK_CACHE):
        assert netCDF4.get_chunk_cache() == (streaming.WRITE_CHUNK_CACHE, *before[1:])
    assert netCDF4.get_chunk_cache() == before and streaming.WRITE_CHUNK_CACHE < before[0]
    with pytest.raises(RuntimeError), streaming.chunk_cache(1 << 20):
        raise RuntimeError("inside")
    assert netCDF4.get_chunk_cache() == before
    seen = []
    real = streaming.chunk_cache

    @contextmanager
    def recording(size):
        with real(size):
            seen.append(netCDF4.get_chunk_cache()[0])
            yield

    monkeypatch.setattr(streaming, "chunk_cache", recording)
    ds = xr.Dataset({"ri_temp": (("T", "sigma0"), np.ones((30, 40)))}, coords={"T": np.arange(30.0),
                                                                                "sigma0": np.arange(40.0)})
    streaming.write_store(ds, tmp_path / "store.h5")
    assert seen == [streaming.WRITE_CHUNK_CACHE] and netCDF4.get_chunk_cache() == before
    xr.testing.assert_identical(xr.open_dataset(tmp_path / "store.h5", engine="netcdf4").load(), ds)
