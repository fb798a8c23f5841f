"""Loads: constant nodal forces and follower forces (the thesis's AdaptiveLoad).

Every load family is vectorised over its members and offers

* ``nodes`` — the loaded nodes, shape (k,);
* ``depends_on`` — the nodes each force depends on, shape (k, c);
* ``force(x)`` — forces at the current coordinates, shape (k, 3) (N);
* ``stiffness(x)`` — ∂force/∂x of the ``depends_on`` nodes, shape (k, 3, 3c)
  (N/m), or ``None`` for a constant load.

The path follower re-evaluates follower forces at every iteration and puts the
load stiffness −ε ∂f/∂u into the tangent (consistent linearisation, hence the
quadratic convergence of Newton's method also with follower loads).
"""

from __future__ import annotations

import numpy as np

from lasmp.origami.structure import node_indices
from lasmp.params.checks import as_numbers, check_range
from lasmp.params.origami import MAX_FORCE

#: what a load family offers (module docstring)
LOAD_ATTRIBUTES = ("nodes", "depends_on", "force", "stiffness")


def is_load(value) -> bool:
    """Whether ``value`` is a load family (it has :data:`LOAD_ATTRIBUTES`)."""
    return all(hasattr(value, a) for a in LOAD_ATTRIBUTES)


def check_loads(loads, n_nodes: int) -> tuple:
    """``loads`` as a tuple of load families whose nodes are nodes of a structure of ``n_nodes``.

    ``loads``: a sequence of load families, or one load family (taken as a list of one).

    Raises
    ------
    ValueError
        Naming the load (its position and class) and what is wrong: not a load family, or a
        node (loaded, or one its force depends on) that is not in 0 … n_nodes − 1.
    """
    if is_load(loads):
        loads = (loads,)
    if isinstance(loads, (str, bytes)) or not hasattr(loads, "__iter__"):
        raise ValueError(f"loads = {loads!r} is not allowed: give a list of load families (NodalLoad, "
                         "PanelFollowerLoad, ArmFollowerLoad from lasmp.origami.loads) or one of them")
    loads = tuple(loads)
    for k, load in enumerate(loads):
        if not is_load(load):
            raise ValueError(f"load {k} = {load!r:.200} is not a load family: give NodalLoad, PanelFollowerLoad or "
                             f"ArmFollowerLoad (lasmp.origami.loads), or an object with {', '.join(LOAD_ATTRIBUTES)}")
        what = f"load {k} ({type(load).__name__})"
        node_indices(what, load.nodes, n_nodes)
        node_indices(what, load.depends_on, n_nodes)
    return loads


def _coordinates(what: str, reference_nodes) -> np.ndarray:
    """``reference_nodes`` as finite coordinates of shape (n_nodes, 3) [m], or a ValueError naming the load
    (a 2-D array of another width gave an IndexError, or was read silently)."""
    x = as_numbers(f"{what} reference_nodes", reference_nodes)
    if x.ndim != 2 or x.shape[1] != 3 or not np.all(np.isfinite(x)):
        raise ValueError(f"{what}: reference_nodes must be finite node coordinates of shape (n_nodes, 3); "
                         f"got shape {x.shape}")
    return x


def _fit(what: str, name: str, value: np.ndarray, shape: tuple, *, rows: bool = False) -> np.ndarray:
    """``value`` broadcast to ``shape`` (``rows``: reshaped to it, one row per loaded node), or a ValueError
    naming the load, the member and both shapes (numpy's message named neither)."""
    try:
        return value.reshape(shape) if rows else np.broadcast_to(value, shape)
    except ValueError:
        raise ValueError(f"{what} {name}: shape {value.shape} does not fit the {shape[0]} loaded node(s) "
                         f"(expected {'shape' if rows else 'a shape broadcasting to'} {shape})") from None


def _skew(a):
    z = np.zeros(a.shape[:-1])
    return np.stack(
        [
            np.stack([z, -a[..., 2], a[..., 1]], axis=-1),
            np.stack([a[..., 2], z, -a[..., 0]], axis=-1),
            np.stack([-a[..., 1], a[..., 0], z], axis=-1),
        ],
        axis=-2,
    )


def _vectors(what: str, name: str, value, k: int, *, unit: str = "", direction: bool = True,
             each: tuple = ("vector", "member", "member"), bound: float | None = None) -> np.ndarray:
    """``value`` as k finite 3-vectors, shape (k, 3), from one (3,) or k (k, 3); non-zero if a ``direction``;
    each component at most ``bound`` in magnitude if given.

    ``each``: (what one is, what it is for, what each of the k is) for the shape's message.
    """
    noun, every, per = each
    try:
        given = as_numbers(name, value)
        if given.shape not in ((3,), (k, 3)):
            raise ValueError(f"parameter {name!r} has shape {given.shape}: must be (3,) (one {noun} for every "
                             f"{every}) or ({k}, 3) (one per {per})")
        check_range(name, given, unit=unit, **({} if bound is None else {"lower": -bound, "upper": bound}))
    except ValueError as error:
        raise ValueError(f"{what}: {error}") from None
    vectors = np.broadcast_to(given, (k, 3))
    zero = np.flatnonzero(~np.any(vectors != 0.0, axis=1)) if direction else ()
    if len(zero):
        raise ValueError(f"{what}: {name} of member {zero[0]} is the zero vector: a direction must have a length")
    return vectors


def _senses(what: str, directions, initial_direction, sign) -> np.ndarray:
    """σ = ±1 per member: the sense of ``initial_direction`` along ``directions`` (k, 3), or ``sign`` as given.

    ``directions`` are the forces' unit lines at the reference coordinates; a member whose line
    is undefined there (a panel of no area, an arm along its plane's normal) or whose
    ``initial_direction`` is perpendicular to it (|cos| ≤ 1e-8: the sense is left to round-off)
    is refused, naming it.
    """
    k = len(directions)
    if (initial_direction is None) == (sign is None):
        raise ValueError(f"{what}: give exactly one of initial_direction (the force's sense in the reference "
                         "configuration) and sign (±1 per member, as a FOLD file stores it)")
    if sign is not None:
        given = as_numbers("sign", sign)
        if given.shape not in ((), (k,)) or np.any(np.abs(given) != 1.0):
            raise ValueError(f"{what}: sign = {given.tolist()!r:.200} is not allowed: must be +1 or -1, one for "
                             f"every member or one for each of the {k}")
        return np.broadcast_to(given, (k,)).copy()
    undefined = np.flatnonzero(~np.all(np.isfinite(directions), axis=1))
    if undefined.size:
        raise ValueError(f"{what}: the force's line of member {undefined[0]} is undefined in the reference "
                         "coordinates (its panel has no area, or its arm has no length or lies along its plane's "
                         "normal)")
    d0 = _vectors(what, "initial_direction", initial_direction, k)
    cos = np.einsum("ka,ka->k", directions, d0) / np.linalg.norm(d0, axis=1)
    across = np.flatnonzero(np.abs(cos) <= 1e-8)
    if across.size:
        q = across[0]
        raise ValueError(f"{what}: initial_direction {d0[q].tolist()} of member {q} is perpendicular to its force's "
                         f"line {(np.round(directions[q], 12) + 0.0).tolist()}: it cannot fix the force's sense")
    return np.where(cos > 0, 1.0, -1.0)


def _unit_derivative(w):
    """ŵ and ∂ŵ/∂w = (I − ŵŵᵀ)/|w| for vectors w, shape (k, 3)."""
    norm = np.linalg.norm(w, axis=-1)[:, None]
    hat = w / norm
    return hat, (np.eye(3) - hat[:, :, None] * hat[:, None, :]) / norm[:, :, None]


class NodalLoad:
    """Constant forces on nodes.

    Parameters
    ----------
    nodes : array_like of int, shape (k,)
        Node indices, integers ≥ 0 (the model checks them against its nodes).
    forces : array_like, shape (k, 3) or (3,)
        Force on each node (N), each component at most :data:`~lasmp.params.origami.MAX_FORCE` in
        magnitude, broadcast to every node if one vector is given.

    Raises
    ------
    ValueError
        For a node that is not an integer ≥ 0 (3.7 was truncated to 3, −1 counted from the
        end), forces of another shape or not finite; naming the value and what is allowed.
    """

    def __init__(self, nodes, forces):
        self.nodes = np.atleast_1d(node_indices("NodalLoad", nodes))
        if self.nodes.ndim != 1:
            raise ValueError(f"NodalLoad: nodes has shape {self.nodes.shape}: must be a list of node indices, "
                             "shape (k,)")
        k = self.nodes.size
        # (NaN and ±inf forces: status 4 at the first increment before)
        self.forces = _vectors("NodalLoad", "forces", forces, k, unit="N", direction=False,
                               each=("force", "node", f"node of {self.nodes.tolist()}"), bound=MAX_FORCE).copy()
        self.depends_on = self.nodes[:, None]

    def force(self, x):
        return self.forces

    def stiffness(self, x):
        return None


class PanelFollowerLoad:
    """Forces of fixed magnitude kept perpendicular to a triangle (Bird's load).

    The force on ``nodes[q]`` is F σ n̂, n̂ the unit normal of triangle
    ``panels[q] = (a, b, c)``, n ∝ (x_b − x_a) × (x_c − x_a); the sign σ = ±1 is
    fixed at construction so that the force initially points along
    ``initial_direction`` (or given as ``sign``).

    Parameters
    ----------
    nodes : array_like of int, shape (k,)
    panels : array_like of int, shape (k, 3)
    magnitude : array_like, shape (k,)
        F (N), 0 ≤ F ≤ :data:`~lasmp.params.origami.MAX_FORCE`.
    reference_nodes : ndarray, shape (n_nodes, 3)
        Coordinates where the initial direction is evaluated (m).
    initial_direction : array_like, shape (k, 3) or (3,)
        Direction the force should have in ``reference_nodes`` (need not be unit; finite, not
        zero, not perpendicular to the panel's normal).
    sign : array_like, shape (k,), optional
        σ = ±1 per member directly, instead of ``initial_direction`` (a FOLD file's).

    Raises
    ------
    ValueError
        For a node index, magnitude or direction that is not allowed, or a panel of no area in
        ``reference_nodes``; naming the member and what is allowed.
    """

    def __init__(self, nodes, panels, magnitude, reference_nodes, initial_direction=None, *, sign=None):
        x0 = _coordinates("PanelFollowerLoad", reference_nodes)
        n = len(x0)
        self.nodes = np.atleast_1d(node_indices("PanelFollowerLoad", nodes, n))
        self.depends_on = _fit("PanelFollowerLoad", "panels", node_indices("PanelFollowerLoad panels", panels, n),
                               (self.nodes.size, 3), rows=True)
        self.magnitude = _fit("PanelFollowerLoad", "magnitude",  # (0 to MAX_FORCE: 1e300 overflowed)
                              check_range("magnitude", magnitude, lower=0.0, upper=MAX_FORCE, unit="N"),
                              self.nodes.shape)
        with np.errstate(invalid="ignore", divide="ignore"):  # (a panel of no area: refused by _senses)
            n0 = self._normal(x0)[0]
        self.sign = _senses("PanelFollowerLoad", n0, initial_direction, sign)

    def _normal(self, x):
        xa, xb, xc = (x[self.depends_on[:, s]] for s in range(3))
        e1, e2 = xb - xa, xc - xa
        w = np.cross(e1, e2)
        hat, dhat = _unit_derivative(w)
        return hat, dhat, e1, e2

    def force(self, x):
        hat = self._normal(x)[0]
        return (self.sign * self.magnitude)[:, None] * hat

    def stiffness(self, x):
        hat, dhat, e1, e2 = self._normal(x)
        # dw = −[e2]× de1 + [e1]× de2, e1 = x_b − x_a, e2 = x_c − x_a
        dw_db = -_skew(e2)
        dw_dc = _skew(e1)
        dw_da = -(dw_db + dw_dc)
        dw = np.concatenate([dw_da, dw_db, dw_dc], axis=-1)
        return (self.sign * self.magnitude)[:, None, None] * (dhat @ dw)


class ArmFollowerLoad:
    """Forces of fixed magnitude perpendicular to an arm, in a given plane.

    The force on the arm's ``head`` node is F σ ŵ with w = p × (x_head − x_tail):
    perpendicular to the arm and lying in the plane with normal p.  The plane is
    either fixed (``plane_normals``; the plane of arms R1, R2 of a BeelzeN cell)
    or follows two nodes, p = x_b − x_a (``plane_nodes``; Beelze's mirror plane,
    whose normal is the line between the two R3 tips).  σ = ±1 is fixed at
    construction so that the force initially points along ``initial_direction``.

    Parameters
    ----------
    tails, heads : array_like of int, shape (k,)
        Arm end nodes; the force acts on ``heads``.
    plane_normals : array_like, shape (k, 3) or (3,), optional
        Fixed p (need not be unit).
    magnitude : array_like, shape (k,)
        F (N), 0 ≤ F ≤ :data:`~lasmp.params.origami.MAX_FORCE`.
    reference_nodes : ndarray, shape (n_nodes, 3)
        Coordinates where the initial direction is evaluated (m).
    initial_direction : array_like, shape (k, 3) or (3,)
    plane_nodes : array_like of int, shape (k, 2), optional
        Nodes (a, b) with p = x_b − x_a, instead of ``plane_normals``.
    sign : array_like, shape (k,), optional
        σ = ±1 per member directly, instead of ``initial_direction`` (a FOLD file's).

    Raises
    ------
    ValueError
        For a node index, magnitude, plane normal or direction that is not allowed (finite, not
        zero; the direction not perpendicular to the force's line), or an arm whose force's line
        is undefined in ``reference_nodes``; naming the member and what is allowed.
    """

    def __init__(self, tails, heads, plane_normals, magnitude, reference_nodes, initial_direction=None,
                 plane_nodes=None, *, sign=None):
        x0 = _coordinates("ArmFollowerLoad", reference_nodes)
        n = len(x0)
        heads = np.atleast_1d(node_indices("ArmFollowerLoad heads", heads, n))
        tails = _fit("ArmFollowerLoad", "tails", node_indices("ArmFollowerLoad tails", tails, n), heads.shape)
        self.nodes = heads
        if (plane_normals is None) == (plane_nodes is None):
            raise ValueError("ArmFollowerLoad: give exactly one of plane_normals and plane_nodes")
        if plane_nodes is None:
            p = _vectors("ArmFollowerLoad", "plane_normals", plane_normals, heads.size)
            self.plane_normal = p / np.linalg.norm(p, axis=1)[:, None]
            self.plane_nodes = None
            self.depends_on = np.stack([tails, heads], axis=1)
        else:
            self.plane_nodes = _fit("ArmFollowerLoad", "plane_nodes",
                                    node_indices("ArmFollowerLoad plane_nodes", plane_nodes, n), (heads.size, 2), rows=True)
            self.depends_on = np.column_stack([tails, heads, self.plane_nodes])
        self.magnitude = _fit("ArmFollowerLoad", "magnitude",  # (0 to MAX_FORCE: 1e300 overflowed)
                              check_range("magnitude", magnitude, lower=0.0, upper=MAX_FORCE, unit="N"),
                              heads.shape)
        with np.errstate(invalid="ignore", divide="ignore"):  # (an undefined line: refused by _senses)
            d = self._direction(x0)[0]
        self.sign = _senses("ArmFollowerLoad", d, initial_direction, sign)

    def _normal(self, x):
        if self.plane_nodes is None:
            return self.plane_normal
        return x[self.plane_nodes[:, 1]] - x[self.plane_nodes[:, 0]]

    def _direction(self, x):
        arm = x[self.depends_on[:, 1]] - x[self.depends_on[:, 0]]
        p = self._normal(x)
        return (*_unit_derivative(np.cross(p, arm)), p, arm)

    def force(self, x):
        hat = self._direction(x)[0]
        return (self.sign * self.magnitude)[:, None] * hat

    def stiffness(self, x):
        hat, dhat, p, arm = self._direction(x)
        skew_p = _skew(p)  # w = p × arm: ∂w/∂x_head = [p]×, ∂w/∂x_tail = −[p]×
        blocks = [-skew_p, skew_p]
        if self.plane_nodes is not None:  # ∂w/∂p = −[arm]×, p = x_b − x_a
            skew_arm = _skew(arm)
            blocks += [skew_arm, -skew_arm]
        dw = np.concatenate(blocks, axis=-1)
        return (self.sign * self.magnitude)[:, None, None] * (dhat @ dw)
