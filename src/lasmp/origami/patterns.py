"""The thesis's four origami patterns (§4.2–4.5) with Table 4.1 defaults.

Every function returns an :class:`~lasmp.origami.problem.OrigamiProblem`; all
geometry, material and load parameters are keywords so sweeps can vary them.
Node numbers are 0-based (the thesis's node k is node k − 1 here).  Angles in
the arguments are in degrees as in the thesis; internally everything is SI/rad.
"""

from __future__ import annotations

import numpy as np

from lasmp.origami.loads import ArmFollowerLoad, NodalLoad, PanelFollowerLoad
from lasmp.origami.problem import ArmAngleOffset, FoldAngleOffset, OrigamiProblem, RelativeHeight
from lasmp.origami.structure import build_structure
from lasmp.origami.mgdcm import PATH_OPTIONS
from lasmp.params.checks import check_range, suggest
from lasmp.params.origami import table_4_1


def _materials(pattern, mu, KF, Kstar, area, theta1, theta2):
    d = table_4_1(pattern)
    out = {
        "mu": d["mu"] if mu is None else mu,
        "KF": d["KF"] if KF is None else KF,
        "Kstar": d["Kstar"] if Kstar is None else Kstar,
        "area": d["area"] if area is None else area,
        "theta1": d["theta1"] if theta1 is None else np.radians(theta1),
        "theta2": d["theta2"] if theta2 is None else np.radians(theta2),
    }
    check_range("Kstar", out["Kstar"], lower=0.0, unit="N")
    return out


def _solver_options(initial_step, **extra):
    check_range("initial_step", initial_step, lower=0.0, upper=1.0, lower_inclusive=False)
    for key in extra:
        if key not in PATH_OPTIONS:
            raise ValueError(f"unknown option {key!r}{suggest(key, PATH_OPTIONS)}; allowed: geometry and material "
                             f"keywords of the pattern and {', '.join(PATH_OPTIONS)}")
    return {"initial_step": float(initial_step), **{k: v for k, v in extra.items() if v is not None}}


def bird(
    *,
    R: float = 0.07,
    L: float = 0.05,
    offset: float = 135.0,
    force: float | None = None,
    mu: float | None = None,
    KF: float | None = None,
    Kstar: float | None = None,
    area: float | None = None,
    theta1: float | None = None,
    theta2: float | None = None,
    initial_step: float = 0.1,
    **solver_options,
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
        Distance of node 0 from the hinge (m).
    L : float
        Hinge length L(r) (m).
    offset : float
        Fold-angle offset from flat at ε = 1 that sets f = L KF offset / R (deg);
        135° as in the thesis (f = 15π/28 N).
    force : float, optional
        f (N), overrides ``offset``.
    mu, KF, Kstar, area, theta1, theta2 : float, optional
        Materials (Pa, N, N, m², deg, deg); default Table 4.1 / §4.1.
    initial_step : float
        Initial load-factor increment Δε0 of the path follower.
    **solver_options
        Further defaults for :func:`lasmp.origami.mgdcm.follow_path`.
    """
    m = _materials("bird", mu, KF, Kstar, area, theta1, theta2)
    check_range("R", R, lower=0.0, lower_inclusive=False, unit="m")
    check_range("L", L, lower=0.0, lower_inclusive=False, unit="m")
    nodes = np.array([[R, 0.0, 0.0], [0.0, L / 2, 0.0], [-R, 0.0, 0.0], [0.0, -L / 2, 0.0]])
    panels = [(0, 1, 3), (1, 2, 3)]
    supports = [(1, 1, 1, 1), (2, 1, 1, 1), (3, 1, 1, 1)]
    s = build_structure(nodes, panels, supports, mu=m["mu"], area=m["area"], KF=m["KF"],
                        theta1=m["theta1"], theta2=m["theta2"])
    f = L * m["KF"] * np.radians(offset) / R if force is None else force
    load = PanelFollowerLoad([0], [(0, 1, 3)], [f], nodes, [0.0, 0.0, 1.0])
    return OrigamiProblem(
        name="bird",
        structure=s,
        loads=(load,),
        KF=m["KF"],
        Kstar=m["Kstar"],
        response=FoldAngleOffset(0, _fold_sign(s, 0, nodes, 0, [0.0, 0.0, 1.0])),
        solver_options=_solver_options(initial_step, **solver_options),
        parameters={"R": R, "L": L, "force": f, **m},
    )


def _fold_sign(structure, fold, nodes, node, direction):
    """σ = ±1 such that σ θ of ``fold`` grows when ``node`` moves along ``direction``."""
    from lasmp.origami.dihedral import dihedral_gradient

    g = dihedral_gradient(nodes[structure.folds[fold]])
    where = list(structure.folds[fold]).index(node)
    return 1.0 if np.dot(g[where], direction) >= 0 else -1.0


def beelze(
    *,
    R1: float = 0.04,
    R2: float = 0.05,
    R3: float = 0.045,
    alpha: float = 67.5,
    force: float = 25.0,
    mu: float | None = None,
    KF: float | None = None,
    Kstar: float | None = None,
    area: float | None = None,
    theta1: float | None = None,
    theta2: float | None = None,
    initial_step: float = 0.1,
    **solver_options,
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
        Arm lengths (m).
    alpha : float
        Angle between the R3 arms and arm R1 (deg), 0 < α < 180.
    force : float
        f (N).
    mu, KF, Kstar, area, theta1, theta2 : float, optional
        Materials (Pa, N, N, m², deg, deg); default Table 4.1 / §4.1.
    initial_step : float
        Initial load-factor increment Δε0.
    """
    m = _materials("beelze", mu, KF, Kstar, area, theta1, theta2)
    for name, value in (("R1", R1), ("R2", R2), ("R3", R3)):
        check_range(name, value, lower=0.0, lower_inclusive=False, unit="m")
    check_range("alpha", alpha, lower=0.0, upper=180.0, lower_inclusive=False, upper_inclusive=False, unit="deg")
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
    s = build_structure(nodes, panels, supports, mu=m["mu"], area=m["area"], KF=m["KF"],
                        theta1=m["theta1"], theta2=m["theta2"])
    load = ArmFollowerLoad([0], [1], None, [force], nodes, [0.0, 0.0, -1.0], plane_nodes=[(4, 3)])
    return OrigamiProblem(
        name="beelze",
        structure=s,
        loads=(load,),
        KF=m["KF"],
        Kstar=m["Kstar"],
        response=ArmAngleOffset(0, 1, 2),
        solver_options=_solver_options(initial_step, **solver_options),
        parameters={"R1": R1, "R2": R2, "R3": R3, "alpha": alpha, "force": force, **m},
    )


def beelze_n(
    N: int = 23,
    *,
    R1: float = 0.07,
    R2: float = 0.07,
    R3: float = 0.095,
    force: float | None = None,
    moment: float = 2.0,
    mu: float | None = None,
    KF: float | None = None,
    Kstar: float | None = None,
    area: float | None = None,
    theta1: float | None = None,
    theta2: float | None = None,
    initial_step: float = 0.1,
    **solver_options,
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
        Number of cells, ≥ 3.
    R1, R2, R3 : float
        Radii R1, R1 + R2 and R3 of the node circles (m).
    force : float, optional
        f per outer node (N); overrides ``moment``.
    moment : float
        M = R2 f (N·m).
    mu, KF, Kstar, area, theta1, theta2 : float, optional
        Materials (Pa, N, N, m², deg, deg); default Table 4.1 / §4.1.
    initial_step : float
        Initial load-factor increment Δε0.
    """
    m = _materials("beelze_n", mu, KF, Kstar, area, theta1, theta2)
    if int(N) != N or N < 3:
        raise ValueError(f"parameter 'N' = {N!r} is out of range: must be an integer >= 3")
    N = int(N)
    for name, value in (("R1", R1), ("R2", R2), ("R3", R3)):
        check_range(name, value, lower=0.0, lower_inclusive=False, unit="m")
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
    s = build_structure(nodes, panels, supports, mu=m["mu"], area=m["area"], KF=m["KF"],
                        theta1=m["theta1"], theta2=m["theta2"])
    f = moment / R2 if force is None else force
    tangential = np.column_stack([-np.sin(phi), np.cos(phi), np.zeros(N)])
    load = ArmFollowerLoad(np.arange(N, 2 * N), np.arange(N), tangential, np.full(N, f), nodes, [0.0, 0.0, 1.0])
    return OrigamiProblem(
        name="beelze_n",
        structure=s,
        loads=(load,),
        KF=m["KF"],
        Kstar=m["Kstar"],
        response=ArmAngleOffset(N, c, 0),
        solver_options=_solver_options(initial_step, **solver_options),
        parameters={"N": N, "R1": R1, "R2": R2, "R3": R3, "force": f, **m},
    )


def kresling(
    layers: int = 4,
    nodes_per_layer: int = 12,
    *,
    D: float = 0.1,
    h: float = 0.05,
    force: float = 11.0,
    mu: float | None = None,
    KF: float | None = None,
    Kstar: float | None = None,
    area: float | None = None,
    theta1: float | None = None,
    theta2: float | None = None,
    initial_step: float = 0.1,
    **solver_options,
) -> OrigamiProblem:
    """Kresling tower (§4.5, Fig. 4.7–4.8).

    ``layers`` rings of ``nodes_per_layer`` nodes on circles of diameter D, ring
    spacing h, each ring directly above the last; node j of ring r is node
    r·n + j, at polar angle 2πj/n.  Between rings r and r + 1 the triangles
    (j, j+1, (j+2)′) and (j, (j+1)′, (j+2)′) (primes: ring r + 1, indices mod n),
    so node j is joined to its ring neighbours and to nodes j+1 and j+2 of the
    ring above.  The bottom ring is fixed; a constant force f acts downwards (−z)
    on every top node.  Response η = H/H0, H0 = (layers − 1) h.

    Parameters
    ----------
    layers : int
        Number of rings, ≥ 2.
    nodes_per_layer : int
        Nodes per ring, ≥ 4.
    D, h : float
        Ring diameter and spacing (m).
    force : float
        Downward force per top node (N).
    mu, KF, Kstar, area, theta1, theta2 : float, optional
        Materials (Pa, N, N, m², deg, deg); default Table 4.1 / §4.1.
    initial_step : float
        Initial load-factor increment Δε0.
    """
    m = _materials("kresling", mu, KF, Kstar, area, theta1, theta2)
    if int(layers) != layers or layers < 2:
        raise ValueError(f"parameter 'layers' = {layers!r} is out of range: must be an integer >= 2")
    if int(nodes_per_layer) != nodes_per_layer or nodes_per_layer < 4:
        raise ValueError(f"parameter 'nodes_per_layer' = {nodes_per_layer!r} is out of range: must be an integer >= 4")
    check_range("D", D, lower=0.0, lower_inclusive=False, unit="m")
    check_range("h", h, lower=0.0, lower_inclusive=False, unit="m")
    n, L = int(nodes_per_layer), int(layers)
    phi = 2 * np.pi * np.arange(n) / n
    ring = np.column_stack([0.5 * D * np.cos(phi), 0.5 * D * np.sin(phi), np.zeros(n)])
    nodes = np.vstack([ring + [0.0, 0.0, r * h] for r in range(L)])
    panels = []
    for r in range(L - 1):
        lo, up = r * n, (r + 1) * n
        for j in range(n):
            panels.append((lo + j, lo + (j + 1) % n, up + (j + 2) % n))
            panels.append((lo + j, up + (j + 1) % n, up + (j + 2) % n))
    supports = [(j, 1, 1, 1) for j in range(n)]
    s = build_structure(nodes, panels, supports, mu=m["mu"], area=m["area"], KF=m["KF"],
                        theta1=m["theta1"], theta2=m["theta2"])
    top = np.arange((L - 1) * n, L * n)
    load = NodalLoad(top, [0.0, 0.0, -force])
    return OrigamiProblem(
        name="kresling",
        structure=s,
        loads=(load,),
        KF=m["KF"],
        Kstar=m["Kstar"],
        response=RelativeHeight(tuple(top.tolist()), tuple(range(n)), (L - 1) * h),
        solver_options=_solver_options(initial_step, **solver_options),
        parameters={"layers": L, "nodes_per_layer": n, "D": D, "h": h, "force": force, **m},
    )
