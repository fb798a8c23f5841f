"""Which patterns an origami study names: registered names and FOLD entries (config → jobs).

A study gives ``pattern`` (one) or ``patterns`` (a list); each is a registered pattern's name
or a FOLD entry (a file with its supports, loads, response and light;
:mod:`lasmp.origami.fold.config`).  :func:`study_patterns` checks them at plan time and
resolves each FOLD entry for the jobs; :func:`problem_of` rebuilds a job's problem from its spec.
"""

from __future__ import annotations

import json
from collections.abc import Mapping
from pathlib import Path

from lasmp.params.checks import check_choice
from lasmp.studies._names import NAME  # a pattern name is used in file names, as a study's
from lasmp.sweep import category


def pattern_names() -> tuple[str, ...]:
    """The registered origami patterns (:data:`lasmp.origami.patterns.PATTERNS`; no solver is imported)."""
    from lasmp.origami.patterns import PATTERNS

    return tuple(PATTERNS)


def patterns_schema() -> dict:
    """Schema of ``patterns``: one registered name, or a list of names and FOLD entries."""
    from lasmp.config_schema import names

    out = names("origami patterns: a registered name, or a list of names and FOLD files (mappings as for "
                "pattern)", pattern_names())
    out["then"]["items"] = {"if": {"type": "object"}, "then": fold_schema(), "else": out["then"]["items"]}
    return out


def fold_schema() -> dict:
    """Schema of a FOLD pattern entry (:func:`lasmp.origami.fold.config.schema`)."""
    from lasmp.origami.fold.config import schema

    return schema()


def _fold_name(entry: Mapping) -> str:
    """A FOLD entry's pattern name: its ``name``, else the file's stem."""
    return str(entry.get("name") or Path(str(entry["fold"])).stem)


def study_patterns(name: str, cfg: Mapping) -> tuple[list[str], dict]:
    """The study's pattern names (its ``pattern`` dimension) and, per FOLD pattern among them, its
    entry resolved for the jobs (:func:`lasmp.origami.fold.config.resolve`: the file's absolute
    path and SHA-256).  A FOLD entry is checked here in full — the file read, the problem built,
    the selectors applied — so that a bad one stops planning, naming the key.  A relative path
    is relative to the working directory.

    Raises
    ------
    ValueError
        ``study '<name>': <key>: ...`` (``pattern``, ``patterns[i]``, and the entry's key).
    """
    if "pattern" in cfg and "patterns" in cfg:
        raise ValueError(f"study {name!r}: give pattern (one) or patterns (a list), not both")
    if "pattern" in cfg:
        items = [("pattern", cfg["pattern"])]
    else:
        given = cfg.get("patterns", list(pattern_names()))
        if isinstance(given, (str, Mapping)):
            items = [("patterns", given)]
        else:
            if not given:
                category("patterns", given, pattern_names())  # "patterns is empty; allowed values: ..."
            items = [(f"patterns[{i}]", v) for i, v in enumerate(given)]
    names, folds = [], {}
    for where, value in items:
        if isinstance(value, Mapping):
            from lasmp.origami.fold.config import from_config, resolve

            pattern = _fold_name(value)
            if not NAME.fullmatch(pattern):
                raise ValueError(f"study {name!r}: {where}: the pattern name {pattern!r} (the file's stem) is not "
                                 "allowed in file names; give name: (letters, digits, '_', '-', '.')")
            try:
                from_config({**dict(value), "name": pattern}, Path.cwd(), where=where)  # errors name the path given
                entry = resolve({**dict(value), "name": pattern}, Path.cwd(), where=where)
            except ValueError as error:
                raise ValueError(f"study {name!r}: {error}") from None
            folds[pattern] = _plain(entry)
        else:
            pattern = check_choice(where, value, pattern_names())
        if pattern in names:
            raise ValueError(f"study {name!r}: {where}: the pattern name {pattern!r} is used twice; give a FOLD "
                             "entry its own name:")
        names.append(pattern)
    return names, folds


def problem_of(spec: Mapping):
    """(problem, stages) of a job: a registered pattern's problem and the study's stages, or a FOLD
    pattern's problem rebuilt from its entry (its file's SHA-256 checked) and the stages with its
    light selection as their mask (:func:`lasmp.origami.fold.config.light_mask`; a stage with its
    own mask keeps it)."""
    stages = spec.get("stages")
    if "fold" not in spec:
        from lasmp.origami import patterns

        return getattr(patterns, spec["pattern"])(), stages
    from lasmp.origami.fold.config import from_config, light_mask

    setup = from_config(spec["fold"], where=f"pattern {spec['pattern']!r}")
    mask = light_mask(setup, spec.get("scene"))
    if mask is not None:
        stages = [{"load_factor": 1.0, "mask": mask}] if stages is None else \
            [{**dict(stage), "mask": dict(stage).get("mask", mask)} for stage in stages]
    return setup.problem, stages


def _plain(value):
    """Plain JSON data of a config value (tuples as lists), for a job's spec."""
    return json.loads(json.dumps(value))
