"""The Bird (§4.2, Fig. 4.1): two triangles and one fold, with its analytic path (4.3)."""

from __future__ import annotations

import numpy as np

from lasmp.origami.builder import Materials, PatternBuilder, check_force, check_length
from lasmp.origami.loads import PanelFollowerLoad
from lasmp.origami.patterns import pattern
from lasmp.origami.problem import FoldAngleOffset, OrigamiProblem, fold_sign
from lasmp.params.checks import check_number
from lasmp.params.origami import MAX_FORCE


@pattern(Materials.table_4_1("bird"))
def bird(
    *,
    R: float = 0.07,
    L: float = 0.05,
    offset: float = 135.0,
    force: float | None = None,
    initial_step: float = 0.1,
    **options,
) -> OrigamiProblem:
    """Bird pattern (§4.2, Fig. 4.1): two triangles and one fold.

    Nodes (0-based): 0 = (R, 0, 0) the loaded wing tip, 1 = (0, L/2, 0),
    2 = (−R, 0, 0), 3 = (0, −L/2, 0); panels (0, 1, 3) and (1, 2, 3); nodes 1–3
    fixed.  A follower force of magnitude f on node 0, perpendicular to panel
    (0, 1, 3) (initially +z), gives the hinge 1–3 the moment ε R f.  Analytic
    path (4.3): ε R f = L KF (θ − θ0) before, L K̄ (θ − θ̄) after irradiation.

    Parameters
    ----------
    R : float
        Distance of node 0 from the hinge (m), in :data:`~lasmp.params.vocabulary.LENGTH_RANGE`.
    L : float
        Hinge length L(r) (m), in LENGTH_RANGE.
    offset : float
        Fold-angle offset from flat at ε = 1 that sets f = L KF offset / R (deg);
        135° as in the thesis (f = 15π/28 N).  At least 0 and at most the offset of the largest
        force, :data:`~lasmp.params.origami.MAX_FORCE` R / (L KF) (a linear hinge's offset: the
        enhanced-linear one stops short of closing, so it may exceed 180°).
    force : float, optional
        f (N), 0 ≤ f ≤ MAX_FORCE; overrides ``offset``.
    initial_step : float
        Initial load-factor increment Δε0 of the path follower.
    **options
        Materials ``mu``, ``KF``, ``Kstar``, ``area``, ``theta1``, ``theta2`` (Pa, N, N,
        m², deg, deg; default Table 4.1 / §4.1) and path options of
        :func:`lasmp.origami.mgdcm.follow_path` (see :class:`~lasmp.origami.builder.PatternBuilder`).
    """
    b = PatternBuilder.registered("bird", initial_step=initial_step, **options)
    check_length(R=R, L=L)
    KF = b.materials.KF
    check_number("offset", offset, lower=0.0, upper=np.degrees(MAX_FORCE * R / (L * KF)) if KF > 0 else None,
                 unit="deg", upper_name="the offset of the largest force, MAX_FORCE R / (L KF)")
    if force is not None:
        check_force("force", force)
    nodes = np.array([[R, 0.0, 0.0], [0.0, L / 2, 0.0], [-R, 0.0, 0.0], [0.0, -L / 2, 0.0]])
    panels = [(0, 1, 3), (1, 2, 3)]
    supports = [(1, 1, 1, 1), (2, 1, 1, 1), (3, 1, 1, 1)]
    s = b.structure(nodes, panels, supports)
    f = L * b.materials.KF * np.radians(offset) / R if force is None else force
    load = PanelFollowerLoad([0], [(0, 1, 3)], [f], nodes, [0.0, 0.0, 1.0])
    return b.problem(s, loads=(load,), response=FoldAngleOffset(0, fold_sign(s, 0, 0, [0.0, 0.0, 1.0])),
                     parameters={"R": R, "L": L, "force": f})
