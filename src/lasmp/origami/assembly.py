"""Vectorised element loops and sparse assembly with a precomputed pattern.

:class:`Model` joins the element families of a :class:`~lasmp.origami.structure.Structure`
(bars, folds, bends: :mod:`lasmp.origami.families`, one protocol) and its loads; it
loops over the families without knowing their laws.
On construction it works out, once, where every element-matrix entry goes in the
reduced (free-DOF) tangent stored as CSC: an index array ``slot`` with one entry
per element-matrix entry (nnz, an extra bin, for entries on fixed DOFs), found from
the node pairs the elements couple (:func:`_csc_pattern`).  Each assembly is then
one ``numpy.bincount`` over the element values and a CSC matrix built from the
fixed ``indices``/``indptr`` — no sorting, no COO→CSC conversion per iteration.

Degrees of freedom are node-major: DOF ``3·node + axis``.
"""

from __future__ import annotations

import copy
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from lasmp.origami.families import _described, check_families
from lasmp.origami.loads import check_loads
from lasmp.origami.structure import Structure


def _element_dofs(node_lists):
    """DOF indices of element nodes, shape (n, 3·nodes_per_element)."""
    node_lists = np.asarray(node_lists, dtype=np.int64)
    return (3 * node_lists[:, :, None] + np.arange(3)).reshape(node_lists.shape[0], 3 * node_lists.shape[1])


def _csc_pattern(node_blocks, reduced):
    """The reduced tangent's CSC pattern and the CSC position of every element-matrix entry.

    Parameters
    ----------
    node_blocks : list of (rows, cols)
        Per element family (or load stiffness): node indices of each element's rows,
        shape (n, p), and columns, shape (n, q); its element matrices are (n, 3p, 3q),
        node-major.
    reduced : ndarray of int, shape (n_dofs,)
        Free-DOF index of every DOF, −1 for a fixed one.

    Returns
    -------
    slot : ndarray of int64, shape (Σ 9 n p q,)
        CSC position of every element-matrix entry, in the order of the blocks' values;
        ``nnz`` (an extra bin) for entries on fixed DOFs.
    indices, indptr : ndarray of int32
        The CSC pattern (rows sorted in each column).
    nnz : int

    Every element couples all three DOFs of each of its nodes with all three of the
    others', so the pattern is worked out on node pairs — a ninth of the entries — and
    the DOFs' positions follow arithmetically: the entry (3I + α, 3J + β) lies at
    ``indptr[column of 3J + β]`` plus the free rows of the nodes coupled to J before I
    plus α's rank among I's free axes.  (Sorting every DOF-level entry instead, with
    ``numpy.unique``, peaked at ~17 kB per DOF while the model was built.)
    """
    free_mask = (reduced >= 0).reshape(-1, 3)
    n_nodes = free_mask.shape[0]
    n_free_axes = free_mask.sum(axis=1)
    axis_rank = np.cumsum(free_mask, axis=1) - free_mask  # rank of a free axis among its node's
    keys = np.concatenate([(cols[:, None, :].astype(np.int64) * n_nodes + rows[:, :, None]).ravel()
                           for rows, cols in node_blocks] + [np.zeros(0, np.int64)])
    pairs, pair_of = np.unique(keys, return_inverse=True)  # sorted by (column node, row node)
    del keys
    pair_row, pair_col = pairs % n_nodes, pairs // n_nodes
    rows_of_pair = n_free_axes[pair_row]
    before = np.cumsum(rows_of_pair) - rows_of_pair  # free rows of earlier pairs, all columns
    first = np.searchsorted(pair_col, np.arange(n_nodes))  # each column node's first pair
    before_in_column = before - before[np.minimum(first[pair_col], max(pairs.size - 1, 0))]
    column_length = np.bincount(pair_col, weights=rows_of_pair, minlength=n_nodes).astype(np.int64)
    free = np.flatnonzero(reduced >= 0)
    lengths = column_length[free // 3]
    indptr = np.concatenate([[0], np.cumsum(lengths)]).astype(np.int64)
    nnz = int(indptr[-1])
    # one column's rows for each column node: the free DOFs of its pairs' row nodes, in order
    pair_entry = np.arange(rows_of_pair.sum()) - np.repeat(before, rows_of_pair)  # k-th free row of the pair
    row_nodes = np.repeat(pair_row, rows_of_pair)
    free_axes_sorted = np.argsort(~free_mask, axis=1, kind="stable")  # free axes first, in order
    row_dofs = 3 * row_nodes + free_axes_sorted[row_nodes, pair_entry]
    column_start = before[np.minimum(first, max(pairs.size - 1, 0))]  # of each column node in row_dofs
    offsets = np.arange(nnz) - np.repeat(indptr[:-1], lengths) + np.repeat(column_start[free // 3], lengths)
    indices = reduced[row_dofs[offsets]].astype(np.int32)
    # the position of every element-matrix entry (e, 3i + α, 3j + β)
    slots, start = [], 0
    for rows, cols in node_blocks:
        n, p_, q_ = rows.shape[0], rows.shape[1], cols.shape[1]
        pair = pair_of[start : start + n * p_ * q_].reshape(n, p_, 1, q_, 1)
        start += n * p_ * q_
        column_dof = reduced[3 * cols[:, :, None] + np.arange(3)]  # (n, q, 3)
        row_free = free_mask[rows]  # (n, p, 3)
        col_start = np.where(column_dof >= 0, indptr[np.maximum(column_dof, 0)], 0)
        slot = before_in_column[pair] + axis_rank[rows][:, :, :, None, None] + col_start[:, None, None, :, :]
        fixed = ~(row_free[:, :, :, None, None] & (column_dof >= 0)[:, None, None, :, :])
        slot[fixed] = nnz
        slots.append(slot.reshape(-1))
    slot = np.concatenate(slots + [np.zeros(0, np.int64)])
    return slot, indices, indptr.astype(np.int32), nnz


@dataclass
class State:
    """Everything one Newton iteration needs at (u, ε).

    Attributes
    ----------
    angles : ndarray, shape (n_hinges,)
        Current (unwrapped) hinge angles (rad).
    internal_force : ndarray, shape (n_free,)
        T(u) on the free DOFs (N).
    load : ndarray, shape (n_free,)
        Load pattern f(u) on the free DOFs (N) (ε = 1).
    tangent : scipy.sparse.csc_matrix, shape (n_free, n_free)
        ∂T/∂u − ε ∂f/∂u (N/m).
    """

    angles: np.ndarray
    internal_force: np.ndarray
    load: np.ndarray
    tangent: sp.csc_matrix


def check_structure(structure) -> None:
    """Refuse what is not a :class:`Structure` (a list, a pattern's name or an ``OrigamiProblem`` was an
    AttributeError on ``n_nodes``)."""
    if not isinstance(structure, Structure):
        hint = (" (an OrigamiProblem: pass problem.structure, or use problem.model())"
                if hasattr(structure, "structure") else "")
        raise ValueError(f"structure {_described(structure)} is not a Structure{hint}: "
                         "build one with lasmp.origami.build_structure(nodes, panels, supports)")


class Model:
    """Bar-and-hinge model with loads, ready for path following.

    Parameters
    ----------
    structure : Structure
        From :func:`lasmp.origami.build_structure` (a problem's is ``problem.structure``).
    loads : sequence or load family
        Load families from :mod:`lasmp.origami.loads` (one is taken as a list of one); their
        nodes must be the structure's (:func:`lasmp.origami.loads.check_loads`).
    families : sequence of ElementFamily, optional
        The element families (:mod:`lasmp.origami.families`); default
        ``structure.families()``.  Their hinge families' angles, in this order, make
        up the model's angle vector.

    Raises
    ------
    ValueError
        Naming the argument that is wrong: ``structure`` not a :class:`Structure`, a load
        (:func:`lasmp.origami.loads.check_loads`) or a family
        (:func:`lasmp.origami.families.check_families`).
    """

    def __init__(self, structure: Structure, loads=(), families=None):
        check_structure(structure)
        self.structure = structure
        self.loads = check_loads(loads, structure.n_nodes)
        self.families = structure.families() if families is None else check_families(families, structure.n_nodes)
        s = structure
        self.n_dofs = s.n_dofs
        self.free = s.free_dofs
        n_free = self.free.size
        reduced = np.full(self.n_dofs, -1, dtype=np.int64)
        reduced[self.free] = np.arange(n_free)
        self._reduced = reduced
        self._family_dofs = [_element_dofs(f.connectivity) for f in self.families]
        node_blocks = [(f.connectivity, f.connectivity) for f in self.families]
        self._load_dofs = []
        for load in self.loads:
            rows = _element_dofs(load.nodes[:, None])
            cols = _element_dofs(load.depends_on)
            self._load_dofs.append((rows, cols))
            if load.stiffness(s.nodes) is not None:
                node_blocks.append((load.nodes[:, None], load.depends_on))
        self._slot, self._indices, self._indptr, self._nnz = _csc_pattern(node_blocks, reduced)
        self._shape = (n_free, n_free)
        self._force_dofs = np.concatenate([d.ravel() for d in self._family_dofs] + [np.zeros(0, np.int64)])
        # where each family writes: offsets into the tangent values, the element forces
        # and the angle vector
        self._layout, k_off, f_off, a_off = [], 0, 0, 0
        for fam, dofs in zip(self.families, self._family_dofs):
            n, m = dofs.shape
            angles = slice(a_off, a_off + n) if fam.has_angles else None
            self._layout.append((k_off, f_off, angles))
            k_off, f_off, a_off = k_off + n * m * m, f_off + n * m, a_off + (n if fam.has_angles else 0)
        self._n_element_entries = k_off
        self.n_angles = a_off
        limits = [fam.angle_limits() for fam in self.families if fam.has_angles]
        #: the poles of the hinge laws, per angle (rad): an iterate may not reach them
        self.angle_lower = np.concatenate([lo for lo, _ in limits] + [np.zeros(0)])
        self.angle_upper = np.concatenate([hi for _, hi in limits] + [np.zeros(0)])

    def beyond_poles(self, angles) -> bool:
        """Whether any hinge angle reached its law's pole (0 or 2π unless that zone is off)."""
        return bool(np.any(angles <= self.angle_lower) or np.any(angles >= self.angle_upper))

    def with_families(self, replacements) -> "Model":
        """A new model with some families replaced (e.g. by irradiated ones).

        ``replacements`` maps a family name to its new family, which must have the same
        connectivity; loads and the precomputed sparsity pattern are shared.
        """
        replacements = dict(replacements)
        families = []
        for fam in self.families:
            new = replacements.pop(fam.name, fam)
            if new.connectivity.shape != fam.connectivity.shape or not np.array_equal(new.connectivity,
                                                                                     fam.connectivity):
                raise ValueError(f"family {fam.name!r}: a replacement must keep the connectivity")
            families.append(new)
        if replacements:
            raise ValueError(f"the model has no families {sorted(replacements)}; it has "
                             f"{[f.name for f in self.families]}")
        model = copy.copy(self)
        model.families = tuple(families)
        return model

    def family(self, name):
        """The family called ``name`` ("bars", "folds", "bends")."""
        for fam in self.families:
            if fam.name == name:
                return fam
        raise ValueError(f"the model has no family {name!r}; it has {[f.name for f in self.families]}")

    def angle_slice(self, name) -> slice:
        """Where family ``name``'s angles lie in the model's angle vector."""
        for fam, (_, _, angles) in zip(self.families, self._layout):
            if fam.name == name and angles is not None:
                return angles
        raise ValueError(f"the model has no hinge family {name!r}")

    # -- coordinates ---------------------------------------------------------
    def coordinates(self, u):
        """Current node coordinates x = X + u, shape (n_nodes, 3) (m)."""
        return self.structure.nodes + np.asarray(u, dtype=float).reshape(-1, 3)

    def expand(self, u_free):
        """Full DOF vector (zeros on fixed DOFs) from free-DOF values."""
        u = np.zeros(self.n_dofs)
        u[self.free] = u_free
        return u

    def hinge_angles(self, u, reference=None):
        """Hinge angles θ (rad) of the hinge families, unwrapped against ``reference`` if given."""
        x = self.coordinates(u)
        parts = [fam.measure(x[fam.connectivity], None if reference is None else reference[angles])
                 for fam, (_, _, angles) in zip(self.families, self._layout) if angles is not None]
        return np.concatenate(parts) if parts else np.zeros(0)

    # -- energies and forces ---------------------------------------------------
    def _evaluations(self, u, reference):
        x = self.coordinates(u)
        return [fam.evaluate(x[fam.connectivity], None if reference is None or angles is None else reference[angles])
                for fam, (_, _, angles) in zip(self.families, self._layout)]

    def strain_energy(self, u, reference=None):
        """Total strain energy U = U_S + U_B + U_F (J), (3.2) without the load term.

        ``reference``: previous hinge angles (rad) for unwrapping across the seam;
        default the neutral angles.
        """
        return float(sum(ev.energy.sum() for ev in self._evaluations(u, reference)))

    def internal_force(self, u, reference=None):
        """Internal force T(u) = ∂U/∂u on all DOFs (N), (3.3–3.4)."""
        vals = np.concatenate([ev.force.ravel() for ev in self._evaluations(u, reference)] + [np.zeros(0)])
        return np.bincount(self._force_dofs, weights=vals, minlength=self.n_dofs)

    def load_vector(self, u):
        """Load pattern f(u) on all DOFs (N) at load factor 1."""
        x = self.coordinates(u)
        f = np.zeros(self.n_dofs)
        for load, (rows, _) in zip(self.loads, self._load_dofs):
            np.add.at(f, rows.ravel(), load.force(x).ravel())
        return f

    def tangent_stiffness(self, u, reference=None, load_factor=0.0):
        """Tangent ∂T/∂u − ε ∂f/∂u on the free DOFs (N/m), CSC."""
        return self.state(u, load_factor, reference).tangent

    def state(self, u, load_factor, reference=None) -> State:
        """Angles, internal force, load and tangent at (u, ε) in one pass.

        :meth:`element_values` then :meth:`assemble`.  ``reference``: the last converged
        angles (rad); default each law's θ0.
        """
        x = self.coordinates(u)
        values, element_forces, theta = self.element_values(x, reference)
        return self.assemble(x, load_factor, values, element_forces, theta)

    def element_values(self, x, reference=None):
        """Element tangents, forces and angles at the coordinates ``x`` (m), flat.

        Elements are evaluated family by family in blocks of ``CHUNK`` that stay in
        cache, written straight into the value buffer of the precomputed pattern.

        Returns
        -------
        values : ndarray, shape (n_entries,)
            Every element-matrix entry (N/m), followed by room for the load stiffness.
        element_forces : ndarray, shape (n_force_entries,)
            Element internal forces (N).
        theta : ndarray, shape (n_angles,)
            Hinge angles (rad).
        """
        values = np.empty(self._slot.size)
        element_forces = np.empty(self._force_dofs.size)
        theta = np.empty(self.n_angles)
        for fam, (k_off, f_off, angles) in zip(self.families, self._layout):
            conn = fam.connectivity
            m = 3 * conn.shape[1]
            for a, b in _chunks(len(conn)):
                ref = None if reference is None or angles is None else reference[angles.start + a : angles.start + b]
                ev = fam.evaluate(x[conn[a:b]], ref, slice(a, b))
                values[k_off + m * m * a : k_off + m * m * b] = ev.stiffness.reshape(-1)
                element_forces[f_off + m * a : f_off + m * b] = ev.force.reshape(-1)
                if angles is not None:
                    theta[angles.start + a : angles.start + b] = ev.angles
        return values, element_forces, theta

    def assemble(self, x, load_factor, values, element_forces, theta) -> State:
        """The :class:`State` from :meth:`element_values` at ``x``: loads, and the sums onto
        the DOFs and into the precomputed CSC pattern (one ``bincount`` each)."""
        T = np.bincount(self._force_dofs, weights=element_forces, minlength=self.n_dofs)
        f = np.zeros(self.n_dofs)
        offset = self._n_element_entries
        for load, (rows, _) in zip(self.loads, self._load_dofs):
            np.add.at(f, rows.ravel(), load.force(x).ravel())
            k_load = load.stiffness(x)
            if k_load is not None:
                values[offset : offset + k_load.size] = -load_factor * k_load.reshape(-1)
                offset += k_load.size
        data = np.bincount(self._slot, weights=values, minlength=self._nnz + 1)[: self._nnz]
        K = sp.csc_matrix((data, self._indices, self._indptr), shape=self._shape)
        return State(theta, T[self.free], f[self.free], K)


#: elements evaluated per block in :meth:`Model.state`
CHUNK = 512


def _chunks(n):
    return [(a, min(a + CHUNK, n)) for a in range(0, n, CHUNK)]
