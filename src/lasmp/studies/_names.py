"""Study names: which names a study may have, and which two studies cannot be in one run.

A study's name is a path and a rule name at once (Snakefile, workflow/rules/studies.smk): the
study owns its store ``results/<name>.h5``, the folder ``results/<name>/`` of its job files and
exports, the folder ``logs/<name>/`` of its logs, and the Snakemake rules ``combine_<id>`` and
``draw_<id>`` (:func:`rule_identifier`).  So a name is letters, digits, ``_``, ``-`` and ``.``,
starting with a letter or digit (:data:`NAME`), and two studies of one run must not meet in any
of these (:func:`check_names`):

* their rule identifiers are the same (``a-b``, ``a.b`` and ``a_b`` are all ``a_b``);
* their names differ only in case (``A`` and ``a``): on a case-insensitive file system (macOS,
  Windows) ``results/A.h5`` and ``results/a.h5`` are one file;
* one's folder is another's store (``x.h5`` and ``x``: ``results/x.h5/`` and ``results/x.h5``),
  or a file of the run (a study ``summary.json`` and the run's ``results/summary.json``).

A name must also be a file's name on Windows, where a run's results may be read or rerun: not a device
Windows reserves (``con``, ``aux``, ``nul``, ``com1``, ..., in any case and whatever follows a ``.``:
``results/aux.h5`` cannot be made there) and not ending in ``.`` (Windows drops it: the folder
``results/x./`` would be ``results/x/``) — :data:`WINDOWS_DEVICES`.

The names of a run's studies come from two places a single JSON schema cannot see together (the
config's ``studies`` and the sweep files' stems), and "distinct after a mapping" is no JSON
schema, so the check is here, shared by :func:`lasmp.studies.plan` and
:func:`lasmp.pipeline.load_run`.
"""

from __future__ import annotations

import re
from collections.abc import Mapping

#: a study's name: letters, digits, '_', '-' and '.', starting with a letter or digit
NAME = re.compile(r"[A-Za-z0-9][A-Za-z0-9_.-]*")

#: what a name may be, in words (for the error messages)
ALLOWED = "letters, digits, '_', '-' and '.', starting with a letter or digit"

#: names Windows keeps for devices: no file's stem (before its first '.') may be one of them, in any case
WINDOWS_DEVICES = frozenset({"con", "prn", "aux", "nul", *(f"{d}{i}" for d in ("com", "lpt") for i in range(1, 10))})

#: files of the run as a whole (workflow/rules/summary.smk) that a study's folder must not be
RUN_FILES = {"results/summary.json": "the run's summary", "results/summary.tsv": "the run's summary table",
             "logs/summary.log": "the run's summary log"}


def rule_identifier(study: str) -> str:
    """The study's name as part of a Snakemake rule's name (``combine_<id>``, ``draw_<id>``).

    A rule's name is a Python identifier: every character but a letter, digit or ``_`` becomes
    ``_`` (``a-b`` and ``a.b`` → ``a_b``).  :func:`check_names` refuses two studies with the same one.
    """
    return re.sub(r"\W", "_", study)


def check_name(name, source: str | None = None) -> str:
    """Return ``name`` if it is a study name (:data:`NAME`).

    Raises
    ------
    ValueError
        ``<source>: study name <name> is not allowed: ...``, saying what is allowed (and, for a
        name YAML read as a number, a truth value or a date, to quote it).
    """
    where = f"{source}: " if source else ""
    if not isinstance(name, str):
        raise ValueError(f"{where}study name {name!r} ({type(name).__name__}) is not allowed: a study's name is "
                         f"text of {ALLOWED} (in YAML, quote a name that reads as a number, a truth value or a "
                         f"date: '{name}':)")
    if not NAME.fullmatch(name):
        raise ValueError(f"{where}study name {name!r} is not allowed: use {ALLOWED}")
    device = name.split(".")[0]
    if device.casefold() in WINDOWS_DEVICES:
        raise ValueError(f"{where}study name {name!r} is not allowed: Windows keeps {device!r} for a device (in any "
                         f"case, whatever follows a '.'), so results/{name}.h5 could not be made there; choose "
                         "another name")
    if name.endswith("."):
        raise ValueError(f"{where}study name {name!r} is not allowed: it ends in '.', which Windows drops from a "
                         f"folder's name (results/{name}/ would be results/{name.rstrip('.')}/); choose another name")
    return name


def study_paths(name: str) -> dict[str, str]:
    """What study ``name`` owns in the working directory: path → what it is (a folder ends in ``/``)."""
    return {f"results/{name}.h5": "store", f"results/{name}/": "folder of job files and exports",
            f"logs/{name}/": "folder of logs"}


def check_names(sources: Mapping[str, str]) -> None:
    """Check the names of a run's studies, each alone and against the others.

    Parameters
    ----------
    sources : mapping of str to str
        Study name → where it is defined (``config``, or the sweep file's path), in the order
        the studies were read; a message about a study names it.

    Raises
    ------
    ValueError
        ``<file>: study name <name> is not allowed: ...`` for a name that is not :data:`NAME`;
        otherwise naming both studies and their files if their Snakemake rules would have the same
        names (:func:`rule_identifier`; Snakemake's own error named neither), if they differ only in
        case, or if one's folder would be another's store or a file of the run (:data:`RUN_FILES`).
    """
    identifiers: dict[str, str] = {}
    owners = {path: (None, what) for path, what in RUN_FILES.items()}  # path casefolded → (study, what)
    seen = {path: path for path in RUN_FILES}  # path casefolded → the path as written
    for name, source in sources.items():
        check_name(name, source)
        ident = rule_identifier(name)
        other = identifiers.setdefault(ident, name)
        if other != name:
            raise ValueError(
                f"{source}: study {name!r} and {sources[other]}: study {other!r} would share the Snakemake rules "
                f"'combine_{ident}' and 'draw_{ident}' (a rule's name is the study's with every character but a "
                "letter, digit or '_' written '_'): rename one of them; study names are letters, digits, '_', '-' "
                "and '.', and must stay distinct when '-' and '.' are read as '_'")
        for path, what in study_paths(name).items():
            key = path.rstrip("/").casefold()
            if key not in owners:
                owners[key], seen[key] = (name, what), path
                continue
            other, its = owners[key]
            if other is not None and name.casefold() == other.casefold():
                raise ValueError(
                    f"{source}: study {name!r} and {sources[other]}: study {other!r} differ only in case: on a "
                    f"case-insensitive file system (macOS, Windows) their stores results/{name}.h5 and "
                    f"results/{other}.h5 are one file, and their folders results/{name}/ and results/{other}/ "
                    "one folder: rename one of them; study names must stay distinct when upper and lower case "
                    "are read alike")
            theirs = (f"{its} {seen[key]}" if other is None
                      else f"the {its} {seen[key]} of {sources[other]}: study {other!r}")
            case = ("" if path.rstrip("/") == seen[key].rstrip("/")
                    else " (on a case-insensitive file system: macOS, Windows)")
            raise ValueError(f"{source}: study {name!r}: its {what} {path} would be {theirs}{case}: rename "
                             + ("the study" if other is None else "one of them"))
