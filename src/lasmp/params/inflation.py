"""Parameters of the inflation problem: names, SI units, thesis defaults, validation.

Defaults are the thesis's Tables 2.1 (material), 2.2 (cylinder) and 2.3 (ball).
``Rbar_i`` defaults to 3·Ri for the cylinder and 2·Ri for the ball; if a user
gives ``Ri`` but not ``Rbar_i``, that ratio is applied to the given ``Ri`` (so
the default irradiation stretch R̄i/Ri is kept).

Only the parameters the active effects read are filled with defaults (a scene
without attenuation never asks for ``sigma0``).  Every parameter that is given
is validated and takes part in broadcasting, active or not, so a sweep keeps
its shape across scenes.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping

import numpy as np

from lasmp.params.checks import check_choice, check_range, suggest

GEOMETRIES = ("cylinder", "ball")

#: name → (unit, description)
PARAMETERS: dict[str, tuple[str, str]] = {
    "Ri": ("m", "inner radius, stress-free reference configuration"),
    "Ro": ("m", "outer radius, stress-free reference configuration"),
    "Rbar_i": ("m", "inner radius during irradiation"),
    "mu1": ("Pa", "shear modulus of the original network"),
    "mu2": ("Pa", "shear modulus of the fully formed second network"),
    "sigma0": ("1/m", "homogeneous extinction coefficient (2.3)"),
    "A": ("m^2/(W s)", "formation rate constant (1.22, 1.23a)"),
    "B": ("m^2/(W s)", "cleavage rate constant (1.22, 1.23b)"),
    "power": ("W/m or W", "source power: p per length (cylinder), P (ball)"),
    "T": ("s", "irradiation time"),
    "schedule": ("", "irradiation history: list of lasmp.photochem.Phase (kinetics only)"),
}

#: Table 2.1 (material) — shared by both geometries.
MATERIAL = {"mu1": 1e6, "mu2": 5e6, "sigma0": 5000.0, "A": 2e-5}

#: Tables 2.2 and 2.3, plus the ratio R̄i/Ri used when only Ri is given.
GEOMETRY_DEFAULTS = {
    "cylinder": {"Ri": 0.03, "Ro": 0.04, "power": 1000.0, "T": 600.0},
    "ball": {"Ri": 0.03, "Ro": 0.04, "power": 20.0, "T": 600.0},
}
RBAR_RATIO = {"cylinder": 3.0, "ball": 2.0}

#: parameters of the mechanics, always read.
MECHANICS = ("Ri", "Ro", "Rbar_i", "mu1", "mu2")

#: optional parameters with a default that is not in the thesis's tables.
EXTRA_DEFAULTS = {"B": 0.0, "schedule": None}

DIMENSION = {"cylinder": 2, "ball": 3}


def dimension(geometry: str) -> int:
    """k = 2 for the cylinder, 3 for the ball."""
    return DIMENSION[check_choice("geometry", geometry, GEOMETRIES)]


def defaults(geometry: str) -> dict:
    """All default parameter values for ``geometry`` (SI units)."""
    check_choice("geometry", geometry, GEOMETRIES)
    d = {**MATERIAL, **GEOMETRY_DEFAULTS[geometry], **EXTRA_DEFAULTS}
    d["Rbar_i"] = RBAR_RATIO[geometry] * d["Ri"]
    return d


def check_names(params: Iterable[str]) -> None:
    """Reject unknown parameter names with a "did you mean" hint."""
    for name in params:
        if name not in PARAMETERS:
            raise ValueError(
                f"unknown parameter {name!r}{suggest(name, PARAMETERS)}; "
                f"known parameters: {', '.join(PARAMETERS)}"
            )


def _validate(p: Mapping) -> None:
    """Range checks (each names the parameter, its value and the allowed range)."""
    # the mechanics' radii are always present (filled from the defaults)
    check_range("Ri", p["Ri"], lower=0.0, lower_inclusive=False, unit="m")
    check_range("Ro", p["Ro"], lower=p["Ri"], lower_inclusive=False, unit="m", lower_name="Ri")
    check_range("Rbar_i", p["Rbar_i"], lower=p["Ri"], unit="m", lower_name="Ri")
    if "mu1" in p:
        check_range("mu1", p["mu1"], lower=0.0, lower_inclusive=False, unit="Pa")
    for name in ("mu2", "sigma0", "A", "B", "power", "T"):
        if name in p:
            check_range(name, p[name], lower=0.0, unit=PARAMETERS[name][0])
    for name, v in p.items():
        if name != "schedule" and not np.all(np.isfinite(v)):
            bad = np.asarray(v)[~np.isfinite(v)].ravel()[0]
            raise ValueError(f"parameter {name!r} = {bad} is out of range: must be finite")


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
    check_names(params)
    base = defaults(geometry)
    wanted = set(MECHANICS) | set(needed)
    p = {k: params[k] for k in params if k != "schedule"}
    for name in wanted:
        if name not in p and name != "schedule":
            if name == "Rbar_i" and "Ri" in params:
                p[name] = RBAR_RATIO[geometry] * np.asarray(params["Ri"], dtype=float)
            else:
                p[name] = base[name]
    for name, value in p.items():
        try:
            p[name] = np.asarray(value, dtype=float)
        except (TypeError, ValueError):
            raise ValueError(f"parameter {name!r} = {value!r} is not a number or an array of numbers") from None
    _validate(p)
    try:
        shape = np.broadcast_shapes(*(v.shape for v in p.values()))
    except ValueError:
        shapes = ", ".join(f"{k}{v.shape}" for k, v in p.items() if v.ndim)
        raise ValueError(f"parameter arrays do not broadcast: {shapes}") from None
    out = {k: np.broadcast_to(v, shape) for k, v in p.items()}
    if "schedule" in wanted:
        out["schedule"] = params.get("schedule", base["schedule"])
    out["shape"] = shape
    return out
