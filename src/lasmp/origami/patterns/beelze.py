"""The Beelze (§4.3, Fig. 4.3): a kite of four triangles around one node."""

from __future__ import annotations

import numpy as np

from lasmp.origami.builder import Materials, PatternBuilder, check_angle, check_force, check_length
from lasmp.origami.loads import ArmFollowerLoad
from lasmp.origami.patterns import pattern
from lasmp.origami.problem import ArmAngleOffset, OrigamiProblem


@pattern(Materials.table_4_1("beelze"))
def beelze(
    *,
    R1: float = 0.04,
    R2: float = 0.05,
    R3: float = 0.045,
    alpha: float = 67.5,
    force: float = 25.0,
    initial_step: float = 0.1,
    **options,
) -> OrigamiProblem:
    """Beelze pattern (§4.3, Fig. 4.3): a kite of four triangles around one node.

    Reconstruction from the text (the figure is not in the text): node 0 is the
    common node at the origin; arms R1 and R2 lie on the mirror axis, opposite,
    node 1 = (0, −R1, 0) and node 2 = (0, R2, 0); the two arms R3 make the angle
    α with arm R1, node 3 = (R3 sin α, −R3 cos α, 0), node 4 its mirror image.
    The text does not say from which arm α is measured; from R1 it puts the
    kite's cross-bar on the short arm's side, as in a kite.  Panels (0, 1, 3),
    (0, 3, 2), (0, 2, 4), (0, 4, 1): 8 bars (4 spokes, 4 rim edges) and 4 folds
    (the spokes).  The mirror plane is x = 0.

    Supports.  The thesis fixes nodes "2, 3" in x, y, z — read as the common node
    and the R2 tip, so that arm R2 is held and arm R1 is driven.  That alone
    leaves the rigid rotation about arm R2 (a singular stiffness).  A flat kite
    whose arms R1 and R2 are collinear has two folding mechanisms: the book fold
    about the straight spine R1–R2 (only the spine folds move; the R1–R2 angle
    stays 180°) and the vertex fold the thesis describes (all four folds, R1 bends
    against R2).  Supports that only fix a symmetric frame (e.g. node 0 fixed,
    R3 tips fixed in z, R1 and R2 tips fixed in x) leave both, and the force on
    the R1 tip then drives mostly the softer book fold.  With arm R2 held, the
    book fold leaves the R1 tip in place, so the load drives the vertex fold
    alone.  Hence: node 0 and node 2 (R2 tip) fixed in x, y, z as in the thesis,
    and node 3 (one R3 tip) fixed in z, which removes the rotation about arm R2.
    The supports are then not mirror-symmetric, but the problem is: the load acts
    in the structure's current mirror plane, whose normal is the line from node 4
    to node 3, so the solution stays mirror-symmetric (about a plane through
    arm R2 that tilts while the kite folds).

    Load: a follower force f on node 1, perpendicular to arm R1 in the mirror
    plane, initially −z; it exerts the moment ε R1 f on arm R1.  Response: the
    angle between arms R1 and R2 as offset from flat (deg).

    Parameters
    ----------
    R1, R2, R3 : float
        Arm lengths (m), in :data:`~lasmp.params.vocabulary.LENGTH_RANGE`.
    alpha : float
        Angle between the R3 arms and arm R1 (deg), 0 < α < 180.
    force : float
        f (N), 0 ≤ f ≤ :data:`~lasmp.params.origami.MAX_FORCE`.
    initial_step : float
        Initial load-factor increment Δε0.
    **options
        Materials ``mu``, ``KF``, ``Kstar``, ``area``, ``theta1``, ``theta2`` (Pa, N, N,
        m², deg, deg; default Table 4.1 / §4.1) and path options of
        :func:`lasmp.origami.mgdcm.follow_path` (see :class:`~lasmp.origami.builder.PatternBuilder`).
    """
    b = PatternBuilder.registered("beelze", initial_step=initial_step, **options)
    check_length(R1=R1, R2=R2, R3=R3)
    check_force("force", force)
    check_angle("alpha", alpha, 180.0)
    a = np.radians(alpha)
    nodes = np.array([
        [0.0, 0.0, 0.0],
        [0.0, -R1, 0.0],
        [0.0, R2, 0.0],
        [R3 * np.sin(a), -R3 * np.cos(a), 0.0],
        [-R3 * np.sin(a), -R3 * np.cos(a), 0.0],
    ])
    panels = [(0, 1, 3), (0, 3, 2), (0, 2, 4), (0, 4, 1)]
    supports = [(0, 1, 1, 1), (2, 1, 1, 1), (3, 0, 0, 1)]
    s = b.structure(nodes, panels, supports)
    load = ArmFollowerLoad([0], [1], None, [force], nodes, [0.0, 0.0, -1.0], plane_nodes=[(4, 3)])
    return b.problem(s, loads=(load,), response=ArmAngleOffset(0, 1, 2),
                     parameters={"R1": R1, "R2": R2, "R3": R3, "alpha": alpha, "force": force})
