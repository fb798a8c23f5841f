"""Vectorised element loops and sparse assembly with a precomputed pattern.

:class:`Model` joins a :class:`~lasmp.origami.structure.Structure` and its loads.
On construction it works out, once, where every element-matrix entry goes in the
reduced (free-DOF) tangent stored as CSC: an index array ``slot`` with one entry
per element-matrix entry (−1 for entries on fixed DOFs).  Each assembly is then
one ``numpy.bincount`` over the element values and a CSC matrix built from the
fixed ``indices``/``indptr`` — no sorting, no COO→CSC conversion per iteration.

Degrees of freedom are node-major: DOF ``3·node + axis``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from lasmp.origami.bars import bar_elements
from lasmp.origami.dihedral import dihedral_angle
from lasmp.origami.hinges import hinge_elements
from lasmp.origami.structure import Structure


def _element_dofs(node_lists):
    """DOF indices of element nodes, shape (n, 3·nodes_per_element)."""
    node_lists = np.asarray(node_lists, dtype=np.int64)
    return (3 * node_lists[:, :, None] + np.arange(3)).reshape(node_lists.shape[0], 3 * node_lists.shape[1])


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


class Model:
    """Bar-and-hinge model with loads, ready for path following.

    Parameters
    ----------
    structure : Structure
    loads : sequence
        Load families from :mod:`lasmp.origami.loads`.
    """

    def __init__(self, structure: Structure, loads=()):
        self.structure = structure
        self.loads = tuple(loads)
        s = structure
        self.n_dofs = s.n_dofs
        self.free = s.free_dofs
        n_free = self.free.size
        reduced = np.full(self.n_dofs, -1, dtype=np.int64)
        reduced[self.free] = np.arange(n_free)
        self._reduced = reduced
        self._bar_dofs = _element_dofs(s.bars)
        self._hinge_dofs = _element_dofs(s.hinges)
        blocks = [(self._bar_dofs, self._bar_dofs), (self._hinge_dofs, self._hinge_dofs)]
        self._load_dofs = []
        for load in self.loads:
            rows = _element_dofs(load.nodes[:, None])
            cols = _element_dofs(load.depends_on)
            self._load_dofs.append((rows, cols))
            if load.stiffness(s.nodes) is not None:
                blocks.append((rows, cols))
        self._n_stiff_blocks = len(blocks)
        r = np.concatenate([np.broadcast_to(a[:, :, None], (a.shape[0], a.shape[1], b.shape[1])).ravel() for a, b in blocks])
        c = np.concatenate([np.broadcast_to(b[:, None, :], (a.shape[0], a.shape[1], b.shape[1])).ravel() for a, b in blocks])
        rr, cc = reduced[r], reduced[c]
        keep = (rr >= 0) & (cc >= 0)
        key = np.where(keep, cc * n_free + rr, -1)  # column-major → CSC order
        unique, slot = np.unique(key[keep], return_inverse=True)
        self._nnz = unique.size
        # CSC position of every element-matrix entry; entries on fixed DOFs go to
        # an extra bin (index nnz) that is dropped after the bincount
        self._slot = np.full(key.size, self._nnz, dtype=np.int64)
        self._slot[keep] = slot
        self._indices = (unique % n_free).astype(np.int32)
        self._indptr = np.searchsorted(unique // n_free, np.arange(n_free + 1)).astype(np.int32)
        self._shape = (n_free, n_free)
        self._force_dofs = np.concatenate([self._bar_dofs.ravel(), self._hinge_dofs.ravel()])
        self._n_bar_entries = 36 * len(s.bars)
        self._n_hinge_entries = 144 * len(s.hinges)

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
        """Hinge angles θ (rad), unwrapped against ``reference`` if given."""
        x = self.coordinates(u)
        return dihedral_angle(x[self.structure.hinges], reference)

    # -- energies and forces ---------------------------------------------------
    def _elements(self, u, reference):
        s = self.structure
        x = self.coordinates(u)
        if reference is None:
            reference = s.hinge_rest_angle
        eb, fb, kb = bar_elements(x[s.bars], s.bar_length, s.bar_area, s.bar_mu)
        theta, eh, fh, kh = hinge_elements(
            x[s.hinges], reference, s.hinge_rest_angle, s.hinge_modulus, s.hinge_length, s.theta1, s.theta2
        )
        return x, theta, (eb, fb, kb), (eh, fh, kh)

    def strain_energy(self, u, reference=None):
        """Total strain energy U = U_S + U_B + U_F (J), (3.2) without the load term.

        ``reference``: previous hinge angles (rad) for unwrapping across the seam;
        default the neutral angles.
        """
        _, _, (eb, _, _), (eh, _, _) = self._elements(u, reference)
        return float(eb.sum() + eh.sum())

    def internal_force(self, u, reference=None):
        """Internal force T(u) = ∂U/∂u on all DOFs (N), (3.3–3.4)."""
        _, _, (_, fb, _), (_, fh, _) = self._elements(u, reference)
        return self._assemble_vector(fb, fh)

    def _assemble_vector(self, fb, fh):
        vals = np.concatenate([fb.ravel(), fh.ravel()])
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

        Elements are evaluated in blocks of ``CHUNK`` that stay in cache, written
        straight into the value buffer of the precomputed pattern.
        """
        s = self.structure
        x = self.coordinates(u)
        reference = s.hinge_rest_angle if reference is None else reference
        values = np.empty(self._slot.size)
        element_forces = np.empty(self._force_dofs.size)
        nb, nh = len(s.bars), len(s.hinges)
        for a, b in _chunks(nb):
            _, fb, kb = bar_elements(x[s.bars[a:b]], s.bar_length[a:b], s.bar_area[a:b], s.bar_mu[a:b])
            values[36 * a : 36 * b] = kb.reshape(-1)
            element_forces[6 * a : 6 * b] = fb.reshape(-1)
        theta = np.empty(nh)
        off_k, off_f = self._n_bar_entries, 6 * nb
        for a, b in _chunks(nh):
            theta[a:b], _, fh, kh = hinge_elements(
                x[s.hinges[a:b]], reference[a:b], s.hinge_rest_angle[a:b], s.hinge_modulus[a:b],
                s.hinge_length[a:b], s.theta1[a:b], s.theta2[a:b],
            )
            values[off_k + 144 * a : off_k + 144 * b] = kh.reshape(-1)
            element_forces[off_f + 12 * a : off_f + 12 * b] = fh.reshape(-1)
        T = np.bincount(self._force_dofs, weights=element_forces, minlength=self.n_dofs)
        f = np.zeros(self.n_dofs)
        offset = self._n_bar_entries + self._n_hinge_entries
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
