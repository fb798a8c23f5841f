"""Combining a study's job files by streaming them, into a chunked, compressed store.

A grid study's jobs each hold a consecutive range of the grid's points in C order
(:mod:`lasmp.sweep`).  :func:`combine_grid` never holds the study in memory:

1. a *skeleton* file with the study's dimensions, coordinates and every variable, filled, laid
   out contiguously (``<out>.grid.tmp``; written by xarray from dask arrays) — or, for a study
   of at most :data:`lasmp.files.IN_MEMORY_BYTES`, arrays in memory;
2. each job file in turn is read (one at a time: memory is one job's), checked against the
   plan (its point range and each dimension's values there) and written into the skeleton's
   region of its points — a range of flat indices is a few rectangular blocks
   (:func:`flat_blocks`), so each lands with h5py's slicing, no read-modify-write;
3. the skeleton is reopened lazily (dask), given the study's last touches (a kind's ``finish``:
   a function Dataset → Dataset that may reduce, lazily) and written again with the store's
   chunks (:func:`chunk_sizes`) and zlib compression — dask streams this copy, a chunk at a
   time — to a ``.tmp`` renamed onto the store.

Why by hand: xarray's ``open_mfdataset`` + ``reshape`` would do step 2 lazily, but keeps every
job file's handle and graph in memory and reshapes flat chunks that do not align with the grid;
the region writes here cost one pass over the data and a fixed working set.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Mapping
from contextlib import contextmanager
from pathlib import Path

import numpy as np

from lasmp.files import IN_MEMORY_BYTES, grid_fits  # (IN_MEMORY_BYTES a module global here: a test sets it to 0)
from lasmp.params.checks import check_flag
from lasmp.store import ENGINE, LAZY_ENGINE, atomic_path, checksummed

# IN_MEMORY_BYTES (lasmp.files, where the combine and draw jobs read it without importing xarray): a
# study whose arrays take at most this many bytes (lasmp.files.grid_fits) is combined in memory
# (the same steps without the skeleton file, and without dask); a larger one streams through the skeleton

#: bytes of one stored chunk: about what a typical selection (a line or a map through the grid)
#: reads per chunk, and what zlib compresses well
CHUNK_BYTES = 1 << 20
#: netCDF-C's chunk cache (bytes a variable) while a store is written: a few stored chunks. Its
#: default, 64 MiB a variable, took the peak memory of combining a 10⁷-point study from 383 to
#: 565 MB in the same time (h5netcdf, which wrote the stores before, kept h5py's 1 MiB)
WRITE_CHUNK_CACHE = 4 * CHUNK_BYTES


def flat_blocks(start: int, stop: int, shape: tuple[int, ...]):
    """The flat (C-order) index range ``start:stop`` of an array of ``shape`` as rectangular blocks.

    Yields ``(index, offset, block_shape)``: a tuple of slices into the array, the block's first
    position within the range, and its shape; the blocks cover the range in order (at most
    2·ndim − 1 of them).
    """
    if start >= stop:
        return
    if len(shape) == 1:
        yield (slice(start, stop),), 0, (stop - start,)
        return
    inner = int(np.prod(shape[1:], dtype=np.int64))
    first, last = start // inner, (stop - 1) // inner
    offset = 0
    if first == last:
        for index, off, block in flat_blocks(start - first * inner, stop - first * inner, shape[1:]):
            yield (slice(first, first + 1), *index), off, (1, *block)
        return
    if start % inner:  # the rest of the first row
        for index, off, block in flat_blocks(start % inner, inner, shape[1:]):
            yield (slice(first, first + 1), *index), off, (1, *block)
        offset = inner - start % inner
        first += 1
    full_stop = (stop // inner) if stop % inner else last + 1
    if full_stop > first:  # whole rows
        yield (slice(first, full_stop), *(slice(None),) * (len(shape) - 1)), offset, (full_stop - first, *shape[1:])
        offset += (full_stop - first) * inner
    if stop % inner and last >= full_stop:  # the start of the last row
        for index, off, block in flat_blocks(0, stop - last * inner, shape[1:]):
            yield (slice(last, last + 1), *index), offset + off, (1, *block)


def chunk_sizes(sizes: Mapping[str, int], categories=(), itemsize: int = 8, target: int = CHUNK_BYTES) -> tuple:
    """Chunk shape of a stored variable: one category value per chunk, the swept dimensions
    sharing the rest of ``target`` bytes about equally (a line or a map through the grid then
    reads few chunks, whichever dimensions it runs along)."""
    names = list(sizes)
    chunks = {d: 1 if d in categories else sizes[d] for d in names}
    swept = [d for d in names if d not in categories]
    budget = max(target // itemsize, 1)
    while swept and int(np.prod([chunks[d] for d in swept])) > budget:
        # halve the largest swept chunk until the chunk fits
        d = max(swept, key=lambda n: chunks[n])
        chunks[d] = max(1, (chunks[d] + 1) // 2)
    return tuple(max(1, min(chunks[d], sizes[d])) for d in names)


def compressed_encoding(ds, categories=()) -> dict:
    """Encoding for a combined store: zlib, shuffle, Fletcher-32 and :func:`chunk_sizes` per array."""
    enc = checksummed(ds)
    for name in ds.variables:
        v = ds[name]
        if v.ndim and v.dtype.kind in "fiub" and v.size > 1:
            chunks = chunk_sizes(dict(zip(v.dims, v.shape)), categories, v.dtype.itemsize)
            enc[name] = {**enc.get(name, {}), "zlib": True, "complevel": 4, "shuffle": True, "chunksizes": chunks}
    return enc


def write_store(ds, path, categories=()) -> Path:
    """Write a combined store (chunked, compressed, checksummed), atomically; dask arrays stream."""
    with atomic_path(path) as tmp, chunk_cache(WRITE_CHUNK_CACHE):
        ds.to_netcdf(tmp, engine=ENGINE, encoding=compressed_encoding(ds, categories))
    return Path(path)


@contextmanager
def chunk_cache(size: int):
    """netCDF-C's chunk cache for the files opened within: ``size`` bytes a variable (the process's
    setting put back on exit)."""
    import netCDF4

    before = netCDF4.get_chunk_cache()
    netCDF4.set_chunk_cache(int(size), *before[1:])
    try:
        yield
    finally:
        netCDF4.set_chunk_cache(*before)


def _fill(dtype):
    dtype = np.dtype(dtype)
    return np.nan if dtype.kind == "f" else (-1 if dtype.kind in "iu" else 0)


def combine_grid(paths, dims: Mapping[str, list], out, *, categories=(), coords=None,
                 finish: Callable | None = None, attrs: Mapping | None = None) -> Path:
    """Stream job files of a grid study into the store ``out`` (see the module docstring).

    Parameters
    ----------
    paths : sequence of path
        The job files; each holds variables over ``point`` (the flat grid index) and, as
        coordinates along ``point``, every dimension's value at its points.
    dims : mapping
        Dimension → values, from the plan (C order).
    out : path
        The combined store.
    categories : sequence of str
        Category dimensions (chunked one value at a time).
    coords : mapping, optional
        Further coordinates of the store (name → DataArray or (dims, values, attrs)), e.g.
        the ``<name>_used`` values computed from the plan.
    finish : callable, optional
        Dataset → Dataset applied lazily before the final write.
    attrs : mapping, optional
        The store's attrs (provenance).

    Raises
    ------
    ValueError
        If a job's points or coordinates disagree with the plan, or a point is missing;
        :class:`lasmp.store.CorruptFiles` (a ValueError) naming a job file that cannot be read.
    """
    import h5py
    import xarray as xr

    from lasmp.store import label, reading

    shape = tuple(len(v) for v in dims.values())
    total = int(np.prod(shape, dtype=np.int64))
    names = list(dims)
    paths = list(paths)
    with reading(paths[0]), xr.open_dataset(paths[0], engine=ENGINE) as first:
        variables = {v: (first[v].dtype, dict(first[v].attrs)) for v in first.data_vars
                     if first[v].dims == ("point",) and v not in dims}
        dim_attrs = {d: dict(first[d].attrs) for d in names}
    rows = max(1, (1 << 22) // max(1, int(np.prod(shape[1:], dtype=np.int64))))
    layout = (min(rows, shape[0]), *shape[1:]) if shape else ()
    wanted = ["point", *names, *variables, *(coords or {})]
    coordinates = {d: (d, np.asarray(dims[d]), dim_attrs[d]) for d in names}

    def finished(ds):
        if coords:
            ds = ds.assign_coords(coords)
        ds = label(finish(ds) if finish else ds)
        ds.attrs = dict(attrs or {})
        return write_store(ds, out, categories)

    def fill(target):
        ranges = [_write_part(target, path, read_arrays(path, wanted), dims, shape, variables, coords or {})
                  for path in paths]
        _check_cover(ranges, dims, shape, total)

    if grid_fits(total, len(variables), IN_MEMORY_BYTES):  # a small study: the same, without the skeleton file
        arrays = {v: np.full(shape, _fill(dt), dtype=dt) for v, (dt, _) in variables.items()}
        fill(arrays)
        return finished(xr.Dataset({v: (names, arrays[v], at) for v, (_, at) in variables.items()}, coords=coordinates))
    import dask.array as da  # (only here: importing it, with the scipy it loads, costs a small study's combine 0.45 s)

    skeleton = xr.Dataset(
        {v: (names, da.full(shape, _fill(dt), dtype=dt, chunks=layout), at) for v, (dt, at) in variables.items()},
        coords=coordinates)
    grid_tmp = Path(str(out) + ".grid.tmp")
    grid_tmp.parent.mkdir(parents=True, exist_ok=True)
    try:
        # (contiguous, as h5netcdf lays out an array without filters; netCDF-C would chunk it by default)
        skeleton.to_netcdf(grid_tmp, engine=ENGINE, encoding={v: {"contiguous": True} for v in skeleton.variables})
        with h5py.File(grid_tmp, "a") as f:  # h5py: the skeleton's variables are its datasets
            fill(f)
        with xr.open_dataset(grid_tmp, engine=LAZY_ENGINE, chunks=dict(zip(names, layout))) as grid:
            return finished(grid.drop_encoding())
    finally:
        grid_tmp.unlink(missing_ok=True)


def read_arrays(path, names) -> dict:
    """The arrays ``names`` of an HDF5/netCDF file (those it has), as NumPy arrays.

    Read with h5py directly: many times cheaper than opening an xarray Dataset, which
    matters when a study has thousands of job files.  Values as stored (no CF decoding: job files
    are written without scale factors or fill values).

    Raises
    ------
    lasmp.store.CorruptFiles
        Naming the file, if it cannot be read (:func:`lasmp.store.reading`).
    """
    import h5py

    from lasmp.store import reading

    with reading(path), h5py.File(path, "r") as f:  # a netCDF4 variable is an HDF5 dataset of the same name
        return {n: np.asarray(f[n][()]) for n in names if n in f}


def _write_part(f, path, part, dims, shape, variables, coords) -> tuple[int, int]:
    """Check one job's points and coordinates against the plan and write its values; its range."""
    flat = part["point"]
    start, stop = (int(flat[0]), int(flat[-1]) + 1) if flat.size else (0, 0)
    if not np.array_equal(flat, np.arange(start, stop)):
        raise ValueError(f"job file {path}: its points are not one consecutive range; rerun that job")
    index = dict(zip(dims, np.unravel_index(flat, shape)))
    for d in dims:
        if not np.array_equal(part[d].astype(str) if part[d].dtype.kind in "OSU" else part[d],
                              np.asarray(dims[d])[index[d]]):
            raise ValueError(f"job file {path}: its {d!r} values disagree with the study's plan; rerun that job")
    for name, c in coords.items():  # values computed from the plan (e.g. <name>_used) against the job's
        if name in part:
            expected = np.asarray(c.values)[tuple(index[d] for d in c.dims)]
            if not np.allclose(part[name], expected, rtol=1e-15, atol=0.0, equal_nan=True):
                raise ValueError(f"job file {path}: its {name!r} values disagree with the study's plan; "
                                 "rerun that job")
    for block, offset, block_shape in flat_blocks(start, stop, shape):
        n = int(np.prod(block_shape))
        for v in variables:
            f[v][block] = part[v][offset:offset + n].reshape(block_shape)
    return start, stop


def _check_cover(ranges, dims, shape, total) -> None:
    """The jobs' ranges must tile 0..total without a gap or an overlap."""
    expected = 0
    for start, stop in sorted(ranges):
        if start > expected:
            break
        if start < expected:
            raise ValueError(f"two jobs hold the same points (from flat index {start}); rerun the study's jobs")
        expected = stop
    if expected != total:
        missing = np.unravel_index(expected, shape)
        where = ", ".join(f"{d}={dims[d][i]!r}" for d, i in zip(dims, missing))
        raise ValueError(f"the jobs do not cover the study: the point {where} is missing")


def open_study(name_or_path, results: str | os.PathLike = "results", *, lazy: bool = True):
    """A study's combined store as a dask-backed, lazily read :class:`xarray.Dataset`.

    ``name_or_path``: a study's name (``"ri_vs_T"`` → ``results/ri_vs_T.h5``) or a path.  The
    store's own chunks are the dask chunks, so a selection reads only the chunks it needs.
    ``lazy=False`` reads the whole store into memory instead (NumPy arrays, no dask; the file is
    closed on return): quicker for a small store, e.g. of at most :data:`lasmp.files.IN_MEMORY_BYTES`.

    Raises
    ------
    ValueError
        Naming the file and what is wrong: no such store (a name: with the stores there are in
        ``results``), a folder, no HDF5 file, a damaged or truncated one, or an HDF5 file that is
        no study store (:func:`lasmp.store.check_study_store`: the attributes, variables and
        dimensions a store has).
    """
    import h5py
    import xarray as xr

    from lasmp.store import check_study_store, reading

    lazy = check_flag("lazy", lazy)  # ("no" was taken as True)
    if not isinstance(name_or_path, (str, os.PathLike)):  # (3 was pathlib's TypeError, None the study 'None')
        raise ValueError(f"name_or_path = {name_or_path!r:.200} is not allowed: give a study's name (e.g. 'ri_vs_T') "
                         "or the path of its store")
    if not str(name_or_path).strip():
        raise ValueError("name_or_path is empty: give a study's name (e.g. 'ri_vs_T') or the path of its store")
    given = path = Path(name_or_path)
    named = path.suffix != ".h5" and not path.is_file()
    if named:  # a name (results/<name>/ is its job folder, not a store)
        path = Path(results) / f"{name_or_path}.h5"
    if not path.is_file() and given.is_dir():
        raise ValueError(f"{str(given)!r} is a folder: a study's store is the file {results}/<study>.h5 (the folder "
                         f"{results}/<study>/ holds its job files)")
    if not path.is_file():
        message = f"no study store {str(path)!r}: run the study first (snakemake --cores 2 {path.stem})"
        if named:
            stores = sorted(p.stem for p in Path(results).glob("*.h5"))
            message += (f"; the stores in {str(results)!r}: {', '.join(stores)}" if stores else
                        f"; {str(results)!r} holds no store" if Path(results).is_dir() else
                        f"; there is no folder {str(results)!r} in {str(Path.cwd())!r}")
        raise ValueError(message)
    if not h5py.is_hdf5(path):
        raise ValueError(f"{str(path)!r} is no HDF5 file (it does not begin as one): a study's store is the HDF5 "
                         "file the combine writes, results/<study>.h5")
    try:
        # (lazily through h5netcdf: a damaged chunk is then HDF5's own OSError when computed, README "Querying results")
        ds = xr.open_dataset(path, engine=LAZY_ENGINE if lazy else ENGINE, chunks={} if lazy else None)
    except OSError as error:  # (HDF5's messages name neither the file nor what it should be)
        raise ValueError(f"{str(path)!r} is not a complete study store (a damaged or truncated HDF5 file: {error}); "
                         "delete it and rerun the study, which combines it again from its job files") from None
    try:  # (any HDF5 file opens, e.g. as a Dataset of phony_dim_0)
        check_study_store(ds, path)
    except ValueError:
        ds.close()
        raise
    if not lazy:
        with ds, reading(path):  # (a chunk that fails its checksum, or cannot be read at all)
            return ds.load()
    return ds
