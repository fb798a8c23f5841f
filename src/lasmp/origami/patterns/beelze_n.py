"""The BeelzeN (§4.4, Fig. 4.5–4.6): N Beelze cells around a centre."""

from __future__ import annotations

import numpy as np

from lasmp.origami.builder import Materials, PatternBuilder, check_count, check_force, check_length, check_nodes
from lasmp.origami.loads import ArmFollowerLoad
from lasmp.origami.patterns import pattern
from lasmp.origami.problem import ArmAngleOffset, OrigamiProblem
from lasmp.params.checks import check_number
from lasmp.params.origami import MAX_FORCE


@pattern(Materials.table_4_1("beelze_n"))
def beelze_n(
    N: int = 23,
    *,
    R1: float = 0.07,
    R2: float = 0.07,
    R3: float = 0.095,
    force: float | None = None,
    moment: float = 2.0,
    initial_step: float = 0.1,
    **options,
) -> OrigamiProblem:
    """BeelzeN pattern (§4.4, Fig. 4.5–4.6): N Beelze cells around a centre.

    Nodes as the thesis's construction code, 0-based: outer node i at radius
    R1 + R2 and polar angle 2πi/N (i = 0 … N−1), node N + i at radius R1 and the
    same angle, node 2N + i at radius R3 and angle 2π(i + ½)/N, centre 3N.
    Panels per cell i (i' = i + 1 mod N): (i, 2N+i, N+i), (N+i, 2N+i, 3N),
    (i', N+i', 2N+i), (N+i', 3N, 2N+i) — 3N + 1 nodes, 4N panels, 7N bars,
    5N folds.  The centre and the R1 circle are fixed.

    Load: on every outer node a follower force f, in the plane of the cell's arms
    R1 (centre → node N+i) and R2 (node N+i → node i), perpendicular to R2,
    initially +z; f = moment / R2 = 28.6 N by default (the thesis's MDef = 2).
    Response: the angle between arms R1 and R2 of cell 0 as offset from flat (deg).

    Parameters
    ----------
    N : int
        Number of cells, ≥ 3, with 3N + 1 at most :data:`~lasmp.params.origami.MAX_PATTERN_NODES`.
    R1, R2, R3 : float
        Radii R1, R1 + R2 and R3 of the node circles (m), in :data:`~lasmp.params.vocabulary.LENGTH_RANGE`.
    force : float, optional
        f per outer node (N), 0 ≤ f ≤ :data:`~lasmp.params.origami.MAX_FORCE`; overrides ``moment``.
    moment : float
        M = R2 f (N·m), 0 ≤ M ≤ MAX_FORCE · R2 (f within its range).
    initial_step : float
        Initial load-factor increment Δε0.
    **options
        Materials ``mu``, ``KF``, ``Kstar``, ``area``, ``theta1``, ``theta2`` (Pa, N, N,
        m², deg, deg; default Table 4.1 / §4.1) and path options of
        :func:`lasmp.origami.mgdcm.follow_path` (see :class:`~lasmp.origami.builder.PatternBuilder`).
    """
    b = PatternBuilder.registered("beelze_n", initial_step=initial_step, **options)
    N = check_count("N", N, 3)
    check_nodes("beelze_n", 3 * N + 1, N=N)
    check_length(R1=R1, R2=R2, R3=R3)
    phi = 2 * np.pi * np.arange(N) / N
    psi = 2 * np.pi * (np.arange(N) + 0.5) / N
    nodes = np.zeros((3 * N + 1, 3))
    nodes[:N, :2] = (R1 + R2) * np.column_stack([np.cos(phi), np.sin(phi)])
    nodes[N : 2 * N, :2] = R1 * np.column_stack([np.cos(phi), np.sin(phi)])
    nodes[2 * N : 3 * N, :2] = R3 * np.column_stack([np.cos(psi), np.sin(psi)])
    c = 3 * N
    panels = []
    for i in range(N):
        j = (i + 1) % N
        panels += [(i, 2 * N + i, N + i), (N + i, 2 * N + i, c), (j, N + j, 2 * N + i), (N + j, c, 2 * N + i)]
    supports = [(N + i, 1, 1, 1) for i in range(N)] + [(c, 1, 1, 1)]
    s = b.structure(nodes, panels, supports)
    if force is None:
        f = check_number("moment", moment, lower=0.0, upper=MAX_FORCE * R2, unit="N m",
                         upper_name="MAX_FORCE R2, the moment of the largest force") / R2
    else:
        f = check_force("force", force)
    tangential = np.column_stack([-np.sin(phi), np.cos(phi), np.zeros(N)])
    load = ArmFollowerLoad(np.arange(N, 2 * N), np.arange(N), tangential, np.full(N, f), nodes, [0.0, 0.0, 1.0])
    return b.problem(s, loads=(load,), response=ArmAngleOffset(N, c, 0),
                     parameters={"N": N, "R1": R1, "R2": R2, "R3": R3, "force": f})
