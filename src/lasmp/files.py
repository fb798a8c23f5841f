"""Files on disk, without xarray: the one atomic write, and the size of a store read whole.

Cheap to import (the standard library; h5py only inside :func:`stored_bytes`): the FOLD writer
uses it without xarray, the draw job (workflow/scripts/draw.py) decides with it, before
xarray is imported, whether to read its store whole, and the run's summary (:mod:`lasmp.summary`)
names a store it cannot read with :func:`reading`.  :mod:`lasmp.store` re-exports
:func:`atomic_path` and the damaged-file errors, :mod:`lasmp.streaming` :data:`IN_MEMORY_BYTES`.
"""

from __future__ import annotations

import errno
import os
from collections.abc import Iterator, Mapping
from contextlib import contextmanager
from pathlib import Path

#: a study whose arrays take at most this many bytes is combined in memory, with dask hidden
#: (:func:`grid_in_memory`), and a store of at most this many bytes is drawn from memory, with dask hidden
#: (workflow/scripts/draw.py)
IN_MEMORY_BYTES = 64 << 20

def fsync(path: str | os.PathLike, *, directory: bool = False) -> None:
    """Flush ``path`` (a file, or with ``directory`` a folder: its entries) from the OS's cache to the disk.

    Parameters
    ----------
    path : path
        The file or folder.
    directory : bool
        Whether ``path`` is a folder: synced only on POSIX (Windows cannot open one), and a file
        system that cannot sync a folder (``EINVAL``, ``ENOTSUP``) is passed over.

    Raises
    ------
    OSError
        If the file cannot be opened or its data not written (e.g. ``EIO``).
    """
    if directory and os.name != "posix":
        return
    # (Windows commits only a file opened for writing; POSIX syncs any descriptor)
    flags = (os.O_RDWR if os.name == "nt" else os.O_RDONLY) | (getattr(os, "O_DIRECTORY", 0) if directory else 0)
    fd = os.open(path, flags)
    try:
        os.fsync(fd)
    except OSError as error:
        if not (directory and error.errno in (errno.EINVAL, errno.ENOTSUP)):
            raise
    finally:
        os.close(fd)


@contextmanager
def atomic_path(path: str | os.PathLike, *, own: bool = False) -> Iterator[Path]:
    """Yield ``<path>.tmp`` to write to; on success sync it and rename it onto ``path`` (atomic).

    Every file lasmp writes goes through here.  Once the block has written and closed the
    ``.tmp`` file, its data are synced to the disk (:func:`fsync`), the file renamed onto
    ``path`` (``os.replace``), then the folder synced (POSIX), so that the rename itself is on
    the disk.  Without the first sync a crash of the machine soon after the rename could leave
    ``path`` naming a file whose data never reached the disk (empty or partly written: the
    kernel may write the rename before the data); without the second, the old file again.

    A failure (or a kill) before the rename leaves ``path`` as it was and at most the ``.tmp``
    file, which is removed on failure and never mistaken for a result.

    ``own=True``: ``<path>.<pid>.tmp``, a temporary file of this process's own, for a file that two
    processes may write at once (a figure's caption, written wherever Snakemake parses the workflow:
    two parses in one folder at once, as the test suite's two workers make, shared one ``.tmp``, and
    one's rename took the other's file away: FileNotFoundError in 40 % of 600 concurrent writes).
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f"{path.name}.{os.getpid()}.tmp" if own else path.name + ".tmp")
    try:
        yield tmp
        fsync(tmp)
        os.replace(tmp, path)
        fsync(path.parent, directory=True)
    finally:
        tmp.unlink(missing_ok=True)


def keep_by_link(path: str | os.PathLike, backup: str | os.PathLike) -> None:
    """Keep the file ``path`` under a second name, ``backup``: a hard link, no data copied.

    The previous version of a file that lasmp replaces only through :func:`atomic_path` (which
    renames a new file onto it, never writes into it) stays whole under ``backup`` until
    :func:`put_back` or an unlink.  A ``backup`` left by a killed run is replaced.

    Raises
    ------
    OSError
        If no hard link can be made (``backup`` on another file system, or one without links).
    """
    backup = Path(backup)
    backup.parent.mkdir(parents=True, exist_ok=True)
    backup.unlink(missing_ok=True)
    os.link(path, backup)


def put_back(backup: str | os.PathLike, path: str | os.PathLike) -> None:
    """Put the file ``backup`` (:func:`keep_by_link`) back as ``path``, atomically (a rename).

    If ``path`` is still the very file ``backup`` names (nothing was renamed onto it), only the
    second name is removed.

    Raises
    ------
    OSError
        If ``backup`` cannot be renamed onto ``path`` (e.g. another file system).
    """
    backup, path = Path(backup), Path(path)
    if path.exists() and os.path.samefile(backup, path):
        backup.unlink()
        return
    os.replace(backup, path)
    fsync(path.parent, directory=True)


def stored_bytes(path: str | os.PathLike) -> int:
    """Bytes of all of an HDF5 file's arrays once read (h5py: shapes and types only, no data read).

    Raises
    ------
    OSError
        If ``path`` cannot be opened as HDF5.
    """
    import h5py

    sizes = []
    with h5py.File(path, "r") as f:
        f.visititems(lambda _, item: sizes.append(item.size * item.dtype.itemsize)
                     if isinstance(item, h5py.Dataset) else None)
    return sum(sizes)


def point_variables(path: str | os.PathLike) -> int:
    """How many data variables of a job file run along its points, as xarray reads them (h5py only).

    Its 1-D datasets as long as ``point``, but ``point`` and the coordinates: those that a
    variable's CF ``coordinates`` attribute names (xarray's decoding of coordinates).

    Raises
    ------
    OSError
        If ``path`` cannot be opened as HDF5.
    KeyError
        If it has no ``point`` dataset.
    """
    import h5py

    with h5py.File(path, "r") as f:
        shape = f["point"].shape
        datasets = {name: item for name, item in f.items() if isinstance(item, h5py.Dataset)}
        coords = {"point"}
        for item in datasets.values():
            named = item.attrs.get("coordinates")
            if named is not None:
                coords.update((named.decode() if isinstance(named, bytes) else str(named)).split())
        return sum(1 for name, item in datasets.items() if item.shape == shape and name not in coords)


def grid_fits(total: int, variables: int, limit: int = IN_MEMORY_BYTES) -> bool:
    """Whether a grid study of ``total`` points and ``variables`` data variables is combined in memory:
    8 bytes a point for each within ``limit`` (:data:`IN_MEMORY_BYTES`). The one rule of
    :func:`lasmp.streaming.combine_grid` (which has read the variables) and of :func:`grid_in_memory`."""
    return int(total) * int(variables) * 8 <= limit


def grid_in_memory(total: int, first_job: str | os.PathLike, limit: int = IN_MEMORY_BYTES) -> bool:
    """Whether a grid study of ``total`` points is combined in memory (:func:`lasmp.streaming.combine_grid`).

    :func:`grid_fits` with the data variables of ``first_job`` along its points
    (:func:`point_variables`): what the combine job decides with, before xarray is imported,
    whether to hide dask (workflow/scripts/combine.py).

    Raises
    ------
    OSError, KeyError
        As :func:`point_variables`, if the job file cannot be read.
    """
    return grid_fits(total, point_variables(first_job), limit)


class CorruptFiles(ValueError):
    """Files that could not be read back: ``problems``, per file what went wrong, and what to do (``advice``)."""

    def __init__(self, problems: Mapping[str, str], advice: str = ""):
        self.problems = dict(problems)
        listing = "; ".join(f"{p}: {why}" for p, why in self.problems.items())
        super().__init__(f"{len(self.problems)} file(s) cannot be read: {listing}" + (f". {advice}" if advice else ""))


#: what to do about a file of lasmp's that cannot be read (a chunk fails its checksum, the file is truncated)
DAMAGED = ("The file is damaged (HDF5 verifies each chunk's Fletcher-32 checksum as it reads it): delete it and "
           "rerun the study; a job file is computed again, a study's store combined again from its job files")


def unreadable(path, error: BaseException) -> CorruptFiles:
    """The :class:`CorruptFiles` error for ``path``, which ``error`` (HDF5's OSError or netCDF-C's RuntimeError,
    naming no file) kept from being read, with what to do (:data:`DAMAGED`)."""
    return CorruptFiles({str(path): f"{type(error).__name__}: {error}"}, DAMAGED)


@contextmanager
def reading(path) -> Iterator[None]:
    """Read ``path`` inside this block: an OSError there (HDF5's, naming no file) or netCDF-C's RuntimeError
    ("NetCDF: HDF error", reading through :data:`lasmp.store.ENGINE`) becomes :func:`unreadable`'s
    :class:`CorruptFiles`, naming the file."""
    try:
        yield
    except OSError as error:
        raise unreadable(path, error) from error
    except RuntimeError as error:  # netCDF-C's for a chunk HDF5 could not read ("NetCDF: HDF error"); others pass
        if not str(error).startswith("NetCDF:"):
            raise
        raise unreadable(path, error) from error
