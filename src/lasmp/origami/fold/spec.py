"""The FOLD format's fields (spec 1.1/1.2): reading a file, resolving its frames, checking types.

Every rejection is a ``ValueError`` naming the field, the index (and the frame when it is
not the key frame) and what was expected, e.g.::

    FOLD edges_vertices[3] (frame 2): vertex 17 is out of range; expected indices 0 … 11
"""

from __future__ import annotations

import json
import os
import sys
from collections.abc import Mapping
from pathlib import Path

import numpy as np

from lasmp.params.checks import check_count, check_number
from lasmp.params.origami import MAX_COORDINATE, MIN_EXTENT
from lasmp.params.vocabulary import LENGTH_RANGE

#: FOLD versions this reader knows (a file with a later file_spec is read, fields it knows)
SPEC_VERSION = 1.2
#: metres per unit of the FOLD ``frame_unit`` values with a physical meaning
UNITS = {"m": 1.0, "cm": 1e-2, "mm": 1e-3, "um": 1e-6, "nm": 1e-9, "in": 0.0254, "pt": 0.0254 / 72.0}
#: the FOLD edge assignments (spec 1.2) and their meaning
ASSIGNMENTS = {"B": "boundary", "M": "mountain", "V": "valley", "F": "flat", "U": "unassigned", "C": "cut",
               "J": "join"}
#: frame-level keys that describe the frame tree, never inherited
FRAME_TREE_KEYS = ("frame_parent", "frame_inherit")


def fold_error(field: str, index=None, frame: int = 0, message: str = "") -> ValueError:
    """A ``ValueError`` naming ``field``, its ``index`` and the ``frame`` (when not the key frame)."""
    where = field if index is None else f"{field}[{index}]"
    if frame:
        where += f" (frame {frame})"
    return ValueError(f"FOLD {where}: {message}")


def load(source) -> dict:
    """The FOLD dictionary of ``source``: a path (str or Path) to a ``.fold`` JSON file, or a
    mapping already in memory (copied, not changed)."""
    if isinstance(source, Mapping):
        return _plain(dict(source))
    if not isinstance(source, (str, os.PathLike)):
        raise ValueError(f"FOLD source {source!r:.80}: expected a path to a .fold file or a FOLD mapping, "
                         f"got {type(source).__name__}")
    path = Path(source)
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except json.JSONDecodeError as err:
        raise ValueError(f"FOLD file {path}: not valid JSON ({err})") from None
    except UnicodeDecodeError as err:  # (a ValueError naming no file)
        raise ValueError(f"FOLD file {path}: not UTF-8 text ({err.reason} at byte {err.start})") from None
    except OSError as err:  # (a missing file, a directory: as a study's entry says it)
        raise ValueError(f"FOLD file {path}: cannot be read ({err.strerror or err})") from None
    if not isinstance(data, dict):
        raise ValueError(f"FOLD file {path}: the top level must be a JSON object, got {type(data).__name__}")
    return data


#: JSON's own leaf types: returned as they are, tested first by exact type (a FOLD file's numbers
#: are most of its values; the ABC check of Mapping on each of them cost a draw job of 22 cycles 1.7 s)
_LEAVES = frozenset({float, int, str, bool, type(None)})


def _plain(value):
    """``value`` with NumPy arrays and scalars turned into lists and Python numbers (a FOLD
    dictionary built in memory may hold them)."""
    if type(value) in _LEAVES:
        return value
    if isinstance(value, (np.ndarray, np.generic)):
        return value.tolist()
    if isinstance(value, Mapping):
        return {k: _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [v if type(v) in _LEAVES else _plain(v) for v in value]
    return value


def frame_count(data: Mapping) -> int:
    """Number of frames: the key frame plus ``file_frames``."""
    frames = data.get("file_frames", [])
    if not isinstance(frames, list) or not all(isinstance(f, dict) for f in frames):
        bad = next((i for i, f in enumerate(frames) if not isinstance(f, dict)), None) if isinstance(frames, list) else None
        raise fold_error("file_frames", bad, message="expected a list of frame objects")
    return 1 + len(frames)


def check_frame(data: Mapping, frame) -> int:
    """``frame`` as a frame index of ``data``: an integer in 0 … n − 1 (0 the key frame, n the
    :func:`frame_count`); an integral float or a 0-d array is taken (:func:`check_count`).

    Raises
    ------
    ValueError
        ``frame = -1 is out of range: the file has 4 frame(s), 0 (key frame) … 3`` for anything else.
        A negative frame is not counted from the end (it was, and -1 silently read the last frame),
        as node and element indices are not.
    """
    n = frame_count(data)
    try:
        return check_count("frame", frame, 0, n - 1)
    except ValueError:
        last = f" (the last is {n - 1}: a negative frame is not counted from the end)" if _is_negative(frame) else ""
        raise ValueError(f"frame = {frame!r} is out of range: the file has {n} frame(s), 0 (key frame) … {n - 1}"
                         + last) from None


def _is_negative(value) -> bool:
    try:
        return not isinstance(value, (bool, np.bool_, str, bytes)) and np.ndim(value) == 0 and float(value) < 0
    except (TypeError, ValueError):
        return False


def resolve_frame(data: Mapping, frame: int = 0) -> dict:
    """Frame ``frame`` (0 = key frame, k = ``file_frames[k - 1]``, checked by :func:`check_frame`)
    with the properties it inherits (``frame_inherit: true`` from ``frame_parent``, recursively).

    A frame without ``frame_inherit`` (or with it false) stands alone; ``frame_inherit`` without
    ``frame_parent`` inherits nothing (there is no parent), as the spec reads.  ``file_*``
    properties are not frame properties and are left out.
    """
    frame, n = check_frame(data, frame), frame_count(data)
    frames = [{k: v for k, v in data.items() if not k.startswith("file_")}, *data.get("file_frames", [])]
    chain, k = [], frame
    while True:
        chain.append(k)
        props = frames[k]
        inherit = props.get("frame_inherit", False)
        if not isinstance(inherit, bool):
            raise fold_error("frame_inherit", frame=k, message=f"expected true or false, got {inherit!r}")
        if k == 0 or not inherit or "frame_parent" not in props:
            break
        parent = props["frame_parent"]
        if isinstance(parent, bool) or not isinstance(parent, int) or not 0 <= parent < n:
            raise fold_error("frame_parent", frame=k, message=f"expected a frame index 0 … {n - 1}, got {parent!r}")
        if parent in chain:
            raise fold_error("frame_parent", frame=k,
                             message=f"frames inherit in a cycle ({' -> '.join(map(str, chain + [parent]))})")
        k = parent
    out = {}
    for k in reversed(chain):  # ancestors first, the frame itself last
        out.update({key: v for key, v in frames[k].items() if key not in FRAME_TREE_KEYS})
    return out


def unit_scale(props: Mapping, scale, frame: int = 0) -> float:
    """Metres per coordinate unit: ``scale`` if given, else from ``frame_unit``.

    Raises
    ------
    ValueError
        When neither gives a physical length: ``frame_unit`` missing, ``"unit"`` or a custom
        string, and no ``scale``.
    """
    unit = props.get("frame_unit", "unit")
    if not isinstance(unit, str):
        raise fold_error("frame_unit", frame=frame, message=f"expected a string, got {unit!r}")
    if scale is not None:
        try:  # (one number: np.float32 or a 0-d array too, not a bool, a text or a list)
            return check_number("scale", scale, lower=LENGTH_RANGE[0], upper=LENGTH_RANGE[1])
        except ValueError:
            raise ValueError(f"scale = {scale!r} is out of range: must be a finite number > 0 (metres per unit), "
                             f"from {LENGTH_RANGE[0]:g} to {LENGTH_RANGE[1]:g}: a unit of 1 nm to 10⁹ m, the lengths "
                             "lasmp takes (lasmp.params.vocabulary.LENGTH_RANGE)") from None
    if unit in UNITS:
        return UNITS[unit]
    what = "is missing" if "frame_unit" not in props else f"is {unit!r}, which has no physical length"
    raise fold_error("frame_unit", frame=frame,
                     message=f"{what}; give scale= (metres per unit) or a frame_unit among {', '.join(UNITS)}")


def scaled_coords(props: Mapping, scale, frame: int = 0) -> tuple[np.ndarray, float]:
    """``vertices_coords`` in metres (:func:`check_coords` × :func:`unit_scale`) and the metres per unit.

    The structure must lie where :func:`lasmp.origami.structure.build_structure` takes it, with the
    same bounds (:data:`lasmp.params.origami.MAX_COORDINATE`, :data:`~lasmp.params.origami.MIN_EXTENT`):
    no coordinate beyond 10¹⁵ m in magnitude, and an extent (the largest side of its bounding box) of
    at least 10⁻¹⁵ m (at 1e300 m the bars' stiffness overflowed; at 1e-300 m the faces had no area).
    So every structure lasmp builds from lengths in LENGTH_RANGE, and writes, reads back (a BeelzeN
    of 10⁹ m arms reaches 2·10⁹ m).

    Raises
    ------
    ValueError
        ``FOLD vertices_coords: ...`` naming the coordinate or the extent, the scale it came from and
        the range.
    """
    x = check_coords(props, frame)
    metres = unit_scale(props, scale, frame)
    given = (f"scale = {metres:g} m per unit" if scale is not None
             else f"frame_unit {props.get('frame_unit')!r}, {metres:g} m per unit")
    allowed = (f"the structure must lie where build_structure takes it (lasmp.params.origami): every coordinate "
               f"at most {MAX_COORDINATE:g} m in magnitude, an extent of at least {MIN_EXTENT:g} m; give the "
               "scale= of the file's units (metres per unit)")
    v, a = np.unravel_index(int(np.argmax(np.abs(x))), x.shape)
    largest = float(abs(x[v, a]))
    if largest > MAX_COORDINATE / metres:  # (compared before multiplying: the product may overflow)
        raise fold_error("vertices_coords", int(v), frame, f"coordinate {'xyz'[a]} = {x[v, a]:.6g} units is "
                                                           f"{largest * metres:.3g} m ({given}): {allowed}")
    x = x * metres
    extent = float(np.max(np.ptp(x, axis=0)))
    if extent < MIN_EXTENT:
        raise fold_error("vertices_coords", frame=frame, message=f"the structure's extent is {extent:.3g} m "
                                                                  f"({given}): {allowed}")
    return x, metres


def _is_number(v) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def _is_index(v) -> bool:
    return isinstance(v, (int, np.integer)) and not isinstance(v, bool)


def _list(props, field, frame, required=True):
    if field not in props:
        if required:
            raise fold_error(field, frame=frame, message="missing; this field is required")
        return None
    value = props[field]
    if not isinstance(value, list):
        raise fold_error(field, frame=frame, message=f"expected a list, got {type(value).__name__}")
    return value


def check_coords(props, frame=0) -> np.ndarray:
    """``vertices_coords`` as an (n, 3) float array (2D coordinates get z = 0)."""
    coords = _list(props, "vertices_coords", frame)
    if not coords:
        raise fold_error("vertices_coords", frame=frame, message="empty; expected at least three vertices")
    out = np.zeros((len(coords), 3))
    for v, c in enumerate(coords):
        if not isinstance(c, list) or len(c) not in (2, 3) or not all(_is_number(a) for a in c):
            raise fold_error("vertices_coords", v, frame, f"expected [x, y] or [x, y, z] (numbers), got {c!r}")
        if not all(abs(a) <= sys.float_info.max for a in c):  # (NaN, ±inf, and an int beyond the floats)
            raise fold_error("vertices_coords", v, frame, f"expected finite numbers, got {c!r}")
        out[v, : len(c)] = c
    return out


def check_index_lists(props, field, n_vertices, frame=0, *, size=None, minimum=1, required=True):
    """A list of lists of vertex indices (``edges_vertices``: ``size=2``; ``faces_vertices``:
    ``minimum=3``), each index in range and none repeated within a list."""
    rows = _list(props, field, frame, required)
    if rows is None:
        return None
    expected = "two vertex indices" if size == 2 else f"a list of at least {minimum} vertex indices"
    out = []
    for r, row in enumerate(rows):
        if not isinstance(row, list) or not all(_is_index(v) for v in row) or \
                (size is not None and len(row) != size) or len(row) < minimum:
            raise fold_error(field, r, frame, f"expected {expected}, got {row!r}")
        for v in row:
            if not 0 <= v < n_vertices:
                raise fold_error(field, r, frame, f"vertex {v} is out of range; expected indices 0 … {n_vertices - 1}")
        if len(set(row)) != len(row):
            what = "joins a vertex to itself" if size == 2 else "repeats a vertex: it is not a simple polygon"
            raise fold_error(field, r, frame, f"{row} {what}")
        out.append([int(v) for v in row])
    return out


def check_per_edge(props, field, n_edges, frame=0, *, kind):
    """A per-edge list of strings (``kind="str"``) or numbers/null (``kind="number"``), one per edge."""
    rows = _list(props, field, frame, required=False)
    if rows is None:
        return None
    if len(rows) != n_edges:
        raise fold_error(field, frame=frame,
                         message=f"has {len(rows)} entries; expected one per edge of edges_vertices ({n_edges})")
    for e, value in enumerate(rows):
        if kind == "str" and not isinstance(value, str):
            raise fold_error(field, e, frame, f"expected a string, got {value!r}")
        if kind == "number" and value is not None and not (_is_number(value) and abs(value) <= sys.float_info.max):
            raise fold_error(field, e, frame, f"expected a finite number (degrees) or null, got {value!r}")
    return rows


def check_assignments(rows, frame=0) -> list:
    """``edges_assignment`` in upper case, each one of :data:`ASSIGNMENTS`."""
    out = []
    for e, a in enumerate(rows):
        if a.upper() not in ASSIGNMENTS:
            raise fold_error("edges_assignment", e, frame,
                             f"unknown assignment {a!r}; expected one of {', '.join(ASSIGNMENTS)}")
        out.append(a.upper())
    return out


def check_angle_range(rows, field, frame=0) -> np.ndarray:
    """Per-edge fold angles (degrees, null → NaN) in FOLD's range [−180, 180] (``edges_foldAngle``,
    ``edges_lasmp:restAngle``: lasmp's θ = π − σρ is then in [0, 2π], the range of its hinges'
    angles; 200° is not the −160° of the same faces but a rest angle θ0 < 0)."""
    angles = np.array([np.nan if a is None else float(a) for a in rows])
    for e, rho in enumerate(angles):
        if not (np.isnan(rho) or -180.0 <= rho <= 180.0):
            raise fold_error(field, e, frame, f"{rho:g} is out of range; expected degrees in [-180, 180]")
    return angles


def check_fold_angles(rows, assignment, frame=0) -> np.ndarray:
    """``edges_foldAngle`` (degrees, null → NaN): in [−180, 180] (:func:`check_angle_range`), and
    of the sign of the assignment (M ≤ 0, V ≥ 0; B, F, C and J are unfolded, 0)."""
    angles = check_angle_range(rows, "edges_foldAngle", frame)
    for e, rho in enumerate(angles):
        if np.isnan(rho):
            continue
        a = assignment[e]
        if (a == "M" and rho > 0) or (a == "V" and rho < 0) or (a in "BFCJ" and rho != 0):
            expected = {"M": "<= 0 (mountain)", "V": ">= 0 (valley)"}.get(a, f"0 ({ASSIGNMENTS[a]} edge)")
            raise fold_error("edges_foldAngle", e, frame,
                             f"{rho:g} does not match edges_assignment {a!r}; expected {expected}")
    return angles


def check_flags(props, field, count, frame) -> list:
    """A per-face list of booleans (``faces_lasmp:flip``); all false when missing."""
    value = props.get(field)
    if value is None:
        return [False] * count
    if not isinstance(value, list) or len(value) != count or not all(isinstance(v, bool) for v in value):
        raise fold_error(field, frame=frame, message=f"expected {count} booleans, one per face")
    return value


def check_fixed(rows, n, frame) -> list:
    """``vertices_lasmp:fixed``: [fix_x, fix_y, fix_z] of 0/1 per vertex."""
    if not isinstance(rows, list) or len(rows) != n:
        raise fold_error("vertices_lasmp:fixed", frame=frame, message=f"expected {n} rows [fix_x, fix_y, fix_z]")
    for v, row in enumerate(rows):
        if not isinstance(row, list) or len(row) != 3 or not all(r in (0, 1) for r in row):
            raise fold_error("vertices_lasmp:fixed", v, frame, f"expected [fix_x, fix_y, fix_z] of 0/1, got {row!r}")
    return [[int(r) for r in row] for row in rows]
