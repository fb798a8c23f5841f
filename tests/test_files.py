"""lasmp.files: the one atomic write of every file lasmp writes, synced to the disk before and after its rename."""

import errno
import os
import stat

import numpy as np
import pytest
import xarray as xr

from lasmp import files, store


def _write_job(path):
    return store.write_atomic(xr.Dataset({"x": ("i", np.arange(10.0))}), path)


def _write_store(path):
    from lasmp.streaming import write_store

    return write_store(xr.Dataset({"x": ("i", np.arange(10.0))}), path)


def _write_fold(path):
    from lasmp.origami import fold, patterns

    return fold.write(path, patterns.bird())


def _write_summary(path):
    from lasmp import summary

    summary.write({}, path)
    return path


def _write_caption(path):
    from lasmp.pipeline import write_caption

    return write_caption(path.parent, path.stem, {"study": "s", "plot": "m:f", "caption": "A caption."})


def _captions_in_turn(folder):
    """Write 300 captions, five stems over and over, each in a folder of its own: what a Snakemake parse does."""
    from pathlib import Path

    from lasmp.pipeline import write_caption

    for i in range(300):
        write_caption(Path(folder) / f"parse{i}", f"fig{i % 5}", {"study": "s", "plot": "m:f", "caption": f"c{i % 5}"})


def test_two_processes_writing_the_same_captions_at_once_both_succeed(tmp_path):
    """Two Snakemake parses in one folder at once (`make test`'s two workers both dry-run the repository's
    workflow) write the same captions: through one shared ``<caption>.tmp``, one process's rename took the
    other's file away (FileNotFoundError in 40 % of these writes); each process now has a temporary file of its own."""
    import multiprocessing

    with multiprocessing.get_context("fork").Pool(2) as pool:
        pool.map(_captions_in_turn, [tmp_path, tmp_path])  # (an error in either is raised here)
    for i in range(300):
        assert [p.name for p in (tmp_path / f"parse{i}").iterdir()] == [f"fig{i % 5}.rst"]
        assert (tmp_path / f"parse{i}" / f"fig{i % 5}.rst").read_text().startswith(f"c{i % 5}\n")


@pytest.fixture
def journal(monkeypatch):
    """The file system calls of an atomic write, in order: ``(call, inode[, size])``."""
    events = []
    real_fsync, real_replace = os.fsync, os.replace

    def fsync(fd):
        stat = os.fstat(fd)
        events.append(("fsync", stat.st_ino, stat.st_size))
        real_fsync(fd)

    def replace(src, dst):
        events.append(("replace", os.stat(src).st_ino))
        real_replace(src, dst)

    monkeypatch.setattr(os, "fsync", fsync)
    monkeypatch.setattr(os, "replace", replace)
    return events


@pytest.mark.parametrize("write, name", [(_write_job, "job.h5"), (_write_store, "study.h5"), (_write_fold, "bird.fold"),
                                         (_write_summary, "summary.json"), (_write_caption, "fig.rst")])
def test_every_writer_syncs_the_whole_file_before_its_rename_and_the_folder_after(tmp_path, journal, write, name):
    """Without the first sync a crash of the machine soon after the rename could leave the name on a file
    whose data never reached the disk; without the second, the rename itself could be lost."""
    path = write(tmp_path / "out" / name)
    written = os.stat(path)
    folder = os.stat(tmp_path / "out").st_ino
    assert [e[:2] for e in journal] == [("fsync", written.st_ino), ("replace", written.st_ino), ("fsync", folder)]
    assert journal[0][2] == written.st_size  # synced once complete (the writer closed it)
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == [name]


def test_a_file_whose_data_cannot_reach_the_disk_is_not_renamed_and_the_old_one_stays(tmp_path, monkeypatch):
    path = tmp_path / "s.h5"
    old = xr.Dataset({"x": ("a", [1.0, 2.0])})
    store.write_atomic(old, path)

    def failing(fd):
        raise OSError(errno.EIO, "Input/output error")

    monkeypatch.setattr(os, "fsync", failing)
    with pytest.raises(OSError, match="Input/output error"):
        store.write_atomic(xr.Dataset({"x": ("a", [3.0])}), path)
    monkeypatch.undo()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["s.h5"]
    xr.testing.assert_identical(store.open_store(path), old)


def test_a_folder_the_file_system_cannot_sync_is_passed_over_but_not_a_file(tmp_path, monkeypatch):
    """(Some network and FUSE file systems answer a folder's fsync with EINVAL: the file is synced and renamed;
    a file's EINVAL is an error, and nothing is renamed.)"""
    real = os.fsync

    def refusing(kind):
        def fsync(fd):
            if stat.S_IFMT(os.fstat(fd).st_mode) == kind:
                raise OSError(errno.EINVAL, "Invalid argument")
            real(fd)
        return fsync

    monkeypatch.setattr(os, "fsync", refusing(stat.S_IFDIR))
    with files.atomic_path(tmp_path / "a.txt") as tmp:
        tmp.write_text("done")
    assert (tmp_path / "a.txt").read_text() == "done"
    monkeypatch.setattr(os, "fsync", refusing(stat.S_IFREG))
    with pytest.raises(OSError, match="Invalid argument"), files.atomic_path(tmp_path / "b.txt") as tmp:
        tmp.write_text("done")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.txt"]


def test_store_reexports_the_one_atomic_write():
    assert store.atomic_path is files.atomic_path
