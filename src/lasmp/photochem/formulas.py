"""Formulas the photochemistry laws share: (2.5), the exact kinetics step of (1.22), (1.23).

Also the pieces of the shape-memory cycle (geometry-agnostic: functions of α, dose and time):
:func:`stage_extent` — one formation stage of a multi-stage program (N networks);
:func:`cleaved_fraction_left` — cleavage by light above the critical frequency (recovery).

Irradiation histories are lists of :class:`Phase`; :func:`kinetics_extent` integrates
the kinetics over one.

The formulas do not check their arguments' domains (α in [0, 1], rates, doses and times ≥ 0):
they run at every quadrature node of every solve, and the solvers check the parameters they
are made from (:mod:`lasmp.params.vocabulary`) once per call.  :class:`Phase` and
:func:`rate_constants` are checked where they are made.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from lasmp.params.checks import check_choice, check_range, suggest

REGIMES = ("formation", "cleavage", "both")


# --------------------------------------------------------------------------- formulas


def closed_form_extent(A, intensity, t) -> np.ndarray:
    """α after formation at constant intensity for time t (2.5).

    Parameters
    ----------
    A : array_like
        Formation rate constant [m²/(W s)].
    intensity : array_like
        Intensity I [W/m²].
    t : array_like
        Irradiation time [s].

    Returns
    -------
    numpy.ndarray
        α = A I t / (1 + A I t) ∈ [0, 1).
    """
    # A t first: it has the parameters' shape, the intensity may have an extra axis of nodes
    dose = (np.asarray(A, dtype=float) * np.asarray(t, dtype=float)) * np.asarray(intensity, dtype=float)
    return dose / (1.0 + dose)


def _phi(D, t):
    """(1 − exp(−D t)) / D, continuous at D = 0 (value t)."""
    D = np.asarray(D, dtype=float)
    t = np.asarray(t, dtype=float)
    Dt = D * t
    with np.errstate(divide="ignore", invalid="ignore"):
        out = np.where(Dt > 0, -np.expm1(-Dt) / np.where(D > 0, D, 1.0), t)
    return out


def kinetics_step(alpha0, a, b, t) -> np.ndarray:
    """Exact solution of dα/dt = a (1 − α)² − b α over time t from α(0) = alpha0.

    With constant a = A I ≥ 0 and b = B I ≥ 0 (1.22 at constant intensity) the
    right-hand side is a(α − α₋)(α − α₊) with roots α₋ α₊ = 1.  The deviation
    y = α − α₋ obeys the Bernoulli equation y' = a y² − D y, D = √(b(4a + b)), so

        y(t) = y0 e^{−D t} / (1 − a y0 (1 − e^{−D t})/D).

    Hand-written because no library integrates a Riccati equation in closed
    form; it is checked against ``scipy.integrate.solve_ivp`` in the tests.
    The special cases b = 0 (formation, (2.5) when alpha0 = 0) and a = 0
    (pure cleavage, α = alpha0 e^{−b t}) are the limits of the same formula.

    Parameters
    ----------
    alpha0 : array_like
        α at the start of the phase (dimensionless, in [0, 1]).
    a, b : array_like
        Formation and cleavage rates A·I and B·I [1/s].
    t : array_like
        Duration [s].
    """
    alpha0, a, b, t = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (alpha0, a, b, t)))
    D = np.sqrt(b * (4.0 * a + b))
    # α₋ = 2a / (2a + b + D): the stable equilibrium, written without cancellation.
    denom = 2.0 * a + b + D
    with np.errstate(divide="ignore", invalid="ignore"):
        alpha_minus = np.where(denom > 0, 2.0 * a / np.where(denom > 0, denom, 1.0), 1.0)
    y0 = alpha0 - alpha_minus
    phi = _phi(D, t)
    grow = 1.0 - a * y0 * phi
    # α = α₋ + y where α falls to α₋ from above (y0 > 0: both terms ≥ 0), and α = α0 + (y − y0),
    # y − y0 = y0 φ (a y0 − D)/(1 − a y0 φ) with φ = (1 − e^{−Dt})/D, where it rises from below
    # (both terms ≥ 0 again): each sum is free of cancellation in its own regime, so (2.5)'s
    # a t/(1 + a t) keeps its relative accuracy at small doses (α₋ + y lost it: 0 at a t = 1e-16)
    # and pure cleavage its α0 e^{−b t} at long times.
    falling = alpha_minus + y0 * np.exp(-D * t) / grow
    rising = alpha0 + y0 * (a * y0 - D) * phi / grow
    return np.where(y0 > 0, falling, rising)


def stage_extent(free, dose) -> np.ndarray:
    """Extent of the network one formation stage makes from the groups still free (N networks, 1.22).

    Stage j of a multi-stage program irradiates with light below the critical frequency
    (Φ_UB = 1, Φ_B = 0, 1.18a) while the body is held in configuration j; the chromophores it
    bonds form network j, stress-free there, out of the groups no earlier network took.  With
    f = 1 − Σ_m α_m the free fraction, (1.16)–(1.19) per network read

        ∂α_j/∂t = A I_j (1 − Σ_m α_m)² = A I_j f²,      ∂α_m/∂t = 0 for m ≠ j,

    so df/dt = −A I_j f² and, at constant intensity over the stage's time T_j, from f0 = 1 − β
    (β = Σ_{m<j} α_m, what the earlier stages left bonded):

        f = f0 / (1 + f0 d),   α_j = f0 − f = f0² d / (1 + f0 d),   d = A I_j T_j.

    f0 = 1 is (2.5); two stages at the same intensity compose to one of the summed time
    (f after both is 1 / (1 + d1 + d2)).  Σ_m α_m = 1 − f ≤ 1: the groups are conserved.

    Parameters
    ----------
    free : array_like
        f0 ∈ [0, 1], the fraction of chromophores still unbonded when the stage starts.
    dose : array_like
        d = A I_j T_j ≥ 0 (dimensionless).
    """
    free = np.asarray(free, dtype=float)
    fd = free * np.asarray(dose, dtype=float)
    return free * fd / (1.0 + fd)


def stage_free(free, dose) -> np.ndarray:
    """The fraction of chromophores a formation stage leaves free: f = f0/(1 + f0 d) (1.22; see :func:`stage_extent`).

    From the stage's own kinetics, to a few ε of itself — not f0 − α_j: where a stage nearly
    saturates (f ≪ f0) the difference keeps f to ε f0 absolute only, and every later stage's α,
    ∝ f², to ~2ε f0/f relative, which no error estimate knows of (a cylinder programmed at Ri with
    a dose of 2e9, then at 0.05 m: the displacement 1e-8 of itself off, 2.1× its estimate, at rtol
    1e-10 with status 0; tests/inflation/test_program.py).

    Parameters
    ----------
    free : array_like
        f0 ∈ [0, 1] when the stage starts.
    dose : array_like
        d = A I_j T_j ≥ 0 (dimensionless).
    """
    free = np.asarray(free, dtype=float)
    return free / (1.0 + free * np.asarray(dose, dtype=float))


def cleaved_fraction_left(dose) -> np.ndarray:
    """exp(−d): the fraction of every network that cleavage at dose d = B I t leaves (1.22, 1.18b).

    Above the critical frequency (Φ_UB = 0, Φ_B = 1) (1.22) reads ∂α_m/∂t = −B I α_m for
    each network alike (a bonded pair cleaves whichever network it belongs to), so at
    constant intensity α_m(t) = α_m(0) e^{−B I t}; under a time-varying intensity d is
    B ∫ I dt.
    """
    return np.exp(-np.asarray(dose, dtype=float))


@dataclass(frozen=True)
class Phase:
    """One phase of an irradiation history.

    Parameters
    ----------
    duration : float
        Length of the phase [s].
    scale : float
        Intensity relative to the source at its nominal ``power`` (0 = dark).
    regime : {"formation", "cleavage", "both"}
        (1.18): ``formation`` (light below the critical frequency, Φ_UB = 1,
        Φ_B = 0: only A acts), ``cleavage`` (above it, Φ_UB = 0, Φ_B = 1: only B
        acts), ``both`` (A and B as given, the general law (1.22)).
    """

    duration: float
    scale: float = 1.0
    regime: str = "formation"

    def __post_init__(self):
        # the checked numbers are kept (frozen: set through object.__setattr__), so a string or a
        # bool given for a duration is refused here, not multiplied later
        for name, value, unit in (("duration", self.duration, "s"), ("scale", self.scale, "")):
            arr = check_range(f"phase {name}", value, lower=0.0, unit=unit)
            object.__setattr__(self, name, float(arr) if arr.ndim == 0 else arr)
        check_choice("phase regime", self.regime, REGIMES)

    def rates(self, A, B):
        """(A, B) active in this phase's regime (1.18)."""
        on_A = self.regime in ("formation", "both")
        on_B = self.regime in ("cleavage", "both")
        return (A if on_A else 0.0 * A), (B if on_B else 0.0 * B)

    @classmethod
    def coerce(cls, value) -> Phase:
        """A Phase from a Phase, a mapping (as in a YAML file) or a (duration, scale, regime) tuple."""
        if isinstance(value, Phase):
            return value
        keys = ("duration", "scale", "regime")
        if isinstance(value, Mapping):
            unknown = [k for k in value if k not in keys]
            if unknown or "duration" not in value:
                what = f"unknown key {unknown[0]!r}{suggest(unknown[0], keys)}" if unknown else "no 'duration'"
                raise ValueError(f"schedule phase {dict(value)!r}: {what}; a phase is {{duration, scale, regime}}")
            return cls(**value)
        if isinstance(value, (list, tuple)) and 1 <= len(value) <= 3:
            return cls(*value)
        raise ValueError(f"schedule phase {value!r}: expected a mapping {{duration, scale, regime}} or a "
                         "(duration, scale, regime) tuple")

    @staticmethod
    def schedule(value) -> list[Phase]:
        """The phases of a ``schedule`` (a sequence of what :meth:`coerce` takes), or a ValueError naming it."""
        if isinstance(value, (str, bytes, Mapping)) or not isinstance(value, (list, tuple)):
            raise ValueError(f"parameter 'schedule' = {value!r:.80}: expected a list of phases "
                             "{duration, scale, regime}")
        phases = [Phase.coerce(p) for p in value]
        for j, phase in enumerate(phases):  # (arrays here met the parameters' shape nowhere: numpy's message)
            for name in ("duration", "scale"):
                if np.ndim(getattr(phase, name)):
                    raise ValueError(f"schedule phase {j + 1}: {name} = {np.asarray(getattr(phase, name)).tolist()!r} "
                                     f"is not one number: a given schedule's phases hold one duration and one scale "
                                     f"each (to sweep the irradiation time, sweep T without a schedule)")
        return phases

    def to_dict(self) -> dict:
        return {"duration": np.asarray(self.duration).tolist(), "scale": np.asarray(self.scale).tolist(),
                "regime": self.regime}  # (floats, or lists for the arrays a default schedule of an array T holds)


def kinetics_extent(intensity, schedule: Sequence[Phase], A, B=0.0) -> np.ndarray:
    """α after an irradiation history, from the kinetics (1.22) with α(0) = 0 (1.20).

    Parameters
    ----------
    intensity : array_like
        Intensity [W/m²] at the nominal source power.
    schedule : sequence of Phase
        Phases in order; phase j has intensity ``scale_j · intensity``.
    A, B : array_like
        Formation [m²/(W s)] and cleavage [m²/(W s)] rate constants (1.23).
    """
    intensity = np.asarray(intensity, dtype=float)
    alpha = np.zeros(np.broadcast_shapes(intensity.shape, np.shape(A), np.shape(B)))
    for phase in map(Phase.coerce, schedule):
        A_on, B_on = phase.rates(np.asarray(A, dtype=float), np.asarray(B, dtype=float))
        I = phase.scale * intensity
        alpha = kinetics_step(alpha, A_on * I, B_on * I, phase.duration)
    return alpha


def rate_constants(wavelength, critical_wavelength, *, zeta_UB, epsilon_B, C0):
    """Rate constants A and B from molecular constants (1.18, 1.23).

    A = Φ_UB ζ_UB C0 / (N_A h ν),  B = Φ_B ε_B / (N_A h ν),  ν = c/λ, with
    Φ_UB = 1, Φ_B = 0 for ν below the critical frequency (λ > λ̄, formation) and
    the reverse above it (λ < λ̄, cleavage).  At the critical frequency itself (λ = λ̄), which (1.18)
    leaves open, the light is taken as cleaving: the formation needs ν strictly below ν̄.

    Parameters
    ----------
    wavelength, critical_wavelength : array_like
        Vacuum wavelengths λ and λ̄ [m] (ν = c/λ is the same in the material).
    zeta_UB : array_like
        Absorptivity of unbonded chromophores [m⁵/mol²] (so that A is in m²/J).
    epsilon_B : array_like
        Molar absorptivity of bonded chromophore pairs [m²/mol].
    C0 : array_like
        Concentration of unbonded chromophores before irradiation [mol/m³].

    Returns
    -------
    (A, B) : tuple of numpy.ndarray
        Rate constants [m²/(W s)].
    """
    lam = check_range("wavelength", wavelength, lower=0.0, lower_inclusive=False, unit="m")
    lam_c = check_range("critical_wavelength", critical_wavelength, lower=0.0, lower_inclusive=False, unit="m")
    from scipy import constants  # (imported here: scipy.constants costs 0.3 s at import)

    photon_energy = constants.N_A * constants.h * constants.c / lam  # N_A h ν [J/mol]
    formation = lam > lam_c  # ν < ν̄  (1.18a)
    phi_UB = np.where(formation, 1.0, 0.0)
    phi_B = 1.0 - phi_UB
    zeta_UB, epsilon_B, C0 = (check_range(n, v, lower=0.0, unit=u) for n, v, u in
                              (("zeta_UB", zeta_UB, "m5 mol-2"), ("epsilon_B", epsilon_B, "m2 mol-1"),
                               ("C0", C0, "mol m-3")))
    A = phi_UB * zeta_UB * C0 / photon_energy  # (1.23a)
    B = phi_B * epsilon_B / photon_energy  # (1.23b)
    return A, B


def default_schedule(T) -> list[Phase]:
    """One formation phase of length T at full power: the kinetics then equal (2.5)."""
    return [Phase(duration=T)]
