"""Snakemake's backup of a study's store while it recombines (the combine's output is flagged `update`):
a hard link to the old store, not a copy of it (lasmp.pipeline.keep_stores_by_link), with Snakemake's own
backup class. (The pipeline end to end: tests/workflow/test_pipeline.py, a failed combine.)"""

import errno
import os
from pathlib import Path

import pytest
from snakemake.persistence import FileBackupMixin

from lasmp.files import atomic_path
from lasmp.pipeline import keep_stores_by_link

STORE = Path("results/grid.h5")  # as Snakemake passes it: a Path, relative to the workdir


class Backups(FileBackupMixin):
    """The part of Snakemake's persistence that keeps an `update` output (in a subclass: the test leaves
    Snakemake's class as it is)."""

    def __init__(self, path):
        self.path = path


@pytest.fixture
def work(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    os.makedirs("results")
    with open(STORE, "wb") as handle:
        handle.write(b"old store " * 1000)
    keep_stores_by_link(Backups, [str(STORE), "results/other.h5"])
    return Backups(tmp_path / ".snakemake")


def recombine(text=b"new store"):
    with atomic_path(STORE) as tmp:  # what a combine does: a new file renamed onto the old
        tmp.write_bytes(text)


def test_the_old_store_is_kept_by_a_link_and_put_back_by_a_rename_when_the_job_fails_after_it(work):
    old = os.stat(STORE)
    work.backup_output(STORE)
    backup = work._get_backup_path(STORE)
    assert os.stat(backup).st_ino == old.st_ino and os.stat(STORE).st_nlink == 2  # no byte copied
    recombine()
    assert open(backup, "rb").read() == b"old store " * 1000  # the new store left the old file as it was
    assert work.restore_output(STORE) is True
    back = os.stat(STORE)
    assert (back.st_ino, back.st_mtime_ns, back.st_nlink) == (old.st_ino, old.st_mtime_ns, 1)
    assert not backup.exists()


def test_a_job_that_fails_before_its_rename_leaves_the_store_untouched(work):
    old = os.stat(STORE)
    work.backup_output(STORE)
    assert work.restore_output(STORE) is True  # (Snakemake then keeps the output: it is not "corrupted")
    now = os.stat(STORE)
    assert (now.st_ino, now.st_mtime_ns, now.st_nlink) == (old.st_ino, old.st_mtime_ns, 1)
    assert not work._get_backup_path(STORE).exists()


def test_a_job_that_succeeds_drops_the_link_and_keeps_the_new_store(work):
    work.backup_output(STORE)
    recombine()
    work.cleanup_backup(STORE)
    assert open(STORE, "rb").read() == b"new store" and not work._get_backup_path(STORE).exists()


def test_on_a_cluster_the_second_restore_keeps_the_store_the_jobs_own_process_left(work):
    """On a cluster the job's own process (`snakemake --mode remote`) backs the store up and, when the job fails,
    puts it back; then the process that submitted the job restores again and finds no backup. Snakemake's own
    restore then says "no backup found" and the output is removed "since it might be corrupted": with the
    cluster-generic executor every store of a failed group of combines was removed, previous and new alike."""
    old = os.stat(STORE)
    work.backup_output(STORE)  # the job's own process: its combine renames a new store in, then fails
    recombine()
    assert work.restore_output(STORE) is True
    assert work.restore_output(STORE) is True  # the submitting process: the previous store stays
    now = os.stat(STORE)
    assert (now.st_ino, now.st_mtime_ns) == (old.st_ino, old.st_mtime_ns)
    # a member of a failed group whose own combine succeeded: its process dropped the backup; the new store stays
    work.backup_output(STORE)
    recombine(b"the new store of a good member")
    work.cleanup_backup(STORE)
    assert work.restore_output(STORE) is True
    assert open(STORE, "rb").read() == b"the new store of a good member"
    # no store at all (a first combine that failed before its rename): nothing to keep, Snakemake's answer
    STORE.unlink()
    assert work.restore_output(STORE) is False and not STORE.exists()


def test_a_backup_left_by_a_killed_run_is_replaced(work):
    work.backup_output(STORE)
    recombine(b"the store of the killed run")  # Snakemake killed: the link is left in .snakemake/backups
    work.backup_output(STORE)
    assert os.stat(work._get_backup_path(STORE)).st_ino == os.stat(STORE).st_ino


def test_without_a_link_and_for_any_other_output_snakemake_copies_as_before(work, monkeypatch):
    other = Path("elsewhere/x.h5")
    other.parent.mkdir()
    other.write_bytes(b"x")
    work.backup_output(other)  # not a store: Snakemake's own copy
    assert os.stat(work._get_backup_path(other)).st_ino != os.stat(other).st_ino

    def no_links(src, dst):
        raise OSError(errno.EXDEV, "Invalid cross-device link")

    monkeypatch.setattr(os, "link", no_links)  # (.snakemake on another file system than results/)
    work.backup_output(STORE)
    assert os.stat(work._get_backup_path(STORE)).st_ino != os.stat(STORE).st_ino
    recombine()
    assert work.restore_output(STORE) is True
    assert open(STORE, "rb").read() == b"old store " * 1000


def test_installing_twice_wraps_snakemake_once_and_takes_the_new_stores(work):
    methods = Backups.backup_output, Backups.restore_output
    keep_stores_by_link(Backups, ["results/third.h5"])
    assert (Backups.backup_output, Backups.restore_output) == methods
    work.backup_output(STORE)  # no longer a store: copied
    assert os.stat(work._get_backup_path(STORE)).st_ino != os.stat(STORE).st_ino


def test_snakemake_backs_up_an_update_output_with_the_class_the_snakefile_changes():
    """(If a Snakemake release moved the backup elsewhere, the Snakefile's change would silently do nothing.)"""
    from snakemake.persistence import PersistenceBase

    assert PersistenceBase.backup_output is FileBackupMixin.backup_output
    assert PersistenceBase.restore_output is FileBackupMixin.restore_output
