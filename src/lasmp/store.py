"""Labelled results on disk: per-job files, combined study stores, provenance.

Conventions (docs/architecture.md, "Data conventions"):

* every swept parameter is a dimension coordinate named as in the config, with CF
  ``units`` and ``long_name`` attrs (from the vocabulary); its values come from the
  config (the job writes them, the combiner checks them against the plan);
* solver outcome is data: per point ``status`` (0 = converged), an error estimate
  and the evaluation count;
* provenance attrs are JSON strings (:func:`provenance`);
* files are netCDF-4 (HDF5) written with netCDF-C (:data:`ENGINE`) to ``<name>.tmp``, synced to the disk and renamed
  (:func:`write_atomic`, :func:`lasmp.files.atomic_path`), so a failed or killed job leaves no partial
  file, and a crash of the machine neither;
* ragged histories are padded along their dimension with NaN (:func:`pad_concat`);
* a grid study's job files are combined by streaming them (:mod:`lasmp.streaming`).

No physics lives here.
"""

from __future__ import annotations

import json
import os
import subprocess
from collections.abc import Mapping, Sequence
from pathlib import Path

import numpy as np
import xarray as xr

import lasmp
from lasmp.files import atomic_path  # noqa: F401 - every writer's atomic write, re-exported here
# (the damaged-file errors, re-exported: they live where the summary reads without xarray)
from lasmp.files import DAMAGED, CorruptFiles, reading, unreadable  # noqa: F401
from lasmp.params import vocabulary

#: xarray's engine for writing job files and stores and for reading them whole: netCDF-C through netCDF4.
#: Against h5netcdf, with which lasmp wrote and read before, the same files (the same Datasets read back,
#: encodings and all) written 2-6x faster (an origami job file of 40 variables 0.08 against 0.47 s) and
#: opened 8.5-10.5x faster (44 variables 0.03 against 0.34 s): h5netcdf resolves and attaches every
#: variable's dimension scales through about 50 h5py calls each; benchmarks/bench_io.py
ENGINE = "netcdf4"
#: and for a study opened lazily (dask): h5netcdf, whose damaged chunk fails as HDF5's own OSError when it
#: is computed (README, "Querying results"), read without netCDF-C's global lock
LAZY_ENGINE = "h5netcdf"

def attrs_for(name: str) -> dict:
    """CF ``units`` and ``long_name`` of a name from the vocabulary (:mod:`lasmp.params.vocabulary`)."""
    return vocabulary.attrs_for(name)


def label(ds: xr.Dataset) -> xr.Dataset:
    """Attach :func:`attrs_for` to every coordinate and variable that has none."""
    for name in list(ds.variables):
        if "long_name" not in ds[name].attrs and name in vocabulary.QUANTITIES:
            ds[name].attrs.update(attrs_for(name))
    return ds


def git_commit() -> str:
    """The commit of the lasmp checkout (``+dirty`` if it has local changes), or ``"unknown"``."""
    here = Path(lasmp.__file__).resolve().parent
    try:
        head = subprocess.run(
            ["git", "-C", str(here), "rev-parse", "HEAD"], capture_output=True, text=True, check=True
        ).stdout.strip()
        dirty = subprocess.run(
            ["git", "-C", str(here), "status", "--porcelain", "--untracked-files=no"],
            capture_output=True,
            text=True,
            check=True,
        ).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"
    return head + ("+dirty" if dirty else "")


def provenance(config: Mapping, *, scenes: Mapping | None = None) -> dict[str, str]:
    """Provenance attrs as JSON strings: package version, git commit, study config, scenes."""
    return {
        "lasmp_version": json.dumps(lasmp.__version__),
        "git_commit": json.dumps(git_commit()),
        "config": json.dumps(config, sort_keys=True, default=str),
        "scene": json.dumps(scenes or {}, sort_keys=True, default=str),
    }


#: the attributes of every combined study store, each JSON text: the provenance (:func:`provenance`), the
#: study's name and its kind (every kind's combine writes them: ``lasmp.studies._base.provenance_attrs``)
STUDY_ATTRS = ("lasmp_version", "git_commit", "config", "scene", "study", "kind")


def _older_work_precision(ds: xr.Dataset) -> bool:
    """Whether ``ds`` is a work-precision store combined before the kinds wrote ``study`` and ``kind``: its
    provenance, dimensions and variables, and ``repeats`` per problem (JSON; a job file's is one number).
    Snakemake sees such a store up to date and does not rewrite it, so it is still opened."""
    try:
        per_problem = isinstance(json.loads(ds.attrs.get("repeats", "")), dict)
    except (TypeError, ValueError):
        per_problem = False
    return (per_problem and "lasmp_version" in ds.attrs and {"problem", "method", "tolerance"} <= set(ds.dims)
            and {"error", "time", "status"} <= set(ds.data_vars))


def check_study_store(ds: xr.Dataset, path) -> str:
    """Check that ``ds``, opened from ``path``, is a lasmp study store; return its kind.

    A store carries :data:`STUDY_ATTRS` (JSON text), its ``kind`` is a registered study kind
    (``lasmp.studies.KINDS``), and it holds the kind's ``store_variables`` and a dimension for each
    parameter its config sweeps.

    Raises
    ------
    ValueError
        Naming the file and what it lacks (a job file is named as one, with the store to open).
    """
    from lasmp.studies import KINDS

    where = f"{str(path)!r}"
    if "job" in ds.attrs or "point" in ds.dims:
        raise ValueError(f"{where} is a job file of a study (results/<study>/jobs/), not a study's store: open "
                         "the study's store, results/<study>.h5 (lasmp.open_study('<study>'))")
    missing = [a for a in STUDY_ATTRS if a not in ds.attrs]
    if {"study", "kind"} & set(missing) and _older_work_precision(ds):
        return "work_precision"
    if missing:
        raise ValueError(f"{where} is an HDF5 file but no lasmp study store: it lacks the attribute(s) "
                         f"{', '.join(map(repr, missing))} (every store the combine writes has "
                         f"{', '.join(map(repr, STUDY_ATTRS))})")
    values = {}
    for name in STUDY_ATTRS:
        try:
            values[name] = json.loads(ds.attrs[name])
        except (TypeError, ValueError):
            raise ValueError(f"{where} is no lasmp study store: its attribute {name!r} = {ds.attrs[name]!r} is not "
                             "JSON text (a store's provenance attributes are)") from None
    kind = values["kind"]
    if not isinstance(kind, str) or kind not in KINDS:
        raise ValueError(f"{where} is no lasmp study store: its kind {kind!r} is none of the study kinds "
                         f"{', '.join(map(repr, KINDS))}")
    spec = KINDS[kind]
    lacking = [v for v in spec.store_variables if v not in ds.data_vars]
    if lacking:
        raise ValueError(f"{where} is not a complete {kind} store: it lacks the variable(s) "
                         f"{', '.join(map(repr, lacking))} (a {kind} store holds {', '.join(spec.store_variables)})")
    config = values["config"] if isinstance(values["config"], Mapping) else {}
    swept = config.get("sweep") if isinstance(config.get("sweep"), Mapping) else {}
    absent = [d for d in swept if d not in ds.dims]
    if absent:
        raise ValueError(f"{where} is not a complete {kind} store: it lacks the dimension(s) "
                         f"{', '.join(map(repr, absent))} (one per parameter its config sweeps)")
    return kind


def checksummed(ds: xr.Dataset) -> dict:
    """An encoding with HDF5's Fletcher-32 checksum on every array variable of ``ds``.

    HDF5 then verifies each chunk when it is read, so a file damaged after it was written
    (a truncated or flipped block) fails to read instead of giving wrong numbers.
    """
    return {v: {"fletcher32": True} for v in ds.variables if ds[v].ndim and ds[v].dtype.kind in "fiub"}


def write_atomic(ds: xr.Dataset, path: str | os.PathLike, *, encoding: Mapping | None = None) -> Path:
    """Write ``ds`` to ``path`` as HDF5 via ``<path>.tmp`` and an atomic rename (:func:`atomic_path`).

    Every array carries a Fletcher-32 checksum (:func:`checksummed`) unless ``encoding`` says
    otherwise for it.
    """
    enc = checksummed(ds)
    for name, spec in (encoding or {}).items():
        enc[name] = {**enc.get(name, {}), **spec}
    with atomic_path(path) as tmp:
        ds.to_netcdf(tmp, engine=ENGINE, encoding=enc)
    return Path(path)


def _read_dataset(name, item) -> None:
    """Read one HDF5 dataset whole (its checksum is verified on the way); return None, so visititems goes on.

    (A visititems callback that returns anything but None stops the walk: one array read, not all.)
    """
    import h5py

    if isinstance(item, h5py.Dataset):
        item[()]


def verify(paths) -> None:
    """Open every file and read all of its data (checksums verified on the way).

    Raises
    ------
    CorruptFiles
        Naming each file that fails, and why.
    """
    import h5py

    problems = {}
    for path in paths:
        try:  # h5py directly: a small part of xarray's cost per file (studies may have thousands)
            with h5py.File(path, "r") as f:
                f.visititems(_read_dataset)
        except Exception as error:  # noqa: BLE001 - any failure to read back is a damaged file
            problems[str(path)] = f"{type(error).__name__}: {error}"
    if problems:
        raise CorruptFiles(problems)


def open_store(path: str | os.PathLike) -> xr.Dataset:
    """Open a store fully into memory (the file is closed on return).

    The on-disk encoding is dropped, so that combining files never writes one file's
    string widths or fill values into another's data.

    Raises
    ------
    CorruptFiles
        Naming the file, if it cannot be read (:func:`unreadable`).
    """
    with reading(path), xr.open_dataset(path, engine=ENGINE) as ds:
        return ds.load().drop_encoding()


def _constant_along(da: xr.DataArray, dim: str) -> bool:
    first = da.isel({dim: 0}, drop=True)
    return bool(((da == first) | (da.isnull() & first.isnull())).all())


def squeeze_constant(ds: xr.Dataset, variables: Sequence[str]) -> xr.Dataset:
    """Keep each of ``variables`` only along the dimensions it varies along."""
    for v in variables:
        for dim in ds[v].dims:
            if _constant_along(ds[v], dim):
                ds[v] = ds[v].isel({dim: 0}, drop=True)
    return ds


def used_coordinates(ds: xr.Dataset, parameters: Sequence[str]) -> xr.Dataset:
    """The variables ``used_<p>`` (the value a solve used for parameter p, e.g. a default that follows
    another parameter) as coordinates ``<p>_used`` kept only along the dimensions they vary along;
    a swept p (a dimension already) drops its ``used_<p>``."""
    names = []
    for p in parameters:
        values = ds[f"used_{p}"]
        ds = ds.drop_vars(f"used_{p}")
        if p not in ds.dims:
            ds = ds.assign_coords({f"{p}_used": values.assign_attrs(attrs_for(p))})
            names.append(f"{p}_used")
    return squeeze_constant(ds, names)


def pad_concat(parts: Sequence[xr.Dataset], dim: str | Sequence[str], *, fill_value: Mapping | None = None) -> xr.Dataset:
    """Stack ragged Datasets along new dimension(s), padding their own dimensions.

    The parts' own dimensions (``step``, ``node`` …) must carry integer index
    coordinates; shorter parts are padded (floats with NaN, others with
    ``fill_value[name]``).  Each part holds the new dimensions as scalar coords,
    and the parts must cover the product of their values.
    """
    dims = [dim] if isinstance(dim, str) else list(dim)
    fill = {v: np.nan for p in parts for v in p.data_vars if p[v].dtype.kind == "f"}
    fill.update(fill_value or {})
    aligned = xr.align(*parts, join="outer", fill_value=fill)

    def stack(group, rest):
        if not rest:
            (only,) = group
            return only
        name = rest[0]
        values = list(dict.fromkeys(p[name].item() for p in group))
        return xr.concat(
            [stack([p for p in group if p[name].item() == v], rest[1:]).drop_vars(name) for v in values],
            dim=xr.DataArray(np.array(values), dims=name, name=name, attrs=group[0][name].attrs),
            data_vars="all",
            coords="different",
            compat="equals",
            join="exact",
            combine_attrs="drop_conflicts",
        )

    return stack(list(aligned), dims)
