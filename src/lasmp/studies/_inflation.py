"""What the inflation study kinds share: geometries × scenes × swept parameters, in batches.

A study's grid is the outer product of its geometries, its models or scenes, and its swept
parameters.  One job takes consecutive grid points (C order; as many as ``job_seconds`` of work
at the kind's ``seconds_per_point``, or the study's ``chunk_size``) and solves those
of each (geometry, model/scene) in one vectorised call.  A kind fills in
:meth:`InflationStudy.solve` (what one group of points computes) and its figures.

``model:`` and ``scene:`` are one concept: ``model`` is an accepted alias whose values are
the named scenes of the thesis (``general``, ``simple``); the store's dimension keeps the
name the study used.
"""

from __future__ import annotations

import json
from collections.abc import Mapping

import numpy as np

from lasmp.params import vocabulary
from lasmp.params.checks import MAX_NODES, solver_settings
from lasmp.params.inflation import GEOMETRIES
from lasmp.scene import NAMED as NAMED_SCENES
from lasmp.studies._base import StudyKind, provenance_attrs
from lasmp.sweep import (
    Job,
    Study,
    category,
    check_keys,
    check_size,
    chunks,
    grid_columns,
    job_hash,
    points_per_job,
    real,
    sweep_size,
    sweep_values,
)

#: the thesis's general and simple solutions
MODELS = tuple(NAMED_SCENES)

#: study keys and their defaults
DEFAULTS = {"rtol": 1e-10, "fixed": {}, "sweep": {}, "scenes": {}, "description": ""}

#: the config schema of the solver settings a kind may take (InflationStudy.solver_keys)
SOLVER_SCHEMA = {
    "nodes": {"description": "Gauss-Legendre nodes per panel (default from rtol; more for a strongly bleaching "
                             "coupled material)", "type": "integer", "minimum": 1, "maximum": MAX_NODES},
    "time_rtol": {"description": "tolerance of the time integrations (current recovery light, coupled "
                                 "extinction; default rtol)", "$ref": "#/$defs/real"},
}


def inflation_parameters() -> list[str]:
    """Numeric inflation parameters (vocabulary) a study may sweep or fix."""
    names = {}
    for g in GEOMETRIES:
        names.update({n: p for n, p in vocabulary.parameters(g).items() if p.sweepable})
    return list(names)


def recorded_parameters(scene_parameters=()) -> list[str]:
    """Parameters stored as ``<name>_used``: the recorded ones and those the scenes read."""
    params = vocabulary.parameters(GEOMETRIES[0])
    out = [n for n, p in params.items() if p.sweepable and (p.record or n in scene_parameters)]
    return out


def scene_keywords(scene_dim: str, name: str, options: Mapping) -> dict:
    """``model=`` for a model dimension, ``scene=`` (a lasmp.scene.Scene) for a scene one."""
    if scene_dim == "model":
        return {"model": name}
    from lasmp.scene import Scene

    opts = options[name]
    return {"scene": Scene.named(opts["named"]) if "named" in opts else Scene(opts)}


def _scene_dim(name: str, cfg: Mapping) -> tuple[str, list[str], dict]:
    """The model/scene dimension: its name, its values and the scenes' options."""
    if "model" in cfg and "scene" in cfg:
        raise ValueError(f"study {name!r}: give either 'model' or 'scene', not both")
    if "scene" not in cfg:
        return "model", category("model", cfg.get("model", ["general"]), MODELS), {}
    defined = dict(cfg.get("scenes", {}))
    allowed = list(MODELS) + [s for s in defined if s not in MODELS]
    try:
        names = category("scene", cfg["scene"], allowed)
    except ValueError as error:  # (a new scene is defined under `scenes:`: say so)
        raise ValueError(f"study {name!r}: {error}; or define it under 'scenes:' (its options: light_source, "
                         "attenuation, photochemistry, recovery_light, light_reactive; README, 'Using the "
                         "library')") from None
    options = {s: dict(defined[s]) if s in defined else {"named": s} for s in names}
    for s in names:  # a scene's options are checked now, not in a job
        try:
            scene_keywords("scene", s, options)
        except ValueError as error:
            raise ValueError(f"study {name!r}: scenes.{s}: {error}") from None
    return "scene", names, options


def check_grid(geometry: str, fixed: Mapping, swept: Mapping) -> None:
    """Check every point of the outer-product grid of ``swept`` (with ``fixed``) against the ranges.

    Without making the grid: each swept parameter's values are checked on their own (the others
    at their first values), then the grid's corners — every combination of each parameter's
    smallest and largest value — for the bounds that couple two parameters (Ro > Ri,
    R̄i ≥ Ri).  Those bounds and the defaults that depend on another parameter (R̄i = 3 Ri)
    are monotone, so the corners are the worst cases.
    """
    first = {p: v[:1] for p, v in swept.items()}
    for p, v in swept.items():
        effective_parameters(geometry, {**fixed, **first, p: v})
    effective_parameters(geometry, grid_corners(fixed, swept))


def grid_corners(fixed: Mapping, swept: Mapping) -> dict:
    """The corners of the outer-product grid of ``swept``: every combination of each swept parameter's
    smallest and largest value (arrays over the corners), with the ``fixed`` values."""
    ends = [np.unique([v.min(), v.max()]) for v in swept.values()]
    corners = np.meshgrid(*ends, indexing="ij") if ends else []
    return {**fixed, **{p: c.ravel() for p, c in zip(swept, corners)}}


def check_corner_doses(check, fixed: Mapping, swept: Mapping) -> None:
    """The photo-doses of a study's grid, at planning: ``check(params)`` (the solver's own dose checks,
    :func:`lasmp.photochem.check_doses`, without solving) at the grid's corners (:func:`grid_corners`).

    A dose is a product of rate constants, times and the intensity at the lit surface (A·T·I, B·T_rec·I,
    I = I0, or p/(2π R̄i) and P/(4π R̄i²) for the hollow bodies' sources), each factor monotonic in one
    parameter, so the largest dose of the grid is at a corner: a grid whose corners pass has no point
    whose job would fail on its dose.  Only where a corner fails are they checked one by one, for the
    message.

    Raises
    ------
    ValueError
        ``at the swept grid's corner T = 1e+300, sigma0 = 100: <the dose check's message>`` (without
        ``at the ...`` when nothing is swept: the message names the fixed values).
    """
    corners = grid_corners(fixed, swept)
    try:
        check(corners)
        return
    except ValueError as error:
        if not swept:
            raise
        first = error
    for i in range(corners[next(iter(swept))].size):
        point = {**fixed, **{p: corners[p][i] for p in swept}}
        try:
            check(point)
        except ValueError as error:
            at = ", ".join(f"{p} = {point[p]:g}" for p in swept)
            raise ValueError(f"at the swept grid's corner {at}: {error}") from None
    raise first


def effective_parameters(geometry: str, params: Mapping, names=None) -> dict:
    """Each parameter's value at each point, as the library resolves defaults (and checks ranges)."""
    from lasmp.params.inflation import inflation_parameters as resolve

    names = inflation_parameters() if names is None else names
    resolved = resolve(geometry, names, params)
    return {p: resolved[p] for p in names}


class InflationStudy(StudyKind):
    """Base of the inflation kinds (see the module docstring)."""

    family = "inflation"
    keys = ("geometry", "model", "scene", "scenes", "fixed", "rtol")
    categories = ("geometry", "model", "scene")
    run_imports = ("lasmp.inflation", "lasmp.jobfile", "netCDF4")  # (netCDF4: PointTable.write)

    def sweepable(self) -> list[str]:
        return inflation_parameters() + super().sweepable()

    #: seconds a point of a scene with the option value (option, value), which integrates in time and
    #: costs far more than the kind's own ``seconds_per_point`` (the coupled extinction: 0.8 ms a point
    #: at rtol 1e-10 in 100-point batches, benchmarks/bench_cycle.py; with margin); a scene's cost is
    #: the kind's plus those of the values it has
    scene_seconds: dict = {("attenuation", "coupled"): 1e-3}

    def check_axis(self, values: np.ndarray) -> None:
        """Range of the kind's own axis (``depth`` ∈ [0, 1], ``ri`` > 0)."""

    #: solver settings a study of the kind may give besides rtol (``nodes``, ``time_rtol``: as the
    #: library's keywords, lasmp.params.checks.solver_settings); passed to every solve
    solver_keys: tuple = ()

    def solver_options(self, name: str, cfg: Mapping, rtol: float) -> dict:
        """The study's solver settings of :attr:`solver_keys` that it gives, checked."""
        given = {k: cfg[k] for k in self.solver_keys if k in cfg}
        try:
            _, _, nodes, time_rtol = solver_settings(rtol, None, given.get("nodes"), given.get("time_rtol"))
        except ValueError as error:
            raise ValueError(f"study {name!r}: {error}") from None
        checked = {"nodes": nodes, "time_rtol": time_rtol}
        return {k: checked[k] for k in given}

    def settings_of(self, spec: Mapping) -> dict:
        """The solver settings a job's spec carries (keywords of the solve)."""
        return {k: spec[k] for k in self.solver_keys if k in spec}

    def seconds_per_point_in(self, scene_dim: str, names, options) -> float:
        """Expected seconds a point in the costliest of the study's models or scenes (jobs are sized by it)."""
        if scene_dim == "model" or not self.scene_seconds:
            return self.seconds_per_point
        scenes = [scene_keywords(scene_dim, s, options)["scene"] for s in names]
        return max(self.seconds_per_point + sum(cost for (option, value), cost in self.scene_seconds.items()
                                                if sc[option] == value) for sc in scenes)

    def plan(self, name: str, cfg: Mapping, *, chunk_size: int | None = None, max_points: int | None = None) -> Study:
        self.check_study(name, cfg)
        raw, cfg = dict(cfg), {**DEFAULTS, **dict(cfg)}
        geometries = category("geometry", cfg.get("geometry", list(GEOMETRIES)), GEOMETRIES)
        scene_dim, scene_names, scenes = _scene_dim(name, cfg)
        cost = self.seconds_per_point_in(scene_dim, scene_names, scenes)
        chunk_size = cfg.get("chunk_size", chunk_size) or points_per_job(cost, self.settings.get("job_seconds"))
        sweep = dict(cfg["sweep"])
        check_size(name, {"geometry": len(geometries), scene_dim: len(scene_names),
                          **{p: sweep_size(p, spec) for p, spec in sweep.items()}}, cfg.get("max_points", max_points))
        values = {p: sweep_values(p, spec) for p, spec in sweep.items()}
        check_keys(f"study {name!r}: fixed", cfg["fixed"], inflation_parameters())
        fixed = {p: real(f"fixed.{p}", v) for p, v in cfg["fixed"].items()}
        both = set(fixed) & set(values)
        if both:
            raise ValueError(f"study {name!r}: {sorted(both)[0]!r} is both swept and fixed; keep one")
        if self.axis:
            self.check_axis(values[self.axis])
        rtol = real("rtol", cfg["rtol"])
        vocabulary.check_value("rtol", rtol)  # the range the solvers accept
        settings = self.solver_options(name, cfg, rtol)
        dims = {"geometry": geometries, scene_dim: scene_names, **{p: v.tolist() for p, v in values.items()}}
        study = Study(name, self.name, raw, dims, fixed, scenes, categories=("geometry", scene_dim))
        swept = {p: v for p, v in values.items() if p != self.axis}
        for geometry in geometries:
            try:
                check_grid(geometry, fixed, swept)
            except ValueError as error:
                raise ValueError(f"study {name!r}, {geometry}: {error}") from None
        self.check_study_doses(name, geometries, scene_dim, scene_names, scenes, fixed, swept, **self.dose_options(cfg))
        # The whole grid (categories included) in C order, cut into chunks of chunk_size points;
        # a job solves each (geometry, model/scene) of its chunk in one vectorised call.  Its spec
        # names its slice of the grid, not the points (they follow from dims): small specs.
        for number, start, stop in chunks(study.size, chunk_size):
            spec = {
                "kind": self.name,
                "scene_dim": scene_dim,
                "scene_options": scenes,
                "dims": dims,
                "fixed": fixed,
                "rtol": rtol,
                "start": start,
                "stop": stop,
                **settings,  # (only those given: a study without them keeps its jobs' names)
            }
            study.jobs.append(Job(name, f"{number:04d}-{job_hash(spec)}", spec))
        return study

    def check_study_doses(self, name, geometries, scene_dim, scene_names, scenes, fixed, swept, **options) -> None:
        """The photo-doses of every (geometry, model/scene) of the study at its grid's corners
        (:func:`check_corner_doses` with :meth:`check_doses`; ``options``: :meth:`dose_options`), so that a
        dose no job could run is refused when the study is planned, naming the study and the parameters,
        not in each of its jobs."""
        for geometry in geometries:
            for s in scene_names:
                scene = scene_keywords(scene_dim, s, scenes)
                try:
                    check_corner_doses(lambda params: self.check_doses(geometry, scene, params, **options),
                                       fixed, swept)
                except ValueError as error:
                    raise ValueError(f"study {name!r}, {geometry}, {scene_dim} {s!r}: {error}") from None

    def dose_options(self, cfg: Mapping) -> dict:
        """Keywords of :meth:`check_doses` from the study's (checked) config: none here."""
        return {}

    def check_doses(self, geometry: str, scene: Mapping, params: Mapping) -> None:
        """The checks the kind's solver runs on ``params`` (the grid's corners) before solving, its dose
        checks among them: :func:`lasmp.inflation.problem.check` (the programming light's doses at R̄i).

        ``scene``: ``{"model": ...}`` or ``{"scene": ...}`` (:func:`scene_keywords`).  Only numpy and the
        library's checks run: planning imports no solver's integrators (scipy), no plotting."""
        from lasmp.inflation.problem import check

        check(geometry, params=dict(params), **scene)

    def describe(self, spec: Mapping) -> str:
        dims = spec["dims"]
        swept = ", ".join(f"{d} ({len(v)})" for d, v in dims.items() if d not in ("geometry", spec["scene_dim"]))
        return (f"{self.name}: points {spec['start']}..{spec['stop'] - 1} ({spec['stop'] - spec['start']}) of "
                f"{'/'.join(dims['geometry'])} x {spec['scene_dim']} {'/'.join(dims[spec['scene_dim']])}"
                + (f" over {swept}" if swept else "") + f", rtol {spec['rtol']:g}")

    # -- one job ---------------------------------------------------------------------------
    def solve(self, geometry: str, scene: Mapping, x, params: Mapping, rtol: float, n: int) -> dict:
        """Results (name → array over the ``n`` points) of one (geometry, model/scene).

        ``x``: the values of the kind's axis at the points (None without an axis).
        """
        raise NotImplementedError

    def run(self, spec: Mapping):
        """Solve one batch of inflation points; return it over ``point`` (a :class:`lasmp.jobfile.PointTable`).

        It holds, along ``point`` (the flat index into the study's grid), every dimension's
        value (geometry, model/scene, swept parameters), the results and, as ``<name>_used``,
        the value each non-swept parameter took (the thesis default where the study gives
        none). (Not a Dataset: a solve job writes it without importing xarray.)
        """
        from lasmp.inflation import assemble
        from lasmp.jobfile import PointTable
        from lasmp.params.vocabulary import attrs_for

        self._settings = self.settings_of(spec)  # (the solver settings its solves take: solver_keys)
        scene_dim, points = spec["scene_dim"], grid_columns(spec["dims"], spec["start"], spec["stop"])
        n = spec["stop"] - spec["start"]
        swept = [p for p in points if p not in ("geometry", scene_dim)]
        numbers = {p: np.asarray(points[p], dtype=float) for p in swept}
        geometry, scene = np.asarray(points["geometry"]), np.asarray(points[scene_dim])
        out: dict = {}
        groups = list(dict.fromkeys(zip(geometry.tolist(), scene.tolist())))
        keywords = {sc: scene_keywords(scene_dim, sc, spec["scene_options"]) for _, sc in groups}
        read = set()
        for g, sc in groups:
            from lasmp.scene import resolve

            read |= set(assemble.effects(resolve(**keywords[sc]), g).parameters)
        used = {p: np.full(n, np.nan) for p in recorded_parameters(read) if p not in swept}
        for g, sc in groups:
            on = (geometry == g) & (scene == sc)
            params = {**spec["fixed"], **{p: v[on] for p, v in numbers.items() if p != self.axis}}
            params = {p: np.broadcast_to(v, (int(on.sum()),)) for p, v in params.items()}
            group = self.solve(g, keywords[sc], numbers[self.axis][on] if self.axis else None, params,
                               spec["rtol"], int(on.sum()))
            for name, value in group.items():
                out.setdefault(name, np.zeros(n, dtype=value.dtype))[on] = value
            for p, value in effective_parameters(g, params, list(used)).items():
                used[p][on] = value
        coords = {"point": np.arange(spec["start"], spec["stop"]), "geometry": ("point", geometry),
                  scene_dim: ("point", scene), **{p: ("point", v, attrs_for(p)) for p, v in numbers.items()},
                  **{f"{p}_used": ("point", v, attrs_for(p)) for p, v in used.items()}}
        variables = {name: ("point", v, attrs_for(name)) for name, v in out.items()}
        return PointTable(variables, coords, attrs={"job": json.dumps(dict(spec), sort_keys=True)})

    # -- combining ----------------------------------------------------------------------------
    def finish(self, ds, plan: Mapping):
        """Kind-specific last step of :meth:`combine`, lazily on the combined Dataset (default: none)."""
        return ds

    def combine(self, plan: Mapping, paths, out):
        """Stream the job files into the chunked, compressed store ``out`` (:mod:`lasmp.streaming`)."""
        from lasmp.streaming import combine_grid

        scene_dim = [d for d in ("model", "scene") if d in plan["dims"]][0]
        return combine_grid(paths, plan["dims"], out, categories=("geometry", scene_dim),
                            coords=used_coordinates(plan, self.axis), finish=lambda ds: self.finish(ds, plan),
                            attrs=provenance_attrs(plan, scenes=scene_provenance(plan)))

    def combines_in_memory(self, plan: Mapping, paths) -> bool:
        """A small grid only (:func:`lasmp.files.grid_in_memory`); a larger one streams through dask."""
        from lasmp.files import grid_in_memory

        return grid_in_memory(int(np.prod([len(v) for v in plan["dims"].values()], dtype=np.int64)), list(paths)[0])

    def schema(self) -> dict:
        from lasmp.config_schema import names

        return {
            "geometry": names("bodies (hollow cylinder, ball)", GEOMETRIES),
            "model": names("named scenes of the thesis (general, simple); a dimension 'model'", MODELS),
            "scene": names("scene names (general, simple, or names defined under `scenes`); a dimension 'scene'"),
            "scenes": {"description": "scene name -> options mapping for lasmp.scene.Scene", "type": "object",
                       "additionalProperties": {"type": "object"}},
            "fixed": {"description": "parameters held at a value other than the thesis default", "type": "object",
                      "propertyNames": {"enum": inflation_parameters()},
                      "additionalProperties": {"$ref": "#/$defs/real"}},
            "rtol": {"description": "relative tolerance of the solver (ri - Ri; the strip: curvature and stretch)",
                     "$ref": "#/$defs/real"},
            **{k: v for k, v in SOLVER_SCHEMA.items() if k in self.solver_keys},
        }


def scene_parameters(plan: Mapping) -> set:
    """Parameters the effects of the study's scenes read, on its geometries."""
    from lasmp.inflation import assemble
    from lasmp.scene import resolve

    dims = plan["dims"]
    scene_dim = "model" if "model" in dims else "scene"
    read = set()
    for g in dims["geometry"]:
        for s in dims[scene_dim]:
            read |= set(assemble.effects(resolve(**scene_keywords(scene_dim, s, plan["scenes"])), g).parameters)
    return read


def used_coordinates(plan: Mapping, axis: str | None = None) -> dict:
    """``<name>_used`` of every recorded parameter the study did not sweep, from the plan.

    Each over the dimensions its value depends on (geometry, and the swept parameters a default
    follows, as R̄i = 3 Ri does): found by varying one dimension at a time, then evaluated on the
    grid of those dimensions alone — the defaults are products of one-dimension functions, so
    this is the value at every point of the study's grid, computed without making that grid.
    """
    import xarray as xr

    from lasmp.store import attrs_for

    dims, fixed = plan["dims"], plan["fixed"]
    swept = {p: np.asarray(v, dtype=float) for p, v in dims.items()
             if p not in ("geometry", "model", "scene", axis)}
    geometries = list(dims["geometry"])
    first = {p: v[:1] for p, v in swept.items()}
    out = {}
    for name in recorded_parameters(scene_parameters(plan)):
        if name in swept or name == axis:
            continue

        def value(g, params):
            return effective_parameters(g, {**fixed, **first, **params}, [name])[name]

        deps = [p for p, v in swept.items() if any(np.unique(value(g, {p: v})).size > 1 for g in geometries)]
        by_geometry = len({float(np.ravel(value(g, {}))[0]) for g in geometries}) > 1
        grid = np.meshgrid(*[swept[p] for p in deps], indexing="ij") if deps else []
        cases = geometries if by_geometry else geometries[:1]
        values = np.stack([value(g, {p: c.ravel() for p, c in zip(deps, grid)}).reshape([len(swept[p]) for p in deps])
                           for g in cases])
        names = (["geometry"] if by_geometry else []) + deps
        out[f"{name}_used"] = xr.DataArray(values if by_geometry else values[0], dims=names, attrs=attrs_for(name))
    return out


def scene_provenance(plan: Mapping) -> dict:
    """Scene name -> all its options, for each model/scene of the study."""
    from lasmp.scene import Scene

    dims = plan["dims"]
    if "model" in dims:
        return {m: Scene.named(m).to_dict() for m in dims["model"]}
    if "scene" in dims:
        return {s: scene_keywords("scene", s, plan["scenes"])["scene"].to_dict() for s in dims["scene"]}
    return {}
