"""A FOLD pattern from a configuration entry: what the pipeline's ``pattern: {fold: ...}`` calls.

The entry (YAML shown; coordinates in metres, after ``scale``)::

    pattern:
      fold: patterns/sheet.fold          # the file, relative to base_dir
      name: sheet                        # the store's pattern name (default: the file's stem)
      scale: 0.001                       # metres per file unit (overrides the file's frame_unit)
      frame: 0                           # 0 = key frame … n - 1 (not counted from the end)
      flat_folds: bending                # or fold
      fold_angles: fold                  # or rest, ignore
      angle_tol: 0.05                    # deg: a 3-D file's fold angles against its geometry
      scheme: N5B8                       # or N4B5
      KB: 10.0                           # N; default KF
      materials: {mu: 2.5e8, KF: 1.0, Kstar: 1.0}      # (area, theta1, theta2 in deg)
      supports:
        - {nodes: {z: min}, fix: z}
        - {nodes: {nearest: [0, 0, 0]}, fix: xyz}
        - {nodes: [4, 7], fix: [1, 1, 0]}
      loads:
        - {nodes: {x: min}, force: [3.0, 0, 0]}        # N on each selected node
        - {nodes: {index: 12}, follower: face, magnitude: 2.0, direction: [0, 0, 1]}
      response: {fold_angle: {assignment: M, nearest: [0.01, 0.02, 0]}}
      light: {edges: folds}              # the light-reactive folds (an edge selector)
      options: {initial_step: 0.05}      # path options and material overrides

Entries a lasmp-written file carries (supports, loads, response, materials) may be left out.
Selectors: :mod:`lasmp.origami.fold.select`.  Every error names the entry's key, e.g.
``pattern.supports[1].nodes: node selector {'z': 'mid'} ...`` (``where=`` gives the head).

:func:`resolve` fixes an entry for a pipeline job (the file's absolute path and its content
hash ``sha256``, which :func:`from_config` checks again), :func:`light_mask` turns the light
selection into the cycle's stage mask.
"""

from __future__ import annotations

import hashlib
from collections.abc import Mapping
from pathlib import Path
from typing import NamedTuple

import numpy as np

from lasmp.origami.fold.pattern import read
from lasmp.origami.fold.select import fold_indices
from lasmp.params.checks import suggest

READ_KEYS = ("scale", "frame", "flat_folds", "fold_angles", "angle_tol")
PROBLEM_KEYS = ("supports", "loads", "response", "materials", "scheme", "KB", "name")
KEYS = ("fold", *READ_KEYS, *PROBLEM_KEYS, "light", "options")
#: what :func:`resolve` adds: the file's content hash (checked by :func:`from_config`)
HASH_KEY = "sha256"


class FoldSetup(NamedTuple):
    """What :func:`from_config` makes: the pattern read, its problem, and the indices (into
    ``problem.folds``, the history's ``fold``) of the light-reactive folds."""

    pattern: object
    problem: object
    light_folds: np.ndarray


def file_hash(path) -> str:
    """SHA-256 (hex) of a file's bytes."""
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def _path(entry, base_dir, where) -> Path:
    if not isinstance(entry, Mapping) or "fold" not in entry:
        raise ValueError(f"{where} {entry!r:.200}: expected a mapping with the key 'fold' (the FOLD file)")
    for key in entry:
        if key not in (*KEYS, HASH_KEY):
            raise ValueError(f"{where}: unknown key {key!r}{suggest(str(key), KEYS)}; allowed: {', '.join(KEYS)}")
    if not isinstance(entry["fold"], (str, Path)) or not str(entry["fold"]):
        raise ValueError(f"{where}.fold = {entry['fold']!r}: expected the path of a FOLD file")
    path = Path(entry["fold"])
    if base_dir is not None and not path.is_absolute():
        path = Path(base_dir) / path
    if not path.is_file():
        relative = "" if Path(entry["fold"]).is_absolute() or base_dir is None else f" (relative to {base_dir})"
        raise ValueError(f"{where}.fold: {entry['fold']}: no such file{relative}")
    return path.resolve()


def resolve(entry: Mapping, base_dir=None, *, where: str = "pattern") -> dict:
    """The entry with ``fold`` made an absolute path and the file's ``sha256`` added: what a
    pipeline job needs to rebuild the problem (and what names its job, so that editing the
    file reruns it).  Only the file is checked here; :func:`from_config` checks the rest."""
    path = _path(entry, base_dir, where)
    return {**dict(entry), "fold": str(path), HASH_KEY: file_hash(path)}


def _key(where, message):
    """``where.key: rest`` for an error message that starts with one of the entry's keys."""
    head = message.split(":", 1)[0].split("[", 1)[0].split(" ", 1)[0]
    if message.startswith("unknown option"):
        return f"{where}.options: {message}"
    if head not in KEYS:
        return f"{where}: {message}"
    return f"{where}.{message}" if message[len(head):][:1] in (":", "[") else f"{where}.{head}: {message}"


def _check_selectors(pattern, entry, where):
    """The supports', loads', response's and light's selectors, each error naming its key."""
    def pick(key, selector, edges=False):
        try:
            return pattern.select_edges(selector) if edges else pattern.select_nodes(selector)
        except ValueError as error:
            raise ValueError(f"{where}.{key}: {error}") from None

    for group in ("supports", "loads"):
        rows = entry.get(group)
        if rows is None:
            continue
        if isinstance(rows, (str, bytes, Mapping)) or not isinstance(rows, (list, tuple)):
            raise ValueError(f"{where}.{group} = {rows!r:.200}: expected a list of entries")
        for r, row in enumerate(rows):
            if not isinstance(row, Mapping):
                continue  # rows (node, fix_x, fix_y, fix_z) or load objects: checked by the problem
            if group == "supports" and set(row) != {"nodes", "fix"}:
                raise ValueError(f"{where}.supports[{r}] {dict(row)!r}: expected the keys 'nodes' and 'fix'")
            pick(f"{group}[{r}].nodes", row.get("nodes", "all"))
    response = entry.get("response")
    if isinstance(response, Mapping) and len(response) == 1 and "type" not in response:
        (kind, value), = response.items()
        if kind == "fold_angle":
            pick("response.fold_angle", value, edges=True)
        elif kind == "relative_height" and isinstance(value, Mapping) and set(value) == {"top", "bottom"}:
            for side in ("top", "bottom"):
                pick(f"response.relative_height.{side}", value[side])
    light = entry.get("light", {"edges": "folds"})
    if not isinstance(light, Mapping) or set(light) != {"edges"}:
        raise ValueError(f"{where}.light = {light!r:.200}: expected {{'edges': <edge selector>}}")
    return pick("light.edges", light["edges"], edges=True)


def from_config(entry: Mapping, base_dir=None, *, where: str = "pattern") -> FoldSetup:
    """Read the FOLD file of a configuration ``entry`` (see module docstring) and build its problem.

    Parameters
    ----------
    entry : mapping
        The entry; with ``sha256`` (from :func:`resolve`) the file must still have that content.
    base_dir : path, optional
        What a relative ``fold`` path is relative to (default: the working directory).
    where : str
        The entry's key in the configuration, the head of every error message.

    Raises
    ------
    ValueError
        ``<where>.<key>: ...`` naming the key at fault: an unknown key (with a suggestion), a
        missing file or one that changed since :func:`resolve`, errors of
        :func:`~.pattern.read` (malformed FOLD), selectors that are malformed or select nothing,
        no loads, errors of :meth:`~.pattern.FoldPattern.problem` (e.g. supports leaving a
        rigid-body mode), a light selection with an edge that is no fold.
    """
    path = _path(entry, base_dir, where)
    if HASH_KEY in entry and file_hash(path) != entry[HASH_KEY]:
        raise ValueError(f"{where}.fold: {path} changed since the study was planned (its sha256 is no longer "
                         f"{entry[HASH_KEY]}); plan again (rerun snakemake)")
    try:
        pattern = read(path, **{k: entry[k] for k in READ_KEYS if k in entry})
    except ValueError as error:
        raise ValueError(f"{where}.fold: {entry['fold']}: {error}") from None
    edges = _check_selectors(pattern, entry, where)
    options = entry.get("options", {})
    if not isinstance(options, Mapping):
        raise ValueError(f"{where}.options = {options!r:.200}: expected a mapping of path options")
    try:
        problem = pattern.problem(**{k: entry[k] for k in PROBLEM_KEYS if k in entry}, **dict(options))
    except ValueError as error:
        raise ValueError(_key(where, str(error))) from None
    except TypeError as error:  # a misspelt option reaches the builder as an unexpected keyword
        raise ValueError(f"{where}.options: {error}") from None
    if not problem.loads:
        raise ValueError(f"{where}.loads: none given and the file has no file_lasmp:loads; give a list of "
                         "{nodes: <selector>, force: [fx, fy, fz]} (N on each node)")
    folds = fold_indices(problem, edges)
    if np.any(folds < 0):
        e = int(edges[np.argmax(folds < 0)])
        raise ValueError(f"{where}.light: edge {e} ({pattern.assignment[e]}, {pattern.kind[e]}) has no folding "
                         "hinge; the light selects folds (M, V, U, and F with flat_folds: fold)")
    return FoldSetup(pattern, problem, folds)


def light_mask(setup: FoldSetup, scene=None) -> dict | None:
    """The cycle's stage ``mask`` that lights only ``setup.light_folds`` (None when it selects every
    fold: the cycle as for a built-in pattern).  The scene's other light-reactive families
    (``bars``, ``bending``) stay lit in full; with folds not light-reactive, the selection is moot."""
    from lasmp.origami.cycle import light_reactive_families

    s = setup.problem.structure
    lit = np.unique(np.asarray(setup.light_folds, dtype=np.int64))
    _, families = light_reactive_families(scene)
    if lit.size == s.n_folds or "folds" not in families:
        return None
    sizes = {"folds": s.n_folds, "bars": len(s.bars), "bending": len(s.bends)}
    names = {"folds": "folds", "bars": "bars", "bends": "bending"}
    mask = {names[f]: np.arange(sizes[names[f]]).tolist() for f in families if sizes[names[f]]}
    mask["folds"] = lit.tolist()
    return mask


def _selector_schema(edges: bool) -> dict:
    """JSON schema of a node (or edge) selector (:mod:`lasmp.origami.fold.select`)."""
    from lasmp.origami.fold.select import EDGE_KEYS, NODE_KEYS
    from lasmp.origami.fold.spec import ASSIGNMENTS

    number, index = {"type": "number"}, {"type": "integer", "minimum": 0}
    point = {"type": "array", "items": number, "minItems": 3, "maxItems": 3}
    coordinate = {"if": {"type": "string"}, "then": {"enum": ["min", "max"]}, "else": number}
    properties = {"index": {"if": {"type": "array"}, "then": {"type": "array", "items": index}, "else": index},
                  "x": coordinate, "y": coordinate, "z": coordinate,
                  "box": {"type": "array", "items": point, "minItems": 2, "maxItems": 2},
                  "near": point, "radius": {"type": "number", "minimum": 0}, "nearest": point}
    words = ["all"]
    if edges:
        one = {"enum": list(ASSIGNMENTS)}
        kinds = {"enum": ["boundary", "fold", "bend"]}
        properties["assignment"] = {"if": {"type": "array"}, "then": {"type": "array", "items": one}, "else": one}
        properties["kind"] = {"if": {"type": "array"}, "then": {"type": "array", "items": kinds}, "else": kinds}
        words += ["folds", "bends", "boundary"]
    criteria = {"type": "object", "minProperties": 1, "additionalProperties": False,
                "propertyNames": {"enum": list(EDGE_KEYS if edges else NODE_KEYS)}, "properties": properties}
    what = "edges (by midpoint)" if edges else "nodes"
    return {"description": f"{what}: an index, a list of indices, {' / '.join(map(repr, words))}, a mapping of "
                           f"criteria ({', '.join(properties)}) or a list of mappings (their union)",
            "if": {"type": "object"}, "then": criteria,
            "else": {"if": {"type": "array"},
                     "then": {"type": "array", "minItems": 1,
                              "items": {"if": {"type": "object"}, "then": criteria, "else": index}},
                     "else": {"if": {"type": "string"}, "then": {"enum": words}, "else": index}}}


def schema() -> dict:
    """JSON schema of a configuration entry (see module docstring), for the study schema
    (:mod:`lasmp.config_schema`; ``#/$defs/real`` is its number)."""
    from lasmp.origami.fold.pattern import FLAT_FOLDS, FOLD_ANGLES

    nodes, edges = _selector_schema(False), _selector_schema(True)
    vector = {"type": "array", "items": {"type": "number"}, "minItems": 3, "maxItems": 3}
    support = {"type": "object", "required": ["nodes", "fix"], "additionalProperties": False,
               "properties": {"nodes": nodes, "fix": {
                   "description": "the fixed axes: a string of x, y, z or [fix_x, fix_y, fix_z] of 0/1",
                   "if": {"type": "string"}, "then": {"pattern": "^[xyz]+$"},
                   "else": {"type": "array", "items": {"enum": [0, 1]}, "minItems": 3, "maxItems": 3}}}}
    load = {"type": "object", "additionalProperties": False, "required": ["nodes"],
            "dependentRequired": {"follower": ["magnitude"]},
            "description": "{nodes, force: [fx, fy, fz]} (N on each node) or {nodes, follower: face | {face: f}, "
                           "magnitude, direction}",
            "properties": {"nodes": nodes, "force": vector, "magnitude": {"type": "number"}, "direction": vector,
                           "follower": {"if": {"type": "object"},
                                        "then": {"type": "object", "required": ["face"], "additionalProperties": False,
                                                 "properties": {"face": {"type": "integer", "minimum": 0}}},
                                        "else": {"const": "face"}}}}
    real = {"$ref": "#/$defs/real"}
    return {
        "description": "a FOLD crease pattern (lasmp.origami.fold.config): the file, relative to the working "
                       "directory, with its supports, loads, response and light",
        "type": "object", "required": ["fold"], "additionalProperties": False,
        "properties": {
            "fold": {"description": "the .fold file, relative to the working directory (or absolute)",
                     "type": "string", "minLength": 1},
            "name": {"description": "the pattern's name in the store (default: the file's stem)",
                     "type": "string", "pattern": r"^[A-Za-z0-9][A-Za-z0-9_.-]*$"},
            "scale": {"description": "metres per file unit (overrides the file's frame_unit)",
                      "type": "number", "exclusiveMinimum": 0},
            "frame": {"description": "the frame to read: 0 (key frame) … n - 1", "type": "integer", "minimum": 0},
            "flat_folds": {"enum": list(FLAT_FOLDS)},
            "fold_angles": {"enum": list(FOLD_ANGLES)}, "scheme": {"enum": ["N5B8", "N4B5"]},
            "angle_tol": {"description": "deg: how far a 3-D file's edges_foldAngle may be from the angle its "
                                         "geometry folds the edge to (lasmp.origami.fold.read; default 0.05)",
                          "type": "number", "exclusiveMinimum": 0},
            "KB": {"description": "bending modulus of the panels (N)", **real},
            "materials": {"type": "object", "additionalProperties": False,
                          "properties": {k: real for k in ("mu", "KF", "Kstar", "area", "theta1", "theta2")}},
            "supports": {"type": "array", "minItems": 1, "items": support},
            "loads": {"type": "array", "minItems": 1, "items": load},
            "response": {"type": "object", "minProperties": 1, "maxProperties": 1, "additionalProperties": False,
                         "properties": {"fold_angle": edges, "relative_height": {
                             "type": "object", "required": ["top", "bottom"], "additionalProperties": False,
                             "properties": {"top": nodes, "bottom": nodes}}}},
            "light": {"description": "the light-reactive folds: {edges: <edge selector>} (default: every fold)",
                      "type": "object", "required": ["edges"], "additionalProperties": False,
                      "properties": {"edges": edges}},
            "options": {"description": "path options (initial_step, max_increments, ...) and material overrides",
                        "type": "object"},
        },
    }
