"""lasmp.summary counts every solve a store records: status, and status_<name> of further solves."""

import numpy as np
import xarray as xr

from lasmp import summary
from lasmp.sweep import Study


def test_every_status_variable_is_counted_with_its_messages(tmp_path):
    study = Study("c", "shape_memory_cycle", {}, {"T": [1.0, 2.0, 3.0]})
    (tmp_path / "results").mkdir()
    xr.Dataset({"ri_temp": ("T", [0.04, 0.05, 0.06]), "status": ("T", [0, -2, 0]),
                "status_rec": ("T", [0, 0, -3])}, coords={"T": [1.0, 2.0, 3.0]}).to_netcdf(
        tmp_path / "results" / "c.h5", engine="h5netcdf")
    entry = summary.study_summary(study, ["c"], tmp_path)
    assert entry["outcomes"] == 3 and entry["converged"] == 2
    assert entry["failed"] == {"-2": {"count": 1, "message": "maximum number of iterations reached"}}
    assert entry["status_rec"]["failed"] == {"-3": {"count": 1, "message": "non-finite value encountered"}}
    assert summary.failures(entry) == 2
    text = summary.format_table({"c": entry})
    assert "status -2: 1 x maximum number of iterations reached" in text
    assert "status_rec -3: 1 x non-finite value encountered" in text


def test_a_store_without_status_has_no_outcomes(tmp_path):
    study = Study("a", "alpha_profile", {}, {"depth": [0.0, 1.0]})
    (tmp_path / "results").mkdir()
    xr.Dataset({"alpha": ("depth", np.array([1.0, 0.5]))}, coords={"depth": [0.0, 1.0]}).to_netcdf(
        tmp_path / "results" / "a.h5", engine="h5netcdf")
    entry = summary.study_summary(study, [], tmp_path)
    assert entry["outcomes"] == 0 and "no solver status" in entry["note"] and summary.failures(entry) == 0


def test_a_study_with_fewer_solves_than_points_says_of_how_many():
    """A pressure path evaluates ΔP at 302 radii and solves the temporary radius twice: "2 of 2", not "2"."""
    entry = {"kind": "pressure_path", "points": 302, "outcomes": 2, "converged": 2, "failed": {}, "store": "s.h5",
             "figures": []}
    line = [ln for ln in summary.format_table({"p": entry}).splitlines() if ln.strip().startswith("p ")][0]
    assert "302" in line and "2 of 2" in line


def test_a_store_whose_status_cannot_be_read_is_named(tmp_path):
    import h5py
    import pytest

    from lasmp import store

    study = Study("c", "temporary_radius", {}, {"T": [1.0, 2.0, 3.0]})
    path = tmp_path / "results" / "c.h5"
    store.write_atomic(xr.Dataset({"status": ("T", [0, -2, 0])}, coords={"T": [1.0, 2.0, 3.0]}), path)
    with h5py.File(path, "r") as f:
        info = f["status"].id.get_chunk_info(0)
    data = bytearray(path.read_bytes())
    data[info.byte_offset + info.size // 2] ^= 0xFF  # fails its Fletcher-32 checksum
    path.write_bytes(bytes(data))
    # (read by netCDF-C, whose error for the chunk is "NetCDF: HDF error")
    with pytest.raises(store.CorruptFiles, match=rf"cannot be read: {path}: RuntimeError: NetCDF: HDF error\. The file "
                                                 "is damaged"):
        summary.study_summary(study, [], tmp_path)


def test_the_summary_reads_its_stores_without_xarray(tmp_path):
    # Snakemake prints it at the end of every run, in its own process: importing xarray (and pandas) there cost
    # more than reading the default study's 16 stores (0.34 s against 0.12 s)
    import subprocess
    import sys

    (tmp_path / "results").mkdir()
    xr.Dataset({"status": ("T", [0, -2, 0])}, coords={"T": [1.0, 2.0, 3.0]}).to_netcdf(
        tmp_path / "results" / "c.h5", engine="h5netcdf")
    code = ("import sys\nfrom lasmp import summary\nfrom lasmp.sweep import Study\n"
            f"entry = summary.study_summary(Study('c', 'temporary_radius', {{}}, {{'T': [1.0, 2.0, 3.0]}}), [], "
            f"{str(tmp_path)!r})\n"
            "print(entry['converged'], entry['outcomes'], 'xarray' in sys.modules, 'pandas' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.split()
    assert out == ["2", "3", "False", "False"]
