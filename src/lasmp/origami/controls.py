"""Path controls: how an increment chooses its load step δε (strategy objects).

Every Newton iteration of :func:`lasmp.origami.mgdcm.follow_path` solves the tangent
for δu_p = K⁻¹ f and δu_r = K⁻¹ R; the correction is δu = δε δu_p + δu_r.  A control
decides δε:

==================  ==========================================  =========================
control             predictor (first iteration)                 corrector (later ones)
==================  ==========================================  =========================
``mgdcm``           ±Δε0 √|GSP|, GSP = (δu_p¹·δu_p¹) /          −(δu_p^k·δu_r) /
                    (δu_p^(k−1)·δu_p^k), never above Δε0        (δu_p^k·δu_p)
``load``            Δε = min(h, distance to the target)         0
``displacement``    (Δū − δu_r[c]) / δu_p[c]                    −δu_r[c] / δu_p[c]
==================  ==========================================  =========================

(δu_p^k the first predictor of increment k; h the current step size.)  MGDCM's
corrections are orthogonal to that predictor, which passes load limits (snap-through)
and displacement limits (snap-back); the GSP's sign flips the direction of loading after
a limit point.

The controls are registered in :data:`CONTROLS` by name; ``control=`` of
``follow_path`` selects one.  A control is built for one path (``control.start``) and
may keep state between increments (MGDCM's GSP); a new control is a class with a
``name`` and the methods of :class:`PathControl`, registered with
``@CONTROLS.register``.
"""

from __future__ import annotations

import numpy as np

from lasmp.registry import Registry

#: keywords of :func:`~lasmp.origami.mgdcm.follow_path` that a problem or a cycle may set for its paths
PATH_OPTIONS = ("initial_step", "control", "max_increments", "max_iterations", "max_cutbacks",
                "rtol_force", "rtol_displacement", "linear_solver")

#: the tangent solvers (:mod:`lasmp.origami.linear`), by name
SOLVERS = ("auto", "splu", "gmres")

#: name → path-control class
CONTROLS: Registry = Registry("control", order=("mgdcm", "load", "displacement"))


class PathControl:
    """Base of the path controls: the interface ``follow_path`` uses.

    Attributes
    ----------
    name : str
    ends_on_load_factor : bool
        The target is a load factor (so the shape-memory cycle's phases may use it).
    grows_past_initial_step : bool
        The step size may double past Δε0 while Newton converges fast and the load steps
        stay below Δε0/2 (MGDCM, whose GSP otherwise lets the steps vanish once the
        structure softens by orders of magnitude).
    lands_on_target : bool
        An increment that steps over the target is recomputed onto it by load control
        (controls that cannot stop on the target by themselves).
    """

    name = ""
    ends_on_load_factor = True
    grows_past_initial_step = False
    lands_on_target = False

    def __init__(self, model, control_dof=None):
        self.direction = 1.0

    def start(self, u, load_factor, target, initial_step):
        """Prepare for a path from (u (free DOFs), ε) towards ``target``."""
        self.direction = 1.0 if target >= self.position(u, load_factor) else -1.0
        self.step_size = abs(float(initial_step))

    def position(self, u, load_factor) -> float:
        """The controlled quantity: ε, or the controlled displacement (m)."""
        return load_factor

    def predictor(self, dup, dur, h, distance) -> float:
        """δε of an increment's first iteration (h: current step size, distance: to the target)."""
        raise NotImplementedError

    def corrector(self, dup1, dup, dur) -> float:
        """δε of a later iteration (dup1: the increment's first δu_p)."""
        raise NotImplementedError

    def accept(self, dup1) -> None:
        """Called after each converged increment with its first δu_p."""


@CONTROLS.register
class LoadControl(PathControl):
    """Load control: fixed steps in ε; cannot pass a load limit point."""

    name = "load"

    def predictor(self, dup, dur, h, distance):
        return self.direction * min(h, abs(distance))

    def corrector(self, dup1, dup, dur):
        return 0.0


@CONTROLS.register
class MGDCM(PathControl):
    """Modified generalised displacement control (Leon, Lopes, Paulino 2014; MERLIN2)."""

    name = "mgdcm"
    grows_past_initial_step = True
    lands_on_target = True

    def start(self, u, load_factor, target, initial_step):
        super().start(u, load_factor, target, initial_step)
        self.gsp_first = None  # δu_p¹·δu_p¹ of the first increment
        self.dup_prev = None

    def predictor(self, dup, dur, h, distance):
        cross = None if self.gsp_first is None else np.dot(self.dup_prev, dup)  # GSP = gsp_first / cross
        if not cross or not self.gsp_first:  # first increment, or no load (δu_p = 0): plain step
            return self.direction * h
        dlam = np.sign(cross) * self.direction * h * np.sqrt(self.gsp_first / abs(cross))
        return float(np.clip(dlam, -self.step_size, self.step_size))  # never coarser than Δε0

    def corrector(self, dup1, dup, dur):
        """δu orthogonal to the increment's first predictor."""
        denominator = np.dot(dup1, dup)
        return -np.dot(dup1, dur) / denominator if denominator != 0 else 0.0

    def accept(self, dup1):
        if self.gsp_first is None:
            self.gsp_first = float(np.dot(dup1, dup1))
        elif np.dot(self.dup_prev, dup1) < 0:
            self.direction = -self.direction  # a limit point was passed
        self.dup_prev = dup1


@CONTROLS.register
class DisplacementControl(PathControl):
    """Displacement control of one free DOF c (global index ``control_dof`` = 3·node + axis)."""

    name = "displacement"
    ends_on_load_factor = False

    def __init__(self, model, control_dof=None):
        super().__init__(model, control_dof)
        from lasmp.params.checks import check_count

        free = model.free
        # an integer (2.7 was truncated to 2, True taken as 1, [3] a TypeError), and a free DOF
        dof = None if control_dof is None else check_count("control_dof", control_dof, 0)
        if dof is None or dof not in set(free.tolist()):
            raise ValueError(
                f"control_dof {control_dof!r} must be a free DOF index (3·node + axis) for control='displacement'"
            )
        self.c = int(np.searchsorted(free, dof))

    def position(self, u, load_factor):
        return u[self.c]

    def predictor(self, dup, dur, h, distance):
        return (self.direction * min(h, abs(distance)) - dur[self.c]) / dup[self.c]

    def corrector(self, dup1, dup, dur):
        return -dur[self.c] / dup[self.c]


class Landing(PathControl):
    """One step of load control by exactly ``dlam`` (onto the target)."""

    name = "landing"

    def __init__(self, dlam):
        self.dlam = dlam

    def predictor(self, dup, dur, h, distance):
        return self.dlam

    def corrector(self, dup1, dup, dur):
        return 0.0


def check_path_options(**options) -> dict:
    """Check the values of path options (any of :data:`lasmp.origami.controls.PATH_OPTIONS`, as given).

    One check for :func:`lasmp.origami.mgdcm.follow_path` and for the problems that carry options (patterns, FOLD
    entries), so a study's bad option is refused when it is planned, not in its job.

    ``initial_step`` is > 0 and, for a control that follows the load factor (``mgdcm``, ``load``; the
    default ``mgdcm`` when ``control`` is not given), ≤ 1: Δε0; for ``displacement`` a displacement (m).
    ``rtol_force`` and ``rtol_displacement`` are relative tolerances in [1e-15, 0.1]
    (:func:`lasmp.params.checks.check_tolerance`).  ``follow_path``'s start ``load_factor0`` and ``target``
    (not options a problem carries) are checked here too: a load factor is one number of magnitude at most
    :data:`lasmp.params.origami.MAX_LOAD_FACTOR` (at 1e300 the load ε f overflowed); ``displacement``'s target
    is a displacement (m), at most :data:`lasmp.params.vocabulary.LENGTH_RANGE`'s largest length in magnitude.

    Returns
    -------
    dict
        The options as checked: counts as int (``"5"`` as 5), tolerances and ``initial_step`` as float.

    Raises
    ------
    ValueError
        Naming the option, its value and what is allowed.
    """
    from lasmp.params.checks import check_choice, check_count, check_number, check_tolerance
    from lasmp.params.origami import MAX_LOAD_FACTOR
    from lasmp.params.vocabulary import LENGTH_RANGE

    control = CONTROLS.check(options.get("control", "mgdcm"), "control")
    load_factor = {"lower": -MAX_LOAD_FACTOR, "upper": MAX_LOAD_FACTOR}
    if CONTROLS[control].ends_on_load_factor:  # Δε0, a load-factor step: (0, 1], as the patterns always had it
        step, target = {"upper": 1.0}, load_factor
    else:  # the controlled displacement's step and target (m)
        step, target = {"unit": "m"}, {"lower": -LENGTH_RANGE[1], "upper": LENGTH_RANGE[1], "unit": "m"}
    checks = {
        "control": lambda v: v,  # (checked above)
        "initial_step": lambda v: check_number("initial_step", v, lower=0.0, lower_inclusive=False, **step),
        "max_increments": lambda v: check_count("max_increments", v, 1),
        "max_iterations": lambda v: check_count("max_iterations", v, 1),
        "max_cutbacks": lambda v: check_count("max_cutbacks", v, 0),
        # one number in [1e-15, 0.1], as every solver's rtol: at 1 a cycle "converged" 4 % off its path
        "rtol_force": lambda v: check_tolerance("rtol_force", v),
        "rtol_displacement": lambda v: check_tolerance("rtol_displacement", v),
        "linear_solver": lambda v: check_choice("linear_solver", v, SOLVERS),
        "load_factor0": lambda v: check_number("load_factor0", v, **load_factor),
        "target": lambda v: check_number("target", v, **target),
    }
    return {name: checks[name](value) for name, value in options.items()}
