"""Bar-and-hinge structure: nodes, panels, supports and their discretisation (§3.2).

:func:`build_structure` turns nodes, panels and supports (the inputs of MERLIN2's
``PrepareData``, but 0-based) into the arrays the element routines need:

* every panel is cut into triangles — triangles stay as they are; a convex
  quadrilateral is cut along its shorter diagonal (**N4B5**: 4 nodes, 5 bars) or
  around an added node at the intersection of its diagonals (**N5B8**: 5 nodes,
  8 bars; of a non-planar one, which do not meet, the midpoint of their common
  perpendicular: :func:`panel_centre`); a convex polygon with more vertices is cut
  around an added node at its vertex centroid (N5B8's generalisation; N4B5 is
  defined for quadrilaterals only);
* bars lie along all triangle edges (plus any ``extra_bars``);
* a rotational spring sits on every edge shared by two triangles: a **folding
  hinge** where the triangles belong to different panels (a crease), a **bending
  hinge** where they belong to the same panel (a panel diagonal) or the edge is one
  of ``bend_edges`` (e.g. a FOLD flat or join edge between two panels).

:func:`build_structure` is :func:`discretise` (the geometry: triangles, bars, hinges) followed by
:func:`equip` (supports and materials), so that one discretisation can serve several problems.

Spring ``(i, j, k, l)`` has its hinge along ``j–k``; ``(i, j, k)`` is the first
triangle with ``j → k`` in that triangle's vertex order and ``l`` is the far node
of the second.  θ is the angle from the half-plane of ``i`` to that of ``l``,
right-handed about the hinge direction ``k − j`` (flat = π); see
:mod:`lasmp.origami.dihedral`.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass, field, replace

import numpy as np

from lasmp.origami.dihedral import dihedral_angle
from lasmp.params.checks import as_numbers, check_choice, check_number, check_range
from lasmp.params.origami import MAX_COORDINATE, MAX_HINGE_MODULUS, MAX_MODULUS, MIN_EXTENT
from lasmp.params.vocabulary import LENGTH_RANGE

SCHEMES = ("N5B8", "N4B5")


@dataclass(frozen=True)
class Structure:
    """Discretised bar-and-hinge model (all arrays 0-based, SI units).

    The record of a discretisation: topology (``nodes``, ``triangles``, ``bars``,
    ``bar_length``, ``hinges``, ``n_folds``, ``hinge_length``, ``fixed``) and the
    constitutive data of every element (``bar_area``, ``bar_mu``, ``hinge_modulus``,
    ``hinge_rest_angle``, ``theta1``, ``theta2``).  :meth:`families` composes them into
    the element families the model evaluates.

    Attributes
    ----------
    nodes : ndarray, shape (n_nodes, 3)
        Reference coordinates (m), including nodes added by N5B8.
    n_input_nodes : int
        Number of nodes given by the user (added nodes follow them).
    panels : tuple of tuple of int
        The panels as given.
    triangles : ndarray, shape (n_triangles, 3)
        The triangulation; ``triangle_panel`` says which panel each came from.
    bars : ndarray, shape (n_bars, 2)
    bar_length, bar_area, bar_mu : ndarray, shape (n_bars,)
        Reference length L0 (m), area A (m²), Ogden shear modulus μ (Pa).
    hinges : ndarray, shape (n_hinges, 4)
        Rotational springs ``(i, j, k, l)``; the first ``n_folds`` are folding
        hinges (creases), the rest bending hinges.
    hinge_length : ndarray, shape (n_hinges,)
        Undeformed hinge length L (m).
    hinge_modulus : ndarray, shape (n_hinges,)
        K (N): KF for folds, KB for bends.
    hinge_rest_angle : ndarray, shape (n_hinges,)
        Neutral angle θ0 (rad, π = flat).
    theta1, theta2 : ndarray, shape (n_hinges,)
        Limits of the linear zone of the enhanced-linear law (rad).
    fixed : ndarray of bool, shape (n_nodes, 3)
        Supported degrees of freedom.
    """

    nodes: np.ndarray
    n_input_nodes: int
    panels: tuple
    triangles: np.ndarray
    triangle_panel: np.ndarray
    bars: np.ndarray
    bar_length: np.ndarray
    bar_area: np.ndarray
    bar_mu: np.ndarray
    hinges: np.ndarray
    n_folds: int
    hinge_length: np.ndarray
    hinge_modulus: np.ndarray
    hinge_rest_angle: np.ndarray
    theta1: np.ndarray
    theta2: np.ndarray
    fixed: np.ndarray
    scheme: str = "N5B8"
    info: dict = field(default_factory=dict)

    @property
    def n_nodes(self) -> int:
        return self.nodes.shape[0]

    @property
    def n_dofs(self) -> int:
        return 3 * self.n_nodes

    @property
    def folds(self) -> np.ndarray:
        """Folding hinges ``(i, j, k, l)``, shape (n_folds, 4)."""
        return self.hinges[: self.n_folds]

    @property
    def bends(self) -> np.ndarray:
        """Bending hinges ``(i, j, k, l)``, shape (n_bends, 4)."""
        return self.hinges[self.n_folds :]

    @property
    def free_dofs(self) -> np.ndarray:
        """Indices of unsupported degrees of freedom (node-major: 3·node + axis)."""
        return np.flatnonzero(~self.fixed.ravel())

    def families(self) -> tuple:
        """The element families: bars, folding hinges, bending hinges (empty ones left out).

        Topology (connectivity, L0, L) and constitutive data (μ, A; K, θ0, θ1, θ2) are
        taken apart here: each family is its topology composed with its law, see
        :mod:`lasmp.origami.families`.  Hinge angles follow the order of ``hinges``
        (folds first).
        """
        from lasmp.origami.bars import OgdenLaw
        from lasmp.origami.families import BarFamily, HingeFamily
        from lasmp.origami.hinges import EnhancedLinearLaw

        out = []
        if len(self.bars):
            out.append(BarFamily(self.bars, self.bar_length, OgdenLaw(self.bar_mu, self.bar_area)))
        for name, rows in (("folds", slice(0, self.n_folds)), ("bends", slice(self.n_folds, None))):
            hinges = self.hinges[rows]
            if len(hinges):
                law = EnhancedLinearLaw(self.hinge_modulus[rows], self.hinge_rest_angle[rows], self.theta1[rows],
                                        self.theta2[rows])
                out.append(HingeFamily(hinges, self.hinge_length[rows], law, name))
        return tuple(out)


def _is_integral(v) -> bool:
    """Whether ``v`` is an integer or an integral float (not a bool, a string, NaN or ±inf)."""
    if isinstance(v, (bool, np.bool_)):
        return False
    if isinstance(v, (int, np.integer)):
        return True
    return isinstance(v, (float, np.floating)) and bool(np.isfinite(v)) and float(v).is_integer()


def node_indices(what: str, value, n_nodes: int | None = None) -> np.ndarray:
    """``value`` as node indices (int64, its shape kept), each an integer in 0 … ``n_nodes`` − 1.

    An integral float (3.0) is taken; a fraction (3.7, which ``int`` would truncate), a bool, a
    string, NaN, a negative index (which numpy would count from the end) or one past the last
    node is not.  ``n_nodes`` None: only ≥ 0 (the nodes are not known yet, e.g. a load).

    Raises
    ------
    ValueError
        ``<what> refers to node <value>, which is …`` naming the allowed indices.
    """
    numbered = "node indices are integers >= 0" if n_nodes is None else f"nodes are numbered 0 … {n_nodes - 1}"
    if isinstance(value, np.ndarray) and value.dtype.kind in "iu":  # (fast path: no element is a bool or a fraction)
        arr = value.astype(np.int64)
        flat = arr.ravel()
        bad = np.flatnonzero((flat < 0) | (flat >= (np.iinfo(np.int64).max if n_nodes is None else n_nodes)))
        if bad.size:
            raise ValueError(f"{what} refers to node {int(flat[bad[0]])}, which is out of range: {numbered}")
        return arr
    try:
        obj = np.asarray(value, dtype=object)
    except ValueError:
        raise ValueError(f"{what}: {value!r} is not allowed: give node indices ({numbered})") from None
    out = np.empty(obj.shape, dtype=np.int64)
    flat = out.reshape(-1)
    for k, v in enumerate(obj.ravel()):
        if not _is_integral(v):
            raise ValueError(f"{what} refers to node {v!r}, which is not a node index: {numbered}")
        if v < 0 or (n_nodes is not None and v >= n_nodes):
            raise ValueError(f"{what} refers to node {int(v)}, which is out of range: {numbered}")
        flat[k] = int(v)
    return out


def _plain(seq) -> tuple:
    """A row as a tuple of Python scalars, for the messages (numpy 2 shows ``np.int64(3)``)."""
    return tuple(v.item() if isinstance(v, np.generic) else v for v in seq)


def _rows(what: str, value, size: int | None = None) -> list:
    """``value`` as a list of rows, each a sequence (of ``size`` entries if given): None, a number or a mapping
    was a TypeError or unpacking's ValueError naming nothing."""
    if isinstance(value, (str, bytes, dict)) or not hasattr(value, "__iter__"):
        raise ValueError(f"{what} = {value!r:.80} is not allowed: give a list of rows")
    rows = list(value)
    for r, row in enumerate(rows):
        if not isinstance(row, (list, tuple, np.ndarray)) or (size is not None and len(row) != size):
            form = "a sequence" if size is None else f"{size} entries"
            raise ValueError(f"{what} row {r} = {row!r:.80} is not allowed: give {form}")
    return rows


def _support_flags(where: str, flags) -> np.ndarray:
    """A support row's (fix_x, fix_y, fix_z): each 0 or 1 (False or True); 0.5 or "no" is not a flag."""
    out = np.zeros(3, dtype=bool)
    for a, flag in enumerate(flags):
        if not (isinstance(flag, (bool, np.bool_)) or (_is_integral(flag) and flag in (0, 1))):
            raise ValueError(f"{where}: fix_{'xyz'[a]} = {flag!r} is not allowed: a support flag is 0 or 1 "
                             "(False or True)")
        out[a] = bool(flag)
    return out


def _panel_triangles(p, panel, nodes, scheme, new_nodes, n_nodes):
    """Triangles of panel ``p`` (appending added nodes to ``new_nodes``)."""
    x = nodes[list(panel)]
    size = float(np.max(np.linalg.norm(x - x.mean(axis=0), axis=1)))
    normal = np.zeros(3)
    for a in range(len(panel)):  # Newell's normal: twice the vector area
        normal += np.cross(x[a], x[(a + 1) % len(panel)])
    area = 0.5 * np.linalg.norm(normal)
    if size == 0.0 or area <= 1e-12 * size**2:
        raise ValueError(f"panel {p} {tuple(panel)} is degenerate (area {area:.3g} m²): its nodes are collinear or coincide")
    unit = normal / (2.0 * area)
    nv = len(panel)
    for a in range(nv):  # convex and (nearly) planar polygon: each corner turns the same way
        turn = np.cross(x[(a + 1) % nv] - x[a], x[(a + 2) % nv] - x[(a + 1) % nv])
        if nv > 3 and np.dot(turn, unit) <= 1e-12 * size**2:
            raise ValueError(
                f"panel {p} {tuple(panel)} is not convex at node {panel[(a + 1) % nv]}: "
                "only convex panels can be discretised"
            )
    if nv == 3:
        return [tuple(panel)]
    if nv == 4 and scheme == "N4B5":
        d02 = np.linalg.norm(x[2] - x[0])
        d13 = np.linalg.norm(x[3] - x[1])
        a0 = 0 if d02 <= d13 else 1  # shorter diagonal
        q = [panel[(a0 + s) % 4] for s in range(4)]
        return [(q[0], q[1], q[2]), (q[0], q[2], q[3])]
    if nv > 4 and scheme == "N4B5":
        raise ValueError(
            f"panel {p} has {nv} nodes; scheme 'N4B5' discretises triangles and quadrilaterals only, use 'N5B8'"
        )
    c = n_nodes + len(new_nodes)
    new_nodes.append(panel_centre(x))
    return [(panel[a], panel[(a + 1) % nv], c) for a in range(nv)]


def panel_centre(x) -> np.ndarray:
    """N5B8's added node of a panel with corners ``x`` (m), shape (nv, 3), nv ≥ 4.

    A quadrilateral's is the intersection of its diagonals; where the panel is not planar they do
    not meet, and it is the midpoint of their common perpendicular (least squares).  A polygon with
    more vertices has its vertex centroid.
    """
    x = np.asarray(x, dtype=float)
    if len(x) != 4:
        return x.mean(axis=0)
    d1, d2 = x[2] - x[0], x[3] - x[1]
    st = np.linalg.lstsq(np.stack([d1, -d2], axis=1), x[1] - x[0], rcond=None)[0]
    return 0.5 * ((x[0] + st[0] * d1) + (x[1] + st[1] * d2))


def build_structure(
    nodes,
    panels,
    supports,
    *,
    scheme: str = "N5B8",
    mu: float,
    area: float = 1e-6,
    KF: float = 1.0,
    KB: float | None = None,
    theta1: float = np.deg2rad(15.0),
    theta2: float = np.deg2rad(345.0),
    fold_rest_angle=None,
    extra_bars=(),
    bend_edges=(),
) -> Structure:
    """Discretise an origami into bars and rotational springs.

    Parameters
    ----------
    nodes : array_like, shape (n_nodes, 3)
        Node coordinates (m) in the stress-free state: finite, at most ``MAX_COORDINATE`` = 1e15 m
        in magnitude, spanning at least ``MIN_EXTENT`` = 1e-15 m (:mod:`lasmp.params.origami`).
    panels : sequence of sequence of int
        Each panel's node indices (0-based integers; an integral float such as 3.0 is
        taken, 3.7 is not), in order around the panel: triangles, convex quadrilaterals
        or convex polygons.
    supports : sequence of (node, fix_x, fix_y, fix_z)
        As MERLIN2's ``Supp`` but 0-based: a 1 (True) fixes that displacement, a 0
        (False) leaves it free; no other flag is allowed.
    scheme : {"N5B8", "N4B5"}
        Discretisation of quadrilateral panels (§3.2).
    mu : float
        Ogden shear modulus of the bars μ (Pa), (4.2): one positive finite number.
    area : float
        Bar cross-section A (m²); the thesis uses 1 mm².
    KF, KB : float
        Rotational modulus per length of folding and bending hinges (N);
        ``KB=None`` uses ``KF``.
    theta1, theta2 : float
        Linear zone of the enhanced-linear law (rad), 0 ≤ θ1 < π < θ2 ≤ 2π; θ1 = 0
        (θ2 = 2π) makes the springs linear on that side, without the pole
        (:mod:`lasmp.origami.hinges`).
    fold_rest_angle : array_like, optional
        Neutral angles θ0 of the folds (rad, π = flat): one angle, or one per fold
        (shape (n_folds,), in the order of ``Structure.folds``); default: the angles of
        ``nodes`` (the given state is stress-free).  Bends are always stress-free
        in the given state.
    extra_bars : sequence of (node, node)
        Bars not on any panel edge (e.g. a truss).
    bend_edges : sequence of (node, node)
        Edges between two panels whose spring is a bending hinge (modulus KB,
        stress-free in the given state) instead of a folding hinge.

    Returns
    -------
    Structure

    Raises
    ------
    ValueError
        Naming the node, panel, support row or option at fault.
    """
    nodes = _checked_nodes(scheme, nodes)  # (the order of the checks: nodes, then materials)
    materials = _checked_materials(mu, area, KF, KB, theta1, theta2)
    geometry = discretise(nodes, panels, scheme=scheme, extra_bars=extra_bars, bend_edges=bend_edges)
    return equip(geometry, supports, **materials, fold_rest_angle=fold_rest_angle)


def _checked_nodes(scheme, nodes) -> np.ndarray:
    """``nodes`` as a finite float array of shape (n_nodes, 3), after checking ``scheme``."""
    check_choice("scheme", scheme, SCHEMES)
    nodes = as_numbers("nodes", nodes)  # (text, ragged rows, complex: numpy's own errors before)
    if nodes.ndim != 2 or nodes.shape[1] != 3 or nodes.shape[0] == 0:
        raise ValueError(f"nodes must have shape (n_nodes, 3); got {nodes.shape}")
    if not np.all(np.isfinite(nodes)):
        bad = int(np.argwhere(~np.isfinite(nodes))[0, 0])
        raise ValueError(f"node {bad} has non-finite coordinates {nodes[bad].tolist()}")
    allowed = (f"every coordinate at most {MAX_COORDINATE:g} m in magnitude and an extent of at least {MIN_EXTENT:g} m "
               "(lasmp.params.origami; coordinates in metres)")
    node, axis = np.unravel_index(int(np.argmax(np.abs(nodes))), nodes.shape)
    if abs(nodes[node, axis]) > MAX_COORDINATE:
        raise ValueError(f"node {node} has {'xyz'[axis]} = {nodes[node, axis]:g} m: {allowed}")
    extent = float(np.max(np.ptp(nodes, axis=0)))
    if nodes.shape[0] > 1 and extent < MIN_EXTENT:
        raise ValueError(f"the nodes span {extent:g} m at most: {allowed}")
    return nodes


#: the ranges of the moduli and the bar area (keywords of lasmp.params.checks.check_number), declared once:
#: μ and A > 0 (a bar of no modulus or no section carries nothing), KF and K* ≥ 0 (a free hinge is a mechanism,
#: whose singular tangent, status 2, is the honest outcome; K* = 0 is no light-made network), each at most
#: lasmp.params.origami's bound; the area at least (1 nm)² and at most (10⁹ m)², as the lengths
MATERIAL_RANGES = {
    "mu": {"lower": 0.0, "lower_inclusive": False, "upper": MAX_MODULUS, "unit": "Pa"},
    "area": {"lower": LENGTH_RANGE[0] ** 2, "upper": LENGTH_RANGE[1] ** 2, "unit": "m^2"},
    "KF": {"lower": 0.0, "upper": MAX_HINGE_MODULUS, "unit": "N"},
    "KB": {"lower": 0.0, "upper": MAX_HINGE_MODULUS, "unit": "N"},
    "Kstar": {"lower": 0.0, "upper": MAX_HINGE_MODULUS, "unit": "N"},
}


def _checked_materials(mu, area, KF, KB, theta1, theta2) -> dict:
    """The materials of :func:`build_structure`, checked: keywords of :func:`equip` (``KB=None`` → ``KF``)."""
    # one number each, all the structure's elements share it (a list reached float() as a TypeError)
    mu, area, KF = (check_number(name, value, **MATERIAL_RANGES[name]) for name, value in
                    (("mu", mu), ("area", area), ("KF", KF)))
    KB = KF if KB is None else check_number("KB", KB, **MATERIAL_RANGES["KB"])
    theta1 = check_number("theta1", theta1, lower=0.0, upper=np.pi, upper_inclusive=False, unit="rad")
    theta2 = check_number("theta2", theta2, lower=np.pi, upper=2 * np.pi, lower_inclusive=False, unit="rad")
    return {"mu": mu, "area": area, "KF": KF, "KB": KB, "theta1": theta1, "theta2": theta2}


def discretise(nodes, panels, *, scheme: str = "N5B8", extra_bars=(), bend_edges=()) -> Structure:
    """The geometric part of :func:`build_structure`: the panels cut into triangles (and N5B8's
    added nodes), bars, folding and bending hinges and their lengths, θ0 the angles of ``nodes``
    — what does not depend on the supports or the materials.  The materials are placeholders
    (μ = 1 Pa, A = 1 m², K = 1 N, the linear zone (0, 2π)) and nothing is fixed:
    :func:`equip` gives it its own, and ``equip(discretise(nodes, panels, ...), supports, ...)``
    is ``build_structure(nodes, panels, supports, ...)``, array for array.  One discretisation
    serves any number of supports and materials (:mod:`lasmp.origami.fold` builds it once to
    measure a file's fold angles, then its problems from it).

    Parameters and errors as :func:`build_structure`'s (``nodes``, ``panels``, ``scheme``,
    ``extra_bars``, ``bend_edges``).
    """
    nodes = _checked_nodes(scheme, nodes)
    n_nodes = nodes.shape[0]

    given_panels, panels = _rows("panels", panels), []
    for p, panel in enumerate(given_panels):
        if not isinstance(panel, (list, tuple, np.ndarray)) or np.ndim(panel) != 1:
            raise ValueError(f"panel {p} = {panel!r} is not allowed: give its node indices in order around it")
        panel = _plain(panel)
        panels.append(tuple(int(v) for v in node_indices(f"panel {p} {panel}", list(panel), n_nodes)))
    panels = tuple(panels)
    triangles, triangle_panel, new_nodes = [], [], []
    node_sets = {}  # node set → the first panel on it (a dict: a Miura sheet has 10⁴ panels)
    for p, panel in enumerate(panels):
        if len(panel) < 3:
            raise ValueError(f"panel {p} {panel} has fewer than 3 nodes")
        if len(set(panel)) != len(panel):
            raise ValueError(f"panel {p} {panel} repeats a node")
        same = node_sets.setdefault(frozenset(panel), p)
        if same != p:  # (two panels on one node set made folds between coincident triangles)
            raise ValueError(f"panel {p} {panel} has the nodes of panel {same} {panels[same]}: give each panel once")
        tris = _panel_triangles(p, panel, nodes, scheme, new_nodes, n_nodes)
        triangles += tris
        triangle_panel += [p] * len(tris)
    if new_nodes:
        nodes = np.vstack([nodes, np.array(new_nodes)])
    triangles = np.array(triangles, dtype=np.int64).reshape(-1, 3)
    triangle_panel = np.array(triangle_panel, dtype=np.int64)

    # edges → the triangles that use them (with the far node and the orientation)
    edge_use: dict[tuple[int, int], list[tuple[int, int, int, int]]] = {}
    for t, tri in enumerate(triangles):
        for a in range(3):
            j, k, i = int(tri[a]), int(tri[(a + 1) % 3]), int(tri[(a + 2) % 3])
            edge_use.setdefault((min(j, k), max(j, k)), []).append((t, i, j, k))
    bars = list(edge_use)
    for b, (u, v) in enumerate(_rows("extra_bars", extra_bars, 2)):
        u, v = (int(w) for w in node_indices(f"extra bar {b} ({u}, {v})", [u, v], n_nodes))
        if u == v:
            raise ValueError(f"extra bar {b} ({u}, {v}) joins a node to itself")
        key = (min(int(u), int(v)), max(int(u), int(v)))
        if key not in edge_use:
            bars.append(key)
    bars = np.array(bars, dtype=np.int64).reshape(-1, 2)
    bar_length = np.linalg.norm(nodes[bars[:, 1]] - nodes[bars[:, 0]], axis=1)
    if bars.size and np.any(bar_length <= 0):
        b = int(np.argmin(bar_length))
        raise ValueError(f"bar {b} {tuple(bars[b])} has zero length: its nodes coincide")

    bend_set = set()
    for b, (u, v) in enumerate(_rows("bend_edges", bend_edges, 2)):
        u, v = (int(w) for w in node_indices(f"bend edge {b} ({u}, {v})", [u, v], n_nodes))
        key = (min(u, v), max(u, v))
        if len(edge_use.get(key, ())) != 2:
            raise ValueError(f"bend edge {b} ({u}, {v}) is not an edge shared by two triangles")
        bend_set.add(key)
    folds, bends = [], []
    for (u, v), uses in edge_use.items():
        if len(uses) > 2:
            raise ValueError(
                f"edge ({u}, {v}) is shared by {len(uses)} triangles (panels "
                f"{sorted({int(triangle_panel[t]) for t, *_ in uses})}); at most two may meet at an edge"
            )
        if len(uses) == 2:
            (t1, i, j, k), (t2, l, _, _) = uses
            hinge = (i, j, k, l)
            crease = triangle_panel[t1] != triangle_panel[t2] and (u, v) not in bend_set
            (folds if crease else bends).append(hinge)
    hinges = np.array(folds + bends, dtype=np.int64).reshape(-1, 4)
    n_folds = len(folds)
    hinge_length = np.linalg.norm(nodes[hinges[:, 2]] - nodes[hinges[:, 1]], axis=1)
    rest = dihedral_angle(nodes[hinges]) if len(hinges) else np.zeros(0)
    n_h = len(hinges)
    return Structure(
        nodes=nodes,
        n_input_nodes=n_nodes,
        panels=panels,
        triangles=triangles,
        triangle_panel=triangle_panel,
        bars=bars,
        bar_length=bar_length,
        bar_area=np.ones(len(bars)),
        bar_mu=np.ones(len(bars)),
        hinges=hinges,
        n_folds=n_folds,
        hinge_length=hinge_length,
        hinge_modulus=np.ones(n_h),
        hinge_rest_angle=rest,
        theta1=np.zeros(n_h),
        theta2=np.full(n_h, 2 * np.pi),
        fixed=np.zeros((nodes.shape[0], 3), dtype=bool),
        scheme=scheme,
    )


def equip(structure: Structure, supports, *, mu: float, area: float = 1e-6, KF: float = 1.0, KB: float | None = None,
          theta1: float = np.deg2rad(15.0), theta2: float = np.deg2rad(345.0), fold_rest_angle=None) -> Structure:
    """``structure``'s geometry (:func:`discretise`) with these supports and materials: every bar
    μ and A, every fold KF and every bend KB, all hinges θ1 and θ2, θ0 of the folds
    ``fold_rest_angle`` (default ``structure``'s: the angles it was discretised in), the bends'
    θ0 ``structure``'s.

    Parameters and errors as :func:`build_structure`'s (``supports`` name input nodes only).
    """
    m = _checked_materials(mu, area, KF, KB, theta1, theta2)
    mu, area, KF, KB, theta1, theta2 = (m[k] for k in ("mu", "area", "KF", "KB", "theta1", "theta2"))

    n_nodes, n_folds, nodes = structure.n_input_nodes, structure.n_folds, structure.nodes
    n_h = len(structure.hinges)
    rest = structure.hinge_rest_angle.copy()
    if fold_rest_angle is not None:
        given = as_numbers("fold_rest_angle", fold_rest_angle)
        if given.shape not in ((), (n_folds,)):
            raise ValueError(f"parameter 'fold_rest_angle' has shape {given.shape}: must be one angle (rad) or one "
                             f"per fold, shape ({n_folds},) (the structure has {n_folds} fold(s))")
        check_range("fold_rest_angle", given, lower=0.0, upper=2 * np.pi, unit="rad")
        rest[:n_folds] = given
    modulus = np.concatenate([np.full(n_folds, float(KF)), np.full(n_h - n_folds, float(KB))])

    fixed = np.zeros((nodes.shape[0], 3), dtype=bool)
    for r, row in enumerate(_rows("supports", supports)):
        row = _plain(row)
        if len(row) != 4:
            raise ValueError(f"support row {r} {row} must be (node, fix_x, fix_y, fix_z)")
        node = int(node_indices(f"support row {r} {row}", row[0], n_nodes))
        fixed[node] |= _support_flags(f"support row {r} {row}", row[1:])

    return replace(structure, bar_area=np.full(len(structure.bars), float(area)),
                   bar_mu=np.full(len(structure.bars), float(mu)), hinge_modulus=modulus, hinge_rest_angle=rest,
                   theta1=np.full(n_h, float(theta1)), theta2=np.full(n_h, float(theta2)), fixed=fixed,
                   info=dict(structure.info))


_MOTIONS = ("translation along x", "translation along y", "translation along z",
            "rotation about x", "rotation about y", "rotation about z")


def warn_prestressed(structure: Structure) -> None:
    """Warn if a hinge rests outside its linear zone, where its law is not moment-free at rest.

    The enhanced-linear law (3.15) is M = L K (θ − θ0) only for θ1 ≤ θ ≤ θ2; a rest angle θ0
    below θ1 (above θ2) lies in a tan zone, where M(θ0) = L K [(θb − θ0) + (2w/π) tan(π(θ0 − θb)/(2w))]
    ≠ 0 (θb the zone's end, w its width; :mod:`lasmp.origami.hinges`).  Such a structure is
    pre-stressed in the geometry it was given — e.g. a FOLD file read as stress-free with a crease
    folded past 165° against the default θ1 = 15°.  Widening the linear zone (``theta1``,
    ``theta2``) past θ0 makes it stress-free.

    Warns
    -----
    UserWarning
        Naming how many hinges rest outside their zone, the worst one (its angle, its zone and its
        moment at rest, N·m) and what to change.
    """
    from lasmp.origami.hinges import angle_limits, enhanced_linear_law  # (hinges imports no structure)

    theta0 = structure.hinge_rest_angle
    lower, upper = angle_limits(structure.theta1, structure.theta2)
    outside = (theta0 < lower) | (theta0 > upper)
    if not outside.any():
        return
    _, moment, _ = enhanced_linear_law(theta0, theta0, structure.hinge_modulus, structure.hinge_length,
                                       structure.theta1, structure.theta2)
    worst = int(np.argmax(np.where(outside, np.abs(moment), -1.0)))
    kind = "fold" if worst < structure.n_folds else "bending hinge"
    warnings.warn(
        f"{int(outside.sum())} hinge(s) rest outside their linear zone [theta1, theta2], where the law (3.15) "
        f"is not moment-free at the rest angle, so the structure starts pre-stressed: e.g. {kind} {worst} "
        f"(nodes {structure.hinges[worst].tolist()}) rests at {np.rad2deg(theta0[worst]):.6g}° with the linear "
        f"zone [{np.rad2deg(structure.theta1[worst]):.6g}°, {np.rad2deg(structure.theta2[worst]):.6g}°] and a "
        f"moment of {moment[worst]:.3g} N·m there; widen theta1/theta2 past the rest angles (or switch a zone "
        "off with 0 / 360°) for a stress-free start", UserWarning, stacklevel=2)


def check_supports(structure: Structure) -> None:
    """Raise if the supports leave a rigid-body motion of the whole structure.

    The six infinitesimal rigid motions (three translations, three rotations about
    the centroid) span the rigid-body modes; the supports remove them all exactly
    when no combination of them leaves every fixed degree of freedom at rest.

    Raises
    ------
    ValueError
        Naming the free rigid-body motion.
    """
    x = structure.nodes - structure.nodes.mean(axis=0)
    modes = np.zeros((structure.n_nodes, 3, 6))
    for a in range(3):
        modes[:, a, a] = 1.0
        e = np.zeros(3)
        e[a] = 1.0
        modes[:, :, 3 + a] = np.cross(e, x)
    modes = modes.reshape(-1, 6)
    # orthonormal basis of the rigid-body space actually spanned (collinear nodes: < 6)
    u, s, vt = np.linalg.svd(modes, full_matrices=False)
    rank = int(np.sum(s > 1e-10 * s[0]))
    basis = u[:, :rank]
    restrained = basis[structure.fixed.ravel()]
    if restrained.shape[0] == 0:
        raise ValueError("supports: no degree of freedom is fixed; the structure can move as a rigid body")
    s2 = np.linalg.svd(restrained, compute_uv=False)
    s2 = np.concatenate([s2, np.zeros(rank - s2.size)])
    if np.min(s2) <= 1e-8:
        _, _, vt2 = np.linalg.svd(restrained)
        free = basis @ vt2[-1]
        coeff = np.linalg.lstsq(modes, free, rcond=None)[0]
        names = [_MOTIONS[c] for c in np.argsort(-np.abs(coeff))[:2] if abs(coeff[c]) > 0.1 * np.abs(coeff).max()]
        moving = np.unique(np.flatnonzero(np.abs(free) > 1e-8 * np.abs(free).max()) // 3)
        raise ValueError(
            "supports leave a rigid-body mode (the stiffness is singular): the structure can move by "
            f"{' combined with '.join(names)} without moving any fixed degree of freedom "
            f"(nodes that move: {moving[:10].tolist()}{' …' if moving.size > 10 else ''}); fix more degrees of freedom"
        )
