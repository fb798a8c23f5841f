"""What a user says about the light that programs an origami: :class:`Light`, :class:`Stage`,
:class:`Recovery` and masks — completed with the vocabulary's defaults and checked.

Every bad value is a ValueError naming it, its value and what is allowed (a negative time or
intensity, an unknown key, an empty mask, an element index out of range, an unknown or not
light-reactive family).  What the light then does is :mod:`lasmp.origami.irradiation`'s.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, fields

import numpy as np

from lasmp.params.checks import as_numbers, check_count, check_number, suggest
from lasmp.params.vocabulary import check_value, parameters, quantity
from lasmp.photochem import MAX_DOSE

#: scene ``light_reactive`` value → the element family it names
REACTIVE_FAMILIES = {"folds": "folds", "bars": "bars", "bending": "bends"}
#: parameters of the light and the photochemistry an origami reads (vocabulary, case "origami")
LIGHT_PARAMETERS = ("I0", "T", "A", "sigma0", "t_hinge", "K2")
#: parameters of the cleaving light (recovery)
RECOVERY_PARAMETERS = ("T_recovery", "I_recovery", "B")


def origami_defaults(names=LIGHT_PARAMETERS) -> dict:
    """Defaults of the light and photochemistry parameters of an origami (K2: None, the problem's K*)."""
    declared = parameters("origami")
    return {n: (None if n == "K2" else declared[n].default_for("origami")) for n in names}


def light_value(name: str, value) -> float:
    """One value of the light (a cycle's, or a stage's): one number (a list or a string was a TypeError),
    in the vocabulary's range; T_recovery may be ∞ (complete cleavage).

    Raises
    ------
    ValueError
        Naming the parameter and its value: not one number; NaN (and +∞ but for T_recovery) as
        ``parameter 'T' = nan is not finite: must be a finite number >= 0 s``, with the vocabulary's range
        (check_number's own message said only "must be a number"); out of that range.
    """
    complete = name == "T_recovery"  # (∞: complete cleavage)
    if np.ndim(value) == 0 and not isinstance(value, (str, bytes)):
        number = as_numbers(name, value)
        if np.isnan(number) or (np.isposinf(number) and not complete):
            rule = quantity(name).bound_rule()
            allowed = f"a number {rule} (inf: complete cleavage)" if complete else f"a finite number {rule}"
            raise ValueError(f"parameter {name!r} = {float(number)} is not finite: must be {allowed}")
    number = check_number(name, value, finite=False)
    if complete and np.isposinf(number):
        return number
    return float(check_value(name, number))


def _resolve(given: Mapping, names) -> dict:
    """``given`` completed with the defaults and range-checked (:func:`light_value`)."""
    out = origami_defaults(names)
    out.update({n: v for n, v in given.items() if v is not None})
    return {name: None if value is None else light_value(name, value) for name, value in out.items()}


@dataclass(frozen=True)
class Light:
    """The light that programs an origami, and its photochemistry constants.

    Parameters (None: the vocabulary's default for origami)
    ----------
    I0 : float
        Intensity on the irradiated face (W/m²).
    T : float
        Irradiation time (s) of a stage that names none.
    A : float
        Formation constant (m²/(W s)), (1.22–1.23).  The formation light does not cleave
        (Φ_B = 0, 1.18a); B belongs to the cleaving light (:class:`Recovery`).
    sigma0 : float
        Extinction coefficient (1/m), (1.15).
    t_hinge : float
        Thickness of the hinges and bars the light passes through (m).
    K2 : float
        Fold modulus of the fully formed second network (N); None: the problem's K*.
    mask : mapping, optional
        Family (``"folds"``, ``"bars"``, ``"bending"``) → the indices of its elements that are
        lit (or a boolean array over them); families left out are dark.  None: every
        light-reactive element is lit.
    """

    I0: float | None = None
    T: float | None = None
    A: float | None = None
    sigma0: float | None = None
    t_hinge: float | None = None
    K2: float | None = None
    mask: Mapping | None = None

    @classmethod
    def coerce(cls, value) -> "Light":
        """A Light from a Light, a mapping of its fields, or None (all defaults)."""
        if value is None or isinstance(value, Light):
            return value or cls()
        if not isinstance(value, Mapping):
            raise ValueError(f"light = {value!r} is not allowed: give a mapping of {', '.join(_names(cls))}")
        _check_keys("light", value, _names(cls))
        return cls(**value)

    def values(self, problem) -> dict:
        """Every parameter's value: given, else the default (K2: ``problem.Kstar``), range-checked."""
        out = _resolve({n: getattr(self, n) for n in LIGHT_PARAMETERS}, LIGHT_PARAMETERS)
        if out["K2"] is None:
            out["K2"] = light_value("K2", problem.Kstar)
        return out


@dataclass(frozen=True)
class Recovery:
    """The cleaving light that lets the temporary shape recover (1.18b: Φ_UB = 0, Φ_B = 1).

    Parameters (None: the vocabulary's default for origami)
    ----------
    T_recovery : float
        Its irradiation time (s); 0: no recovery, ``numpy.inf``: complete cleavage.
    I_recovery : float
        Its intensity on the irradiated face (W/m²), attenuated through the thickness as the
        formation light.
    B : float
        Cleavage constant (m²/(W s)).
    steps : int
        Equilibria along the recovery (equal steps of the networks' remaining fraction at the
        lit face; a step that fails is halved).
    """

    T_recovery: float | None = None
    I_recovery: float | None = None
    B: float | None = None
    steps: int = 10

    @classmethod
    def coerce(cls, value) -> "Recovery":
        """A Recovery from a Recovery, a mapping of its fields, a time T_recovery (s: one number, a 0-d array
        too) or None (none)."""
        if value is None:
            return cls(T_recovery=0.0)
        if isinstance(value, Recovery):
            return value
        if isinstance(value, Mapping):
            _check_keys("recovery", value, _names(cls))
            return cls(**value)
        number = value[()] if isinstance(value, np.ndarray) and value.ndim == 0 else value  # (0-d: as np.float64)
        if isinstance(number, (int, float, np.number)) and not isinstance(number, bool):
            return cls(T_recovery=number)  # (checked by values(), as a mapping's: float() dropped a complex one's 1j)
        raise ValueError(f"recovery = {value!r} is not allowed: give T_recovery (s) or a mapping of "
                         f"{', '.join(_names(cls))}")

    def values(self) -> dict:
        out = _resolve({n: getattr(self, n) for n in RECOVERY_PARAMETERS}, RECOVERY_PARAMETERS)
        try:  # (inf was an OverflowError, None or a list a TypeError)
            out["steps"] = check_count("steps", self.steps, 1)
        except ValueError:
            raise ValueError(f"recovery steps = {self.steps!r} is not allowed: must be an integer >= 1") from None
        rate = float(out["B"]) * float(out["I_recovery"])  # (Python floats: an overflow is inf, not a warning)
        if out["T_recovery"] > 0 and not rate <= MAX_DOSE:
            raise ValueError(f"the cleaving light's rate B·I_recovery = {rate:.3g} 1/s (B = {float(out['B']):g}, "
                             f"I_recovery = {float(out['I_recovery']):g}) is not allowed: at most {MAX_DOSE:.0e} 1/s, "
                             "the bound of a photo-dose per second (a faster light cleaves every bond within "
                             "1e-100 s; beyond it the kinetics' √(b (4a + b)) of (1.22) overflowed)")
        return out


@dataclass(frozen=True)
class Stage:
    """One stage of a sequential irradiation: load to ε, then irradiate a group of elements.

    Parameters
    ----------
    load_factor : float
        ε at which the stage irradiates (the path goes there from the last stage).
    T : float, optional
        Irradiation time (s); default the light's T.
    mask : mapping, optional
        As :attr:`Light.mask`; default the light's mask.
    I0 : float, optional
        Intensity (W/m²); default the light's I0.
    """

    load_factor: float = 1.0
    T: float | None = None
    mask: Mapping | None = None
    I0: float | None = None

    @classmethod
    def coerce(cls, value) -> "Stage":
        if isinstance(value, Stage):
            return value
        if isinstance(value, Mapping):
            _check_keys("stage", value, _names(cls))
            return cls(**value)
        raise ValueError(f"stage {value!r} is not allowed: give a Stage or a mapping of {', '.join(_names(cls))}")


def _names(cls):
    return [f.name for f in fields(cls)]


def _check_keys(what, mapping, allowed):
    for key in mapping:
        if key not in allowed:
            raise ValueError(f"{what}: unknown key {key!r}{suggest(str(key), allowed)}; allowed keys: "
                             f"{', '.join(map(repr, allowed))}")


def lit_elements(mask, reactive: Mapping[str, int]) -> dict[str, np.ndarray]:
    """Family name → boolean array of its lit elements, from a mask (see :attr:`Light.mask`).

    ``reactive``: the light-reactive families (scene name → number of elements).  Raises a
    ValueError naming the family, the value and what is allowed for an unknown family, a
    family that is not light-reactive, an empty mask or an index out of range.
    """
    if mask is None:
        return {REACTIVE_FAMILIES[n]: np.ones(k, dtype=bool) for n, k in reactive.items()}
    if not isinstance(mask, Mapping):
        raise ValueError(f"mask = {mask!r} is not allowed: give a mapping of a family "
                         f"({', '.join(map(repr, reactive))}) to the indices of its lit elements")
    out = {REACTIVE_FAMILIES[n]: np.zeros(k, dtype=bool) for n, k in reactive.items()}
    for name, value in mask.items():
        if name not in REACTIVE_FAMILIES:
            raise ValueError(f"mask: unknown family {name!r}{suggest(str(name), REACTIVE_FAMILIES)}; "
                             f"allowed: {', '.join(map(repr, REACTIVE_FAMILIES))}")
        if name not in reactive:
            raise ValueError(f"mask: the family {name!r} is not light-reactive in this scene (light_reactive: "
                             f"{', '.join(map(repr, reactive))}); add it to the scene's light_reactive")
        n = reactive[name]
        if isinstance(value, (list, tuple)) and len({isinstance(v, (bool, np.bool_)) for v in value}) > 1:
            raise ValueError(f"mask {name!r} = {value!r} mixes True/False with indices (numpy would read True "
                             "as index 1): give element indices (integers) or a boolean array")
        arr = np.asarray(value)
        if arr.dtype == bool:
            if arr.shape != (n,):
                raise ValueError(f"mask {name!r}: a boolean mask must have one entry per element ({n}); "
                                 f"got shape {arr.shape}")
            index = np.flatnonzero(arr)
        else:
            if arr.size and (arr.dtype.kind not in "iu" or arr.ndim != 1):
                raise ValueError(f"mask {name!r} = {value!r} is not allowed: give element indices (integers) "
                                 "or a boolean array")
            index = arr.astype(np.int64).ravel()
        if index.size == 0:
            raise ValueError(f"mask {name!r} = {value!r} is empty: name at least one element "
                             f"(the {name} are numbered 0 … {n - 1}), or leave the family out")
        bad = index[(index < 0) | (index >= n)]
        if bad.size:
            raise ValueError(f"mask {name!r}: element {int(bad[0])} is out of range: the {name} are numbered "
                             f"0 … {n - 1}")
        out[REACTIVE_FAMILIES[name]][index] = True
    return out
