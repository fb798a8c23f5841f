"""The work-precision study's problems: what each one solves, its knob and its tolerances.

Declarations only (read when the pipeline plans; see :mod:`lasmp.accuracy`).
"""

from __future__ import annotations

from dataclasses import dataclass, field

from lasmp.scene import scene_for_model

# The problems' declarations below are read when the pipeline plans (the Snakefile), which must
# not import the solvers, mpmath or xarray: those are imported inside the functions that run.

#: what the ``tolerance`` coordinate means for each knob
KNOBS = {
    "rtol": "relative tolerance rtol of the temporary radius (root search and quadrature)",
    "time_rtol": "tolerance time_rtol of the time (or depth) integrator, quadrature at rtol = 1e-12",
    "nodes": "depth resolution: Gauss-Legendre nodes per panel, integrators at 1e-12",
    "initial_step": "initial load-factor increment Δε0 of the path follower",
    "newton_rtol": "Newton tolerance rtol_force = rtol_displacement of every increment",
}

#: knob values (written as literals so equal values of two knobs are equal floats)
TOLERANCES = {
    "rtol": (1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11, 1e-12, 1e-13),
    "time_rtol": (1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11, 1e-12),
    "nodes": (3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 10.0, 12.0, 16.0),
    "initial_step": (0.5, 0.2, 0.1, 0.05),
    "newton_rtol": (1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10),
}

#: the tight run the origami methods are compared with (default Δε0 of the pattern)
ORIGAMI_REFERENCE_OPTIONS = {"control": "mgdcm", "rtol_force": 1e-12, "rtol_displacement": 1e-11}

#: path controls compared in the origami problems
PATH_CONTROLS = ("mgdcm", "load")

#: the hard case of the inflation study (thin boundary layer), 1/m
HARD_SIGMA0 = 1e6

#: status of a (problem, method, tolerance) the problem does not measure
STATUS_NOT_MEASURED = -200

#: inflation parameters the reference needs (all explicit)
_INFLATION_NAMES = ("Ri", "Ro", "Rbar_i", "mu1", "mu2", "sigma0", "A", "power", "T")


@dataclass(frozen=True)
class AccuracyProblem:
    """One problem of the study.

    Attributes
    ----------
    name : str
        Label (the ``problem`` coordinate and the figure's file name).
    solver : {"inflation", "origami"}
    case : str
        Geometry ("cylinder", "ball") or pattern ("bird", "kresling").
    knob : str
        Key of :data:`KNOBS`: what the tolerance coordinate means.
    parameters : dict
        Overrides of the physical defaults (inflation: thesis Tables 2.1–2.3;
        origami: Table 4.1 and the pattern's own defaults).
    repeats, warmup : int
        Timed and untimed runs per point: 5 for the inflation (a run costs 2–700 ms,
        and the machine is shared, so the minimum needs several), 2 for the origami
        (a cycle costs 0.1–5 s).
    scene_options : dict
        Options of the scene every run includes (default: the thesis's general scene).
    quantity : {"temporary", "recovered"}
        Inflation: which radius is measured — the temporary one, or the one after recovery
        (``T_recovery`` and the recovery light's parameters in ``parameters``).
    """

    name: str
    solver: str
    case: str
    knob: str
    parameters: dict = field(default_factory=dict)
    repeats: int = 5
    warmup: int = 1
    scene_options: dict = field(default_factory=dict)
    quantity: str = "temporary"

    @property
    def tolerances(self) -> tuple:
        return TOLERANCES[self.knob]

    @property
    def thesis_case(self) -> bool:
        """The thesis's temporary radius over rtol, which every quadrature solves."""
        return self.solver == "inflation" and self.quantity == "temporary" and not self.scene_options

    @property
    def methods(self) -> tuple:
        if self.thesis_case and self.knob == "rtol":
            from lasmp.inflation import QUADRATURES

            return tuple(QUADRATURES)
        if self.solver == "inflation":  # the cycle's solvers integrate on their own rule
            return ("dop853",) if self.knob == "time_rtol" else ("gauss_legendre",)
        return PATH_CONTROLS

    @property
    def scene(self) -> dict:
        """The effects every run includes (default: the thesis's general scene, the solvers' default)."""
        from lasmp.scene import Scene

        return Scene(self.scene_options).to_dict() if self.scene_options else scene_for_model("general").to_dict()

    @property
    def description(self) -> str:
        what = ("temporary shape (node displacements)" if self.solver == "origami" else
                "inner radius after recovery ri_rec" if self.quantity == "recovered" else "temporary inner radius ri")
        extra = ", ".join(f"{k} = {v:g}" for k, v in self.parameters.items()) or "defaults"
        effects = ", ".join(f"{k}: {v}" for k, v in self.scene_options.items())
        return f"{self.case}, {extra}{f' ({effects})' if effects else ''}: {what} against {KNOBS[self.knob]}"


def _problems() -> dict[str, AccuracyProblem]:
    out = []
    for geometry in ("cylinder", "ball"):
        out.append(AccuracyProblem(f"inflation_{geometry}_defaults", "inflation", geometry, "rtol"))
        out.append(AccuracyProblem(f"inflation_{geometry}_sigma0_1e6", "inflation", geometry, "rtol",
                                   {"sigma0": HARD_SIGMA0}))
    for pattern in ("bird", "kresling"):
        for knob in ("initial_step", "newton_rtol"):
            out.append(AccuracyProblem(f"origami_{pattern}_{knob}", "origami", pattern, knob, repeats=2))
    out += cycle_problems()
    return {p.name: p for p in out}


#: recovery times of the cycle's problems [s]: the temporary light's, and the current light's (shorter:
#: its reference takes fixed steps)
RECOVERY_TIMES = {"temporary": 1000.0, "current": 300.0}


def cycle_problems() -> list[AccuracyProblem]:
    """The shape-memory cycle's problems: recovery (temporary, current light) and the coupled extinction."""
    out = []
    for geometry in ("cylinder", "ball"):
        out.append(AccuracyProblem(f"recovery_{geometry}_temporary", "inflation", geometry, "rtol",
                                   {"T_recovery": RECOVERY_TIMES["temporary"]}, repeats=3, quantity="recovered"))
    current = {"T_recovery": RECOVERY_TIMES["current"]}
    for knob in ("time_rtol", "nodes"):
        out.append(AccuracyProblem(f"recovery_cylinder_current_{knob}", "inflation", "cylinder", knob, current,
                                   repeats=2, scene_options={"recovery_light": "current"}, quantity="recovered"))
        out.append(AccuracyProblem(f"coupled_cylinder_{knob}", "inflation", "cylinder", knob, repeats=3,
                                   scene_options={"attenuation": "coupled"}))
    out.append(AccuracyProblem("coupled_cylinder_current_time_rtol", "inflation", "cylinder", "time_rtol", current,
                               repeats=2, scene_options={"attenuation": "coupled", "recovery_light": "current"},
                               quantity="recovered"))
    return out


#: every problem of the study, by name
PROBLEMS = _problems()
