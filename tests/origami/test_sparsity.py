"""Model's precomputed CSC pattern (found from node pairs) against sorting every DOF-level entry."""

import numpy as np
import pytest

from lasmp.origami import patterns


def _pattern_by_sorting(model):
    """The CSC pattern and slots the old way: every DOF-level entry through numpy.unique."""
    blocks = [(d, d) for d in model._family_dofs]
    blocks += [(r, c) for load, (r, c) in zip(model.loads, model._load_dofs)
               if load.stiffness(model.structure.nodes) is not None]
    n_free = model.free.size
    r = np.concatenate([np.broadcast_to(a[:, :, None], (len(a), a.shape[1], b.shape[1])).ravel() for a, b in blocks])
    c = np.concatenate([np.broadcast_to(b[:, None, :], (len(a), a.shape[1], b.shape[1])).ravel() for a, b in blocks])
    rr, cc = model._reduced[r], model._reduced[c]
    keep = (rr >= 0) & (cc >= 0)
    unique, slot = np.unique((cc * n_free + rr)[keep], return_inverse=True)
    slots = np.full(r.size, unique.size, dtype=np.int64)
    slots[keep] = slot
    return slots, unique % n_free, np.searchsorted(unique // n_free, np.arange(n_free + 1))


@pytest.mark.parametrize("name", ["bird", "beelze", "beelze_n", "kresling", "miura"])
def test_node_pair_pattern_is_the_sorted_one(name):
    """Follower loads (bird, beelze…) and supports of single axes (miura) included."""
    model = getattr(patterns, name)().model()
    slot, indices, indptr = _pattern_by_sorting(model)
    np.testing.assert_array_equal(model._slot, slot)
    np.testing.assert_array_equal(model._indices, indices)
    np.testing.assert_array_equal(model._indptr, indptr)
