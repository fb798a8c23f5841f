"""A FOLD pattern from a configuration entry: what the pipeline's ``pattern: {fold: ...}`` calls.

The entry (YAML shown; coordinates in metres, after ``scale``)::

    pattern:
      fold: patterns/sheet.fold          # the file, relative to base_dir
      scale: 0.001                       # metres per unit, if the file has no frame_unit
      frame: 0                           # 0 = key frame
      flat_folds: bending                # or fold
      fold_angles: fold                  # or rest, ignore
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
Selectors: :mod:`lasmp.origami.fold.select`.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import NamedTuple

import numpy as np

from lasmp.origami.fold.pattern import read
from lasmp.origami.fold.select import fold_indices
from lasmp.params.checks import suggest

READ_KEYS = ("scale", "frame", "flat_folds", "fold_angles")
PROBLEM_KEYS = ("supports", "loads", "response", "materials", "scheme", "KB", "name")
KEYS = ("fold", *READ_KEYS, *PROBLEM_KEYS, "light", "options")


class FoldSetup(NamedTuple):
    """What :func:`from_config` makes: the pattern read, its problem, and the indices (into
    ``problem.folds``, the history's ``fold``) of the light-reactive folds."""

    pattern: object
    problem: object
    light_folds: np.ndarray


def from_config(entry: Mapping, base_dir=None) -> FoldSetup:
    """Read the FOLD file of a configuration ``entry`` (see module docstring) and build its problem.

    Raises
    ------
    ValueError
        Naming the unknown key (with a suggestion), or from :func:`~.pattern.read`, the selectors
        and :meth:`~.pattern.FoldPattern.problem`; a light selection with an edge that is no fold.
    """
    if not isinstance(entry, Mapping) or "fold" not in entry:
        raise ValueError(f"pattern entry {entry!r:.200}: expected a mapping with the key 'fold' (the FOLD file)")
    for key in entry:
        if key not in KEYS:
            raise ValueError(f"pattern entry: unknown key {key!r}{suggest(key, KEYS)}; allowed: {', '.join(KEYS)}")
    path = Path(entry["fold"])
    if base_dir is not None and not path.is_absolute():
        path = Path(base_dir) / path
    pattern = read(path, **{k: entry[k] for k in READ_KEYS if k in entry})
    problem = pattern.problem(**{k: entry[k] for k in PROBLEM_KEYS if k in entry}, **dict(entry.get("options", {})))
    light = entry.get("light", {"edges": "folds"})
    if not isinstance(light, Mapping) or set(light) != {"edges"}:
        raise ValueError(f"pattern entry light {light!r}: expected {{'edges': <edge selector>}}")
    edges = pattern.select_edges(light["edges"])
    folds = fold_indices(problem, edges)
    if np.any(folds < 0):
        e = int(edges[np.argmax(folds < 0)])
        raise ValueError(f"pattern entry light: edge {e} ({pattern.assignment[e]}, {pattern.kind[e]}) has no folding hinge")
    return FoldSetup(pattern, problem, folds)
