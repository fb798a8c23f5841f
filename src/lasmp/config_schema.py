"""The JSON schema of one study, generated from the registries and the vocabulary.

The schema's lists — study kinds, their keys, geometries, named scenes, patterns, the
parameters a study may sweep or fix — are not written out anywhere: they come from
:data:`lasmp.studies.KINDS`, :data:`lasmp.geometries.GEOMETRIES` and
:mod:`lasmp.params.vocabulary`, so a new law, geometry, pattern or kind is in the schema as
soon as its module exists.  :func:`validate_study` checks a study against it before any plan
is made, with messages that name the file and the key::

    config/sweeps/x.yaml: study 'x': sweep: 'sigma_0' is not one of ['Ri', 'Ro', ...]

``python -m lasmp.config_schema`` prints the schema (YAML) for reading.
"""

from __future__ import annotations

from collections.abc import Mapping

REAL = {
    "description": "a number; strings such as \"1e5\" (YAML 1.1 reads 1e5 as a string) are accepted",
    "type": ["number", "string"],
    "pattern": r"^\s*[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?\s*$",
}

VALUES = {
    "description": "a list of numbers, or a range {start, stop, num, spacing}",
    "if": {"type": "array"},
    "then": {"type": "array", "minItems": 1, "items": {"$ref": "#/$defs/real"}},
    "else": {
        "type": "object",
        "additionalProperties": False,
        "required": ["start", "stop", "num"],
        "properties": {
            "start": {"$ref": "#/$defs/real"},
            "stop": {"$ref": "#/$defs/real"},
            "num": {"type": "integer", "minimum": 1},
            "spacing": {"enum": ["linear", "log"]},
        },
    },
}


def names(description: str, choices=None) -> dict:
    """Schema of a category key: one name or a non-empty list of distinct names (from ``choices``)."""
    item = {"enum": list(choices)} if choices is not None else {"type": "string"}
    return {"description": description, "if": {"type": "array"},
            "then": {"type": "array", "minItems": 1, "uniqueItems": True, "items": item}, "else": item}


def study_schema() -> dict:
    """The schema of one study (JSON Schema draft 2020-12), from the registries."""
    from lasmp.studies import KINDS, kind
    from lasmp.studies._base import COMMON_KEYS

    kinds = {name: kind(name) for name in KINDS}
    properties = {
        "kind": {"description": "what each point computes: " + "; ".join(
            f"{n}: {k.description}" for n, k in kinds.items()), "enum": list(kinds)},
        "description": {"type": "string"},
        "chunk_size": {"description": "parameter points per job (overrides the config's chunk_size)",
                       "type": "integer", "minimum": 1},
        "max_points": {"description": "largest grid this study may have (overrides the config's max_points)",
                       "type": "integer", "minimum": 1},
    }
    # each kind admits only its own keys, with its own schema for each (a key may mean different
    # things to two kinds: `scene` names scenes for the inflation kinds, gives options for origami)
    branches = []
    for n, k in kinds.items():
        own = {**k.schema(), "sweep": {
            "description": "parameter -> values; the study's grid is their outer product", "type": "object",
            "propertyNames": {"enum": list(k.sweepable())}, "additionalProperties": {"$ref": "#/$defs/values"}}}
        branches.append({"if": {"properties": {"kind": {"const": n}}, "required": ["kind"]},
                         "then": {"propertyNames": {"enum": [*COMMON_KEYS, *k.keys]}, "properties": own}})
    return {
        "$schema": "https://json-schema.org/draft/2020-12/schema",
        "title": "one study (an entry of `studies` in config/config.yaml, or a file config/sweeps/<name>.yaml)",
        "type": "object",
        "required": ["kind"],
        "$defs": {"real": REAL, "values": VALUES},
        "properties": properties,
        "allOf": branches,
    }


def _where(error) -> str:
    path = ".".join(str(p) for p in error.absolute_path)
    return f"{path}: " if path else ""


def validate_study(name: str, study, source: str | None = None) -> None:
    """Check one study against :func:`study_schema`.

    Raises
    ------
    ValueError
        ``<source>: study '<name>': <key>: <what is wrong>`` for the first error found
        (the most specific one jsonschema reports).
    """
    import jsonschema

    where = f"{source}: " if source else ""
    if not isinstance(study, Mapping):
        raise ValueError(f"{where}study {name!r} is empty or not a mapping of keys (kind, sweep, ...): "
                         f"got {study!r}")
    validator = jsonschema.Draft202012Validator(study_schema())
    errors = sorted(validator.iter_errors(study), key=lambda e: (-len(e.absolute_path), e.path))
    if errors:
        best = jsonschema.exceptions.best_match(errors)
        # a string that is not a number fails REAL's pattern: say so, not the pattern
        message = (f"{best.instance!r} is not a number" if best.validator == "pattern" and best.schema is REAL
                   # a sweep value that is neither list nor range (the schema's else branch says "object")
                   else f"{best.instance!r} is not a list of values or a range {{start, stop, num, spacing}} "
                        f"(for one value, fix the parameter: fixed: {{{best.path[-1]}: {best.instance!r}}})"
                   if best.validator == "type" and best.schema is VALUES["else"] else best.message)
        raise ValueError(f"{where}study {name!r}: {_where(best)}{message}")


if __name__ == "__main__":  # pragma: no cover - a reading aid
    import yaml

    print(yaml.safe_dump(study_schema(), sort_keys=False, allow_unicode=True))
