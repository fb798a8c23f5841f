"""The LASMP shape-memory cycle of an origami (thesis §3.5).

1. Load: follow the path ε: 0 → 1 (MGDCM).
2. Irradiate: the light-reactive element families — the scene's ``light_reactive``
   option, read as data (:func:`light_reactive_families`: ``folds`` → the family
   ``"folds"``) — each get a second network, a new family composed from the old one
   and its :class:`~lasmp.origami.families.SecondNetwork` (modulus K*, the angles θ*
   at ε = 1), and the model is rebuilt with them
   (:meth:`~lasmp.origami.assembly.Model.with_families`).  Every light-reactive fold
   gets K̄ = KF + K* and
   θ̄ = (KF θ0 + K* θ*)/(KF + K*), θ* its angle at ε = 1 (3.22), in the same
   enhanced-linear law (3.23–3.24).  For a fold inside [θ1, θ2] the moment is
   unchanged, M(θ*) = L KF (θ* − θ0); for a fold outside it is not (the tangent
   zone of the law is not linear in K), so the irradiated structure starts out of
   balance: equilibrium is restored at ε = 1 by Newton's method and the removed
   out-of-balance force is reported.
3. Unload: follow the path ε: 1 → 0.  The final shape is the temporary shape.
"""

from __future__ import annotations

import json
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np
import xarray as xr

from lasmp.origami.controls import CONTROLS
from lasmp.origami.families import SecondNetwork
from lasmp.origami.hinges import irradiated_fold_law  # noqa: F401  (its home before the families)
from lasmp.origami.mgdcm import OK, PATH_OPTIONS, STATUS_MESSAGES, check_tangent, equilibrate, follow_path
from lasmp.origami.problem import OrigamiProblem
from lasmp.origami.structure import check_supports
from lasmp.params.checks import check_choice, check_range, suggest
from lasmp.scene import NOT_SUPPORTED, OPTIONS, Scene

#: phase codes of the history's ``phase`` variable
PHASES = ("loading", "unloading")



@dataclass
class CycleResult:
    """Outcome of :func:`shape_memory_cycle`.

    Attributes
    ----------
    nodes_loaded : ndarray, shape (n_nodes, 3)
        Coordinates at ε = 1 before irradiation (m); NaN if loading failed.
    nodes_temporary : ndarray, shape (n_nodes, 3)
        Coordinates after unloading — the temporary shape (m); NaN if the cycle
        failed before.
    history : xarray.Dataset
        Converged increments of both phases over dimension ``step``:
        ``load_factor``, ``phase`` (0 loading, 1 unloading; the unloading phase
        starts with the irradiated, re-equilibrated state at ε = 1),
        ``displacement`` (step, node, xyz), ``fold_angle`` (step, fold),
        ``response`` (the pattern's measure), ``iterations``; over ``fold``:
        ``fold_angle_irradiated`` and ``fold_outside_linear_zone``.  Attrs:
        pattern, status, message, KF, Kstar, the removed residual, parameters.
    status : int
        0 = ok; otherwise the failing phase's :data:`lasmp.origami.mgdcm`
        status code (1 no convergence, 2 singular tangent, 3 max increments,
        4 non-finite).
    message : str
        What happened; on failure which phase and increment and what failed.
    failed_phase : str or None
        "loading", "irradiation" (re-equilibration) or "unloading".
    failed_increment : int or None
        Increment of the failed phase (1-based).
    folds_outside : ndarray of int
        Folds whose angle θ* at irradiation lies outside [θ1, θ2].
    irradiation_residual : float
        ‖R‖ (N) of the irradiated structure at the loaded state, removed by
        re-equilibration (0 up to round-off when no fold is outside).
    fold_angle_irradiated : ndarray, shape (n_folds,)
        θ* (rad).
    n_increments, n_iterations : int
        Converged increments and Newton iterations of both phases (the
        re-equilibration's iterations included).
    light_reactive : tuple of str
        The element families that received a second network (``("folds",)``).
    scene : lasmp.scene.Scene
        The validated scene of the cycle.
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

    @property
    def ok(self) -> bool:
        return self.status == OK


#: scene value of ``light_reactive`` → the element families (names) that get a second network
LIGHT_REACTIVE = {"folds": ("folds",), "bars": ("bars",), "bending": ("bends",)}


def light_reactive_families(scene) -> tuple[Scene, tuple[str, ...]]:
    """The validated scene and the element families it makes light-reactive.

    ``scene``: a :class:`~lasmp.scene.Scene`, a mapping of options, a scene name or
    None (the default scene); validated by :meth:`Scene.coerce`, so an unknown or
    misspelt option is an error.  Values of ``light_reactive`` that the scene
    vocabulary knows but origami does not implement yet (``bars``, ``bending``) are
    refused.
    """
    if isinstance(scene, Mapping) and not isinstance(scene, Scene) and "light_reactive" in scene:
        value = scene["light_reactive"]  # the option's own wording, before the scene's
        check_choice("light_reactive", value, OPTIONS["light_reactive"])
        if value in NOT_SUPPORTED["light_reactive"]:
            supported = [v for v in OPTIONS["light_reactive"] if v not in NOT_SUPPORTED["light_reactive"]]
            raise ValueError(f"light_reactive {value!r} is not supported yet; supported: "
                             f"{', '.join(repr(v) for v in supported)}")
    scene = Scene() if scene is None else Scene.coerce(scene)
    return scene, LIGHT_REACTIVE[scene["light_reactive"]]


def shape_memory_cycle(problem: OrigamiProblem, *, Kstar=None, scene=None, **path_options) -> CycleResult:
    """Load, irradiate and unload an origami; return its temporary shape and path.

    Parameters
    ----------
    problem : OrigamiProblem
        From :mod:`lasmp.origami.patterns` or built by hand.
    Kstar : float, optional
        K* of the light-made network (N); None = ``problem.Kstar`` (Table 4.1).
    scene : lasmp.scene.Scene, mapping or str, optional
        Validated with :meth:`lasmp.scene.Scene.coerce` (None: the default scene); its
        ``light_reactive`` option selects the element families that get a second
        network ("folds", the default; "bars" and "bending" are not supported yet).
    **path_options
        Override ``problem.solver_options`` for both phases: ``initial_step``,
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
        For unknown options or scene options, supports that leave a rigid-body mode,
        or a singular initial stiffness (naming the free DOFs).
    """
    for key in path_options:
        if key not in PATH_OPTIONS:
            raise ValueError(f"unknown option {key!r}{suggest(key, PATH_OPTIONS)}; allowed: {', '.join(PATH_OPTIONS)}")
    scene, reactive = light_reactive_families(scene)
    Kstar = problem.Kstar if Kstar is None else float(check_range("Kstar", Kstar, lower=0.0, unit="N"))
    options = {**problem.solver_options, **path_options}
    # the cycle's phases end on load factors, so only the load-driven controls apply
    check_choice("control", options.get("control", "mgdcm"), CONTROLS.select(lambda c: c.ends_on_load_factor))
    s = problem.structure
    check_supports(s)
    model = problem.model()
    check_tangent(model)

    loading = follow_path(model, None, 0.0, target=1.0, **options)
    paths = [loading]
    folds_outside = np.zeros(0, dtype=np.int64)
    residual = np.nan
    theta_star = np.full(s.n_folds, np.nan)
    failed_phase = failed_increment = None
    eq_iterations = 0
    status, message = loading.status, ""
    nan_nodes = np.full_like(s.nodes, np.nan)
    nodes_loaded = nodes_temporary = nan_nodes
    if loading.ok:
        u_star = loading.u[-1]
        nodes_loaded = model.coordinates(u_star)
        angles_star = loading.angles[-1]
        theta_star = angles_star[: s.n_folds]
        outside = (theta_star < s.theta1[: s.n_folds]) | (theta_star > s.theta2[: s.n_folds])
        folds_outside = np.flatnonzero(outside)
        present = {f.name for f in model.families}  # a pattern without folds has no "folds" family
        irradiated = model.with_families({
            name: model.family(name).with_second_network(_second_network(model, name, Kstar, nodes_loaded, angles_star))
            for name in reactive if name in present
        })
        eq = equilibrate(
            irradiated, u_star, 1.0, reference_angles=angles_star,
            rtol_force=options.get("rtol_force", 1e-9), rtol_displacement=options.get("rtol_displacement", 1e-9),
        )
        residual, eq_iterations = eq.initial_residual, eq.iterations
        if not eq.ok:
            status, failed_phase = eq.status, "irradiation"
            message = f"re-equilibration after irradiation failed: {STATUS_MESSAGES[eq.status]}"
        else:
            unloading = follow_path(irradiated, eq.u, 1.0, target=0.0, reference_angles=eq.angles, **options)
            paths.append(unloading)
            status = unloading.status
            if unloading.ok:
                nodes_temporary = irradiated.coordinates(unloading.u[-1])
                message = "cycle complete"
            else:
                failed_phase, failed_increment = "unloading", unloading.failed_increment
                message = f"unloading: {unloading.message}"
    else:
        failed_phase, failed_increment = "loading", loading.failed_increment
        message = f"loading: {loading.message}"
    if len(folds_outside):
        message += (f"; {len(folds_outside)} fold(s) outside [θ1, θ2] when irradiated (first: "
                    f"{folds_outside[:5].tolist()}), equilibrium restored removing ‖R‖ = {residual:.3e} N")

    history = _history(problem, paths, Kstar, status, message, theta_star, folds_outside, residual)
    return CycleResult(
        nodes_loaded=nodes_loaded,
        nodes_temporary=nodes_temporary,
        history=history,
        status=int(status),
        message=message,
        failed_phase=failed_phase,
        failed_increment=failed_increment,
        folds_outside=folds_outside,
        irradiation_residual=float(residual),
        fold_angle_irradiated=theta_star,
        n_increments=int(sum(len(p.load_factor) - 1 for p in paths)),
        n_iterations=int(sum(p.iterations.sum() for p in paths) + eq_iterations),
        light_reactive=reactive,
        scene=scene,
    )


def _second_network(model, name, Kstar, x_star, angles_star) -> SecondNetwork:
    """The light-made network of family ``name`` at the loaded state: modulus K* and the
    family's measure there (the converged angles θ* for hinges, lengths for bars)."""
    family = model.family(name)
    memory = (angles_star[model.angle_slice(name)] if family.has_angles
              else family.measure(x_star[family.connectivity]))
    return SecondNetwork(np.full(len(memory), float(Kstar)), memory)


def _history(problem, paths, Kstar, status, message, theta_star, folds_outside, residual) -> xr.Dataset:
    s = problem.structure
    u = np.concatenate([p.u for p in paths]).reshape(-1, s.n_nodes, 3)
    lam = np.concatenate([p.load_factor for p in paths])
    folds = np.concatenate([p.angles[:, : s.n_folds] for p in paths])
    phase = np.concatenate([np.full(len(p.load_factor), k, dtype=np.int8) for k, p in enumerate(paths)])
    its = np.concatenate([p.iterations for p in paths])
    resp = problem.response
    response = np.array([resp(s.nodes + ui, th) for ui, th in zip(u, folds)])
    ds = xr.Dataset(
        {
            "load_factor": ("step", lam, {"units": "1", "long_name": "load factor ε"}),
            "phase": ("step", phase, {"long_name": "phase of the shape-memory cycle",
                                      "flag_values": [0, 1], "flag_meanings": " ".join(PHASES)}),
            "displacement": (("step", "node", "xyz"), u, {"units": "m", "long_name": "node displacement"}),
            "fold_angle": (("step", "fold"), folds,
                           {"units": "rad", "long_name": "fold dihedral angle (π = flat)"}),
            "response": ("step", response, {"units": resp.units, "long_name": resp.long_name,
                                            "response_name": resp.name}),
            "iterations": ("step", its, {"units": "1", "long_name": "Newton iterations of the increment"}),
            "fold_angle_irradiated": ("fold", theta_star,
                                      {"units": "rad", "long_name": "fold angle theta* when irradiated"}),
            "fold_outside_linear_zone": ("fold", np.isin(np.arange(s.n_folds), folds_outside).astype(np.int8),
                                         {"long_name": "fold outside [theta1, theta2] when irradiated",
                                          "flag_values": [0, 1], "flag_meanings": "inside outside"}),
        },
        coords={"step": np.arange(lam.size), "node": np.arange(s.n_nodes), "xyz": ["x", "y", "z"],
                "fold": np.arange(s.n_folds)},
        attrs={"pattern": problem.name, "status": int(status), "message": message, "KF": problem.KF,
               "Kstar": Kstar, "irradiation_residual_N": float(residual),
               "parameters": json.dumps({k: float(v) if np.ndim(v) == 0 else np.asarray(v).tolist()
                                         for k, v in problem.parameters.items()}, sort_keys=True)},
    )
    return ds
