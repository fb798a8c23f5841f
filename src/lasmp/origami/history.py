"""The history of a shape-memory cycle as a Dataset, its intersections and its shape ratios.

:func:`finish` turns the phases of a cycle (:mod:`lasmp.origami.cycle`) into the
:class:`~lasmp.origami.cycle.CycleResult`: the history over ``step`` (every converged state
of every phase), the panel pairs passing through each other at each state
(:mod:`lasmp.origami.intersections`) and the fixity and recovery ratios on the pattern's
response r:

    fixity   = (r_temp − r_orig)/(r_loaded − r_orig),
    recovery = (r_temp − r_rec)/(r_temp − r_orig),

r_orig the original shape's, r_loaded the loaded shape's at the (last) irradiation, r_temp
the temporary shape's and r_rec the recovered one's (r_temp without a recovery); :mod:`lasmp.ratios`.
"""

from __future__ import annotations

import json

import numpy as np
import xarray as xr

from lasmp import ratios
from lasmp.origami.intersections import IntersectionCheck, first_step

#: phase codes of the history's ``phase`` variable
PHASES = ("loading", "unloading", "recovery", "loading_between_stages")


def shape_ratios(response, loaded_step, temporary_step, recovered_step):
    """(fixity, recovery) from the response at each step (NaN where a state was not reached)."""
    r = np.asarray(response, dtype=float)
    pick = (lambda k: r[k] if k is not None and k < r.size else np.nan)
    orig, loaded, temp, rec = r[0], pick(loaded_step), pick(temporary_step), pick(recovered_step)
    return float(ratios.fixity(temp, loaded, orig)), float(ratios.recovery_ratio(temp, rec, orig))


def finish(run, scene, reactive, check_intersections=True):
    """The :class:`~lasmp.origami.cycle.CycleResult` of a run (see :class:`lasmp.origami.cycle._Run`)."""
    from lasmp.origami.cycle import CycleResult

    s, problem, paths = run.s, run.problem, run.paths
    residual = max(run.residuals) if run.residuals else np.nan
    message = run.message
    if len(run.folds_outside):
        message += (f"; {len(run.folds_outside)} fold(s) outside [θ1, θ2] when irradiated (first: "
                    f"{run.folds_outside[:5].tolist()}), equilibrium restored removing ‖R‖ = {residual:.3e} N")
    kstar = np.zeros(s.n_folds)
    for net in run.networks.get("folds", []):
        kstar = kstar + net.modulus
    lengths = np.cumsum([len(p.load_factor) for p in paths])
    ends = {phase: int(lengths[k]) - 1 for k, phase in enumerate(run.phases)}  # last step of each phase
    unloaded = 1 in ends and (run.status == 0 or run.failed_phase == "recovery")
    counts = np.zeros(int(lengths[-1]) if len(lengths) else 0, dtype=np.int64)
    if check_intersections and counts.size:  # (state by state, so path by path: a shared loading path's once)
        from lasmp.origami.cycle import along_path

        check = IntersectionCheck(s)
        counts = np.concatenate([along_path(p, lambda p: check.along(s.nodes[None] + p.u.reshape(-1, s.n_nodes, 3),
                                                                    p.angles)) for p in paths])
    first = first_step(counts)
    if first is not None:
        message += f"; panels pass through each other from step {first} ({int(counts.max())} pair(s) at most)"
    response = _responses(problem, paths)
    fixity, recovery = shape_ratios(response, run.loaded_step, ends.get(1) if unloaded else None,
                                    ends.get(2, ends.get(1)) if unloaded else None)
    if unloaded and 2 not in ends:
        recovery = 0.0  # no recovery: nothing recovered
    Kstar = run.prog.values["K2"] if run.prog.direct else (float(kstar.mean()) if kstar.size else np.nan)
    history = _history(problem, paths, run, Kstar, message, kstar, counts, response, (fixity, recovery))
    return CycleResult(
        nodes_loaded=run.nodes_loaded,
        nodes_temporary=run.nodes_temporary,
        history=history,
        status=int(run.status),
        message=message,
        failed_phase=run.failed_phase,
        failed_increment=run.failed_increment,
        folds_outside=run.folds_outside,
        irradiation_residual=float(residual),
        fold_angle_irradiated=run.theta_star,
        n_increments=int(sum(len(p.load_factor) - 1 for k, p in enumerate(paths) if run.phases[k] != 2)
                         + sum(len(p.load_factor) for k, p in enumerate(paths) if run.phases[k] == 2)),
        n_iterations=int(sum(p.iterations.sum() for k, p in enumerate(paths) if run.phases[k] != 2)
                         + run.eq_iterations),
        light_reactive=reactive,
        scene=scene,
        nodes_recovered=run.nodes_recovered,
        Kstar=kstar,
        networks={name: list(nets) for name, nets in run.networks.items()},
        light_used=run.prog.used(),
        first_intersection_step=first,
        fixity=fixity,
        recovery=recovery,
    )


def _responses(problem, paths):
    s, resp = problem.structure, problem.response
    u = np.concatenate([p.u for p in paths]).reshape(-1, s.n_nodes, 3)
    folds = np.concatenate([p.angles[:, : s.n_folds] for p in paths])
    return np.array([resp(s.nodes + ui, th) for ui, th in zip(u, folds)])


def _history(problem, paths, run, Kstar, message, kstar, counts, response, ratios) -> xr.Dataset:
    s = problem.structure
    u = np.concatenate([p.u for p in paths]).reshape(-1, s.n_nodes, 3)
    lam = np.concatenate([p.load_factor for p in paths])
    folds = np.concatenate([p.angles[:, : s.n_folds] for p in paths])
    phase = np.concatenate([np.full(len(p.load_factor), run.phases[k], dtype=np.int8) for k, p in enumerate(paths)])
    stage = np.concatenate([np.full(len(p.load_factor), run.stage_index[k], dtype=np.int16)
                            for k, p in enumerate(paths)])
    its = np.concatenate([p.iterations for p in paths])
    resp = problem.response
    present = sorted(set(run.phases))
    ds = xr.Dataset(
        {
            "load_factor": ("step", lam, {"units": "1", "long_name": "load factor ε"}),
            "phase": ("step", phase, {"long_name": "phase of the shape-memory cycle",
                                      "flag_values": present, "flag_meanings": " ".join(PHASES[k] for k in present)}),
            "stage": ("step", stage, {"units": "1", "long_name": "irradiation stages applied before the state"}),
            "displacement": (("step", "node", "xyz"), u, {"units": "m", "long_name": "node displacement"}),
            "fold_angle": (("step", "fold"), folds,
                           {"units": "rad", "long_name": "fold dihedral angle (π = flat)"}),
            "response": ("step", response, {"units": resp.units, "long_name": resp.long_name,
                                            "response_name": resp.name}),
            "iterations": ("step", its, {"units": "1", "long_name": "Newton iterations of the increment"}),
            "intersecting_pairs": ("step", counts, {"units": "1",
                                                    "long_name": "panel pairs that pass through each other"}),
            "fold_angle_irradiated": ("fold", run.theta_star,
                                      {"units": "rad", "long_name": "fold angle theta* when irradiated"}),
            "fold_outside_linear_zone": ("fold", np.isin(np.arange(s.n_folds), run.folds_outside).astype(np.int8),
                                         {"long_name": "fold outside [theta1, theta2] when irradiated",
                                          "flag_values": [0, 1], "flag_meanings": "inside outside"}),
            "fold_Kstar": ("fold", kstar, {"units": "N", "long_name": "fold modulus added by irradiation"}),
        },
        coords={"step": np.arange(lam.size), "node": np.arange(s.n_nodes), "xyz": ["x", "y", "z"],
                "fold": np.arange(s.n_folds)},
        attrs={"pattern": problem.name, "status": int(run.status), "message": message, "KF": problem.KF,
               "Kstar": Kstar, "irradiation_residual_N": float(max(run.residuals) if run.residuals else np.nan),
               "fixity": ratios[0], "recovery": ratios[1],
               "first_intersection_step": -1 if first_step(counts) is None else first_step(counts),
               "parameters": json.dumps({k: float(v) if np.ndim(v) == 0 else np.asarray(v).tolist()
                                         for k, v in problem.parameters.items()}, sort_keys=True)},
    )
    return ds
