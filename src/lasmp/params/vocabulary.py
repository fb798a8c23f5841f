"""The vocabulary: every parameter and stored quantity, declared once.

A :class:`Quantity` is anything lasmp stores or draws (name, CF ``units``, ``long_name``, a
mathtext ``symbol``); a :class:`Parameter` is a quantity a user sets, with its default (per
geometry or pattern where they differ), its allowed range, what may be swept, and the effect
family that reads it.  Everything that needs to know about a parameter derives from here:

* the library's checks (:func:`check_value`) — the same messages everywhere::

      parameter 'Ro' = 0.02 m is out of range: must be > Ri (0.03 m)

* store attrs (:func:`attrs_for`, used by :mod:`lasmp.store`), plot labels
  (:mod:`lasmp.plots`), the sweep validation and the config schema's parameter lists
  (:mod:`lasmp.config_schema`).

The thesis's parameters are declared below.  A plug-in that reads a new parameter declares it
in its own module with :func:`declare` (see docs/architecture.md, "Extending lasmp"); the
registry is :data:`QUANTITIES` (parameters: :func:`parameters`).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass

import numpy as np

from lasmp.params.checks import as_numbers, check_range, suggest
from lasmp.params.origami import MAX_HINGE_MODULUS

#: CF units → how a message or an axis label writes them
UNIT_TEXT = {"1": "", "m-1": "1/m", "m2 W-1 s-1": "m^2/(W s)", "W m-1 (cylinder), W (ball)": "W/m or W",
             "W m-2": "W/m^2", "degree": "deg"}
#: CF units → axis-label text (matplotlib)
UNIT_LABEL = {"1": "–", "m-1": "1/m", "m2 W-1 s-1": "m²/(W s)", "W m-2": "W/m²", "degree": "°"}


@dataclass(frozen=True)
class Quantity:
    """A named quantity with CF metadata.

    Attributes
    ----------
    name : str
        As in the code, the configs and the stores (``"Rbar_i"``).
    units : str
        CF/UDUNITS units (``"m"``, ``"m-1"``, ``"1"`` dimensionless, ``""`` none).
    long_name : str
        CF ``long_name``: what it is, in words.
    symbol : str
        Matplotlib mathtext for axis labels (``r"$\\bar R_i$"``), or ``""``.
    """

    name: str
    units: str
    long_name: str
    symbol: str = ""

    @property
    def unit_text(self) -> str:
        """Units as messages write them (``"1/m"``)."""
        return UNIT_TEXT.get(self.units, self.units)

    @property
    def attrs(self) -> dict:
        """CF attrs ``{"long_name", "units"}`` (empty units omitted)."""
        return {"long_name": self.long_name, **({"units": self.units} if self.units else {})}


@dataclass(frozen=True)
class Parameter(Quantity):
    """A quantity the user sets.

    Attributes
    ----------
    family : str
        The effect family that reads it: ``"mechanics"``, ``"light_source"``,
        ``"attenuation"``, ``"photochemistry"``, ``"origami"``, … (its room in
        docs/architecture.md).
    default : float, mapping or callable, optional
        A number; a mapping case → number (case = geometry or pattern); or a callable
        ``(case, given) -> value`` for a default that depends on other parameters
        (R̄i = 3 Ri for the cylinder).  None: no default (the parameter must be given).
    lower, upper : float or str, optional
        Bounds: a number or the name of another parameter.
    lower_inclusive, upper_inclusive : bool
        Whether the bound itself is allowed.
    cases : tuple of str
        Geometries / patterns it applies to; ``()`` = all.
    sweepable : bool
        Whether a study may sweep or fix it (numbers only; a schedule is not).
    record : bool
        Whether every study of its cases stores the value each point used (``<name>_used``)
        even where no effect of the study reads it (the thesis's parameters do; a plug-in's
        parameter is recorded where a study's scene reads it).
    """

    family: str = "mechanics"
    default: float | Mapping | Callable | None = None
    lower: float | str | None = None
    upper: float | str | None = None
    lower_inclusive: bool = True
    upper_inclusive: bool = True
    cases: tuple = ()
    sweepable: bool = True
    record: bool = False

    def applies_to(self, case: str) -> bool:
        return not self.cases or case in self.cases

    def default_for(self, case: str, given: Mapping | None = None):
        """The default value for ``case`` (``given``: values set so far, for dependent defaults)."""
        d = self.default
        if callable(d):
            return d(case, given or {})
        if isinstance(d, Mapping):
            return d[case]
        return d

    def bound_rule(self) -> str:
        """The allowed range in words (``"> Ri"``, ``">= 0 1/m"``), for schemas and docs."""
        parts = []
        for bound, inclusive, op in ((self.lower, self.lower_inclusive, ">"), (self.upper, self.upper_inclusive, "<")):
            if bound is not None:
                text = bound if isinstance(bound, str) else f"{bound:g} {self.unit_text}".rstrip()
                parts.append(f"{op}{'=' if inclusive else ''} {text}")
        return " and ".join(parts) or "any finite number"


#: name → Quantity (parameters included)
QUANTITIES: dict[str, Quantity] = {}


def declare(quantity: Quantity) -> Quantity:
    """Add a quantity to the vocabulary (once; a second, different declaration is an error)."""
    old = QUANTITIES.get(quantity.name)
    if old is not None and old != quantity:
        raise ValueError(f"quantity {quantity.name!r} is declared twice, differently: {old} and {quantity}")
    QUANTITIES[quantity.name] = quantity
    return quantity


#: registries whose plug-in modules may declare quantities ("module:attribute"); loaded before the
#: vocabulary is listed, so a law's own parameter (``alpha0`` of ``photochemistry: uniform``) is known
PLUGINS = ("lasmp.photochem:LAWS", "lasmp.light:SOURCES", "lasmp.light:ATTENUATIONS", "lasmp.studies:KINDS")


def load_plugins() -> None:
    """Import the plug-in modules of :data:`PLUGINS` (each registry loads its package once)."""
    import importlib

    for ref in PLUGINS:
        module, attribute = ref.split(":")
        getattr(importlib.import_module(module), attribute).names()


def quantity(name: str) -> Quantity:
    """The declared quantity ``name`` (ValueError with a suggestion if unknown)."""
    load_plugins()
    try:
        return QUANTITIES[name]
    except KeyError:
        raise ValueError(f"unknown quantity {name!r}{suggest(name, QUANTITIES)}") from None


def parameters(case: str | None = None, *, family: str | None = None) -> dict[str, Parameter]:
    """Declared parameters, optionally only those of ``case`` and/or one effect ``family``."""
    load_plugins()
    return {n: q for n, q in QUANTITIES.items() if isinstance(q, Parameter)
            and (case is None or q.applies_to(case)) and (family is None or q.family == family)}


def attrs_for(name: str) -> dict:
    """CF ``units`` and ``long_name`` of a declared name (``{"long_name": name}`` if undeclared)."""
    if name not in QUANTITIES:
        load_plugins()
    q = QUANTITIES.get(name)
    return dict(q.attrs) if q is not None else {"long_name": name}


def as_float_array(name: str, value) -> np.ndarray:
    """``value`` as a float array, or a ValueError naming the parameter."""
    return as_numbers(name, value)


def check_value(name: str, value, given: Mapping | None = None) -> np.ndarray:
    """Check a value against the declared range of parameter ``name``; return it as floats.

    ``given`` holds the other parameters' values, for bounds that name one (``Ro > Ri``).
    Non-finite values are rejected for every parameter.

    Raises
    ------
    ValueError
        Naming the parameter, the (first) offending value and what is allowed.
    """
    p = QUANTITIES[name] if name in QUANTITIES else quantity(name)  # (a plug-in's: loaded on first use)
    if not isinstance(p, Parameter):
        raise ValueError(f"{name!r} is a quantity, not a parameter with a range to check")
    arr = as_float_array(name, value)
    kw = {"unit": p.unit_text}
    for side in ("lower", "upper"):
        bound = getattr(p, side)
        if isinstance(bound, str):
            if bound not in (given or {}):
                raise ValueError(f"checking parameter {name!r} needs the value of {bound!r}, its {side} bound, in given=")
            kw[side], kw[f"{side}_name"] = given[bound], bound
        elif bound is not None:
            kw[side] = bound
        kw[f"{side}_inclusive"] = getattr(p, f"{side}_inclusive")
    check_range(name, arr, **kw)
    if not np.all(np.isfinite(arr)):
        bad = arr[~np.isfinite(arr)].ravel()[0]
        raise ValueError(f"parameter {name!r} = {bad} is out of range: must be finite")
    return arr


def axis_label(name: str, attrs: Mapping | None = None) -> str:
    """``long_name, symbol (units)`` for an axis, from the vocabulary (or the given CF attrs)."""
    q = QUANTITIES.get(name)
    attrs = dict(attrs or (q.attrs if q else {}))
    units = attrs.get("units", "")
    units = UNIT_LABEL.get(units, units)
    text = attrs.get("long_name", name)
    symbol = q.symbol if q else ""
    return f"{text}, {symbol} ({units})" if symbol else f"{text} ({units})"


# --------------------------------------------------------------------------- the thesis's vocabulary

INFLATION = ("cylinder", "ball")
#: the case of every origami parameter (the patterns share their light and photochemistry)
ORIGAMI = ("origami",)
#: the stretched strip irradiated from one face (lasmp.strip)
STRIP = ("strip",)
#: bodies of the two-network material: they share the moduli, the attenuation and the photochemistry
MATERIAL = INFLATION + STRIP

#: the lengths a body may have [m] (the radii Ri, Ro, R̄i of a hollow body, the strip's thickness H): 1 nm, below
#: which no continuum holds, to 10⁹ m, so every ratio of radii up to 10¹⁸.  Checked against the references at the
#: corners of this box (tests/inflation/test_radii.py, tests/strip/test_strip_limits.py); beyond it results with
#: status 0 were wrong: the powers R^k and (R̄i/Ri)^k left the doubles or cancelled (ri = Ri at R̄i = 1e120 m, the
#: ball 100 % off at R̄i/Ri = Ro/Ri = 1e24), and a strip of H ≤ 1e-18 m, whose κH is below rounding, came out flat
LENGTH_RANGE = (1e-9, 1e9)

#: the strip's programming stretch λ̄ [-] (the call's and each programme stage's): a millionth to a million, far
#: beyond any elastomer's.  Checked against the reference at both ends (tests/strip/test_strip_limits.py), where the
#: error estimate bounds the error and flags −5 where the tolerance is not met; beyond it results with status 0 were
#: wrong: the curvature came out 0 with error 0 at λ̄ = 1e20 (it is 1.4e-8 1/m, as λ̄^(−1/2)) and NaN at 1e100
STRETCH_RANGE = (1e-6, 1e6)

#: R̄i/Ri when R̄i is not given (Tables 2.2, 2.3)
RBAR_RATIO = {"cylinder": 3.0, "ball": 2.0}


def _rbar_i_default(case, given):
    Ri = given.get("Ri", QUANTITIES["Ri"].default_for(case))
    return RBAR_RATIO[case] * np.asarray(Ri, dtype=float)


#: the recovery light's parameters that default to a programming one (1.18b, 1.22): the cleavage constant
#: B to the formation constant A (the same chromophore absorbing at the two wavelengths with equal quantum
#: efficiency), the recovery light's extinction and source to the programming light's
RECOVERY_COUNTERPARTS = {"B": "A", "sigma0_recovery": "sigma0", "power_recovery": "power", "I0_recovery": "I0"}


def recovery_value(name: str, case: str, recovery: Mapping, programming: Mapping):
    """The recovery light's ``name``: its value in ``recovery``, else its programming counterpart's.

    The counterpart (:data:`RECOVERY_COUNTERPARTS`) is taken from ``programming`` (the values given
    for the programming), else its default for ``case``.  One lookup for every body: the hollow
    bodies', the strip's and the studies' records of the values used.
    """
    value = recovery.get(name)
    if value is not None:
        return value
    counterpart = RECOVERY_COUNTERPARTS[name]
    value = programming.get(counterpart)
    return value if value is not None else QUANTITIES[counterpart].default_for(case, programming)


def _programming_value(name):
    """Vocabulary default of the recovery parameter ``name``: :func:`recovery_value` with nothing given for it.

    (Not for B, whose vocabulary default is the programming's, 0: :func:`recovery_value` gives B = A.)
    """
    return lambda case, given: recovery_value(name, case, {}, given)


for _q in (
    # mechanics of the inflated bodies (Tables 2.1–2.3)
    Parameter("Ri", "m", "inner radius in the stress-free reference configuration", r"$R_i$",
              default=0.03, lower=LENGTH_RANGE[0], upper=LENGTH_RANGE[1], cases=INFLATION, record=True),
    Parameter("Ro", "m", "outer radius in the stress-free reference configuration", r"$R_o$",
              default=0.04, lower="Ri", lower_inclusive=False, upper=LENGTH_RANGE[1], cases=INFLATION, record=True),
    Parameter("Rbar_i", "m", "inner radius during irradiation", r"$\bar R_i$",
              default=_rbar_i_default, lower="Ri", upper=LENGTH_RANGE[1], cases=INFLATION, record=True),
    Parameter("mu1", "Pa", "shear modulus of the original network", r"$\mu_1$",
              default=1e6, lower=0.0, lower_inclusive=False, cases=MATERIAL, record=True),
    Parameter("mu2", "Pa", "shear modulus of the light-activated (second) network", r"$\mu_2$",
              default=5e6, lower=0.0, cases=MATERIAL, record=True),
    # light (2.22, 2.46) and attenuation (1.15, 2.3)
    Parameter("power", "W m-1 (cylinder), W (ball)", "power of the line (cylinder) or point (ball) light source",
              r"$p$ or $P$", family="light_source", default={"cylinder": 1000.0, "ball": 20.0}, lower=0.0,
              cases=INFLATION, record=True),
    Parameter("sigma0", "m-1", "extinction coefficient", r"$\sigma_0$", family="attenuation",
              default=5000.0, lower=0.0, cases=MATERIAL + ORIGAMI, record=True),
    # photochemistry (1.22, 1.23, 2.5)
    Parameter("A", "m2 W-1 s-1", "network formation constant", r"$A$", family="photochemistry",
              default=2e-5, lower=0.0, cases=MATERIAL + ORIGAMI, record=True),
    Parameter("B", "m2 W-1 s-1", "network cleavage constant", r"$B$", family="photochemistry",
              default={"cylinder": 0.0, "ball": 0.0, "strip": 0.0, "origami": 2e-5}, lower=0.0,
              cases=MATERIAL + ORIGAMI,
              record=True),  # origami: the cleaving light of the recovery (formation light has Φ_B = 0, 1.18)
    Parameter("T", "s", "irradiation time", r"$T$", family="photochemistry",
              default=600.0, lower=0.0, cases=MATERIAL + ORIGAMI, record=True),
    Parameter("schedule", "", "irradiation history: list of lasmp.photochem.Phase (kinetics only)",
              family="photochemistry", default=None, cases=MATERIAL, sweepable=False),
    # recovery: the unloaded body irradiated with light above the critical frequency (1.18b, 1.22)
    Parameter("T_recovery", "s", "recovery irradiation time (cleaving light)", r"$T_\mathrm{rec}$",
              family="recovery", default={"cylinder": 600.0, "ball": 600.0, "origami": 0.0, "strip": 600.0},
              lower=0.0, cases=INFLATION + ORIGAMI + STRIP),  # origami: no recovery unless a study asks for it
    Parameter("sigma0_recovery", "m-1", "extinction coefficient of the recovery light", r"$\sigma_{0,\mathrm{rec}}$",
              family="recovery", default=_programming_value("sigma0_recovery"), lower=0.0, cases=INFLATION + STRIP),
    Parameter("power_recovery", "W m-1 (cylinder), W (ball)", "power of the recovery light source",
              r"$p_\mathrm{rec}$ or $P_\mathrm{rec}$", family="recovery", default=_programming_value("power_recovery"),
              lower=0.0, cases=INFLATION),
    # origami (Table 4.1)
    Parameter("Kstar", "N", "fold modulus added by irradiation", r"$K^*$", family="origami",
              default=lambda case, given: __import__("lasmp.origami.patterns", fromlist=["PATTERNS"]).PATTERNS[case]
              .materials.Kstar, lower=0.0, upper=MAX_HINGE_MODULUS, cases=("origami",)),  # the pattern's default, looked up lazily
    Parameter("KF", "N", "rotational modulus per length KF", r"$K_F$", family="origami",
              default=lambda case, given: __import__("lasmp.origami.patterns", fromlist=["PATTERNS"]).PATTERNS[case]
              .materials.KF, lower=0.0, upper=MAX_HINGE_MODULUS, cases=("origami",), sweepable=False),
    # solver settings
    Parameter("rtol", "1", "relative tolerance of the solver", family="solver", default=1e-10, lower=1e-15,
              upper=0.1, cases=("solver",), sweepable=False),
    # origami programmed by the light (lasmp.origami.irradiation)
    Parameter("I0", "W m-2", "intensity of the light on the irradiated face", r"$I_0$",
              family="light_source", default=1000.0, lower=0.0, cases=ORIGAMI + STRIP, record=True),
    Parameter("t_hinge", "m", "thickness of the hinges and panels the light passes through", r"$t_h$",
              family="attenuation", default=5e-4, lower=0.0, lower_inclusive=False, cases=ORIGAMI),
    Parameter("K2", "N", "fold modulus of the fully formed second network", r"$K_2$", family="origami",
              default=lambda case, given: __import__("lasmp.origami.patterns", fromlist=["PATTERNS"]).PATTERNS[case]
              .materials.Kstar, lower=0.0, upper=MAX_HINGE_MODULUS, cases=ORIGAMI),  # Table 4.1's K* (saturated)
    Parameter("I_recovery", "W m-2", "intensity of the cleaving light on the irradiated face", r"$I_r$",
              family="light_source", default=1000.0, lower=0.0, cases=ORIGAMI),
    # axes of study kinds
    Quantity("depth", "1", "normalised depth in the irradiation configuration", r"$d$"),  # d of (2.29)
    Quantity("ri", "m", "current inner radius", r"$r_i$"),
    # categories
    Quantity("geometry", "", "inflated body"),
    Quantity("model", "", "model (named scene) of the light-activated network"),
    Quantity("scene", "", "scene: the effects the computation includes"),
    Quantity("pattern", "", "origami pattern"),
    # results
    Quantity("ri_temp", "m", "inner radius in the temporary (stress-free) shape"),
    Quantity("alpha", "1", "extent of the second network", r"$\alpha$"),
    Quantity("dP_original", "Pa", "pressure difference Pi - Po carried by the original network"),
    Quantity("dP_second", "Pa", "pressure difference Pi - Po carried by the second network"),
    Quantity("dP_total", "Pa", "pressure difference Pi - Po of the irradiated body"),
    Quantity("status", "", "solver status (0 = converged)"),
    Quantity("error", "m", "error estimate of ri_temp"),
    Quantity("nfev", "", "number of function evaluations"),
    Quantity("intersecting_pairs", "1", "panel pairs that pass through each other"),
    Quantity("first_intersection_step", "1", "first step with panels passing through each other (-1: none)"),
    Quantity("ri_rec", "m", "inner radius after recovery by cleaving light", r"$r_{i,\mathrm{rec}}$"),
    Quantity("status_rec", "", "solver status of ri_rec (0 = converged)"),
    Quantity("error_rec", "m", "error estimate of ri_rec"),
    Quantity("nfev_rec", "", "number of function evaluations of the recovery solve"),
    # the ratios SMP papers report, for every body (inflation: r = ri, loaded = R̄i, original = Ri)
    Quantity("fixity", "1", "shape fixity (r_temp - r_orig)/(r_loaded - r_orig)", r"$R_f$"),
    Quantity("recovery", "1", "shape recovery (r_temp - r_rec)/(r_temp - r_orig)", r"$R_r$"),
    Quantity("fixity_error", "1", "error estimate of fixity"),
    Quantity("recovery_error", "1", "error estimate of recovery"),
):
    declare(_q)
del _q

# --------------------------------------------------------------------------- the strip (lasmp.strip)

UNIT_TEXT["rad m-1"] = UNIT_LABEL["rad m-1"] = "rad/m"

for _q in (
    # mechanics and light of the strip (its moduli, attenuation and photochemistry are the ones above)
    Parameter("stretch", "1", "length stretch of the strip during irradiation (programming stretch)",
              r"$\bar\lambda$", default=1.5, lower=STRETCH_RANGE[0], upper=STRETCH_RANGE[1], cases=STRIP, record=True),
    Parameter("H", "m", "thickness of the strip in the stress-free reference configuration", r"$H$",
              default=1e-3, lower=LENGTH_RANGE[0], upper=LENGTH_RANGE[1], cases=STRIP, record=True),
    # categories and results
    Quantity("mode", "", "strip mode: plane strain (width held) or uniaxial (width free)"),
    Quantity("curvature", "m-1", "curvature of the mid-surface in the temporary shape (> 0: irradiated face convex)",
             r"$1/r_m$"),
    Quantity("angle_per_length", "rad m-1", "bending angle per original length in the temporary shape",
             r"$\kappa$"),
    Quantity("stretch_mid", "1", "length stretch of the mid-surface in the temporary shape", r"$\lambda_m$"),
    Quantity("stretch_front", "1", "length stretch of the irradiated face in the temporary shape", r"$\lambda_0$"),
    Quantity("stretch_back", "1", "length stretch of the back face in the temporary shape", r"$\lambda_H$"),
    Quantity("thickness", "m", "thickness of the strip in the temporary shape", r"$t$"),
    Quantity("curvature_error", "m-1", "error estimate of the curvature"),
    Quantity("stretch_error", "1", "error estimate of the mid-surface stretch"),
    Quantity("nit", "", "number of Newton iterations"),
):
    declare(_q)
del _q

# ------------------------------------------------- the strip's shape-memory cycle (lasmp.strip.recovery)

for _q in (
    # the cleaving light on a face of the curled strip (its B, sigma0_recovery and T_recovery are the ones above)
    Parameter("I0_recovery", "W m-2", "intensity of the cleaving light on the irradiated face of the strip",
              r"$I_{0,\mathrm{rec}}$", family="recovery", default=_programming_value("I0_recovery"), lower=0.0, cases=STRIP),
    # the recovered shape (as the temporary one's), and the ratios on the strip's two measures
    Quantity("curvature_rec", "m-1", "curvature of the mid-surface after recovery by cleaving light",
             r"$1/r_{m,\mathrm{rec}}$"),
    Quantity("angle_per_length_rec", "rad m-1", "bending angle per original length after recovery",
             r"$\kappa_\mathrm{rec}$"),
    Quantity("stretch_mid_rec", "1", "length stretch of the mid-surface after recovery", r"$\lambda_{m,\mathrm{rec}}$"),
    Quantity("stretch_front_rec", "1", "length stretch of the face X = 0 after recovery", r"$\lambda_{0,\mathrm{rec}}$"),
    Quantity("stretch_back_rec", "1", "length stretch of the face X = H after recovery", r"$\lambda_{H,\mathrm{rec}}$"),
    Quantity("thickness_rec", "m", "thickness of the strip after recovery", r"$t_\mathrm{rec}$"),
    Quantity("curvature_error_rec", "m-1", "error estimate of curvature_rec"),
    Quantity("stretch_error_rec", "1", "error estimate of stretch_mid_rec"),
    Quantity("nit_rec", "", "number of Newton iterations of the recovery solve"),
    Quantity("stretch_programmed", "1", "length stretch the strip is released from (its last stage's)",
             r"$\bar\lambda_\mathrm{last}$"),
    Quantity("recovery_curvature", "1", "recovery of the curvature (c_temp - c_rec)/c_temp (> 1: curls the other way)",
             r"$R_{r,\kappa}$"),
):
    declare(_q)
del _q
