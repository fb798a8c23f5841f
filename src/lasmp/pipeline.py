"""What the Snakefile needs from lasmp: every study of a run, validated, planned, with figures.

:func:`load_run` reads the config's studies and the sweep files, checks each study against
the generated schema (:mod:`lasmp.config_schema`) and plans it (:mod:`lasmp.studies`) —
all before any job runs — and returns a :class:`Run`: the studies, their jobs, figures and
exports.  Every error names the file (or ``config``), the study and the key.

A figure is ``results/figures/<stem>.png`` and ``.svg``; one whose spec has an ``animation``
(``{plot, caption}``: a function returning an object with ``save(path)``) also has
``results/figures/<stem>.gif`` (:func:`figure_paths`).  A kind with an ``exports(study)``
method names further files its figure stage writes from the store (the origami cycles as
FOLD files, ``results/<study>/fold/*.fold``); :func:`draw_figures` writes them all.

Importing this module (the Snakefile does, at parse time) must stay cheap: no solver,
matplotlib or mpmath is imported here or by the planning code.
"""

from __future__ import annotations

import glob
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path

from lasmp.config_schema import validate_study
from lasmp.studies import check_names, figure_specs, kind, plan_study, rule_identifier  # noqa: F401


@dataclass
class Run:
    """The studies of one run.

    Attributes
    ----------
    studies : dict
        Study name → :class:`lasmp.sweep.Study`.
    figures : dict
        Figure stem → spec (:func:`lasmp.studies.figure_specs`).
    sources : dict
        Study name → where it was defined (``config`` or the sweep file's path).
    exports : dict
        Path → ``{study, write, sel, spec}``: a file the study's figure stage writes from its
        store by ``write`` = "module:function" (called with the store at ``sel``, ``spec`` and
        the path).
    """

    studies: dict
    figures: dict
    sources: dict = field(default_factory=dict)
    exports: dict = field(default_factory=dict)

    @property
    def jobs(self) -> dict:
        """(study, job name) → Job."""
        return {(job.study, job.name): job for study in self.studies.values() for job in study.jobs}

    def figures_of(self, study: str) -> list[str]:
        """Figure stems of one study, in order."""
        return [stem for stem, spec in self.figures.items() if spec["study"] == study]

    def exports_of(self, study: str) -> list[str]:
        """Paths of the files one study's figure stage exports, in order."""
        return [path for path, spec in self.exports.items() if spec["study"] == study]

    def default_studies(self) -> list[str]:
        """Studies the default target computes (kinds that time things are left out)."""
        return [name for name, s in self.studies.items() if kind(s.kind).default_target]


def _load_yaml(stream):
    """YAML ``stream`` (text or a file) as plain data, as ``yaml.safe_load`` reads it: by PyYAML's C parser
    where it is built (libyaml, 8x faster: the Snakefile reads every sweep file at each parse), its
    pure-Python one otherwise; the same resolver and constructor either way."""
    import yaml

    return yaml.load(stream, Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))


def read_sweeps(pattern: str) -> dict[str, tuple[str, object]]:
    """Study name (the file's stem) → (path, contents) for each file matching ``pattern``.

    Raises
    ------
    ValueError
        Naming the file, if it is not valid YAML.
    """
    import yaml

    out = {}
    for path in sorted(glob.glob(pattern)):
        try:
            with open(path) as handle:
                out[Path(path).stem] = (path, _load_yaml(handle))
        except yaml.YAMLError as error:
            raise ValueError(f"{path}: not valid YAML: {error}") from None
    return out


def config_sources(config_files) -> dict[str, str]:
    """Study name → the config file that defines it (the last of ``config_files`` whose ``studies``
    names it, as Snakemake merges them); files that do not read as YAML mappings are passed over."""
    import yaml

    sources = {}
    for path in config_files:
        try:
            studies = (_load_yaml(Path(path).read_text()) or {}).get("studies") or {}
        except (OSError, yaml.YAMLError, AttributeError):
            continue
        sources.update({name: str(path) for name in studies} if isinstance(studies, Mapping) else {})
    return sources


def load_run(config: Mapping, sweeps: Mapping[str, tuple[str, object]] | None = None, config_files=()) -> Run:
    """Validate and plan every study of a run.

    Parameters
    ----------
    config : mapping
        The Snakemake config (config/config.yaml merged with any ``--configfile``), already
        checked against workflow/schemas/config.schema.yaml.
    sweeps : mapping, optional
        Study name → (path, contents) of the sweep files (default: :func:`read_sweeps` of
        ``config["sweeps"]``).
    config_files : sequence of str, optional
        The config files Snakemake read (config/config.yaml, any ``--configfile``): a message about
        a study defined in one names it (else "config").

    Raises
    ------
    ValueError
        ``<file>: study '<name>': <key>: <what is allowed>``; or, before any study is checked, a name
        that is not allowed or two studies that cannot be in one run, naming both and their files
        (:func:`lasmp.studies.check_names`: the same rule names, ``a-b`` and ``a_b``; names that
        differ only in case, ``A`` and ``a``).
    """
    if sweeps is None:
        sweeps = read_sweeps(config.get("sweeps", "config/sweeps/*.yaml"))
    settings = {k: config.get(k) for k in ("chunk_size", "max_points", "job_seconds")}
    sources = config_sources(config_files)
    entries = {name: (sources.get(name, "config"), study) for name, study in dict(config.get("studies") or {}).items()}
    for name, (path, study) in sweeps.items():
        if name in entries:
            raise ValueError(f"{path}: study {name!r} is defined twice: in the config and in {path}")
        entries[name] = (path, study)
    check_names({name: source for name, (source, _) in entries.items()})
    studies = {}
    for name, (source, study) in entries.items():
        validate_study(name, study, source)
        try:
            studies[name] = plan_study(name, study, **settings)
        except ValueError as error:
            text = str(error)
            prefix = f"study {name!r}"
            raise ValueError(f"{source}: {text if text.startswith(prefix) else f'{prefix}: {text}'}") from None
    exports = {}
    for study in studies.values():
        for spec in getattr(kind(study.kind), "exports", lambda s: [])(study):
            exports[spec["path"]] = {k: v for k, v in spec.items() if k != "path"}
    return Run(studies, figure_specs(studies), {n: s for n, (s, _) in entries.items()}, exports)


def serialize_params_without_pandas(persistence: type) -> None:
    """Make Snakemake record the jobs' params without importing pandas (0.35 s of every Snakemake start, measured).

    For the ``params`` rerun trigger (profiles/default) Snakemake turns each job's params into text; where pandas
    is installed (xarray needs it) it imports pandas to ask whether a value is a DataFrame, hashed if so, and
    otherwise takes the value's ``repr`` (Snakemake 9.27, ``PersistenceBase._serialize_param``: a property that
    picks ``_serialize_param_pandas`` or ``_serialize_param_builtin``). lasmp's params are plain data — the plan's
    dicts, lists, strings and numbers, never a pandas object — so ``_serialize_param_builtin`` gives the same
    text: the params recorded before this change still match, and no job reruns. Replaced once, and only
    where Snakemake's property is still what it was.

    Parameters
    ----------
    persistence : type
        ``snakemake.persistence.PersistenceBase``.
    """
    if isinstance(vars(persistence).get("_serialize_param"), property) and \
            hasattr(persistence, "_serialize_param_builtin"):
        persistence._serialize_param = property(lambda self: self._serialize_param_builtin)


def keep_stores_by_link(backups: type, stores) -> None:
    """Make Snakemake keep a study's previous store by a hard link, not a whole copy, while it recombines.

    A combine's output, the store, is flagged ``update``: Snakemake does not delete it before the
    job, and to put it back if the job fails it first copies it, whole, to .snakemake/backups/ —
    before every recombine the time, the disk and the I/O of a second store (a 2 GiB store: 3-6 s
    here, more on a cluster's shared file system).  lasmp never writes into a store
    (:func:`lasmp.files.atomic_path` writes a new file and renames it onto the old one), so a hard
    link keeps the old store as well as the copy did (:func:`lasmp.files.keep_by_link`), and the
    old store is put back by a rename (:func:`lasmp.files.put_back`) where Snakemake copied it back
    into place.  Where no link can be made (another file system) Snakemake copies as before.

    A store whose job failed and of which no backup is left is kept, not handed to Snakemake
    (which finds "no backup" and removes the output "since it might be corrupted"): on a cluster
    the job's own process (``snakemake --mode remote``, the only one that backs the store up) has
    already put the previous store back, or — a member of a group job that failed for another
    member — replaced it with its new one, and the process that submitted the job then restores
    again (Snakemake 9.27, measured with the cluster-generic executor: every store of a failed
    group of combines was removed, the previous ones and the new ones).  Either way the file is
    whole: a store is only ever renamed into place complete, never written into.

    Parameters
    ----------
    backups : type
        Snakemake's class that backs up an ``update`` output (``snakemake.persistence.FileBackupMixin``:
        ``backup_output(path)``, ``restore_output(path)``, ``_get_backup_path(path)``); its two methods
        are replaced (once: the Snakefile may be parsed twice in one process), Snakemake's own kept for
        every path but ``stores``.
    stores : iterable of str
        The stores' paths as the rules name them (``results/<study>.h5``).
    """
    from lasmp import files

    if "_lasmp_stores" not in vars(backups):
        copy_backup, copy_restore = backups.backup_output, backups.restore_output

        def backup_output(self, path):
            path = Path(path)
            if str(path) in backups._lasmp_stores and path.is_file() and not path.is_symlink():
                try:
                    return files.keep_by_link(path, self._get_backup_path(path))
                except OSError:
                    pass
            return copy_backup(self, path)

        def restore_output(self, path):
            path, backup = Path(path), self._get_backup_path(Path(path))
            if str(path) in backups._lasmp_stores and not path.is_symlink():
                if backup.is_file():
                    try:
                        files.put_back(backup, path)
                        return True
                    except OSError:
                        pass
                elif not backup.exists() and path.is_file():  # put back or renewed by the job's own process
                    from snakemake.logging import logger

                    logger.warning(f"Kept {path}, whole (a store is only renamed into place complete): no backup "
                                   "of it is left, as the job's own process has put the previous store back, or "
                                   "written the new one before another job of its group failed.")
                    return True
            return copy_restore(self, path)

        backups.backup_output, backups.restore_output = backup_output, restore_output
    backups._lasmp_stores = frozenset(str(Path(s)) for s in stores)


#: where a figure's animation goes: in results/figures/, beside the figure's PNG and SVG
ANIMATIONS = "results/figures"


def figure_paths(stem: str, spec: Mapping) -> list[str]:
    """The files of one figure: ``results/figures/<stem>.png`` and ``.svg``, and with an
    ``animation`` in its spec ``results/figures/<stem>.gif``."""
    out = [f"results/figures/{stem}.{ext}" for ext in ("png", "svg")]
    if spec.get("animation"):
        out.append(f"{ANIMATIONS}/{stem}.gif")
    return out


def draw_figures(store_path, figures, exports=(), *, in_memory: bool = False) -> None:
    """The figure stage of one study: draw each figure from the store ``store_path`` (opened
    lazily; each reads only its selection) to its ``paths`` (:func:`figure_paths`), its
    animation to the ``.gif`` among them, and write each export to its ``path``.

    ``figures``: specs of :func:`lasmp.studies.figure_specs` with their ``paths``;
    ``exports``: specs of :attr:`Run.exports` with their ``path``; ``in_memory``: read the store
    whole first (a small one; no dask, ``lasmp.open_study(..., lazy=False)``).  Every file is
    written atomically.

    Raises
    ------
    lasmp.store.CorruptFiles
        Naming the store, if a chunk of it cannot be read (it fails its checksum, the file is
        truncated): HDF5's own OSError names no file.
    RuntimeError
        Naming the figure, its plot function and the store, if a figure cannot be drawn otherwise.
    """
    import importlib

    from lasmp import open_study, plots

    store = open_study(store_path, lazy=not in_memory)
    for spec in figures:
        try:
            still = [p for p in spec["paths"] if not str(p).endswith(".gif")]
            plots.save(plots.draw(store, spec), *still)
            for path in (p for p in spec["paths"] if str(p).endswith(".gif")):
                animation = spec["animation"]
                plots.draw(store, {"plot": animation["plot"], "sel": spec.get("sel"), "x": spec.get("x"),
                                   "options": animation.get("options", {})}).save(path)
        except Exception as error:  # the draw job fails (its store stays): say what to do
            _raise_if_damaged(store_path, error)
            raise RuntimeError(
                f"figure {Path(spec['paths'][0]).stem!r} ({spec['plot']}) could not be drawn from {store_path}: "
                f"{type(error).__name__}: {error}. The study's store and job files are kept: after a fix a rerun "
                "only draws again") from error
    for spec in exports:
        module, function = spec["write"].split(":")
        write = getattr(importlib.import_module(module), function)
        try:
            selected = store.sel(spec.get("sel") or {}).load()
        except OSError as error:
            _raise_if_damaged(store_path, error)
            raise
        write(selected, spec["spec"], spec["path"])


def _raise_if_damaged(store_path, error: BaseException) -> None:
    """Raise :class:`lasmp.store.CorruptFiles` naming the store if ``error`` (an OSError) came from reading it:
    the store is read back whole (:func:`lasmp.store.verify`) to tell a damaged store from, say, a figure
    file that could not be written."""
    from lasmp import store

    if isinstance(error, OSError):
        try:
            store.verify([store_path])
        except store.CorruptFiles as bad:
            raise store.CorruptFiles(bad.problems, store.DAMAGED) from error


def write_caption(folder, stem: str, spec: Mapping) -> str:
    """Write a figure's caption (reST) to ``folder/<stem>.rst`` if its text changed; return the path.

    The caption is the figure spec's ``caption`` (what the figure shows and which thesis figure it
    reproduces) followed by where the figure and its store are.
    """
    text = (spec.get("caption") or f"Figure ``{stem}``.") + (
        f"\n\nDrawn from ``results/{spec['study']}.h5`` by ``{spec['plot']}``.\n")
    path = Path(folder) / f"{stem}.rst"
    if not path.exists() or path.read_text() != text:
        from lasmp.store import atomic_path

        with atomic_path(path, own=True) as tmp:  # (two Snakemake parses in one folder may write it at once)
            tmp.write_text(text)
    return str(path.resolve())
