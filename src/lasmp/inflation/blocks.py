"""Large calls in blocks of points: bounded memory, the same result.

A call of the public API over N points broadcasts every parameter to N and builds a rule of
about 100 nodes × 3 arrays per point: a whole-call batch needs about 2 KB a point, so 1e7 points
did not fit in memory although the result needs about 60 bytes a point.  :func:`run` instead
takes the call's array arguments (parameters, program stages, ``ri``, ``depth``) in their
broadcast shape, hands the solver ``BLOCK`` points at a time as flat arrays (gathered from the
arguments as given, never broadcast to N), and writes each block's answer into preallocated
outputs.  Peak memory is then the outputs plus one block's working set, and the cost per point
does not grow with N (a block's arrays stay in the cache hierarchy's upper levels).

A point's result does not depend on which other points share its batch (the sums of
:mod:`lasmp.inflation.rule`, elementwise arithmetic everywhere else), so a blocked call gives
bit-identical results to one batch of every point (tests/inflation/test_blocks.py).  The
exceptions are the time integrations of the ``current`` recovery light and the coupled
extinction, whose adaptive steps serve a batch together: blocking bounds their memory too, and
their results stay within their tolerances.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping

import numpy as np

from lasmp.params.checks import broadcast_shape, check_plain_arrays

#: points per block: its working set (the rule, the root search's arrays and the quadrature's
#: temporaries, about 2 KB a point) is about 35 MB (measured at 1e7 points: about 40 MB above the
#: outputs, README "Scale / performance"), and its Python overhead (a few thousand
#: NumPy calls) is below 0.1 µs a point
BLOCK = 16384

#: parameters that are not per-point values (passed to every block as they are)
WHOLE = ("schedule",)


def _float(value) -> np.ndarray:
    """``value`` as a float array; TypeError for a complex one (numpy would warn and drop its imaginary part:
    the call's checks refuse it)."""
    value = np.asarray(value)
    if value.dtype.kind == "c":
        raise TypeError
    return value.astype(float)


def _arrays(params: Mapping, program, extra: Mapping):
    """The call's per-point arguments as arrays, keyed by where they go; None if one is not numeric."""
    out = {}
    try:
        for name, value in params.items():
            if name not in WHOLE:
                out[("param", name)] = _float(value)
        for j, stage in enumerate(program or ()):
            for key, value in stage.items():
                out[("stage", j, key)] = _float(value)
        for name, value in extra.items():
            out[("extra", name)] = _float(value)
    except (TypeError, ValueError, AttributeError, OverflowError):
        return None
    return out


def _label(key) -> str:
    """How a user names an argument of ``_arrays``: 'T', 'program stage 2: T', 'ri'."""
    return f"program stage {key[1] + 1}: {key[2]}" if key[0] == "stage" else key[1]


def _shape(arrays):
    """Broadcast shape of the arguments.

    Raises
    ------
    ValueError
        Where they do not broadcast, naming each array argument and its shape (parameters,
        program stages and the call's own arrays alike: numpy's message names none of them).
    """
    return broadcast_shape("the arguments'", {_label(k): a for k, a in arrays.items()})


def _block_call(arrays, shape, index, params, program, extra):
    """The call's arguments for the flat points ``index`` (a tuple of unravelled indices): 1-d arrays."""
    q = {name: v for name, v in params.items() if name in WHOLE}
    prog = [dict(stage) for stage in program] if program is not None else None
    ex = dict(extra)
    for key, a in arrays.items():
        value = np.broadcast_to(a, shape)[index] if a.ndim else a
        if key[0] == "param":
            q[key[1]] = value
        elif key[0] == "stage":
            prog[key[1]][key[2]] = value
        else:
            ex[key[1]] = value
    return q, prog, ex


class Outputs:
    """Flat output arrays of N points, allocated from the first block's values (their dtypes)."""

    def __init__(self, size: int):
        self.size, self.arrays = size, None

    def put(self, start: int, stop: int, values: Mapping):
        if self.arrays is None:
            self.arrays = {n: np.empty(self.size, dtype=np.asarray(v).dtype) for n, v in values.items()}
        for n, v in values.items():
            self.arrays[n][start:stop] = np.asarray(v).reshape(-1)


def run(solve: Callable, params: Mapping, program=None, extra: Mapping | None = None, check: Callable | None = None,
        block: int | None = None):
    """``solve(params, program, extra) -> dict of arrays``, per block of points, into flat outputs.

    Parameters
    ----------
    solve : callable
        The unblocked computation on 1-d arguments of one block; returns flat arrays, one value
        a point.
    params : mapping
        The call's parameters (scalars, arrays that broadcast; ``schedule`` goes to every block).
    program : sequence of mapping, optional
        Program stages whose values may be arrays (they broadcast with the parameters).
    extra : mapping, optional
        Further per-point arguments (``ri`` of pressure_difference, ``depth`` of alpha_profile).
    check : callable, optional
        Called once before the first block: validates the whole call (on the arguments as given,
        cheaply), so a bad value is reported as the unblocked call reports it, before any work.
    block : int, optional
        Points per block (default ``BLOCK``).

    Returns
    -------
    (dict, tuple) or None
        Flat arrays of all points and the broadcast shape; None where the call has at most one
        block of points, or arguments that are not numeric (the unblocked call then runs as it
        is and reports them).

    Raises
    ------
    ValueError
        If the arrays do not broadcast (naming each and its shape), whatever their size; for a
        masked array or xarray arguments on different dims (:func:`~lasmp.params.checks.check_plain_arrays`).
    """
    block = BLOCK if block is None else int(block)
    extra = dict(extra or {})
    check_plain_arrays({**{n: v for n, v in params.items() if n not in WHOLE}, **extra}, program)
    if program is not None and (isinstance(program, (str, bytes, Mapping)) or
                                not all(isinstance(s, Mapping) for s in program)):
        return None  # (the unblocked call says what is wrong with it)
    arrays = _arrays(params, program, extra)
    if arrays is None:
        return None
    shape = _shape(arrays)
    size = int(np.prod(shape, dtype=np.int64))
    if size <= block:
        return None
    if check is not None:
        check()
    out = Outputs(size)
    for start in range(0, size, block):
        stop = min(size, start + block)
        index = np.unravel_index(np.arange(start, stop), shape)
        out.put(start, stop, solve(*_block_call(arrays, shape, index, params, program, extra)))
    return out.arrays, shape
