"""Validators shared by all solvers.

Every check raises ``ValueError`` with a message of the form::

    parameter 'Ro' = 0.03 m is out of range: must be > Ri (0.03 m)

so that a user (or a sweep job's log) always learns which parameter, which value
and what is allowed.  Arrays are checked element-wise; the message quotes the
first offending element and its index.
"""

from __future__ import annotations

import difflib
from collections.abc import Iterable, Mapping, Sequence

import numpy as np


def _fmt(value, unit: str) -> str:
    text = f"{float(value):.6g}"
    return f"{text} {unit}".rstrip()


def check_unmasked(name: str, value) -> None:
    """Refuse a masked array with masked elements: ``numpy.asarray`` drops the mask, so the values under
    it would be solved for as if they were given (ValueError naming the parameter and the first index)."""
    if np.ma.isMaskedArray(value) and np.ma.count_masked(value):
        mask = np.ma.getmaskarray(value)
        first = tuple(int(i) for i in np.argwhere(mask)[0])
        raise ValueError(f"parameter {name!r} is a masked array with {int(mask.sum())} masked element(s) "
                         f"(the first at index {first}): the solvers have no mask and would use the values "
                         f"under it; drop those points or fill them (numpy.ma.filled)")


def _dims(value):
    """The dimension names of an xarray object (DataArray, Variable) of at least one axis, else None."""
    if type(value).__module__.split(".")[0] == "xarray" and np.ndim(value) >= 1:
        return tuple(getattr(value, "dims", ()))
    return None


def check_plain_arrays(named: Mapping, program=None) -> None:
    """Refuse what numpy would read silently otherwise: masked elements, and xarray arrays on different dims.

    The solvers broadcast their arguments by position, as numpy does.  Two DataArrays on different
    dimensions (``T`` on ``"T"``, ``Rbar_i`` on ``"Rbar_i"``) would then be paired element by
    element, not crossed as xarray would cross them; DataArrays on the same dims (in the same order)
    mean the same either way and are accepted, as are plain arrays beside them.

    Parameters
    ----------
    named : mapping
        The call's arguments as given (name → value).
    program : sequence of mapping, optional
        Program stages, whose values count as ``program stage j: <key>``.

    Raises
    ------
    ValueError
        Naming the parameter with masked elements, or the labelled arguments and their dims, with
        the two ways to say what is meant (``xarray.broadcast`` first, or numpy arrays shaped to
        broadcast).
    """
    items = list(named.items())
    if program is not None and not isinstance(program, (str, bytes, Mapping)):
        items += [(f"program stage {j + 1}: {key}", value) for j, stage in enumerate(program)
                  if isinstance(stage, Mapping) for key, value in stage.items()]
    labelled = {}
    for name, value in items:
        check_unmasked(name, value)
        dims = _dims(value)
        if dims is not None:
            labelled[name] = dims
    if len(set(labelled.values())) > 1:
        listed = ", ".join(f"{n} (dims {d})" for n, d in labelled.items())
        raise ValueError(f"xarray arguments on different dimensions: {listed}. The solvers broadcast by "
                         f"position, as numpy does, so these would be paired element by element; broadcast "
                         f"them by name first (xarray.broadcast(...), then the same dims in the same order), "
                         f"or pass numpy arrays shaped to broadcast (one axis each, e.g. x[:, None] and y[None, :])")


def _real(x) -> float:
    """One element of an object array as a float: not True, a text, bytes, a date or a duration (``float`` or
    numpy takes them)."""
    if isinstance(x, (bool, np.bool_, str, bytes, np.datetime64, np.timedelta64)):
        raise TypeError
    return float(x)


def _has_flag(items) -> bool:
    """Whether a (nested) list or tuple holds True or False anywhere."""
    return any(isinstance(x, (bool, np.bool_)) or isinstance(x, (list, tuple)) and _has_flag(x) for x in items)


def as_numbers(name: str, value) -> np.ndarray:
    """``value`` as a float array, or a ValueError naming the parameter (None is not a number, not NaN;
    a masked array with masked elements is refused by :func:`check_unmasked`)."""
    check_unmasked(name, value)
    try:
        raw = np.asarray(value)
        if raw.dtype.kind == "O":  # numpy would turn None into NaN: convert element by element
            return np.vectorize(_real, otypes=[float])(raw) if raw.size else raw.astype(float)
        if raw.dtype.kind in "bcUSmMV":  # (True is no length, 1+2j no real number, "600" no number, a date or
            raise TypeError             # duration no SI value: numpy would take 1.0, the text, days since 1970;
                                        # a config's "1e5" is converted by sweep.real)
        if isinstance(value, (list, tuple)) and _has_flag(value):  # [600.0, True]: numpy reads True as 1.0
            raise TypeError
        return raw.astype(float)
    except OverflowError:  # (a Python int beyond the largest float, 10**400)
        raise ValueError(f"parameter {name!r} = {value!r} is beyond the largest float ({np.finfo(float).max:.3g})") from None
    except (TypeError, ValueError):
        raise ValueError(f"parameter {name!r} = {value!r} is not a number or an array of numbers") from None


def check_range(
    name: str,
    value,
    *,
    lower=None,
    upper=None,
    lower_inclusive: bool = True,
    upper_inclusive: bool = True,
    unit: str = "",
    lower_name: str | None = None,
    upper_name: str | None = None,
    finite: bool = True,
) -> np.ndarray:
    """Check that ``value`` lies in the interval given by ``lower`` and ``upper``.

    Parameters
    ----------
    name : str
        Parameter name as the user spells it (``"Ro"``, ``"sigma0"``).
    value : array_like
        Value(s) to check; NaN is always rejected.
    lower, upper : array_like, optional
        Bounds, broadcast against ``value``; ``None`` means unbounded.
    lower_inclusive, upper_inclusive : bool
        Whether the bound itself is allowed.
    unit : str
        Unit for the message (``"m"``, ``"1/m"``).
    lower_name, upper_name : str, optional
        Name of another parameter a bound comes from (``"Ri"``), for the message.
    finite : bool
        Whether ±inf is rejected too (default: yes; NaN always is).

    Returns
    -------
    numpy.ndarray
        ``value`` as a float array.

    Raises
    ------
    ValueError
        If any element is not a number, NaN, infinite (with ``finite``) or out of range.
    """
    arr = as_numbers(name, value)
    bad = np.isnan(arr)
    parts = []
    if lower is not None:
        lo = np.broadcast_to(np.asarray(lower, dtype=float), np.broadcast_shapes(arr.shape, np.shape(lower)))
        bad = bad | ~((arr >= lo) if lower_inclusive else (arr > lo))
        parts.append((">=" if lower_inclusive else ">", lo, lower_name))
    if upper is not None:
        hi = np.broadcast_to(np.asarray(upper, dtype=float), np.broadcast_shapes(arr.shape, np.shape(upper)))
        bad = bad | ~((arr <= hi) if upper_inclusive else (arr < hi))
        parts.append(("<=" if upper_inclusive else "<", hi, upper_name))
    if np.any(bad):
        bad = np.broadcast_to(bad, np.broadcast_shapes(bad.shape, arr.shape))
        idx = tuple(int(i) for i in np.argwhere(bad)[0])
        v = np.broadcast_to(arr, bad.shape)[idx]
        where = f" (at index {idx})" if bad.ndim else ""
        allowed = []
        for op, bound, bname in parts:
            b = np.broadcast_to(bound, bad.shape)[idx] if np.ndim(bound) else bound
            label = f"{bname} ({_fmt(b, unit)})" if bname else _fmt(b, unit)
            allowed.append(f"{op} {label}")
        rule = " and ".join(allowed) if allowed else ("a finite number" if finite else "a number")
        if np.isnan(v):  # (NaN is out of every range, and a float: say why it is refused)
            rule += " (NaN is no number)"
        raise ValueError(
            f"parameter {name!r} = {_fmt(v, unit) if not np.isnan(v) else 'nan'}{where} is out of range: "
            f"must be {rule}"
        )
    if finite and not np.all(np.isfinite(arr)):
        idx = tuple(int(i) for i in np.argwhere(~np.isfinite(arr))[0]) if arr.ndim else ()
        where = f" (at index {idx})" if arr.ndim else ""
        raise ValueError(f"parameter {name!r} = {arr[idx]}{where} is out of range: must be finite")
    return arr


def check_count(name: str, value, minimum: int, maximum: int | None = None) -> int:
    """``value`` as an int, which it must be (an integral float is taken), ≥ ``minimum`` (cells, rings, limits)
    and, if given, ≤ ``maximum``.  A number written as text ("3", "1e3") is taken as that number: YAML 1.1
    reads a config's ``1e3`` as text, and counts come from configs (chunk_size, max_increments, repeats).

    Raises
    ------
    ValueError
        Naming the parameter and its value (a bool, bytes, a text that is no number, NaN, ±inf, a fraction or
        a non-number included).
    """
    message = (f"parameter {name!r} = {value!r} is out of range: must be an integer >= {minimum}"
               + ("" if maximum is None else f" and <= {maximum}"))
    if isinstance(value, (bool, np.bool_, bytes)) or np.ndim(value) != 0:
        raise ValueError(message)
    try:
        number = float(value)
    except (TypeError, ValueError, OverflowError):
        raise ValueError(message) from None
    if not np.isfinite(number) or number != int(number) or number < minimum or maximum is not None and number > maximum:
        raise ValueError(message)
    return int(number)


def check_number(name: str, value, **bounds) -> float:
    """One number (not a list or an array) within ``bounds`` (the keywords of :func:`check_range`), as a float.

    Raises
    ------
    ValueError
        ``parameter 'mu' = [1e9, 2e9] is not allowed: must be one number`` for anything with a shape,
        else :func:`check_range`'s message.
    """
    try:
        scalar = np.ndim(value) == 0
    except ValueError:  # a ragged list
        scalar = False
    if not scalar:
        unit = bounds.get("unit", "")
        raise ValueError(f"parameter {name!r} = {value!r} is not allowed: must be one number"
                         + (f" ({unit})" if unit else ""))
    return float(check_range(name, value, **bounds))


def check_flag(name: str, value) -> bool:
    """A yes/no option: ``True`` or ``False`` (a NumPy bool or a 0-d bool array too), as a bool.

    Raises
    ------
    ValueError
        For anything else — a string such as ``"no"``, which ``bool`` takes as True, or a number.
    """
    if isinstance(value, np.ndarray) and value.shape == () and value.dtype == bool:  # (as check_number takes 0-d)
        value = value.item()
    if not isinstance(value, (bool, np.bool_)):
        raise ValueError(f"parameter {name!r} = {value!r} is not allowed: must be True or False")
    return bool(value)


def check_tolerance(name: str, value) -> float:
    """A relative tolerance: one number in [1e-15, 0.1] (ValueError naming ``name`` otherwise)."""
    if np.ndim(value) != 0:
        raise ValueError(f"parameter {name!r} = {value!r} is out of range: must be one number in [1e-15, 0.1]")
    return float(check_range(name, value, lower=1e-15, upper=0.1))


#: most Gauss–Legendre nodes per panel ``nodes=`` may ask for: 1000 cost seconds a point (10**30 overflowed
#: a C long, 10**4 did not end in minutes), where 16 give double precision on the panels
MAX_NODES = 1000


def solver_settings(rtol, maxiter=None, nodes=None, time_rtol=None) -> tuple:
    """A solver call's settings, checked and converted: (rtol, maxiter, nodes, time_rtol).

    ``rtol`` and ``time_rtol`` (None: rtol's) are tolerances (:func:`check_tolerance`); ``maxiter``
    (iterations, ≥ 1) and ``nodes`` (Gauss–Legendre nodes per panel, 1 to :data:`MAX_NODES`) integers or None.

    Raises
    ------
    ValueError
        Naming the setting, its value and what is allowed (a root search of 0 iterations
        returned ri = Ri with status 0; rtol = 0 divided by zero; a NaN time_rtol never ended).
    """
    return (check_tolerance("rtol", rtol),
            None if maxiter is None else check_count("maxiter", maxiter, 1),
            None if nodes is None else check_count("nodes", nodes, 1, MAX_NODES),
            None if time_rtol is None else check_tolerance("time_rtol", time_rtol))


def broadcast_shape(what: str, arrays: Mapping, *shapes) -> tuple:
    """The shape ``arrays`` (name → array) broadcast to, with any further ``shapes``.

    Raises
    ------
    ValueError
        ``<what> arrays do not broadcast to one shape: <name> <shape>, …`` (numpy's message
        names none of them).
    """
    try:
        return np.broadcast_shapes(*shapes, *(np.shape(v) for v in arrays.values()))
    except ValueError:
        named = ", ".join(f"{n} {np.shape(v)}" for n, v in arrays.items() if np.ndim(v))
        raise ValueError(f"{what} arrays do not broadcast to one shape: {named}"
                         + "".join(f" with {s}" for s in shapes if s)) from None


def compact(value):
    """The smallest array that broadcasts to ``value`` as ``value`` does: ``value``'s axes of stride 0
    (those :func:`numpy.broadcast_to` made) cut to length 1, no copy.

    A check of a value computed from several broadcast parameters (a photo-dose, a product of three)
    then works on arrays the size the user gave, not on the call's whole shape.
    """
    value = np.asarray(value)
    return value[tuple(slice(None, 1) if stride == 0 else slice(None) for stride in value.strides)] if value.ndim else value


def check_schedule_or_T(params: Mapping, reads_schedule: bool) -> None:
    """Refuse ``T`` beside a ``schedule`` where the law reads the schedule: the phases' durations are then
    the irradiation, and T would be ignored without a word (a sweep over T gave one value at every point)."""
    if reads_schedule and params.get("schedule") is not None and params.get("T") is not None:
        raise ValueError("parameters 'T' and 'schedule' are both given: with a schedule its phases' durations are "
                         "the irradiation time and T is not read; give one of them")


def check_finite_vector(name: str, value, size: int, unit: str = "") -> np.ndarray:
    """``value`` as a float vector of ``size`` finite elements (a state: displacements, angles).

    Raises
    ------
    ValueError
        Naming the parameter, its shape or its first non-finite element, and what is allowed.
    """
    arr = as_numbers(name, value)
    if arr.shape != (size,):
        raise ValueError(f"parameter {name!r} has shape {arr.shape}: must be a vector of {size} values")
    check_range(name, arr, unit=unit)
    return arr


def suggest(word: str, choices: Iterable[str]) -> str:
    """Return ``" (did you mean 'x'?)"`` for the closest choice, or ``""``."""
    close = difflib.get_close_matches(str(word), [str(c) for c in choices], n=1, cutoff=0.6)
    return f" (did you mean {close[0]!r}?)" if close else ""


def check_choice(name: str, value, choices: Iterable[str]) -> str:
    """Check that ``value`` is one of ``choices``.

    Raises
    ------
    ValueError
        Naming the parameter, the value, the allowed values and the closest match.
    """
    choices = list(choices)
    if value not in choices:
        raise ValueError(
            f"{name} {value!r} is not allowed{suggest(value, choices)}; "
            f"allowed values: {', '.join(repr(c) for c in choices)}"
        )
    return value


def stage_mappings(program, keys: Sequence[str], form: str) -> list[Mapping] | None:
    """The stages of a multi-stage ``program``, checked for form only (each solver converts the values).

    Parameters
    ----------
    program : sequence of mapping or None
        None: no programme.
    keys : sequence of str
        The keys a stage may give.
    form : str
        What a stage looks like, for the messages (e.g. ``"{'Rbar_i': ... (m), 'T': ... (s)}"``).

    Raises
    ------
    ValueError
        If ``program`` is not an ordered sequence (a list), is empty, or a stage is not a mapping
        or has an unknown key; the message names the stage and what is allowed.
    """
    if program is None:
        return None
    if isinstance(program, (str, bytes, Mapping)) or not isinstance(program, Sequence):
        raise ValueError(f"parameter 'program' = {program!r} is not allowed: give an ordered sequence (a list) of "
                         f"stages, each a mapping {form}")
    if len(program) == 0:
        raise ValueError(f"parameter 'program' is empty: give at least one stage {form}")
    for j, stage in enumerate(program, 1):
        if not isinstance(stage, Mapping):
            raise ValueError(f"program stage {j} = {stage!r} is not a mapping: give {form}")
        for key in stage:
            if key not in keys:
                raise ValueError(f"program stage {j}: unknown key {key!r}{suggest(str(key), keys)}; allowed keys: "
                                 f"{', '.join(map(repr, keys))}")
    return list(program)
