"""A grid job's results along ``point``, and its job file, without xarray.

The inflation and strip study kinds solve a batch of grid points and return what a job file
holds: arrays along the one dimension ``point`` (results, and as coordinates every dimension's
value and every ``<name>_used``), their CF attrs and the job's attrs.  A :class:`PointTable` is
that, with the two things done to it:

* :meth:`PointTable.to_dataset` — the :class:`xarray.Dataset` (``lasmp.studies.run_job``);
* :meth:`PointTable.write` — the job file, through netCDF4 (netCDF-C) directly, the very file
  ``lasmp.store.write_atomic`` writes of that Dataset (xarray's netcdf4 engine): the same
  variables in the same order, types, dimensions, Fletcher-32 checksums, chunking and attributes
  (``_FillValue`` NaN on floats, CF ``coordinates`` on the data variables). A solve job writes its
  file so (workflow/scripts/job.py) and never imports xarray and pandas, which cost each of
  those jobs about 0.7 s of its 1–2 s.

By hand because it is the encoding of one fixed shape of Dataset (1-D along ``point``, floats,
integers and strings, and 0-d strings), which tests/test_jobfile.py compares, variable by variable
and attribute by attribute, with the file xarray writes.
"""

from __future__ import annotations

import os
from collections.abc import Mapping
from pathlib import Path

import numpy as np

from lasmp.files import atomic_path

DIM = "point"


def _entry(value) -> tuple[tuple, np.ndarray, dict]:
    """``(dims, values, attrs)`` of a Dataset-constructor entry: an array along ``point``, a
    ``(dims, values[, attrs])`` tuple, or a 0-d value."""
    if isinstance(value, tuple):
        dims, values, *attrs = value
        dims = (dims,) if isinstance(dims, str) else tuple(dims)
        return dims, np.asarray(values), dict(attrs[0]) if attrs else {}
    values = np.asarray(value)
    return ((DIM,) if values.ndim else ()), values, {}


class PointTable:
    """A job's variables and coordinates along ``point`` (each ``(dims, values, attrs)``) and its attrs.

    Parameters
    ----------
    data_vars, coords : mapping
        Name → an entry as :class:`xarray.Dataset` takes it: ``(dims, values)`` or
        ``(dims, values, attrs)`` with dims ``"point"`` or ``()``, or an array along ``point``
        (``coords["point"]``: the points' flat indices into the study's grid).
    attrs : mapping
        The job's attrs (strings).

    Raises
    ------
    ValueError
        If an entry runs along another dimension than ``point``, or two along ``point``
        differ in length.
    """

    def __init__(self, data_vars: Mapping, coords: Mapping, attrs: Mapping | None = None):
        self.data_vars = {name: _entry(v) for name, v in data_vars.items()}
        self.coords = {name: _entry(v) for name, v in coords.items()}
        self.attrs = dict(attrs or {})
        lengths = set()
        for name, (dims, values, _) in {**self.data_vars, **self.coords}.items():
            if dims not in ((DIM,), ()) or values.ndim != len(dims):
                raise ValueError(f"variable {name!r} has dims {dims} and shape {values.shape}: a job's variables run "
                                 f"along {DIM!r} or are scalars")
            if dims:
                lengths.add(len(values))
        if len(lengths) > 1:
            raise ValueError(f"the variables along {DIM!r} differ in length: {sorted(lengths)}")
        self.size = lengths.pop() if lengths else 0

    def __contains__(self, name) -> bool:
        return name in self.data_vars or name in self.coords

    def __getitem__(self, name) -> np.ndarray:
        """The values of a variable or coordinate."""
        return (self.data_vars.get(name) or self.coords[name])[1]

    def to_dataset(self):
        """The :class:`xarray.Dataset` of the same variables, coordinates and attrs."""
        import xarray as xr

        return xr.Dataset(self.data_vars, coords=self.coords, attrs=self.attrs)

    def write(self, path: str | os.PathLike) -> Path:
        """Write the job file ``path`` (atomically, :func:`lasmp.files.atomic_path`): the file
        ``lasmp.store.write_atomic(self.to_dataset(), path)`` writes, without xarray."""
        import netCDF4

        # CF: a data variable names the coordinates that label it (all but the dimension's own, sorted as xarray does)
        labels = " ".join(sorted(name for name in self.coords if name != DIM))
        with atomic_path(path) as tmp:
            with netCDF4.Dataset(tmp, "w", format="NETCDF4") as f:
                f.createDimension(DIM, self.size)
                for name, (dims, values, attrs) in [*self.data_vars.items(), *self.coords.items()]:
                    if name in self.data_vars and labels:
                        attrs = {**attrs, "coordinates": labels}
                    _write_variable(f, name, dims, values, attrs)
                f.setncatts(self.attrs)
        return Path(path)


def _write_variable(f, name: str, dims: tuple, values: np.ndarray, attrs: dict) -> None:
    """One variable as xarray's netcdf4 engine writes it (with lasmp's ``checksummed`` encoding):
    strings as variable-length strings, numbers with a Fletcher-32 checksum if they are arrays,
    floats with a NaN ``_FillValue``."""
    if values.dtype.kind in "USO":
        var = f.createVariable(name, str, dims)
        var[...] = values.astype(object) if values.ndim else np.array(str(values), dtype=object)
    elif values.dtype.kind in "fiu":
        var = f.createVariable(name, values.dtype, dims, zlib=False, complevel=4, shuffle=True,
                               fletcher32=bool(values.ndim), contiguous=False, chunksizes=None, endian="native",
                               fill_value=np.nan if values.dtype.kind == "f" else None)
        var[...] = values
    else:
        raise ValueError(f"variable {name!r} has dtype {values.dtype}: a job file holds floats, integers and strings")
    var.setncatts(attrs)
