"""The LASMP shape-memory cycle of an origami (thesis §3.5), programmed by the light.

1. Load: follow the path ε: 0 → ε_1 (MGDCM); ε_1 = 1 for the thesis's cycle.
2. Irradiate: the light-reactive element families — the scene's ``light_reactive``
   option (:func:`light_reactive_families`: ``folds``, ``bars``, ``bending`` or a list
   of them) — each get a second network, a new family composed from the old one and its
   :class:`~lasmp.origami.families.SecondNetwork` (its modulus and the family's measure
   now: θ* for hinges, L* for bars), and the model is rebuilt with them
   (:meth:`~lasmp.origami.assembly.Model.with_families`).  The moduli come from
   ``Kstar=`` given directly (the thesis: K* for every fold; μ2 = μ K*/KF for bars,
   KB K*/KF for bends) or from the light's dose (``light=``,
   :mod:`lasmp.origami.irradiation`).  A light-reactive fold gets K̄ = KF + K* and
   θ̄ = (KF θ0 + K* θ*)/K̄ (3.22) in the same enhanced-linear law (3.23–3.24).  For a
   fold inside [θ1, θ2] the moment is unchanged, M(θ*) = L KF (θ* − θ0); for a fold
   outside it is not (the law equals two enhanced-linear springs, and the second is not
   moment-free at its own θ* in a tangent zone), so the irradiated structure starts out
   of balance: equilibrium is restored at ε_1 by Newton's method and the removed
   out-of-balance force is reported.  A new bar network is stress-free at L*.
3. Sequential irradiation (``stages=``): load (or unload) to ε_2, irradiate stage 2's
   group, … — one :class:`~lasmp.origami.irradiation.Stage` each; one stage at ε = 1 is
   the thesis's cycle, computed exactly as before.
4. Unload: follow the path to ε = 0.  The final shape is the temporary shape.
5. Recovery (``recovery=``): the cleaving light reduces every network's α
   (:meth:`~lasmp.origami.irradiation.Programme.cleaved`); the structure is followed
   through equilibria at ε = 0 as the networks fade, back towards its original shape.

Along the way every state is checked for panels passing through each other
(:mod:`lasmp.origami.intersections`): the history's ``intersecting_pairs`` and the
result's ``first_intersection_step``.  The history is built in
:mod:`lasmp.origami.history`.
"""

from __future__ import annotations

import contextlib
import logging
from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np
import xarray as xr

from lasmp.origami.controls import CONTROLS
from lasmp.origami.families import SecondNetwork
from lasmp.origami.hinges import angle_limits, irradiated_fold_law  # noqa: F401  (irradiated_fold_law: its home before)
from lasmp.origami.irradiation import REACTIVE_FAMILIES, programme
from lasmp.origami.mgdcm import (
    OK, PATH_OPTIONS, STATUS_MESSAGES, check_loaded, check_path_options, check_tangent, equilibrate, follow_path,
)
from lasmp.origami.problem import OrigamiProblem
from lasmp.origami.structure import check_supports
from lasmp.params.checks import check_choice, check_flag, suggest
from lasmp.scene import OPTIONS, Scene, as_values

#: the phases of a cycle as they start (INFO); the increments of each path log in lasmp.origami.mgdcm
log = logging.getLogger(__name__)

#: scene value of ``light_reactive`` → the element families (names) that get a second network
LIGHT_REACTIVE = {name: (family,) for name, family in REACTIVE_FAMILIES.items()}

#: inside :func:`shared_loading`: the shared first loading paths (:class:`_Shared`) by (problem, target, path
#: options); None outside
_SHARED_LOADING: dict | None = None


@dataclass
class _Shared:
    """A first loading path shared inside :func:`shared_loading`, with what is computed from it once."""

    problem: object  # kept alive, so that the id in the key stays this problem's
    path: object
    intersections: np.ndarray | None = None  # its panel-intersection counts, once computed (:func:`along_path`)


@contextlib.contextmanager
def shared_loading():
    """Within this context, cycles of the same problem share their first loading path.

    A cycle's first phase loads the original structure from its stress-free state to the first
    stage's load factor: ``follow_path(problem.model(), None, 0, target=ε_1, **options)``, which
    depends on the problem, ε_1 and the path options only — not on K*, the light, later stages,
    the recovery or the scene (the scene picks the light-reactive families, which only change the
    model at irradiation).  Cycles that differ only in those (a study's job sweeping T or K*) solve
    it once: the later ones take the earlier one's path, the same object, computed by the same call
    as alone (so their results are bit for bit the same; tests/origami/test_shared_loading.py).  Cycles
    match by the problem *object* (a study's problems are cached and never changed; a problem
    must not be changed inside the context) and by equal ε_1 and options.  The panel-intersection
    counts along a shared path (:func:`along_path`) are computed once too: a state's count
    depends on that state alone.  Outside the context nothing is kept; on leaving it, what it
    kept is dropped.
    """
    global _SHARED_LOADING
    outer, _SHARED_LOADING = _SHARED_LOADING, {}
    try:
        yield
    finally:
        _SHARED_LOADING = outer


@dataclass
class CycleResult:
    """Outcome of :func:`shape_memory_cycle`.

    Attributes
    ----------
    nodes_loaded : ndarray, shape (n_nodes, 3)
        Coordinates at the last stage's load factor before its irradiation (ε = 1 for the
        thesis's cycle) (m); NaN if loading failed.
    nodes_temporary : ndarray, shape (n_nodes, 3)
        Coordinates after unloading — the temporary shape (m); NaN if the cycle
        failed before.
    nodes_recovered : ndarray, shape (n_nodes, 3)
        Coordinates after the recovery (m); the temporary shape without one, NaN if it failed.
    history : xarray.Dataset
        Converged states of every phase over dimension ``step`` (:mod:`lasmp.origami.history`):
        ``load_factor``, ``phase`` (0 loading, 1 unloading, 2 recovery, 3 loading between
        irradiation stages; a phase after an irradiation starts with the irradiated,
        re-equilibrated state), ``stage``, ``displacement``, ``fold_angle``, ``response``,
        ``iterations``, ``intersecting_pairs``; over ``fold``: ``fold_angle_irradiated``,
        ``fold_outside_linear_zone`` and ``fold_Kstar``.  Attrs: pattern, status, message,
        KF, Kstar, the removed residual, fixity, recovery, parameters.
    status : int
        0 = ok; otherwise the failing phase's :data:`lasmp.origami.mgdcm` status code
        (1 no convergence, 2 singular tangent, 3 max increments, 4 non-finite).
    message : str
        What happened; on failure which phase and increment and what failed.
    failed_phase : str or None
        "loading", "irradiation" (re-equilibration), "unloading" or "recovery".
    failed_increment : int or None
        Increment of the failed phase (1-based).
    folds_outside : ndarray of int
        Folds whose angle θ* at an irradiation lies outside [θ1, θ2].
    irradiation_residual : float
        ‖R‖ (N) of the irradiated structure, removed by re-equilibration (the largest over
        the stages; 0 up to round-off when no fold is outside).
    fold_angle_irradiated : ndarray, shape (n_folds,)
        θ* (rad) at the last stage.
    n_increments, n_iterations : int
        Converged increments and Newton iterations of all phases (re-equilibrations
        included).
    light_reactive : tuple of str
        The element families that received a second network (``("folds",)``).
    scene : lasmp.scene.Scene
        The validated scene of the cycle.
    Kstar : ndarray, shape (n_folds,)
        The light-made modulus K* (N) of each fold, summed over the stages (0 for a fold
        that is not light-reactive or never lit).
    networks : dict
        Family name → one :class:`SecondNetwork` (moduli, memory) per stage.
    light_used : dict
        The light's and the cleaving light's parameters the cycle read, defaults filled in, NaN
        where not read (:meth:`lasmp.origami.irradiation.Programme.used`; SI units as
        :class:`lasmp.origami.lighting.Light` and ``Recovery``).
    first_intersection_step : int or None
        First step of the history with panels passing through each other, None if none.
    fixity, recovery : float
        (r_temp − r_orig)/(r_loaded − r_orig) and (r_temp − r_rec)/(r_temp − r_orig) on the
        pattern's response r (NaN where not reached; recovery 0 without a recovery).
    """

    nodes_loaded: np.ndarray
    nodes_temporary: np.ndarray
    history: xr.Dataset
    status: int
    message: str
    failed_phase: str | None
    failed_increment: int | None
    folds_outside: np.ndarray
    irradiation_residual: float
    fold_angle_irradiated: np.ndarray
    n_increments: int
    n_iterations: int
    light_reactive: tuple = ("folds",)
    scene: Scene | None = None
    nodes_recovered: np.ndarray | None = None
    Kstar: np.ndarray | None = None
    networks: dict = field(default_factory=dict)
    light_used: dict = field(default_factory=dict)
    first_intersection_step: int | None = None
    fixity: float = np.nan
    recovery: float = np.nan

    @property
    def ok(self) -> bool:
        return self.status == OK


def light_reactive_families(scene) -> tuple[Scene, tuple[str, ...]]:
    """The validated scene and the element families it makes light-reactive.

    ``scene``: a :class:`~lasmp.scene.Scene`, a mapping of options, a scene name or
    None (the default scene); validated by :meth:`Scene.coerce`, so an unknown or
    misspelt option is an error.  ``light_reactive`` is one family or a list of them.
    """
    if isinstance(scene, Mapping) and not isinstance(scene, Scene) and "light_reactive" in scene:
        value = scene["light_reactive"]  # the option's own wording, before the scene's
        for v in ([value] if isinstance(value, str) else list(value) if isinstance(value, (list, tuple)) else [value]):
            check_choice("light_reactive", v, OPTIONS["light_reactive"])
    scene = Scene() if scene is None else Scene.coerce(scene)
    return scene, tuple(REACTIVE_FAMILIES[v] for v in as_values("light_reactive", scene["light_reactive"]))


def _check_options(path_options):
    for key in path_options:
        if key not in PATH_OPTIONS:
            raise ValueError(f"unknown option {key!r}{suggest(key, PATH_OPTIONS)}; allowed: {', '.join(PATH_OPTIONS)}")


def check_problem(problem) -> OrigamiProblem:
    """``problem`` if it is an :class:`OrigamiProblem`; a ValueError saying how to make one otherwise.

    A pattern's name is not a problem (``shape_memory_cycle("bird")`` was an AttributeError): the
    pattern function makes one, with its geometry, load and materials as keywords.
    """
    if isinstance(problem, OrigamiProblem):
        return problem
    from lasmp.origami.patterns import PATTERNS

    names = ", ".join(repr(n) for n in PATTERNS)
    hint = (f"patterns.{problem}()" if isinstance(problem, str) and problem in PATTERNS
            else "a pattern's problem such as patterns.bird()")
    raise ValueError(f"problem = {problem!r:.200} is not an OrigamiProblem: pass {hint} (lasmp.origami.patterns; "
                     f"registered patterns: {names}), fold.read(...).problem(...) or PatternBuilder(...).problem(...)")


def _prepare(problem, Kstar, light, stages, recovery, scene, path_options):
    """What a cycle needs before it solves, every argument checked: (scene, reactive, options, model, programme)."""
    check_problem(problem)
    _check_options(path_options)
    check_path_options(**path_options)
    scene, reactive = light_reactive_families(scene)
    if Kstar is not None and light is not None:
        raise ValueError("give either Kstar= (the network's modulus directly) or light= (made by the light), not both")
    options = {**problem.solver_options, **path_options}
    # the cycle's phases end on load factors, so only the load-driven controls apply
    check_choice("control", options.get("control", "mgdcm"), CONTROLS.select(lambda c: c.ends_on_load_factor))
    check_supports(problem.structure)
    model = problem.model()
    check_loaded(model)
    present = {f.name: f for f in model.families}  # a pattern without folds has no "folds" family
    names = [n for n, fam in REACTIVE_FAMILIES.items() if fam in reactive and fam in present]
    prog = programme(problem, present, names, scene, Kstar=problem.Kstar if Kstar is None and light is None else Kstar,
                     light=light, stages=stages, recovery=recovery)
    return scene, reactive, options, model, prog


def check_cycle(problem: OrigamiProblem, *, Kstar=None, light=None, stages=None, recovery=None, scene=None,
                **path_options) -> None:
    """Check the arguments of :func:`shape_memory_cycle` without solving anything.

    Raises the ValueError ``shape_memory_cycle`` would raise for them (options, scene, light,
    stages with their masks, recovery, supports) — so a study refuses them when it is planned,
    not when its job runs.
    """
    _prepare(problem, Kstar, light, stages, recovery, scene, path_options)


def shape_memory_cycle(problem: OrigamiProblem, *, Kstar=None, light=None, stages=None, recovery=None, scene=None,
                       check_intersections: bool = True, **path_options) -> CycleResult:
    """Load, irradiate and unload an origami; return its temporary shape and path.

    Parameters
    ----------
    problem : OrigamiProblem
        From :mod:`lasmp.origami.patterns` (``patterns.bird()``; a pattern's name is not a
        problem), a FOLD file (``fold.read(...).problem(...)``) or built by hand.
    Kstar : float, optional
        K* of the light-made network given directly (N): the saturated, uniform case.
        None and no ``light``: ``problem.Kstar`` (Table 4.1).
    light : lasmp.origami.irradiation.Light or mapping, optional
        The light that makes the networks (``I0``, ``T``, ``A``, ``sigma0``, ``t_hinge``,
        ``K2``, ``mask``); the scene's ``photochemistry`` and ``attenuation`` apply.  Not
        with ``Kstar``.
    stages : sequence of Stage or mapping, optional
        Sequential irradiation: each ``{load_factor, T, mask, I0}``; default one stage at
        ε = 1 with the light's time and mask.
    recovery : float, mapping or Recovery, optional
        The cleaving light after unloading: T_recovery (s), or ``{T_recovery, I_recovery,
        B, steps}``; default none.
    scene : lasmp.scene.Scene, mapping or str, optional
        Validated with :meth:`lasmp.scene.Scene.coerce` (None: the default scene); its
        ``light_reactive`` option selects the element families that get a second network
        ("folds", the default, "bars", "bending" or a list).
    check_intersections : bool
        Count panels passing through each other at every state (:mod:`lasmp.origami.intersections`);
        True or False.
    **path_options
        Override ``problem.solver_options`` for every path: ``initial_step``,
        ``control`` ("mgdcm" or "load"), ``max_increments``, ``max_iterations``,
        ``max_cutbacks``, ``rtol_force``, ``rtol_displacement``.

    Returns
    -------
    CycleResult
        Non-convergence is reported in ``status``/``message`` with the history up
        to the last converged increment; no exception.

    Raises
    ------
    ValueError
        For a problem that is not an :class:`OrigamiProblem` (a pattern's name), unknown
        options or scene options, a ``check_intersections`` that is not a bool, bad light,
        stage, mask or recovery input (naming it, its value and what is allowed), supports
        that leave a rigid-body mode, or a singular initial stiffness (naming the free DOFs).
    """
    scene, reactive, options, model, prog = _prepare(problem, Kstar, light, stages, recovery, scene, path_options)
    check_intersections = check_flag("check_intersections", check_intersections)  # ("no" was True)
    check_tangent(model)
    run = _Run(problem, model, prog, options)
    run.irradiate_and_unload()
    if run.status == OK and prog.values["T_recovery"] > 0:
        run.recover()
    from lasmp.origami.history import finish

    return finish(run, scene, reactive, check_intersections)


class _Run:
    """The phases of one cycle and what they leave: paths, states, networks, status."""

    def __init__(self, problem, model, prog, options):
        self.problem, self.model, self.prog, self.options = problem, model, prog, options
        self.s = problem.structure
        self.paths, self.phases, self.stage_index = [], [], []  # one PathResult (or recovery) each
        self.networks = {name: [] for name in prog.first_moduli}
        self.extents = {name: [] for name in prog.first_moduli}
        self.base = {name: model.family(name) for name in prog.first_moduli}
        self.status, self.message, self.failed_phase, self.failed_increment = OK, "", None, None
        self.residuals, self.eq_iterations = [], 0
        self.folds_outside = np.zeros(0, dtype=np.int64)
        self.theta_star = np.full(self.s.n_folds, np.nan)
        nan = np.full_like(self.s.nodes, np.nan)
        self.nodes_loaded = self.nodes_temporary = self.nodes_recovered = nan
        self.loaded_step = None  # history step of the last loaded state before its irradiation
        self.current = model

    def _rtol(self):
        return {"rtol_force": self.options.get("rtol_force", 1e-9),
                "rtol_displacement": self.options.get("rtol_displacement", 1e-9)}

    def _fail(self, status, phase, message, increment=None):
        self.status, self.failed_phase, self.message, self.failed_increment = status, phase, message, increment

    def _add(self, path, phase, stage):
        self.paths.append(path)
        self.phases.append(phase)
        self.stage_index.append(stage)

    def irradiate_and_unload(self):
        u, eps, ref = None, 0.0, None
        outside = np.zeros(self.s.n_folds, dtype=bool)
        for j, stage in enumerate(self.prog.stages):
            log.info("stage %d of %d: loading to ε = %g", j + 1, len(self.prog.stages), stage.load_factor)
            if j == 0:
                path = self._first_loading(stage.load_factor)
            else:
                path = follow_path(self.current, u, eps, target=stage.load_factor, reference_angles=ref, **self.options)
            self._add(path, 0 if j == 0 else 3, j)
            if not path.ok:
                what = "loading" if j == 0 else f"loading to stage {j}"
                return self._fail(path.status, "loading", f"{what}: {path.message}", path.failed_increment)
            u_star, angles_star = path.u[-1], path.angles[-1]
            x_star = self.current.coordinates(u_star)
            self.nodes_loaded, self.loaded_step = x_star, sum(len(p.load_factor) for p in self.paths) - 1
            self.theta_star = angles_star[: self.s.n_folds]
            lower, upper = angle_limits(self.s.theta1[: self.s.n_folds], self.s.theta2[: self.s.n_folds])
            outside |= (self.theta_star < lower) | (self.theta_star > upper)
            self.current = self.current.with_families(self._networks(j, x_star, angles_star))
            eq = equilibrate(self.current, u_star, stage.load_factor, reference_angles=angles_star, **self._rtol())
            self.residuals.append(eq.initial_residual)
            self.eq_iterations += eq.iterations
            self.folds_outside = np.flatnonzero(outside)
            if not eq.ok:
                return self._fail(eq.status, "irradiation",
                                  f"re-equilibration after irradiation failed: {STATUS_MESSAGES[eq.status]}")
            log.info("stage %d irradiated: re-equilibrated in %d iterations", j + 1, eq.iterations)
            u, eps, ref = eq.u, stage.load_factor, eq.angles
        log.info("unloading from ε = %g", eps)
        unloading = follow_path(self.current, u, eps, target=0.0, reference_angles=ref, **self.options)
        self._add(unloading, 1, len(self.prog.stages))
        if not unloading.ok:
            return self._fail(unloading.status, "unloading", f"unloading: {unloading.message}",
                              unloading.failed_increment)
        self.nodes_temporary = self.nodes_recovered = self.current.coordinates(unloading.u[-1])
        self.message = "cycle complete"

    def _first_loading(self, target):
        """The path from the stress-free state to ``target``; inside :func:`shared_loading` the one
        an earlier cycle of the same problem, target and options followed, if any."""
        key = (id(self.problem), float(target), tuple(sorted(self.options.items())))
        shared = _SHARED_LOADING is not None
        if shared:
            try:
                hash(key)
            except TypeError:  # an option's value that cannot be a key (a list): not shared
                shared = False
        if shared and key in _SHARED_LOADING:
            log.info("the loading path of an earlier cycle of this problem, shared "
                     "(lasmp.origami.cycle.shared_loading)")
            return _SHARED_LOADING[key].path
        path = follow_path(self.current, None, 0.0, target=target, reference_angles=None, **self.options)
        if shared:
            _SHARED_LOADING[key] = _Shared(self.problem, path)
        return path

    def _networks(self, j, x, angles):
        """The families irradiated at stage ``j`` in the state (x, angles): one more network each."""
        out = {}
        for name, extent in self.prog.stage(j).items():
            moduli = self.prog.moduli(name, extent)
            if j > 0 and not np.any(moduli):
                continue  # nothing of this family lit in this stage
            family = self.current.family(name)
            memory = angles[self.current.angle_slice(name)] if family.has_angles else family.measure(x[family.connectivity])
            self.networks[name].append(SecondNetwork(moduli, memory))
            self.extents[name].append(extent)
            out[name] = family.with_second_network(self.networks[name][-1])
        return out

    def _cleaved_model(self, time):
        """The model after ``time`` (s) of the cleaving light: every network with its faded modulus."""
        families = {}
        for name, nets in self.networks.items():
            family = self.base[name]
            for net, extent in zip(nets, self.extents[name]):
                family = family.with_second_network(SecondNetwork(self.prog.moduli(name, self.prog.cleaved(extent, time)),
                                                                  net.memory))
            families[name] = family
        return self.model.with_families(families)

    def recover(self):
        """Equilibria at ε = 0 while the cleaving light fades the networks (equal steps of the
        remaining fraction φ = e^{−B I_r t} at the lit face; a failed step is halved)."""
        v = self.prog.values
        rate = v["B"] * v["I_recovery"]
        last = self.paths[-1]
        u, ref = last.u[-1], last.angles[-1]
        end = np.exp(-rate * v["T_recovery"]) if rate > 0 else 1.0
        states, phi, step, cutbacks = [], 1.0, (1.0 - end) / v["steps"], 0
        max_cutbacks = self.options.get("max_cutbacks", 10)
        while phi > end and step > 0:
            target = max(end, phi - step)
            time = v["T_recovery"] if target <= end else -np.log(target) / rate
            eq = equilibrate(self._cleaved_model(time), u, 0.0, reference_angles=ref, **self._rtol())
            self.eq_iterations += eq.iterations
            if not eq.ok:
                cutbacks += 1
                if cutbacks > max_cutbacks:
                    self._fail(eq.status, "recovery", f"recovery: equilibrium at t = {time:.6g} s failed "
                               f"({STATUS_MESSAGES[eq.status]}, {max_cutbacks} step halvings tried)", len(states) + 1)
                    break
                step *= 0.5
                continue
            u, ref, phi = eq.u, eq.angles, target
            log.info("recovery at t = %.6g s: network fraction left %.4g, %d iterations", time, target, eq.iterations)
            states.append((eq.u, eq.angles, eq.iterations))
        if states:
            from lasmp.origami.mgdcm import PathResult

            self._add(PathResult(np.array([s[0] for s in states]), np.zeros(len(states)),
                                 np.array([s[1] for s in states]), np.array([s[2] for s in states], dtype=np.int64),
                                 OK, "recovered"), 2, len(self.prog.stages))
        if self.status == OK:
            self.nodes_recovered = self.model.coordinates(u)
            self.message += "; recovered"
        else:
            self.nodes_recovered = np.full_like(self.s.nodes, np.nan)


def along_path(path, count):
    """``count(path)``: what :func:`lasmp.origami.history.finish` computes at each state of a path (the
    intersection counts); for a loading path shared inside :func:`shared_loading`, computed once."""
    entry = next((e for e in (_SHARED_LOADING or {}).values() if e.path is path), None)
    if entry is None:
        return count(path)
    if entry.intersections is None:
        entry.intersections = count(path)
    return entry.intersections
