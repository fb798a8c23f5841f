"""lasmp.store: atomic writes, combining per-job files, ragged padding, provenance, labels."""

import json
import re

import numpy as np
import pytest
import xarray as xr

import lasmp
from lasmp import store


DIMS = {"geometry": ["cylinder", "ball"], "model": ["general", "simple"], "T": [60.0, 600.0, 6000.0],
        "sigma0": [0.0, 5000.0]}


def _value(geometry, model, T, sigma0):
    return 10.0 * DIMS["geometry"].index(geometry) + 100.0 * DIMS["model"].index(model) + T * 1e-3 + sigma0


def _parts(chunk=5):
    """Per-job Datasets as solver jobs write them (values: a known function of the point)."""
    grid = np.meshgrid(*[np.asarray(v) for v in DIMS.values()], indexing="ij")
    flat = {d: g.ravel() for d, g in zip(DIMS, grid)}
    parts = []
    for start in range(0, flat["T"].size, chunk):
        idx = np.arange(start, min(start + chunk, flat["T"].size))
        vals = {d: v[idx] for d, v in flat.items()}
        y = np.array([_value(*row) for row in zip(*vals.values())])
        parts.append(xr.Dataset(
            {"ri_temp": ("point", y), "status": ("point", (idx % 3 == 0).astype(int))},
            coords={"point": idx, **{d: ("point", v) for d, v in vals.items()},
                    "Ri_used": ("point", np.full(idx.size, 0.03))},
        ))
    return parts[::-1]  # order must not matter


def _write_parts(tmp_path, parts):
    paths = []
    for i, part in enumerate(parts):
        paths.append(store.write_atomic(part, tmp_path / "jobs" / f"{i:03d}.h5"))
    return paths


@pytest.fixture(params=["in memory", "through the skeleton file"], autouse=True)
def combine_path(request, monkeypatch):
    """Every combine test runs both ways a grid study is combined (a small one in memory)."""
    from lasmp import streaming

    if request.param != "in memory":
        monkeypatch.setattr(streaming, "IN_MEMORY_BYTES", 0)
    return request.param


def _combined(tmp_path, parts=None, **kw):
    from lasmp.streaming import combine_grid

    out = combine_grid(_write_parts(tmp_path, _parts() if parts is None else parts), DIMS, tmp_path / "s.h5",
                       categories=("geometry", "model"), **kw)
    return xr.open_dataset(out, engine="h5netcdf").load()


def test_combine_grid_places_every_value_on_its_grid_point(tmp_path):
    ds = _combined(tmp_path, coords={"Ri_used": xr.DataArray(0.03, attrs={"units": "m"})})
    assert ds["ri_temp"].dims == ("geometry", "model", "T", "sigma0")
    for g in DIMS["geometry"]:
        for m in DIMS["model"]:
            for T in DIMS["T"]:
                for s in DIMS["sigma0"]:
                    assert ds["ri_temp"].sel(geometry=g, model=m, T=T, sigma0=s).item() == _value(g, m, T, s)
    assert ds["geometry"].values.tolist() == DIMS["geometry"]
    assert ds["T"].attrs["units"] == "s" and ds["sigma0"].attrs["units"] == "m-1"
    assert ds["ri_temp"].attrs["units"] == "m"
    assert ds["status"].dtype.kind == "i"
    assert "Ri_used" in ds.coords and "Ri_used" not in ds.data_vars and ds["Ri_used"].dims == ()


def test_combine_grid_rejects_missing_points_and_disagreeing_coordinates(tmp_path):
    parts = _parts()
    with pytest.raises(ValueError, match=r"the point geometry=.* is missing"):
        _combined(tmp_path / "a", parts[1:])
    bad = parts[0].assign_coords(T=("point", parts[0]["T"].values * 1.5))
    with pytest.raises(ValueError, match="'T' values disagree"):
        _combined(tmp_path / "b", [bad] + parts[1:])
    assert set(parts[0]["model"].values) == {"simple"}
    swapped = parts[0].assign_coords(model=("point", np.full(parts[0].sizes["point"], "general")))
    with pytest.raises(ValueError, match="'model' values disagree"):
        _combined(tmp_path / "c", [swapped] + parts[1:])
    with pytest.raises(ValueError, match="'Ri_used' values disagree"):
        _combined(tmp_path / "d", coords={"Ri_used": xr.DataArray(0.04)})
    with pytest.raises(ValueError, match="two jobs hold the same points"):
        _combined(tmp_path / "e", parts + parts[:1])
    assert not list((tmp_path / "e").glob("*.tmp"))  # no half-written store, no skeleton left


def test_combine_grid_names_a_job_file_it_cannot_read(tmp_path):
    """A job file damaged after the pipeline's check (a flipped byte fails its chunk's Fletcher-32 checksum) is
    named, with what to do, instead of HDF5's bare OSError."""
    import h5py

    from lasmp.streaming import combine_grid

    paths = _write_parts(tmp_path, _parts())
    with h5py.File(paths[2], "r") as f:
        info = f["ri_temp"].id.get_chunk_info(0)
    data = bytearray(paths[2].read_bytes())
    data[info.byte_offset + info.size // 2] ^= 0xFF
    paths[2].write_bytes(bytes(data))
    with pytest.raises(store.CorruptFiles, match=re.escape(f"cannot be read: {paths[2]}: OSError") + r".*delete it "
                                                 r"and rerun the study; a job file is computed again"):
        combine_grid(paths, DIMS, tmp_path / "s.h5", categories=("geometry", "model"))
    assert not (tmp_path / "s.h5").exists() and not list(tmp_path.glob("*.tmp"))


def test_squeeze_constant_keeps_only_the_dims_a_value_varies_along(tmp_path):
    ds = _combined(tmp_path).assign_coords(Ri_used=(tuple(DIMS), np.full([len(v) for v in DIMS.values()], 0.03)))
    ds = store.squeeze_constant(ds, ["Ri_used"])
    assert ds["Ri_used"].dims == () and ds["Ri_used"].item() == 0.03
    ds = store.squeeze_constant(ds, ["ri_temp"])
    assert ds["ri_temp"].dims == ("geometry", "model", "T", "sigma0")


def test_squeeze_constant_takes_nan_as_equal_to_nan():
    """A value that is NaN all along a dimension (a quantity a case does not have) is constant along it."""
    ds = xr.Dataset({"v": (("a", "b"), [[np.nan, 1.0], [np.nan, 1.0], [np.nan, 1.0]]),
                     "w": ("a", [np.nan, np.nan, np.nan]), "x": ("a", [np.nan, 1.0, np.nan])})
    out = store.squeeze_constant(ds, ["v", "w", "x"])
    assert out["v"].dims == ("b",) and np.isnan(out["v"].values[0]) and out["v"].values[1] == 1.0
    assert out["w"].dims == () and np.isnan(out["w"].item())
    assert out["x"].dims == ("a",)


def test_write_atomic_round_trip_keeps_units(tmp_path):
    ds = _combined(tmp_path)
    ds.attrs = store.provenance({"kind": "temporary_radius"})
    path = store.write_atomic(ds, tmp_path / "sub" / "s.h5")
    assert sorted(p.name for p in path.parent.iterdir()) == ["s.h5"]
    back = xr.open_dataset(path, engine="h5netcdf")
    xr.testing.assert_identical(back.load(), ds)
    assert back["T"].attrs == {"long_name": "irradiation time", "units": "s"}
    back.close()


def test_write_atomic_failure_leaves_no_file_and_keeps_the_old_one(tmp_path, monkeypatch):
    path = tmp_path / "s.h5"
    old = xr.Dataset({"x": ("a", [1.0, 2.0])})
    store.write_atomic(old, path)

    def broken(self, target, **kwargs):
        with open(target, "wb") as handle:  # half a file, then the job dies
            handle.write(b"\x89HDF\r\n")
        raise RuntimeError("killed")

    monkeypatch.setattr(xr.Dataset, "to_netcdf", broken)
    with pytest.raises(RuntimeError, match="killed"):
        store.write_atomic(xr.Dataset({"x": ("a", [3.0])}), path)
    with pytest.raises(RuntimeError, match="killed"):
        store.write_atomic(xr.Dataset({"x": ("a", [3.0])}), tmp_path / "new.h5")
    monkeypatch.undo()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["s.h5"]
    xr.testing.assert_identical(store.open_store(path), old)


def test_verify_reads_every_array_and_names_a_file_damaged_in_any_of_them(tmp_path):
    """A flipped byte in the data of each array in turn (the first, a middle and the last one written; floats,
    integers and booleans) fails its Fletcher-32 checksum: verify reads every array, not only the first it visits."""
    import h5py

    names = ("a_first", "i_status", "m_middle", "o_ok", "z_last")
    values = {n: np.linspace(1.0, 2.0, 500) + i for i, n in enumerate(names)}
    values["i_status"] = np.arange(500, dtype=np.int64) % 7 - 5  # integers and booleans are checksummed too
    values["o_ok"] = np.arange(500) % 3 == 0
    ds = xr.Dataset({n: ("point", v) for n, v in values.items()})
    good = store.write_atomic(ds, tmp_path / "good.h5")
    store.verify([good])
    for n in names:
        path = tmp_path / f"bad_{n}.h5"
        path.write_bytes(good.read_bytes())
        with h5py.File(path, "r") as f:
            offset = f[n].id.get_chunk_info(0).byte_offset + 10
        data = bytearray(path.read_bytes())
        data[offset] ^= 0xFF
        path.write_bytes(bytes(data))
        with pytest.raises(store.CorruptFiles) as info:
            store.verify([good, path])
        assert list(info.value.problems) == [str(path)], n


def test_pad_concat_pads_ragged_histories_with_nan():
    def run(pattern, nstep, nnode):
        return xr.Dataset(
            {"load_factor": ("step", np.linspace(0, 1, nstep)),
             "panels": (("panel", "corner"), np.arange(nnode * 3).reshape(nnode, 3))},
            coords={"step": np.arange(nstep), "panel": np.arange(nnode), "corner": np.arange(3), "pattern": pattern},
        )

    ds = store.pad_concat([run("bird", 3, 2), run("kresling", 5, 4)], "pattern", fill_value={"panels": -1})
    ds = ds.sel(pattern=["bird", "kresling"])
    assert ds.sizes["step"] == 5
    np.testing.assert_array_equal(ds["load_factor"].sel(pattern="bird").values[3:], [np.nan, np.nan])
    np.testing.assert_allclose(ds["load_factor"].sel(pattern="kresling").values, np.linspace(0, 1, 5))
    assert ds["panels"].dtype.kind == "i"
    assert (ds["panels"].sel(pattern="bird").values[2:] == -1).all()


def test_provenance_is_json():
    attrs = store.provenance({"kind": "alpha_profile", "sweep": {"depth": [0, 1]}}, scenes={"general": {"a": "b"}})
    assert json.loads(attrs["lasmp_version"]) == lasmp.__version__
    commit = json.loads(attrs["git_commit"])
    assert commit == "unknown" or re.fullmatch(r"[0-9a-f]{40}(\+dirty)?", commit)
    assert json.loads(attrs["config"])["sweep"] == {"depth": [0, 1]}
    assert json.loads(attrs["scene"]) == {"general": {"a": "b"}}


def test_attrs_for_gives_cf_units():
    assert store.attrs_for("sigma0") == {"long_name": "extinction coefficient", "units": "m-1"}
    assert store.attrs_for("Kstar")["units"] == "N"
    assert "units" not in store.attrs_for("status")


def test_combining_files_keeps_every_string_whole(tmp_path):
    """Encodings read from one file (e.g. a string width) must not leak into the combined store."""
    paths = []
    for pattern, text in (("bird", "fold angle"), ("kresling", "relative height H/H0, a longer text")):
        ds = xr.Dataset({"response_long_name": ((), text), "x": ("step", [1.0, 2.0])},
                        coords={"pattern": pattern, "step": [0, 1]})
        paths.append(store.write_atomic(ds, tmp_path / f"{pattern}.h5"))
    combined = store.pad_concat([store.open_store(p) for p in paths], "pattern")
    back = store.open_store(store.write_atomic(combined, tmp_path / "all.h5"))
    assert back["response_long_name"].values.tolist() == ["fold angle", "relative height H/H0, a longer text"]
    assert back["pattern"].values.tolist() == ["bird", "kresling"]


def test_open_study_finds_the_store_by_name_beside_its_job_folder(tmp_path, monkeypatch):
    """results/<name>/ (the job files) and results/<name>.h5 (the store) sit side by side: a name opens the
    store from any working directory — the folder is no path to a study (it was opened as one)."""
    results = tmp_path / "results"
    (results / "grid" / "jobs").mkdir(parents=True)
    ds = xr.Dataset({"ri_temp": ("T", np.array([1.0, 2.0])), "status": ("T", [0, 0]), "error": ("T", [0.0, 0.0]),
                     "nfev": ("T", [3, 3])}, coords={"T": [60.0, 600.0]},
                    attrs={**store.provenance({"kind": "temporary_radius", "sweep": {"T": [60.0, 600.0]}}),
                           "study": '"grid"', "kind": '"temporary_radius"'})
    store.write_atomic(ds, results / "grid.h5")
    for cwd in (tmp_path, results):
        monkeypatch.chdir(cwd)
        with lasmp.open_study("grid", results=results) as opened:
            np.testing.assert_array_equal(opened["ri_temp"].values, [1.0, 2.0])
    with pytest.raises(ValueError, match=r"no study store .*nothing\.h5.*run the study first"):
        lasmp.open_study("nothing", results=results)
    half = results / "half.h5"
    half.write_bytes((results / "grid.h5").read_bytes()[:3000])
    with pytest.raises(ValueError, match=r"half\.h5' is not a complete study store"):
        lasmp.open_study(half)
    # mistakes the review found answered with another file's name or a phony Dataset
    with pytest.raises(ValueError, match="name_or_path is empty"):
        lasmp.open_study("")
    for bad in (3, None):  # (3 was pathlib's TypeError, None opened the study 'None')
        with pytest.raises(ValueError, match=rf"name_or_path = {bad} is not allowed: give a study's name"):
            lasmp.open_study(bad, results=results)
    with pytest.raises(ValueError, match=r"parameter 'lazy' = 'no' is not allowed: must be True or False"):
        lasmp.open_study("grid", results=results, lazy="no")  # (read lazily: "no" is true)
    with pytest.raises(ValueError, match=r"jobs' is a folder: a study's store is the file"):
        lasmp.open_study(results / "grid" / "jobs", results=results)
    other = store.write_atomic(xr.Dataset({"x": ("i", [1.0])}), tmp_path / "other.h5")
    with pytest.raises(ValueError, match=r"other\.h5' is an HDF5 file but no lasmp study store"):
        lasmp.open_study(other)
    # a work-precision store an earlier lasmp combined with its provenance only (without study/kind)
    older = xr.Dataset({v: (("problem", "method", "tolerance"), np.ones((1, 1, 2))) for v in ("error", "time")},
                       coords={"problem": ["p"], "method": ["m"], "tolerance": [1e-2, 1e-4]},
                       attrs={**store.provenance({"study": "accuracy"}), "repeats": '{"p": 3}'})
    older["status"] = older["error"].astype(int) * 0
    with lasmp.open_study(store.write_atomic(older, tmp_path / "older.h5")) as opened:
        assert opened["error"].shape == (1, 1, 2)
