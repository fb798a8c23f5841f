"""Study kind ``strip_shape``: the temporary shape of the released strip (lasmp.strip) at each point.

Grid, jobs and combining as the inflation kinds (:class:`~lasmp.studies._inflation.InflationStudy`:
geometries × models/scenes × swept parameters, in batches of ``chunk_size`` points solved in
one vectorised call); the geometries are those of the ``strip`` family, the parameters the
strip's (:func:`lasmp.params.vocabulary.parameters` of ``strip``: ``stretch``, ``H``, ``I0``,
``mu1``, ``mu2``, ``sigma0``, ``A``, ``T``, ``B``).  Keys besides the inflation kinds':
``mode`` (``plane_strain``, default, or ``uniaxial``) and ``shapes`` (draw the temporary
shapes: ``{length: <original length drawn, m>, at: [values of the swept parameter]}``).

Stores ``curvature``, ``angle_per_length``, ``stretch_mid``, ``stretch_front``,
``stretch_back``, ``thickness``, ``status``, ``curvature_error``, ``stretch_error`` and
``nit``, with ``<name>_used`` for the parameters not swept.  Figures (:mod:`lasmp.plots.strip`):
curvature and stretch against the swept parameter — against σ0·H, with curvature·H, where
σ0 or H is swept (the strip's shape depends on their product only), one line per model/scene or
per value of a second swept parameter — and, with ``shapes``, the temporary shapes to scale.
"""

from __future__ import annotations

import json
from collections.abc import Mapping

import numpy as np

from lasmp.geometries import GEOMETRIES
from lasmp.params import vocabulary
from lasmp.studies import KINDS
from lasmp.studies._base import figure, figure_stem, study_line, thesis
from lasmp.studies._inflation import DEFAULTS, InflationStudy, _scene_dim, scene_keywords
from lasmp.sweep import (
    points_per_job,
    Job,
    Study,
    category,
    check_keys,
    check_size,
    chunks,
    grid_columns,
    job_hash,
    real,
    sweep_size,
    sweep_values,
)

#: the strip's geometries (the ``strip`` family)
STRIPS = GEOMETRIES.select(lambda g: g.family == "strip")

#: ``mode:`` (the first is the default; lasmp.strip.MODES, without importing the solver)
MODES = ("plane_strain", "uniaxial")

#: most values of the swept parameter one shapes figure draws
MAX_SHAPES = 8

#: stored results: name in the store ← field of lasmp.strip.StripShapeResult
RESULTS = {"curvature": "curvature", "angle_per_length": "angle_per_length", "stretch_mid": "stretch_mid",
           "stretch_front": "stretch_front", "stretch_back": "stretch_back", "thickness": "thickness",
           "status": "status", "curvature_error": "error", "stretch_error": "stretch_error", "nit": "nit"}


def sweepable_parameters(recovery: bool = False) -> list[str]:
    """Numeric parameters of the strip (vocabulary) a study may sweep or fix.

    The recovery light's (family ``recovery``: ``T_recovery``, ``sigma0_recovery``,
    ``I0_recovery``) only with ``recovery`` (kind ``strip_cycle``): a temporary shape ignores them.
    """
    return list(dict.fromkeys(n for g in STRIPS for n, p in vocabulary.parameters(g).items()
                              if p.sweepable and (recovery or p.family != "recovery")))


def recovery_light() -> list[str]:
    """The recovery light's parameters of the strip (family ``recovery``; kind ``strip_cycle`` only)."""
    return [n for n in sweepable_parameters(recovery=True) if n not in sweepable_parameters()]


def recorded() -> list[str]:
    """The strip's parameters that every study stores as ``<name>_used`` (declared ``record``)."""
    return [n for g in STRIPS for n, p in vocabulary.parameters(g).items() if p.sweepable and p.record]


def used_values(plan: Mapping) -> dict:
    """``<name>_used`` of the parameters a strip study records and does not sweep, from its plan.

    The strip's defaults depend on no other parameter, so each is one number: the fixed value or
    the vocabulary's default (as :meth:`StripShape.run` records it per point).
    """
    import xarray as xr

    from lasmp.scene import Scene
    from lasmp.store import attrs_for
    from lasmp.strip.problem import MECHANICS, effects, strip_parameters as resolve

    dims = plan["dims"]
    scene_dim = "model" if "model" in dims else "scene"
    read = [*MECHANICS, *recorded()]
    for s in dims[scene_dim]:
        kw = scene_keywords(scene_dim, s, plan["scenes"])
        read += effects(kw.get("scene") or Scene.named(kw["model"])).parameters
    names = [p for p in dict.fromkeys(read) if p not in dims and p in sweepable_parameters()]
    values = resolve(names, plan["fixed"])
    return {f"{p}_used": xr.DataArray(float(values[p][0]), attrs=attrs_for(p)) for p in names}


def resolve_scene(scene: Mapping):
    """The Scene of :func:`lasmp.studies._inflation.scene_keywords`' ``{"model": ...}`` or ``{"scene": ...}``."""
    from lasmp.scene import resolve

    return resolve(scene.get("model", "general"), scene.get("scene"))


def check_values(where: str, values: Mapping) -> None:
    """Each value against the vocabulary's range (the strip's bounds are numbers, none names another)."""
    for p, v in values.items():
        try:
            vocabulary.check_value(p, v)
        except ValueError as error:
            raise ValueError(f"{where}: {error}") from None


@KINDS.register
class StripShape(InflationStudy):
    name = "strip_shape"
    store_variables = ("curvature", "stretch_mid", "thickness", "status")
    family = "strip"
    description = "the temporary shape of the released strip: curvature and photo-fixed stretch (exact flexure)"
    seconds_per_point = 1e-4  # ~40-100 µs a point at rtol 1e-10 (benchmarks/bench_strip.py), with margin
    keys = ("geometry", "model", "scene", "scenes", "fixed", "rtol", "mode", "shapes")
    run_imports = ("lasmp.strip.problem", "lasmp.scene", "lasmp.jobfile", "netCDF4")

    #: whether the recovery light's parameters may be swept or fixed (kind ``strip_cycle``)
    recovery = False

    #: stored results: name in the store ← field of the result
    results = RESULTS

    def sweepable(self) -> list[str]:
        return sweepable_parameters(self.recovery)

    def plan(self, name: str, cfg: Mapping, *, chunk_size: int | None = None, max_points: int | None = None) -> Study:
        self.check_study(name, cfg)
        raw, cfg = dict(cfg), {**DEFAULTS, "mode": MODES[0], **dict(cfg)}
        geometries = category("geometry", cfg.get("geometry", list(STRIPS)), STRIPS)
        scene_dim, scene_names, scenes = _scene_dim(name, cfg)
        self._check_sources(name, geometries, scene_dim, scene_names, scenes)
        sweep = dict(cfg["sweep"])
        check_size(name, {"geometry": len(geometries), scene_dim: len(scene_names),
                          **{p: sweep_size(p, spec) for p, spec in sweep.items()}}, cfg.get("max_points", max_points))
        values = {p: sweep_values(p, spec) for p, spec in sweep.items()}
        check_keys(f"study {name!r}: fixed", cfg["fixed"], self.sweepable())
        fixed = {p: real(f"fixed.{p}", v) for p, v in cfg["fixed"].items()}
        both = set(fixed) & set(values)
        if both:
            raise ValueError(f"study {name!r}: {sorted(both)[0]!r} is both swept and fixed; keep one")
        check_values(f"study {name!r}", {**fixed, **values})
        mode = cfg["mode"]
        if mode not in MODES:
            raise ValueError(f"study {name!r}: mode {mode!r} is not allowed; allowed values: "
                             f"{', '.join(map(repr, MODES))}")
        self.check_study_doses(name, geometries, scene_dim, scene_names, scenes, fixed, values, mode=mode,
                               **self.dose_options(cfg))
        rtol = real("rtol", cfg["rtol"])
        vocabulary.check_value("rtol", rtol)  # the range the solvers accept
        self._check_shapes(name, cfg.get("shapes"), values)
        dims = {"geometry": geometries, scene_dim: scene_names, **{p: v.tolist() for p, v in values.items()}}
        study = Study(name, self.name, raw, dims, fixed, scenes, categories=("geometry", scene_dim))
        size = cfg.get("chunk_size", chunk_size) or points_per_job(self.seconds_per_point, self.settings.get("job_seconds"))
        for number, start, stop in chunks(study.size, size):
            spec = {"kind": self.name, "scene_dim": scene_dim, "scene_options": scenes, "dims": dims, "fixed": fixed,
                    "rtol": rtol, "mode": mode, "start": start, "stop": stop}
            study.jobs.append(Job(name, f"{number:04d}-{job_hash(spec)}", spec))
        return study

    def _check_sources(self, name, geometries, scene_dim, scene_names, scenes) -> None:
        """Every scene's effects exist for the strip (checked now, not in a job): its light source fits
        it, its attenuation is one the strip has (lasmp.strip.problem.effects), and a cycle's recovery
        light is the temporary one."""
        from lasmp.light import SOURCES
        from lasmp.strip.problem import check_recovery_light, effects

        for s in scene_names:
            source = scene_keywords(scene_dim, s, scenes).get("scene")
            option = SOURCES[source["light_source"]] if source is not None else None
            for g in geometries:
                if option is not None and not option.fits(GEOMETRIES[g]):
                    raise ValueError(f"study {name!r}: scenes.{s}: light_source {option.name!r} does not fit "
                                     f"geometry {g!r}")
            if source is None:
                continue
            try:
                effects(source)
                if self.recovery:
                    check_recovery_light(source)
            except ValueError as error:
                raise ValueError(f"study {name!r}: scenes.{s}: {error}") from None

    def check_doses(self, geometry, scene, params, mode=MODES[0]):
        """As :func:`lasmp.strip.temporary_shape_result` checks a call before solving
        (:func:`lasmp.strip.problem.set_up`: the doses on the lit face among them)."""
        from lasmp.strip.problem import set_up

        set_up(dict(params), resolve_scene(scene), mode)

    @staticmethod
    def _check_shapes(name, shapes, values) -> None:
        if shapes is None:
            return
        if not isinstance(shapes, Mapping):
            raise ValueError(f"study {name!r}: shapes = {shapes!r} is not allowed: give {{length: <m>, at: [...]}}")
        check_keys(f"study {name!r}: shapes", shapes, ("length", "at"))
        if "length" not in shapes or real("shapes.length", shapes["length"]) <= 0:
            raise ValueError(f"study {name!r}: shapes.length (the original length drawn, m) must be given and > 0")
        if len(values) != 1:
            raise ValueError(f"study {name!r}: shapes needs exactly one swept parameter; got {list(values) or 'none'}")
        at = shapes.get("at", [])
        if not isinstance(at, (list, tuple)) or len(at) > MAX_SHAPES:
            raise ValueError(f"study {name!r}: shapes.at = {at!r} is not allowed: at most {MAX_SHAPES} values")
        (swept,) = values.items()
        lo, hi = float(np.min(swept[1])), float(np.max(swept[1]))
        for i, v in enumerate(at):
            if not lo <= real(f"shapes.at[{i}]", v) <= hi:  # (drawn at the nearest swept value, silently)
                raise ValueError(f"study {name!r}: shapes.at[{i}] = {v!r} is outside the swept {swept[0]} "
                                 f"[{lo:g}, {hi:g}]: the shapes are drawn at swept values")

    # -- one job ---------------------------------------------------------------------------
    def run(self, spec: Mapping):
        """Solve one batch of strip points; return it over ``point`` (a :class:`lasmp.jobfile.PointTable`, as
        the inflation kinds)."""
        from lasmp.jobfile import PointTable
        from lasmp.params.vocabulary import attrs_for
        from lasmp.scene import Scene
        from lasmp.strip.problem import MECHANICS, effects, strip_parameters as resolve

        scene_dim, points = spec["scene_dim"], grid_columns(spec["dims"], spec["start"], spec["stop"])
        n = spec["stop"] - spec["start"]
        swept = [p for p in points if p not in ("geometry", scene_dim)]
        numbers = {p: np.asarray(points[p], dtype=float) for p in swept}
        geometry, scene = np.asarray(points["geometry"]), np.asarray(points[scene_dim])
        groups = list(dict.fromkeys(zip(geometry.tolist(), scene.tolist())))
        scenes = {}
        for _g, sc in groups:
            kw = scene_keywords(scene_dim, sc, spec["scene_options"])
            scenes[sc] = kw.get("scene") or Scene.named(kw["model"])
        # the values each point used, recorded as <name>_used: the strip's recorded parameters and
        # those any of the study's scenes read (the same columns for every point)
        read = [p for p in dict.fromkeys([*MECHANICS, *recorded(), *(n for s in scenes.values()
                                                                      for n in effects(s).parameters)])
                if p not in swept and p in sweepable_parameters()]
        out, used = {}, {p: np.full(n, np.nan) for p in read}
        for g, sc in groups:
            on = (geometry == g) & (scene == sc)
            m = int(on.sum())
            params = {**spec["fixed"], **{p: v[on] for p, v in numbers.items()}}
            for name, value in self.solve(spec, scenes[sc], params, m).items():
                out.setdefault(name, np.zeros(n, dtype=value.dtype))[on] = value
            resolved = resolve(read, {k: v for k, v in params.items() if k not in recovery_light()})
            for p in read:
                used[p][on] = np.broadcast_to(resolved[p], (m,))
        coords = {"point": np.arange(spec["start"], spec["stop"]), "geometry": ("point", geometry),
                  scene_dim: ("point", scene), "mode": spec["mode"],
                  **{p: ("point", v, attrs_for(p)) for p, v in numbers.items()},
                  **{f"{p}_used": ("point", v, attrs_for(p)) for p, v in used.items()}}
        variables = {name: ("point", v, attrs_for(name)) for name, v in out.items()}
        return PointTable(variables, coords, attrs={"job": json.dumps(dict(spec), sort_keys=True)})

    def solve(self, spec: Mapping, scene, params: Mapping, m: int) -> dict:
        """The stored results of ``m`` points of one scene (arrays (m,)): the temporary shapes."""
        from lasmp.strip import temporary_shape_result

        res = temporary_shape_result(mode=spec["mode"], rtol=spec["rtol"], scene=scene, **params)
        return {name: np.broadcast_to(np.asarray(getattr(res, f)), (m,)) for name, f in self.results.items()}

    def describe(self, spec: Mapping) -> str:
        return super().describe(spec) + f", {spec['mode']}"

    def finish(self, ds, plan: Mapping):
        """The mode as a scalar coordinate (the jobs' own is not kept by the combine)."""
        return ds.assign_coords(mode=plan["config"].get("mode", MODES[0]))

    def combine(self, plan: Mapping, paths, out):
        """Stream the job files into the store ``out`` (:func:`lasmp.streaming.combine_grid`), ``<name>_used`` from the plan."""
        from lasmp.streaming import combine_grid
        from lasmp.studies._inflation import provenance_attrs, scene_provenance

        scene_dim = [d for d in ("model", "scene") if d in plan["dims"]][0]
        return combine_grid(paths, plan["dims"], out, categories=("geometry", scene_dim), coords=used_values(plan),
                            finish=lambda ds: self.finish(ds, plan),
                            attrs=provenance_attrs(plan, scenes=scene_provenance(plan)))

    # -- figures ------------------------------------------------------------------------------
    def figures(self, study: Study) -> list[dict]:
        scene_dim = study.category_dims[1]
        swept = study.sweep_dims
        shapes = study.config.get("shapes")
        out = []
        for g in study.dims["geometry"]:
            if len(swept) in (1, 2) and (len(swept) == 1 or len(study.dims[swept[1]]) <= 8):
                per = scene_dim if len(swept) == 1 else swept[1]
                sels = [{"geometry": g}] if len(swept) == 1 else [{"geometry": g, scene_dim: s}
                                                                 for s in study.dims[scene_dim]]
                for sel in sels:
                    x = "σ0·H" if swept[0] in ("sigma0", "H") else f"``{swept[0]}``"
                    caption = (f"The released strip ({g}): curvature of its mid-surface (positive: the irradiated "
                               f"face is convex) and its photo-fixed stretch, against {x}; one line per {per}."
                               + thesis(None) + study_line(study))
                    out.append(figure(figure_stem(study, sel), "lasmp.plots.strip:shape_curves", sel, swept[0],
                                      caption=caption, category="strip", per=per))
            if shapes:
                for s in study.dims[scene_dim]:
                    sel = {"geometry": g, scene_dim: s}
                    caption = (f"Temporary shapes of a strip ({g}, {scene_dim} {s}) of original length "
                               f"{real('shapes.length', shapes['length']) * 1e3:g} mm, to scale, for several "
                               f"``{swept[0]}``: stretched, irradiated from one face (marked), released — it keeps "
                               "a stretch and curls with the irradiated face outside (Lendlein et al., Nature "
                               "2005)." + thesis(None) + study_line(study))
                    out.append(figure(figure_stem(study, sel) + "_shapes", "lasmp.plots.strip:temporary_shapes", sel,
                                      swept[0], caption=caption, category="strip",
                                      length=real("shapes.length", shapes["length"]),
                                      at=[real("shapes.at", v) for v in shapes.get("at", [])]))
        return out

    def schema(self) -> dict:
        from lasmp.config_schema import names

        out = super().schema()
        return {**out,
                "geometry": names("the strip", STRIPS),
                "fixed": {**out["fixed"], "propertyNames": {"enum": self.sweepable()}},
                "mode": {"description": "strip: width held (plane_strain, the exact flexure) or free (uniaxial)",
                         "enum": list(MODES)},
                "shapes": {"description": "strip: also draw the temporary shapes, to scale", "type": "object",
                           "additionalProperties": False, "required": ["length"],
                           "properties": {"length": {"$ref": "#/$defs/real"},
                                          "at": {"type": "array", "maxItems": MAX_SHAPES,
                                                 "items": {"$ref": "#/$defs/real"}}}}}
