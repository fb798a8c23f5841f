"""Study kind ``strip_cycle``: the strip's whole cycle — programme, release, recovery by cleaving light.

Each point solves the temporary shape of the released strip after programming (one stage, or a
``program`` of several, from either face) and the shape after recovery for ``T_recovery``
through the face ``face`` (:func:`lasmp.strip.recovered_shape_result`: the cleaving light frozen
in the curled strip, :mod:`lasmp.strip.recovery`), and stores

=========================================  =====================================================
``curvature``, ``angle_per_length``,       the temporary shape and its solve (as ``strip_shape``)
``stretch_mid/front/back``, ``thickness``,
``status``, ``curvature_error``,
``stretch_error``, ``nit``
the same with ``_rec``                     the recovered shape and its solve (its error
                                           estimates include the temporary shape's)
``stretch_programmed``                     λ̄ of the last stage (the stretch released from)
``fixity``                                 (λ_temp − 1)/(λ̄ − 1) of the mid-surface stretch
``recovery``                               (λ_temp − λ_rec)/(λ_temp − 1)
``recovery_curvature``                     (c_temp − c_rec)/c_temp (> 1: curls the other way)
=========================================  =====================================================

with the recovery light's parameters as ``<name>_used`` (``T_recovery``; ``B`` = A,
``sigma0_recovery`` = sigma0, ``I0_recovery`` = I0 unless the study sets them), kept only
along the dimensions they vary along.

Config: the keys of ``strip_shape`` (:mod:`lasmp.studies.strip_shape`; ``shapes`` draws the
temporary and recovered shapes for a few T_recovery), ``face`` (``front``, default, or ``back``:
the face the cleaving light enters) and ``program``, a list of stages ``{stretch, T, I0, face}``
whose numeric values are numbers (SI) or the name of the study's parameter of that key: that
stage then takes the point's value, swept, fixed or default (a key left out does the same).
The two faces lit in turn at a swept second time::

    program: [{face: front, T: 600}, {face: back, T: T}]
    sweep: {T: [60, 600], T_recovery: {start: 1, stop: 1.0e+4, num: 30, spacing: log}}

Figures (:mod:`lasmp.plots.strip_cycle`), per geometry: curvature and stretch through the cycle
(original, programmed, temporary, recovered) for a few T_recovery, beside the ratios against
T_recovery; with ``shapes``, per geometry and model/scene, the temporary and recovered strips
drawn to scale.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from lasmp.studies import KINDS
from lasmp.studies._base import check_program, figure, figure_stem, study_line, thesis
from lasmp.studies.strip_shape import MODES, RESULTS, StripShape, resolve_scene
from lasmp.sweep import Job, job_hash, real

#: the faces (lasmp.strip.FACES, without importing the solver)
FACES = ("front", "back")

#: keys of a stage whose values are numbers or a reference to the study's parameter of that name
NUMERIC_STAGE_KEYS = ("stretch", "T", "I0")

#: the recovery light's parameters recorded as ``<name>_used`` (lasmp.strip.recovery.RECOVERY_LIGHT)
RECOVERY_PARAMETERS = ("T_recovery", "B", "sigma0_recovery", "I0_recovery")

#: stored results of the recovered shape: name in the store ← field of RecoveredShapeResult
RECOVERED = {f"{name}_rec": field for name, field in RESULTS.items()}
RATIOS = {"stretch_programmed": "programmed", "fixity": "fixity", "recovery": "recovery",
          "recovery_curvature": "recovery_curvature"}


def check_face(study: str, where: str, value) -> str:
    if value not in FACES:
        raise ValueError(f"study {study!r}: {where} = {value!r} is not allowed; allowed values: 'front', 'back'")
    return value


def stages_at(program) -> list[dict] | None:
    """The library's ``program=``: a reference is the call's own parameter, i.e. the key left out."""
    if program is None:
        return None
    return [{k: v for k, v in stage.items() if not (k in NUMERIC_STAGE_KEYS and v == k)} for stage in program]


@KINDS.register
class StripCycle(StripShape):
    name = "strip_cycle"
    store_variables = StripShape.store_variables + ("curvature_rec", "stretch_mid_rec", "status_rec", "fixity",
                                                    "recovery")
    description = ("the strip's shape-memory cycle: temporary shape after programming (stages from either face), "
                   "shape after recovery by cleaving light, fixity and recovery ratios")
    seconds_per_point = 2.5e-4  # two solves of ~40-110 µs a point (benchmarks/bench_strip.py), with margin
    keys = StripShape.keys + ("program", "face")
    recovery = True
    results = {**RESULTS, **RECOVERED, **RATIOS}

    # -- planning ---------------------------------------------------------------------------
    def plan(self, name, cfg, *, chunk_size=None, max_points=None):
        program = check_program(name, cfg.get("program"), NUMERIC_STAGE_KEYS, {"face": FACES})
        face = check_face(name, "face", cfg.get("face", FACES[0]))
        if program is not None:
            self._check_stages(name, program, cfg)
        study = super().plan(name, cfg, chunk_size=chunk_size, max_points=max_points)
        jobs, study.jobs = study.jobs, []
        for job in jobs:  # the program and face go into every job's spec, so into its name too
            spec = {**job.spec, "program": program, "face": face}
            study.jobs.append(Job(name, f"{job.name.split('-')[0]}-{job_hash(spec)}", spec))
        return study

    def dose_options(self, cfg):
        return {"program": cfg.get("program")}  # (checked by plan before)

    def check_doses(self, geometry, scene, params, mode=MODES[0], program=None):
        """As :func:`lasmp.strip.recovered_shape_result` checks a call before solving
        (:func:`lasmp.strip.api.set_up_recovery`: the doses of the programming, its stages and the cleaving light)."""
        from lasmp.params.vocabulary import QUANTITIES
        from lasmp.strip.api import set_up_recovery

        params = dict(params)
        rec = {p: params.pop(p) for p in RECOVERY_PARAMETERS if p in params}
        rec.setdefault("T_recovery", QUANTITIES["T_recovery"].default_for("strip"))  # (as solve)
        set_up_recovery(params, rec, resolve_scene(scene), mode, stages_at(program))

    @staticmethod
    def _check_stages(name, program, cfg):
        """Each numeric stage value in its range (checked now, not in a job)."""
        from lasmp.params.vocabulary import check_value

        for j, stage in enumerate(program, 1):
            for key, value in stage.items():
                if key in NUMERIC_STAGE_KEYS and not isinstance(value, str):
                    try:
                        check_value(key, value)
                    except ValueError as error:
                        raise ValueError(f"study {name!r}: program stage {j}: {error}") from None

    def describe(self, spec: Mapping) -> str:
        stages = f", program of {len(spec['program'])} stages" if spec.get("program") else ""
        return super().describe(spec) + stages + f", recovery through the {spec.get('face', 'front')} face"

    # -- one job ------------------------------------------------------------------------------
    def solve(self, spec: Mapping, scene, params: Mapping, m: int) -> dict:
        """Temporary and recovered shapes, ratios and the recovery light's values of ``m`` points (arrays (m,))."""
        from lasmp.strip import recovered_shape_result
        from lasmp.strip.recovery import recovery_parameters

        params = dict(params)
        rec = {p: params.pop(p, None) for p in RECOVERY_PARAMETERS}
        if rec["T_recovery"] is None:
            from lasmp.params.vocabulary import QUANTITIES

            rec["T_recovery"] = QUANTITIES["T_recovery"].default_for("strip")
        res = recovered_shape_result(**rec, face=spec.get("face", "front"), mode=spec["mode"], rtol=spec["rtol"],
                                     scene=scene, program=stages_at(spec.get("program")), **params)
        out = {name: getattr(res.temporary, f) for name, f in RESULTS.items()}
        out.update({name: getattr(res, f) for name, f in RECOVERED.items()})
        out.update({name: getattr(res, f) for name, f in RATIOS.items()})
        shape = np.shape(res.curvature)
        used = recovery_parameters(params, {k: np.asarray(v, dtype=float) for k, v in rec.items() if v is not None},
                                   shape, int(np.prod(shape, dtype=int)))
        out.update({f"used_{p}": used[p] for p in RECOVERY_PARAMETERS})
        return {k: np.broadcast_to(np.asarray(v).reshape(-1) if np.ndim(v) else np.asarray(v), (m,))
                for k, v in out.items()}

    def finish(self, ds, plan: Mapping):
        """The recovery light's values as ``<name>_used`` coordinates (kept only where they vary), and the mode."""
        from lasmp import store

        return super().finish(store.used_coordinates(ds, RECOVERY_PARAMETERS), plan)

    # -- figures ------------------------------------------------------------------------------
    def figures(self, study) -> list[dict]:
        scene_dim = study.category_dims[1]
        swept = study.sweep_dims
        shapes = study.config.get("shapes")
        x = "T_recovery" if "T_recovery" in swept else None
        face = study.config.get("face", "front")
        out = []
        for g in study.dims["geometry"]:
            sel = {"geometry": g}
            out.append(figure(
                figure_stem(study, sel) + "_cycle", "lasmp.plots.strip_cycle:cycle_curves", sel, x, category="strip",
                caption=(f"The strip's shape-memory cycle ({g}): curvature and mid-surface stretch of the original "
                         "strip a), held flat and irradiated b) (each stage of a programme), released c) and "
                         f"recovered by cleaving light through its {face} face d), for a few recovery times; beside "
                         "them fixity and recovery against T_recovery. Other swept parameters at their middle "
                         "value." + thesis(None) + study_line(study))))
            if shapes and x is not None:
                for s in study.dims[scene_dim]:
                    sel = {"geometry": g, scene_dim: s}
                    out.append(figure(
                        figure_stem(study, sel) + "_recovery_shapes", "lasmp.plots.strip_cycle:recovery_shapes", sel,
                        x, category="strip", length=real("shapes.length", shapes["length"]),
                        at=[real("shapes.at", v) for v in shapes.get("at", [])],
                        caption=(f"A strip ({g}, {scene_dim} {s}) of original length "
                                 f"{real('shapes.length', shapes['length']) * 1e3:g} mm, to scale: released after "
                                 f"programming (top) and after recovery through its {face} face for several "
                                 "T_recovery (bottom); orange: the face X = 0." + thesis(None) + study_line(study))))
        return out

    @staticmethod
    def _check_shapes(name, shapes, values) -> None:
        """``shapes`` draws the strip for a few T_recovery: T_recovery must be swept (others at their middle)."""
        if shapes is None:
            return
        if "T_recovery" not in values:
            raise ValueError(f"study {name!r}: shapes needs T_recovery swept; got {list(values) or 'none'}")
        StripShape._check_shapes(name, shapes, {"T_recovery": values["T_recovery"]})

    def schema(self) -> dict:
        out = super().schema()
        numeric = {key: {"description": f"a number (SI) or '{key}': the study's {key} at each point",
                         "anyOf": [{"$ref": "#/$defs/real"}, {"const": key}]} for key in NUMERIC_STAGE_KEYS}
        stage = {"type": "object", "additionalProperties": False,
                 "properties": {**numeric, "face": {"description": "the face the stage's light enters",
                                                    "enum": list(FACES)}}}
        return {**out,
                "program": {"description": "strip: multi-stage programming, stages {stretch, T, I0, face}, one "
                                           "network each", "type": "array", "minItems": 1, "items": stage},
                "face": {"description": "strip: the face the cleaving light enters", "enum": list(FACES)},
                "shapes": {**out["shapes"], "description": "strip: also draw the temporary and recovered shapes, to "
                                                           "scale, at a few T_recovery"}}
