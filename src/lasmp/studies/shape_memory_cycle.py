"""Study kind ``shape_memory_cycle``: a hollow body's whole cycle — program, unload, recover by cleaving light.

Each point solves the temporary radius ri_temp after programming (one stage, or a ``program``
of several) and the radius ri_rec after recovery for ``T_recovery``
(:func:`lasmp.inflation.recovered_radius_result`; the scene's ``recovery_light`` says whether
the light follows the recovering body), and stores

=================================  ==========================================================
``ri_temp``, ``status``,           the temporary radius and its solve (as ``temporary_radius``)
``error``, ``nfev``
``ri_rec``, ``status_rec``,        the recovered radius and its solve
``error_rec``, ``nfev_rec``
``fixity``                         (ri_temp − Ri)/(R̄i − Ri), R̄i of the last stage
``recovery``                       (ri_temp − ri_rec)/(ri_temp − Ri)
``fixity_error``,                  their error estimates, propagated from the radii's
``recovery_error``                 (:attr:`lasmp.inflation.RecoveredRadiusResult.fixity_error`)
=================================  ==========================================================

with the recovery light's parameters as ``<name>_used`` (``B`` = A, ``sigma0_recovery`` =
sigma0, ``power_recovery`` = power unless the study sets them).

Config: the keys of every inflation kind, and ``program``, a list of stages
``{Rbar_i: …, T: …}`` whose values are numbers (m, s) or the name of the study's parameter of
that key (``Rbar_i``, ``T``): that stage then takes the point's value, swept, fixed or default
(a stage leaving a key out does the same).  So the second stage's time is swept by::

    program: [{Rbar_i: 0.09, T: 600}, {Rbar_i: 0.06, T: T}]
    sweep: {T: {start: 1, stop: 1.0e+4, num: 30, spacing: log}}

Figures, per geometry: the cycle (ri/Ri at the original, irradiated, temporary and recovered
shapes) for a few T_recovery beside ri_rec against T_recovery; per geometry and model/scene
with two swept parameters: fixity and recovery over them.
"""

from __future__ import annotations

import json
from collections.abc import Mapping

import numpy as np

from lasmp.studies import KINDS
from lasmp.studies._base import check_program, figure, figure_stem, study_line, thesis
from lasmp.studies._inflation import InflationStudy
from lasmp.sweep import Job, job_hash

#: the recovery light's parameters recorded as ``<name>_used`` (with what they default to)
RECOVERY_PARAMETERS = ("T_recovery", "B", "sigma0_recovery", "power_recovery")

#: keys of a stage
STAGE_KEYS = ("Rbar_i", "T")


def stages_at(program, params: Mapping, n: int) -> list[dict] | None:
    """The library's ``program=`` at the points: references and missing keys take the point's parameter."""
    if program is None:
        return None
    out = []
    for stage in program:
        one = {}
        for key in STAGE_KEYS:
            value = stage.get(key, key)
            if value != key:
                one[key] = value
            elif key in params:  # a reference (or a key left out): the point's swept or fixed value
                one[key] = np.asarray(params[key])
        out.append(one)  # (a key left to the default takes the library's, the call's own parameter)
    return out


@KINDS.register
class ShapeMemoryCycle(InflationStudy):
    name = "shape_memory_cycle"
    store_variables = ("ri_temp", "status", "error", "ri_rec", "status_rec", "error_rec", "fixity",
                       "recovery")
    description = ("the whole shape-memory cycle: temporary radius after programming, radius after recovery by "
                   "cleaving light, fixity and recovery ratios")
    solver_keys = ("nodes", "time_rtol")
    keys = InflationStudy.keys + ("program",) + solver_keys
    run_imports = InflationStudy.run_imports + ("lasmp.inflation.recovery",)
    # ~12-16 µs a point in the temporary light (a temporary solve shared by the points of a body,
    # and the recovery's); the current light and the coupled extinction integrate in time:
    # 7.5 and 2.7 ms a point at rtol 1e-10 in 100-point batches, 18 ms both (benchmarks/bench_cycle.py)
    seconds_per_point = 2e-5
    scene_seconds = {("recovery_light", "current"): 1.5e-2, ("attenuation", "coupled"): 4e-3}

    # -- planning ---------------------------------------------------------------------------
    def plan(self, name, cfg, *, chunk_size=None, max_points=None):
        program = check_program(name, cfg.get("program"), STAGE_KEYS)
        study = super().plan(name, cfg, chunk_size=chunk_size, max_points=max_points)
        if program is not None:
            self._check_stage_radii(name, study, program)
            jobs, study.jobs = study.jobs, []
            for job in jobs:  # the program goes into every job's spec, so into its name too
                spec = {**job.spec, "program": program}
                study.jobs.append(Job(name, f"{job.name.split('-')[0]}-{job_hash(spec)}", spec))
        return study

    @staticmethod
    def _check_stage_radii(name, study, program):
        """Every numeric stage radius ≥ Ri at every Ri of the study (Ri swept, fixed or default)."""
        from lasmp.params.inflation import defaults

        for geometry in study.dims["geometry"]:
            Ri = study.dims.get("Ri") or [study.fixed.get("Ri", defaults(geometry)["Ri"])]
            for j, stage in enumerate(program, 1):
                for key, value in stage.items():
                    bound = {"Rbar_i": max(Ri), "T": 0.0}[key]
                    if not isinstance(value, str) and value < bound:
                        rule = f">= Ri ({bound:g} m)" if key == "Rbar_i" else ">= 0 s"
                        raise ValueError(f"study {name!r}, {geometry}: program stage {j}: parameter {key!r} = "
                                         f"{value:g} is out of range: must be {rule}")

    def dose_options(self, cfg):
        return {"program": cfg.get("program")}  # (checked by plan before)

    def check_doses(self, geometry, scene, params, program=None):
        """As :func:`lasmp.inflation.recovered_radius_result` checks a call before solving: the programming
        light's doses and the ``program`` stages' (:func:`lasmp.inflation.problem.check`) and the recovery
        light's (:func:`lasmp.inflation.recovery.all_parameters`)."""
        from lasmp.inflation.problem import check
        from lasmp.inflation.recovery import all_parameters
        from lasmp.params.inflation import defaults

        params = dict(params)
        given = {p: params.pop(p) for p in RECOVERY_PARAMETERS if p in params}
        given.setdefault("T_recovery", defaults(geometry)["T_recovery"])
        n = max((np.size(v) for v in params.values()), default=1)
        programming = all_parameters(geometry, scene.get("model", "general"), scene.get("scene"), params, given)[0]
        check(geometry, params=programming, program=stages_at(program, params, n), **scene)

    def describe(self, spec: Mapping) -> str:
        stages = f", program of {len(spec['program'])} stages" if spec.get("program") else ""
        return super().describe(spec) + stages

    # -- one job ------------------------------------------------------------------------------
    def run(self, spec: Mapping):
        self._program = spec.get("program")
        return super().run(spec)

    def solve(self, geometry, scene, x, params, rtol, n):
        from lasmp.inflation import recovered_radius_result
        from lasmp.inflation.recovery import recovery_parameters
        from lasmp.params.inflation import defaults

        params = dict(params)
        T_recovery = params.pop("T_recovery", defaults(geometry)["T_recovery"])
        given = {p: params.pop(p, None) for p in RECOVERY_PARAMETERS[1:]}
        res = recovered_radius_result(geometry, T_recovery=T_recovery, rtol=rtol,
                                      program=stages_at(getattr(self, "_program", None), params, n),
                                      **getattr(self, "_settings", {}), **given, **scene, **params)
        used = recovery_parameters(geometry, params, T_recovery=T_recovery, **given)
        t = res.temporary
        out = {"ri_temp": t.x, "status": t.status, "error": t.error, "nfev": t.nfev,
               "ri_rec": res.x, "status_rec": res.status, "error_rec": res.error, "nfev_rec": res.nfev,
               "fixity": res.fixity, "recovery": res.recovery,
               "fixity_error": res.fixity_error, "recovery_error": res.recovery_error,
               **{f"used_{p}": np.asarray(used[p], dtype=float) for p in RECOVERY_PARAMETERS}}
        return {k: np.broadcast_to(v, (n,)) for k, v in out.items()}

    def finish(self, ds, plan):
        """The recovery light's effective parameters as ``<name>_used`` coordinates (kept only where they vary)."""
        from lasmp import store

        return store.used_coordinates(ds, RECOVERY_PARAMETERS)

    # -- figures ------------------------------------------------------------------------------
    def figures(self, study):
        scene_dim = study.category_dims[1]
        swept = study.sweep_dims
        out = []
        for g in study.dims["geometry"]:
            out.append(figure(
                figure_stem(study, {"geometry": g}) + "_cycle", "lasmp.plots.inflation_cycle:cycle_path",
                {"geometry": g}, "T_recovery" if "T_recovery" in swept else None, category="inflation",
                caption=(f"The {g}'s shape-memory cycle in ri/Ri: original a), irradiated b) (each stage of a program), "
                         "temporary after unloading c), recovered by cleaving light d) for a few recovery times; beside "
                         "it ri_rec/Ri against T_recovery. Other swept parameters at their middle value."
                         + thesis(None) + study_line(study))))
            if len(swept) >= 2:
                x = "T" if "T" in swept else swept[0]
                for s in study.dims[scene_dim]:
                    sel = {"geometry": g, scene_dim: s}
                    out.append(figure(
                        figure_stem(study, sel) + "_ratios", "lasmp.plots.inflation_cycle:ratio_maps", sel, x,
                        category="inflation",
                        caption=(f"Fixity (ri_temp - Ri)/(Rbar_i - Ri) and recovery (ri_temp - ri_rec)/(ri_temp - Ri) "
                                 f"of the {g} ({scene_dim} {s}) over the two swept parameters; red crosses mark points "
                                 "whose solves did not converge." + thesis(None) + study_line(study))))
        return out

    def schema(self):
        stage = {"type": "object", "additionalProperties": False,
                 "properties": {key: {"description": f"a number (SI) or '{key}': the study's {key} at each point",
                                      "anyOf": [{"$ref": "#/$defs/real"}, {"const": key}]} for key in STAGE_KEYS}}
        return {"program": {"description": "multi-stage programming: stages {Rbar_i, T}, one network each",
                            "type": "array", "minItems": 1, "items": stage}}


def program_of(ds) -> list[dict] | None:
    """The program a store's study ran (from its ``config`` attr), or None."""
    return json.loads(ds.attrs.get("config", "{}")).get("program")
