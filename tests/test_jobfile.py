"""lasmp.jobfile: a grid job's PointTable written without xarray is the very file xarray writes of its Dataset.

For the first job of every grid study of the shipped config (each inflation and strip kind) and a few
made tables: the two files compared through netCDF-C itself (global attributes, the variables in order,
each one's type, dimensions, filters, chunking, attributes in order and values) and through xarray (the
Datasets read back identical); and the job run and written so imports neither xarray nor pandas.
"""

import json
import subprocess
import sys
from pathlib import Path

import netCDF4
import numpy as np
import pytest
import yaml

from lasmp.jobfile import PointTable
from lasmp.pipeline import load_run
from lasmp.studies import solve_job, write_job

REPO = Path(__file__).resolve().parents[1]
RUN = load_run(yaml.safe_load((REPO / "config" / "config.yaml").read_text()))


def first_grid_jobs():
    """The first job's spec of each study whose kind returns a PointTable (by kind and study)."""
    from lasmp.studies import plan_study

    out = {}
    for name, study in RUN.studies.items():
        spec = study.jobs[0].spec
        if spec["kind"] not in ("origami_cycle", "work_precision"):
            out[f"{spec['kind']}:{name}"] = spec
    # the grid kind the config has no study of, over scenes of its own
    out["pressure_map:made"] = plan_study("pm", {
        "kind": "pressure_map", "geometry": ["cylinder", "ball"], "scene": ["general", "dim"],
        "scenes": {"dim": {"attenuation": "none"}},
        "sweep": {"ri": {"start": 0.03, "stop": 0.09, "num": 4}, "T": [60.0, 600.0]}}).jobs[0].spec
    assert {spec["kind"] for spec in out.values()} == {"alpha_profile", "pressure_path", "pressure_map", "temporary_radius",
                                                     "shape_memory_cycle", "strip_shape", "strip_cycle"}
    return out


GRID_JOBS = first_grid_jobs()


def describe(path) -> dict:
    """Everything netCDF-C reads of a file: global attributes, and per variable (in order) its type,
    dimensions, filters, chunking, attributes (in order) and values."""
    with netCDF4.Dataset(path) as f:
        f.set_auto_mask(False)
        out = {"attrs": [(k, f.getncattr(k)) for k in f.ncattrs()], "dims": {k: len(d) for k, d in f.dimensions.items()},
               "variables": []}
        for name, v in f.variables.items():
            out["variables"].append((name, str(v.dtype), v.dimensions, v.filters(), v.chunking(), v.endian(),
                                     [(k, v.getncattr(k)) for k in v.ncattrs()], v[...]))
    return out


def assert_same_file(ours, theirs):
    a, b = describe(ours), describe(theirs)
    assert a["attrs"] == b["attrs"] and a["dims"] == b["dims"]
    assert [v[0] for v in a["variables"]] == [v[0] for v in b["variables"]]
    for mine, xarrays in zip(a["variables"], b["variables"]):
        *meta_a, attrs_a, data_a = mine
        *meta_b, attrs_b, data_b = xarrays
        assert meta_a == meta_b, mine[0]
        assert [k for k, _ in attrs_a] == [k for k, _ in attrs_b], mine[0]
        for (k, x), (_, y) in zip(attrs_a, attrs_b):
            np.testing.assert_array_equal(x, y, err_msg=f"{mine[0]}.{k}")
        assert np.asarray(data_a).dtype == np.asarray(data_b).dtype, mine[0]
        np.testing.assert_array_equal(data_a, data_b, err_msg=mine[0])


@pytest.mark.parametrize("spec", list(GRID_JOBS.values()), ids=list(GRID_JOBS))
def test_a_grid_job_file_is_the_file_xarray_writes(spec, tmp_path):
    import xarray as xr

    from lasmp.store import ENGINE, write_atomic

    table = solve_job(spec)
    assert isinstance(table, PointTable)
    ours = write_job(table, tmp_path / "ours.h5")
    theirs = write_atomic(table.to_dataset(), tmp_path / "xarray.h5")
    assert_same_file(ours, theirs)
    with xr.open_dataset(ours, engine=ENGINE) as a, xr.open_dataset(theirs, engine=ENGINE) as b:
        assert a.load().identical(b.load())
        assert json.loads(a.attrs["job"]) == json.loads(json.dumps(spec))


def test_made_tables_with_scalars_strings_and_integers(tmp_path):
    from lasmp.store import write_atomic

    n = 7
    table = PointTable(
        {"x": ("point", np.linspace(0, 1, n), {"units": "m", "long_name": "a length"}),
         "flag": ("point", np.arange(n) % 3), "gap": ("point", np.array([1.0, np.nan, 3, 4, 5, 6, 7]))},
        {"point": np.arange(10, 10 + n), "geometry": ("point", np.array(["ball", "cylinder"] * 3 + ["ball"])),
         "mode": "uniform", "T": ("point", np.full(n, 60.0), {"units": "s"}), "Ri_used": ((), 0.03)},
        attrs={"job": "{}", "note": "ünïcode"})
    assert_same_file(write_job(table, tmp_path / "ours.h5"), write_atomic(table.to_dataset(), tmp_path / "xarray.h5"))
    # with no coordinate but the points: no `coordinates` attribute
    bare = PointTable({"x": ("point", np.ones(3))}, {"point": np.arange(3)})
    assert_same_file(write_job(bare, tmp_path / "b1.h5"), write_atomic(bare.to_dataset(), tmp_path / "b2.h5"))


def test_a_point_table_refuses_what_is_no_job_file():
    with pytest.raises(ValueError, match=r"variable 'x' has dims \('T',\)"):
        PointTable({"x": ("T", np.ones(3))}, {})
    with pytest.raises(ValueError, match=r"differ in length: \[2, 3\]"):
        PointTable({"x": ("point", np.ones(3))}, {"point": np.arange(2)})
    with pytest.raises(ValueError, match="variable 'ok' has dtype bool"):
        PointTable({"ok": ("point", np.ones(2, bool))}, {"point": np.arange(2)}).write("/nonexistent/never.h5")


def test_a_table_reads_as_its_dataset():
    table = PointTable({"status": ("point", np.array([0, 2]))}, {"point": np.arange(2), "T": ("point", [1.0, 2.0])})
    assert "status" in table and "T" in table and "nfev" not in table
    np.testing.assert_array_equal(table["status"], [0, 2])
    ds = table.to_dataset()
    assert list(ds.data_vars) == ["status"] and set(ds.coords) == {"point", "T"}


def test_a_grid_job_is_solved_and_written_without_xarray(tmp_path, heavy_imports):
    spec = GRID_JOBS[next(k for k in GRID_JOBS if k.startswith("temporary_radius:"))]
    code = ("import sys\n"
            "from lasmp.studies import job_outcome, solve_job, write_job\n"
            f"result = solve_job({spec!r})\n"
            "job_outcome(result)\n"
            "write_job(result, sys.argv[1])\n")
    assert heavy_imports(code, ("xarray", "pandas", "dask", "h5netcdf"), args=[tmp_path / "job.h5"]) == []
    assert (tmp_path / "job.h5").stat().st_size > 0
