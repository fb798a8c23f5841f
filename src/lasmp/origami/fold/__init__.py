"""FOLD import and export (the JSON format of the edemaine/fold project, spec 1.1/1.2).

* :func:`read` (source, scale=, flat_folds=, fold_angles=, frame=) → :class:`FoldPattern`,
  whose :meth:`FoldPattern.problem` (supports, loads, response, materials) gives the
  :class:`~lasmp.origami.problem.OrigamiProblem` a shape-memory cycle runs; a file written by
  lasmp carries all of these (``lasmp:`` fields) and ``read(path).problem()`` rebuilds it;
* :func:`write` (path, problem, result=None): the pattern and one frame per increment of a
  cycle; :func:`write_obj` (path, nodes, problem): one shape as OBJ; :func:`to_dict`;
* selectors for files without lasmp's fields: :func:`select_nodes`, :func:`select_edges`,
  :func:`supports_from`, :func:`loads_from`, :func:`response_from`, :func:`fold_indices`, and
  :func:`from_config` (a configuration entry ``{fold: path, supports: ..., loads: ..., light: ...}``
  → pattern, problem and light-reactive folds; what an ``origami_cycle`` study's
  ``pattern: {fold: ...}`` calls, with :func:`~.config.resolve` pinning the file for its jobs and
  :func:`~.config.light_mask` lighting only the selected folds).

Conventions.  FOLD's fold angle ρ (``edges_foldAngle``, deg in [−180, 180]) is the deviation
from flat, valley > 0 (the faces' counter-clockwise normals turn towards each other); lasmp's
θ (rad, π = flat) is the angle on the side of the first triangle's normal, so ρ = σ(π − θ)
with σ = ±1 per hinge (:mod:`.hinges`).  Submodules: :mod:`.spec` (fields, frames, units),
:mod:`.topology` (faces, cuts, rigid folding), :mod:`.pattern` (reading), :mod:`.export`
(writing), :mod:`.serial` (lasmp's fields), :mod:`.select` (selectors), :mod:`.config`,
:mod:`.stored` (a cycle read back from a study's store, for :func:`write`).
"""

from lasmp.origami.fold.config import FoldSetup, from_config
from lasmp.origami.fold.export import orient_panels, to_dict, write, write_obj
from lasmp.origami.fold.pattern import FLAT_FOLDS, FOLD_ANGLES, FoldPattern, read
from lasmp.origami.fold.select import (fold_indices, loads_from, response_from, select_edges, select_nodes,
                                       supports_from)
from lasmp.origami.fold.serial import MeanFoldAngleOffset
from lasmp.origami.fold.spec import ASSIGNMENTS, UNITS

__all__ = ["ASSIGNMENTS", "FLAT_FOLDS", "FOLD_ANGLES", "FoldPattern", "FoldSetup", "from_config", "MeanFoldAngleOffset",
           "UNITS", "fold_indices",
           "loads_from", "orient_panels", "read", "response_from", "select_edges", "select_nodes", "supports_from",
           "to_dict", "write", "write_obj"]
