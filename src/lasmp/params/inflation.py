"""Parameters of the inflation problem, as the vocabulary declares them.

Defaults are the thesis's Tables 2.1 (material), 2.2 (cylinder) and 2.3 (ball)
(:mod:`lasmp.params.vocabulary`).  ``Rbar_i`` defaults to 3·Ri for the cylinder and 2·Ri
for the ball; if a user gives ``Ri`` but not ``Rbar_i``, that ratio is applied to the given
``Ri`` (so the default irradiation stretch R̄i/Ri is kept).

Only the parameters the active effects read are filled with defaults (a scene without
attenuation never asks for ``sigma0``).  Every parameter that is given is validated and
takes part in broadcasting, active or not, so a sweep keeps its shape across scenes.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping

import numpy as np

from lasmp.geometries import GEOMETRIES as _REGISTRY
from lasmp.params.checks import broadcast_shape, check_choice, check_range, check_schedule_or_T, suggest
from lasmp.params.vocabulary import LENGTH_RANGE, RBAR_RATIO, as_float_array, check_value, parameters

__all__ = ["GEOMETRIES", "MECHANICS", "RBAR_RATIO", "check_ri", "defaults", "dimension", "inflation_parameters",
           "known_parameters"]

#: the hollow bodies (geometries of the inflation family)
GEOMETRIES = _REGISTRY.select(lambda g: g.family == "inflation")

#: parameters of the mechanics, always read.
MECHANICS = ("Ri", "Ro", "Rbar_i", "mu1", "mu2")

#: parameters whose bounds name another one come after it
_ORDER = ("Ri", "Ro", "Rbar_i")


def dimension(geometry: str) -> int:
    """k = 2 for the cylinder, 3 for the ball."""
    if geometry not in GEOMETRIES:
        if geometry in _REGISTRY:  # a registered geometry of another family (the strip)
            raise ValueError(f"geometry {geometry!r} is not a hollow body; allowed values: "
                             f"{', '.join(repr(g) for g in GEOMETRIES)}")
        check_choice("geometry", geometry, GEOMETRIES)  # (the hollow bodies only: the strip is refused above)
    return _REGISTRY[geometry].k


def known_parameters(geometry: str | None = None) -> dict:
    """Name → :class:`~lasmp.params.vocabulary.Parameter` of the inflation problem."""
    return parameters(geometry or GEOMETRIES[0])


def defaults(geometry: str) -> dict:
    """All default parameter values for ``geometry`` (SI units)."""
    dimension(geometry)
    out = {}
    for name, p in known_parameters(geometry).items():
        out[name] = p.default_for(geometry, out)
    out["Rbar_i"] = float(out["Rbar_i"])
    return out


def check_names(params: Iterable[str], geometry: str | None = None) -> None:
    """Reject unknown parameter names with a "did you mean" hint."""
    known = known_parameters(geometry)
    for name in params:
        if name not in known:
            raise ValueError(
                f"unknown parameter {name!r}{suggest(name, known)}; "
                f"known parameters: {', '.join(known)}"
            )


def _validate(p: Mapping) -> None:
    """Range checks from the vocabulary (each names the parameter, its value and the allowed range)."""
    for name in sorted(p, key=lambda n: (_ORDER.index(n) if n in _ORDER else len(_ORDER))):
        if name != "schedule":
            check_value(name, p[name], p)


def inflation_parameters(geometry: str, needed: Iterable[str], params: Mapping) -> dict:
    """Validated, broadcast parameter arrays for one inflation computation.

    Parameters
    ----------
    geometry : {"cylinder", "ball"}
    needed : iterable of str
        Parameters the active effects read (the mechanics' are always read).
    params : mapping
        Values given by the user (SI units, scalars or arrays).

    Returns
    -------
    dict
        Float arrays broadcast to one shape (key ``"shape"`` holds it), plus
        ``schedule`` if needed.

    Raises
    ------
    ValueError
        Unknown name, value out of range, or arrays that do not broadcast.
    """
    dimension(geometry)
    check_names(params, geometry)
    check_schedule_or_T(params, "schedule" in needed)
    known = known_parameters(geometry)
    wanted = set(MECHANICS) | set(needed)
    p = {k: as_float_array(k, params[k]) for k in params if k != "schedule"}
    # plain defaults first, then those that follow other parameters (R̄i = 3 Ri, sigma0_recovery = sigma0),
    # each with the values given or resolved so far
    missing = sorted(wanted - set(p) - {"schedule"}, key=lambda n: (callable(known[n].default), n))
    for name in missing:
        p[name] = as_float_array(name, known[name].default_for(geometry, p))
    _validate(p)
    shape = broadcast_shape("parameter", p)
    out = {k: np.broadcast_to(v, shape) for k, v in p.items()}
    if "schedule" in wanted:
        out["schedule"] = params.get("schedule", known["schedule"].default)
    out["shape"] = shape
    return out


def check_ri(name: str, ri) -> np.ndarray:
    """The current inner radius ``ri`` [m] as a float array, within the lengths a body may have
    (:data:`lasmp.params.vocabulary.LENGTH_RANGE`; 1e300 m overflowed ri^k, 1e-300 m made ri/Ri − 1 = −1:
    ΔP = −inf with a RuntimeWarning).

    Raises
    ------
    ValueError
        Naming ``name``, the value and the range.
    """
    return check_range(name, ri, lower=LENGTH_RANGE[0], upper=LENGTH_RANGE[1], unit="m")
