"""The shape-memory ratios SMP papers report, for any measure r of a body's shape.

    fixity   = (r_temp − r_orig)/(r_loaded − r_orig)    how much of the programmed change stays,
    recovery = (r_temp − r_rec)/(r_temp − r_orig)       how much of the fixed change is undone,

with r_orig the original shape's, r_loaded the shape the body was released (unloaded) from,
r_temp the temporary shape's and r_rec the recovered one's.  NaN where the denominator is zero:
nothing was programmed (fixity) or nothing was fixed (recovery).  The hollow bodies use them on
the inner radius (:mod:`lasmp.inflation.recovery`), the strip on its mid-surface stretch and
curvature (:mod:`lasmp.strip.recovery`), origami on the pattern's response
(:mod:`lasmp.origami.history`).
"""

from __future__ import annotations

import numpy as np

from lasmp.params.checks import as_numbers, broadcast_shape, check_plain_arrays


def numbers(**named) -> tuple:
    """The arguments ``named`` (name → value) as float arrays, in order: :func:`~lasmp.params.checks.as_numbers`
    for each, after :func:`~lasmp.params.checks.check_plain_arrays` on all (DataArrays on different dims would
    be paired by position, not crossed by name), and broadcasting to one shape
    (:func:`~lasmp.params.checks.broadcast_shape`, naming each: numpy's message named none)."""
    check_plain_arrays(named)
    arrays = {name: as_numbers(name, value) for name, value in named.items()}
    broadcast_shape("the arguments'", arrays)
    return tuple(arrays.values())


def _ratio(numerator, denominator):
    numerator, denominator = np.asarray(numerator, dtype=float), np.asarray(denominator, dtype=float)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(denominator != 0, numerator / denominator, np.nan)


def where_measured(ratio, usable, fixed=None, error=None):
    """``ratio`` where its shapes stand, NaN elsewhere: ``usable`` (the points' statuses allow their
    values, :func:`lasmp.status.kept`) and, for a recovery, the fixed change ``fixed`` = r_temp − r_orig
    larger than its ``error`` (a change within its own error was not fixed: the ratio would be noise over noise)."""
    ok = np.asarray(usable, dtype=bool)
    if fixed is not None:
        ok = ok & (np.abs(np.asarray(fixed, dtype=float)) > np.asarray(error, dtype=float))
    return np.where(ok, ratio, np.nan)


def fixity(temporary, loaded, original):
    """(r_temp − r_orig)/(r_loaded − r_orig) [-]; NaN where r_loaded = r_orig.  Broadcasts.

    Raises
    ------
    ValueError
        Naming the argument that is not a number or an array of numbers (None, a text, True:
        :func:`lasmp.params.checks.as_numbers`), DataArrays on different dims or arrays that do not
        broadcast (:func:`numbers`); NaN is taken (a failed shape's), and gives NaN.
    """
    temporary, loaded, original = numbers(temporary=temporary, loaded=loaded, original=original)
    return _ratio(temporary - original, loaded - original)


def recovery_ratio(temporary, recovered, original):
    """(r_temp − r_rec)/(r_temp − r_orig) [-]: 0 none, 1 back to the original shape; NaN where r_temp = r_orig.

    Raises
    ------
    ValueError
        As :func:`fixity`.
    """
    temporary, recovered, original = numbers(temporary=temporary, recovered=recovered, original=original)
    return _ratio(temporary - recovered, temporary - original)
