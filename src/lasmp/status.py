"""One status vocabulary for every solver outcome that lasmp stores.

Solver outcome is data, not an exception (docs/architecture.md, "Data conventions"): every
temporary radius, origami cycle and work-precision point carries an integer ``status``, and
0 always means success.  The codes of the different solvers do not overlap, so one table
explains any store:

==========  ==========================  ====================================================
code        solver                      meaning
==========  ==========================  ====================================================
0           all                         converged (inflation: also the exact ri = Ri where
                                        there is no second network, or R̄i = Ri)
−1 … −5     inflation root search       as scipy.optimize.elementwise.find_root, plus −5
            (−2, −3, −5: strip Newton)  (the error estimate above 10 rtol)
1 … 4       origami path following      no convergence, singular tangent, max increments,
                                        non-finite
−100        work-precision study        the method raised an exception
−200        work-precision study        this (problem, method, tolerance) is not measured
==========  ==========================  ====================================================

``describe(code)`` gives the message; ``STATUS`` maps every code to its :class:`Status`.
"""

from __future__ import annotations

import warnings
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Status:
    """One status code: its number, a short name, the solver it comes from and what it means."""

    code: int
    name: str
    solver: str
    message: str


_TABLE = (
    Status(0, "converged", "all",
           "converged (inflation: also the exact ri = Ri where there is no second network, or R̄i = Ri)"),
    # inflation: the root search (codes < 0 as scipy.optimize.elementwise.find_root's)
    Status(-1, "invalid_bracket", "inflation", "invalid bracket: ΔP does not change sign on [Ri, R̄i]"),
    Status(-2, "max_iterations", "inflation", "maximum number of iterations reached"),
    Status(-3, "non_finite_value", "inflation", "non-finite value encountered"),
    # (the strip's Newton ends with −2, −3 and −5 too: lasmp.strip.result; one message serves both)
    Status(-5, "quadrature_error", "inflation",
           "converged, but the error estimate exceeds 10·rtol of the value (inflation: ri; strip: its curvature or "
           "mid-surface stretch)"),
    # origami: path following and the shape-memory cycle
    Status(1, "not_converged", "origami",
           "Newton iterations did not converge within max_iterations, even after max_cutbacks step halvings"),
    Status(2, "singular", "origami", "tangent stiffness singular (factorisation failed)"),
    Status(3, "max_increments", "origami", "max_increments reached before the target"),
    Status(4, "non_finite", "origami", "non-finite residual or displacement"),
    # the work-precision study
    Status(-100, "exception", "work_precision", "the method raised an exception"),
    Status(-200, "not_measured", "work_precision", "this (problem, method, tolerance) is not measured"),
)

#: code → Status
STATUS: dict[int, Status] = {s.code: s for s in _TABLE}

CONVERGED = 0

#: converged, but the error estimate exceeds 10 rtol (inflation, strip): the values are kept
INACCURATE = -5


def kept(status) -> np.ndarray:
    """Where a point's values stand: converged (0) or converged less accurately than asked (−5)."""
    status = np.asarray(status)
    return (status == CONVERGED) | (status == INACCURATE)


def describe(code: int) -> str:
    """The message of a status code (``"unknown status <code>"`` for a code not in the table)."""
    try:
        whole = float(code) == int(code)
    except (TypeError, ValueError, OverflowError):  # (NaN, inf, a string)
        whole = False
    if not whole:
        return f"unknown status {code!r}"  # (not truncated to a code: 2.7 is no status 2)
    status = STATUS.get(int(code))
    return status.message if status else f"unknown status {int(code)}"


def messages(solver: str) -> dict[int, str]:
    """code → message for one solver's codes, success (0) included."""
    return {s.code: s.message for s in _TABLE if s.solver in (solver, "all")}


def code(solver: str, name: str) -> int:
    """The code of ``name`` among ``solver``'s statuses (e.g. ``code("origami", "singular")`` = 2)."""
    for s in _TABLE:
        if s.name == name and s.solver in (solver, "all"):
            return s.code
    raise ValueError(f"no status {name!r} for solver {solver!r}")


def _first(mask) -> tuple:
    """Index of the first True of ``mask`` (() for a scalar)."""
    return tuple(int(i) for i in np.argwhere(mask)[0]) if np.ndim(mask) else ()


def usable(res, name: str, variant: str, messages: Mapping[int, str]) -> np.ndarray:
    """Where a per-point result may be used: converged, or converged with its quadrature estimate above rtol (−5).

    A −5 point is kept with a RuntimeWarning that says it is less accurate than asked.  Elsewhere
    a RuntimeWarning names ``name`` (the function the caller called), how many points failed, the
    first one's index and status (its message from ``messages``) and ``variant``, the function
    that returns the status; the caller's value there is NaN.  ``res`` has ``success`` and
    ``status`` arrays of one shape.
    """
    rough = res.status == INACCURATE
    ok = kept(res.status)
    if np.any(rough):  # kept, but said: the value is less accurate than the call asked
        warnings.warn(f"{name}: {int(np.sum(rough))} point(s) are less accurate than rtol asks (first at index "
                      f"{_first(rough)}, status -5: {messages.get(-5, '?')}); their values are kept; use {variant} "
                      "for the error estimates", RuntimeWarning, stacklevel=4)
    if not np.all(ok):
        bad = _first(~ok)
        status = int(res.status[bad])
        warnings.warn(f"{name}: {int(np.sum(~ok))} point(s) did not converge and are NaN (first at index {bad}, "
                      f"status {status}: {messages.get(status, '?')}); use {variant} for details",
                      RuntimeWarning, stacklevel=4)  # (the user's call: its function, then converged_or_nan)
    return ok
