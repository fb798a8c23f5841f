"""A shape-memory cycle read back from a study's store, for :func:`lasmp.origami.fold.write`.

The ``origami_cycle`` store holds each cycle's history over ``step`` (padded with NaN, or −1
for integers, to the study's longest) and over ``node`` and ``fold`` (padded to its largest
pattern).  :func:`stored_cycle` cuts one cycle's history back to its own steps, nodes and
folds and gives what :func:`~lasmp.origami.fold.write` reads of a
:class:`~lasmp.origami.cycle.CycleResult`: ``history``, ``status``, ``message`` and
``irradiation_residual``.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

#: the history's variables over ``step`` (and ``node``, ``xyz``, ``fold``) and over ``fold``
STEP_VARIABLES = ("load_factor", "phase", "stage", "displacement", "fold_angle", "response", "iterations",
                  "intersecting_pairs")
FOLD_VARIABLES = ("fold_angle_irradiated", "fold_outside_linear_zone", "fold_Kstar")


class StoredCycle(NamedTuple):
    """The parts of a cycle's result that a FOLD file records."""

    history: object
    status: int
    message: str
    irradiation_residual: float


def stored_cycle(ds, problem) -> StoredCycle:
    """One cycle of an ``origami_cycle`` store (``ds`` selected at one pattern and point, loaded)
    as the result :func:`~lasmp.origami.fold.write` takes, for ``problem`` (the job's problem).

    Raises
    ------
    ValueError
        If the store's cycle has no converged state, or more nodes or folds than the problem.
    """
    s = problem.structure
    steps = np.flatnonzero(np.isfinite(ds["load_factor"].values))
    if steps.size == 0:
        raise ValueError(f"pattern {problem.name!r}: the stored cycle has no converged state")
    for dim, n in (("node", s.n_nodes), ("fold", s.n_folds)):
        if dim in ds.dims and ds.sizes[dim] < n:
            raise ValueError(f"pattern {problem.name!r}: the store has {ds.sizes[dim]} {dim}s, the problem {n}")
    names = [v for v in (*STEP_VARIABLES, *FOLD_VARIABLES) if v in ds]
    cut = {"step": steps, "node": slice(0, s.n_nodes), "fold": slice(0, s.n_folds)}
    history = ds[names].isel({d: v for d, v in cut.items() if d in ds[names].dims})
    history = history.drop_vars([c for c in history.coords if c not in history.dims])
    history.attrs = {"Kstar": float(ds["Kstar_used"])}
    residual = float(ds["irradiation_residual"]) if "irradiation_residual" in ds else np.nan
    return StoredCycle(history, int(ds["status"]), str(ds["message"].item()), residual)
