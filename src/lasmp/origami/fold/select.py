"""Selectors: supports, loads, response and light chosen by index or geometry, for a FOLD
pattern whose file carries none (the pipeline's ``pattern: {fold: ...}`` entries).

A **node selector** is

* an index or a list of indices, or ``"all"``;
* a mapping of criteria, all of which must hold (coordinates in metres, after ``scale``):
  ``{"index": [..]}``, ``{"x": "min"}`` / ``"max"`` / a value (likewise ``y``, ``z``; equal
  within ``tol``), ``{"box": [[x0, y0, z0], [x1, y1, z1]]}``, ``{"near": [x, y, z],
  "radius": r}``; ``{"nearest": [x, y, z]}`` then keeps the one node nearest to the point;
* a list of mappings: the union of their nodes.

An **edge selector** is the same over the edges' midpoints, plus ``"folds"``, ``"bends"``,
``"boundary"`` and the criteria ``{"assignment": "M" | [..]}``, ``{"kind": "fold"}``.
An empty selection is an error naming the selector.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np

from lasmp.origami.fold.hinges import hinge_edges, hinge_signs
from lasmp.origami.loads import NodalLoad, PanelFollowerLoad
from lasmp.origami.problem import FoldAngleOffset, RelativeHeight
from lasmp.params.checks import as_numbers, check_count, check_number, check_range

AXES = {"x": 0, "y": 1, "z": 2}
NODE_KEYS = ("index", "x", "y", "z", "box", "near", "radius", "nearest")
EDGE_KEYS = NODE_KEYS + ("assignment", "kind")


def _pick(points, selector, what, tol, extra=None):
    """Indices of ``points`` chosen by ``selector``; ``extra(key, value)`` → mask for the keys
    only edges have."""
    n = len(points)
    if tol is None:
        tol = 1e-9 * (float(np.max(np.ptp(points, axis=0))) or 1.0)
    if isinstance(selector, np.ndarray):
        selector = selector.tolist()
    if isinstance(selector, str) and selector == "all":
        return np.arange(n)
    if isinstance(selector, (int, np.integer)) and not isinstance(selector, bool):
        selector = [selector]
    if isinstance(selector, Sequence) and not isinstance(selector, str) and selector and \
            all(isinstance(s, Mapping) for s in selector):
        return np.unique(np.concatenate([_pick(points, s, what, tol, extra) for s in selector]))
    if isinstance(selector, Sequence) and not isinstance(selector, str):
        selector = {"index": list(selector)}
    if not isinstance(selector, Mapping) or not selector:
        raise ValueError(f"{what} selector {selector!r}: expected an index, a list of indices, 'all', "
                         "a mapping of criteria or a list of mappings")
    keys = EDGE_KEYS if extra else NODE_KEYS
    for key in selector:
        if key not in keys:
            raise ValueError(f"{what} selector {dict(selector)!r}: unknown key {key!r}; expected {', '.join(keys)}")
    mask = np.ones(n, dtype=bool)
    for key, value in selector.items():
        if key == "index":
            idx = np.atleast_1d(np.asarray(value))
            if idx.dtype.kind not in "iu" or np.any((idx < 0) | (idx >= n)):
                raise ValueError(f"{what} selector {dict(selector)!r}: index out of range; expected 0 … {n - 1}")
            m = np.zeros(n, dtype=bool)
            m[idx] = True
            mask &= m
        elif key in AXES:
            c = points[:, AXES[key]]
            target = {"min": c.min(), "max": c.max()}.get(value, value) if isinstance(value, str) else value
            try:  # (one finite number: an integer or a 0-d array too, not a bool, a text or a list)
                target = check_number(key, target, unit="m")
            except ValueError:
                raise ValueError(f"{what} selector {dict(selector)!r}: {key} must be 'min', 'max' or a number "
                                 "(m)") from None
            mask &= np.abs(c - target) <= tol
        elif key == "box":
            lo, hi = _points(what, selector, key, value, 2)
            mask &= np.all((points >= lo - tol) & (points <= hi + tol), axis=1)
        elif key == "near":
            if "radius" not in selector:
                raise ValueError(f"{what} selector {dict(selector)!r}: 'near' needs a 'radius' (m)")
            radius = check_range(f"{what} selector radius", selector["radius"], lower=0.0, unit="m")
            mask &= np.linalg.norm(points - _points(what, selector, key, value, 1)[0], axis=1) <= radius + tol
        elif key in ("assignment", "kind"):
            mask &= extra(key, value)
    out = np.flatnonzero(mask)
    if "nearest" in selector and out.size:
        d = np.linalg.norm(points[out] - _points(what, selector, "nearest", selector["nearest"], 1)[0], axis=1)
        out = out[[int(np.argmin(d))]]
    if not out.size:
        raise ValueError(f"{what} selector {dict(selector)!r} selects nothing")
    return out


def _points(what, selector, key, value, count) -> np.ndarray:
    """``count`` points [x, y, z] (m) of a selector's ``key`` (one for near/nearest, two corners for box), checked."""
    form = "[x, y, z] (m)" if count == 1 else "[[x, y, z], [x, y, z]] (m, the corners)"
    try:
        arr = np.asarray(value, dtype=float).reshape(count, 3)
    except (TypeError, ValueError):
        raise ValueError(f"{what} selector {dict(selector)!r}: {key} must be {form}") from None
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{what} selector {dict(selector)!r}: {key} must be {form} of finite numbers")
    return arr


def select_nodes(nodes, selector, tol=None) -> np.ndarray:
    """Node indices chosen by ``selector`` (see module docstring); ``tol`` (m) for coordinate
    equality, default 1e-9 × the pattern's size."""
    return _pick(np.asarray(nodes, dtype=float), selector, "node", tol)


def select_edges(pattern, selector, tol=None) -> np.ndarray:
    """Edge indices of ``pattern`` (a :class:`~.pattern.FoldPattern`) chosen by ``selector``."""
    if isinstance(selector, str) and selector in ("folds", "bends", "boundary"):
        return pattern.edges_of(selector.rstrip("s") if selector != "boundary" else "boundary")
    assignment, kind = np.array(pattern.assignment), np.array(pattern.kind)

    def extra(key, value):
        values = [value] if isinstance(value, str) else list(value)
        return np.isin(assignment if key == "assignment" else kind, values)

    mid = pattern.nodes[pattern.edges].mean(axis=1)
    return _pick(mid, selector, "edge", tol, extra)


def _fix(value):
    if isinstance(value, str) and set(value) <= set("xyz") and value:
        return [int(a in value) for a in "xyz"]
    if isinstance(value, Sequence) and len(value) == 3 and all(v in (0, 1) for v in value):
        return [int(v) for v in value]
    raise ValueError(f"support fix {value!r}: expected a string of axes ('xyz', 'z') or [fix_x, fix_y, fix_z] of 0/1")


def supports_from(pattern, entries) -> list:
    """Support rows ``(node, fix_x, fix_y, fix_z)`` from ``[{"nodes": <selector>, "fix": "xyz"}, ...]``
    (rows already in that form pass through)."""
    rows = []
    for r, entry in enumerate(entries):
        if not isinstance(entry, Mapping):
            rows.append(tuple(entry))
            continue
        if set(entry) != {"nodes", "fix"}:
            raise ValueError(f"supports[{r}] {dict(entry)!r}: expected the keys 'nodes' and 'fix'")
        fix = _fix(entry["fix"])
        rows += [(int(v), *fix) for v in pattern.select_nodes(entry["nodes"])]
    return rows


def _face_triangle(pattern, node, face=None):
    """(previous, node, next) around the given face, or the first face with ``node``."""
    faces = pattern.faces if face is None else [pattern.faces[face]]
    for f in faces:
        if node in f:
            a = f.index(node)
            return (f[a - 1], node, f[(a + 1) % len(f)])
    raise ValueError(f"follower load: node {node} is not on face {face}")


def loads_from(pattern, entries, reference_nodes) -> list:
    """Load families from ``[{"nodes": <selector>, "force": [fx, fy, fz]}, ...]`` (a constant
    force on each node, N) or ``{"nodes": ..., "follower": "face" | {"face": f}, "magnitude": F,
    "direction": [dx, dy, dz]}`` (a force of magnitude F normal to the node's face — the first
    face with the node, or face f — initially along ``direction``).  Load objects pass through."""
    out = []
    for r, entry in enumerate(entries):
        if not isinstance(entry, Mapping):
            out.append(entry)
            continue
        nodes = pattern.select_nodes(entry.get("nodes", "all"))
        if "force" in entry and set(entry) <= {"nodes", "force"}:
            out.append(NodalLoad(nodes, _vector(f"loads[{r}] force", entry["force"])))
        elif "follower" in entry and "magnitude" in entry and set(entry) <= {"nodes", "follower", "magnitude",
                                                                           "direction"}:
            face = _follower_face(r, entry["follower"], len(pattern.faces))
            tris = [_face_triangle(pattern, int(v), face) for v in nodes]
            magnitude = check_range(f"loads[{r}] magnitude", entry["magnitude"], lower=0.0, unit="N")
            direction = _vector(f"loads[{r}] direction", entry.get("direction", [0.0, 0.0, 1.0]))
            try:
                out.append(PanelFollowerLoad(nodes, tris, np.full(len(nodes), float(magnitude)), reference_nodes,
                                             direction))
            except ValueError as error:  # (a direction in a face's plane: the member is a selected node)
                where = f"loads[{r}] (direction {direction.tolist()}, nodes {np.asarray(nodes).tolist()})"
                raise ValueError(f"{where}: {error}") from None
        else:
            raise ValueError(f"loads[{r}] {dict(entry)!r}: expected {{'nodes', 'force'}} or "
                             "{'nodes', 'follower', 'magnitude'} (and optionally 'direction')")
    return out


def _vector(name: str, value) -> np.ndarray:
    """A force or direction [x, y, z]: three finite numbers."""
    arr = as_numbers(name, value)
    if arr.shape != (3,):
        raise ValueError(f"{name} {value!r}: expected [x, y, z], three numbers")
    return check_range(name, arr)


def _follower_face(r: int, follower, n_faces: int):
    """The face a follower load is normal to: None for ``"face"`` (each node's first face), else ``{"face": f}``'s f."""
    if follower == "face":
        return None
    if not (isinstance(follower, Mapping) and set(follower) == {"face"}):
        raise ValueError(f"loads[{r}] follower {follower!r}: expected 'face' (each node's first face) or "
                         "{'face': f} (a face index)")
    face = check_count(f"loads[{r}] follower face", follower["face"], 0)
    if face >= n_faces:
        raise ValueError(f"loads[{r}] follower face {face} is out of range: the pattern has {n_faces} faces "
                         f"(0 … {n_faces - 1})")
    return face


def fold_indices(problem, edges) -> np.ndarray:
    """lasmp fold index (into ``problem.folds``, the history's ``fold``) of each FOLD edge of
    a problem built by :meth:`FoldPattern.problem` (or of its structure; −1 for an edge
    without a folding hinge)."""
    s = getattr(problem, "structure", problem)
    of_hinge = hinge_edges(s, s.info["fold"]["edges"])[: s.n_folds]
    where = {int(e): f for f, e in enumerate(of_hinge)}
    return np.array([where.get(int(e), -1) for e in np.atleast_1d(edges)], dtype=np.int64)


def response_from(pattern, structure, spec):
    """A response measure from ``{"fold_angle": <edge selector>}`` (FOLD fold angle of the first
    selected edge, deg, valley > 0) or ``{"relative_height": {"top": <nodes>, "bottom": <nodes>}}``
    (η = H/H0 along z)."""
    if len(spec) != 1:
        raise ValueError(f"response {spec!r}: expected one of 'fold_angle', 'relative_height'")
    (kind, value), = spec.items()
    if kind == "fold_angle":
        e = pattern.select_edges(value)[0]
        f = int(fold_indices(structure, [e])[0])
        if f < 0:
            raise ValueError(f"response fold_angle: edge {e} has no folding hinge")
        sigma = hinge_signs(structure, pattern.flip)[f]
        return FoldAngleOffset(f, -sigma, name="fold_angle", long_name=f"FOLD fold angle of edge {e}")
    if kind == "relative_height":
        top, bottom = pattern.select_nodes(value["top"]), pattern.select_nodes(value["bottom"])
        H0 = pattern.nodes[top, 2].mean() - pattern.nodes[bottom, 2].mean()
        return RelativeHeight(tuple(top.tolist()), tuple(bottom.tolist()), float(H0))
    raise ValueError(f"response {spec!r}: expected 'fold_angle' or 'relative_height'")
