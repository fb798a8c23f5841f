"""From a study in a sweep config to the solver jobs that compute it.

A *study* is one entry of ``config["studies"]`` (config/config.yaml) or one file
config/sweeps/<name>.yaml.  It names what to compute (``kind``), for which bodies
(``geometry``) or origami ``patterns``, under which ``model`` or ``scene``, and the
parameters to sweep (lists, or ranges with linear or log spacing)::

    kind: temporary_radius
    geometry: [cylinder, ball]
    model: [general, simple]
    sweep:
      T: {start: 1.0, stop: 1.0e+6, num: 100, spacing: log}
    fixed:
      sigma0: 2000.0

The categories and swept parameters span an outer-product grid.  :func:`plan_study`
cuts it into jobs: one inflation job takes ``chunk_size`` consecutive grid points and
solves those of each (geometry, model/scene) in one vectorised call; one origami job
runs one shape-memory cycle of one (pattern, K*).  A job's spec is plain data
(JSON-serialisable dicts and lists of floats) and its file is named by a hash of it,
so a job is recomputed only when what it computes changes: adding or editing one
study never touches another's files.

The JSON schemas in workflow/schemas/ check the shape of a study; this module
checks what a schema cannot say well (value ranges, which names a kind accepts)
with messages that name the key and what is allowed.
"""

from __future__ import annotations

import hashlib
import itertools
import json
import re
from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np

from lasmp.params.checks import check_choice, check_range, suggest
from lasmp.params.inflation import GEOMETRIES
from lasmp.scene import NAMED as NAMED_SCENES

#: Inflation parameters (SI) a study may sweep or fix; thesis Tables 2.1-2.3.
INFLATION_PARAMETERS = ("Ri", "Ro", "Rbar_i", "mu1", "mu2", "sigma0", "A", "B", "power", "T")

#: What each kind computes, the extra sweep axis it needs, and its category dims.
KINDS = {
    "temporary_radius": {"axis": None, "family": "inflation"},  # ri in the stress-free state (2.28, 2.52)
    "alpha_profile": {"axis": "depth", "family": "inflation"},  # alpha against depth d (2.23, 2.29)
    "pressure_path": {"axis": "ri", "family": "inflation"},  # Delta P against ri (2.27, 2.51)
    "origami_cycle": {"axis": None, "family": "origami"},  # shape-memory cycle (ch. 4)
}
MODELS = tuple(NAMED_SCENES)  # the thesis's general and simple solutions
PATTERNS = ("bird", "beelze", "beelze_n", "kresling")  # functions of lasmp.origami.patterns
SPACINGS = ("linear", "log")

#: Study keys and their defaults (after schema validation).
DEFAULTS = {"rtol": 1e-10, "fixed": {}, "sweep": {}, "scenes": {}, "description": ""}

#: names that results/<name> already means (figures; the accuracy target's store)
RESERVED = ("figures", "accuracy", "logs")

_FLOAT = re.compile(r"^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$")


def real(name: str, value) -> float:
    """A config number as float; accepts YAML's ``1e5`` (a string in YAML 1.1)."""
    if isinstance(value, bool) or not (
        isinstance(value, (int, float)) or (isinstance(value, str) and _FLOAT.match(value.strip()))
    ):
        raise ValueError(f"{name} = {value!r} is not a number")
    return float(value)


def sweep_values(name: str, spec) -> np.ndarray:
    """The values of one swept parameter: a list, or ``{start, stop, num, spacing}``.

    ``spacing: linear`` (default) gives ``numpy.linspace``; ``spacing: log`` gives
    ``numpy.geomspace`` and needs positive ends.
    """
    if isinstance(spec, Mapping):
        unknown = set(spec) - {"start", "stop", "num", "spacing"}
        if unknown:
            key = sorted(unknown)[0]
            raise ValueError(
                f"sweep.{name}: unknown key {key!r}{suggest(key, ['start', 'stop', 'num', 'spacing'])}; "
                "allowed keys: 'start', 'stop', 'num', 'spacing'"
            )
        for key in ("start", "stop", "num"):
            if key not in spec:
                raise ValueError(f"sweep.{name}: a range needs 'start', 'stop' and 'num' (missing {key!r})")
        start, stop = real(f"sweep.{name}.start", spec["start"]), real(f"sweep.{name}.stop", spec["stop"])
        num = spec["num"]
        if isinstance(num, bool) or not isinstance(num, int) or num < 1:
            raise ValueError(f"sweep.{name}.num = {num!r} is not allowed: must be an integer >= 1")
        spacing = check_choice(f"sweep.{name}.spacing", spec.get("spacing", "linear"), SPACINGS)
        if spacing == "log":
            check_range(f"sweep.{name}.start", start, lower=0.0, lower_inclusive=False)
            check_range(f"sweep.{name}.stop", stop, lower=0.0, lower_inclusive=False)
            return np.geomspace(start, stop, num)
        return np.linspace(start, stop, num)
    if isinstance(spec, (list, tuple)) and spec:
        values = np.array([real(f"sweep.{name}[{i}]", v) for i, v in enumerate(spec)])
        if len(np.unique(values)) != len(values):
            raise ValueError(f"sweep.{name} = {list(spec)} has repeated values; each value must appear once")
        return values
    raise ValueError(
        f"sweep.{name} = {spec!r} is not allowed: give a non-empty list of numbers or "
        "{start, stop, num, spacing: linear|log}"
    )


def _names(key: str, value, choices) -> list[str]:
    """A category key (``geometry``, ``model``, ``patterns``): one name or a list."""
    names = [value] if isinstance(value, str) else list(value)
    if not names:
        raise ValueError(f"{key} is empty; allowed values: {', '.join(map(repr, choices))}")
    for name in names:
        check_choice(key, name, choices)
    if len(set(names)) != len(names):
        raise ValueError(f"{key} = {names} has repeated names")
    return names


@dataclass(frozen=True)
class Job:
    """One solver job: the file it writes and everything its script needs."""

    study: str
    name: str
    spec: dict

    @property
    def path(self) -> str:
        """``results/<study>/batch/<name>.h5`` (inflation) or ``…/cycle/<name>.h5`` (origami)."""
        folder = "cycle" if KINDS[self.spec["kind"]]["family"] == "origami" else "batch"
        return f"results/{self.study}/{folder}/{self.name}.h5"


@dataclass
class Study:
    """A validated study: its dimensions (in order, with their values) and its jobs.

    ``dims`` maps each dimension of the combined Dataset to its coordinate values:
    first the categories (``geometry`` and ``model``/``scene``, or ``pattern``),
    then the swept parameters in the order the config gives them.
    """

    name: str
    kind: str
    config: dict
    dims: dict
    fixed: dict
    scenes: dict = field(default_factory=dict)
    jobs: list = field(default_factory=list)

    @property
    def family(self) -> str:
        return KINDS[self.kind]["family"]

    @property
    def category_dims(self) -> list[str]:
        return [d for d in self.dims if d in ("geometry", "model", "scene", "pattern")]

    @property
    def sweep_dims(self) -> list[str]:
        return [d for d in self.dims if d not in self.category_dims]

    @property
    def path(self) -> str:
        return f"results/{self.name}.h5"


def job_hash(spec: Mapping) -> str:
    """Ten hex digits of SHA-1 over the job's canonical JSON: same work, same name."""
    return hashlib.sha1(json.dumps(spec, sort_keys=True).encode()).hexdigest()[:10]


def _allowed_sweep(kind: str) -> list[str]:
    if KINDS[kind]["family"] == "origami":
        return ["Kstar"]
    axis = KINDS[kind]["axis"]
    return list(INFLATION_PARAMETERS) + ([axis] if axis else [])


def _check_keys(where: str, mapping: Mapping, allowed) -> None:
    for key in mapping:
        if key not in allowed:
            raise ValueError(
                f"{where}: unknown key {key!r}{suggest(key, allowed)}; allowed keys: "
                f"{', '.join(map(repr, allowed))}"
            )


def _scene_dim(name: str, cfg: Mapping) -> tuple[str, list[str], dict]:
    """The model/scene dimension: its name, its values and the scenes' options."""
    if "model" in cfg and "scene" in cfg:
        raise ValueError(f"study {name!r}: give either 'model' or 'scene', not both")
    if "scene" not in cfg:
        return "model", _names("model", cfg.get("model", ["general"]), MODELS), {}
    defined = dict(cfg.get("scenes", {}))
    allowed = list(MODELS) + [s for s in defined if s not in MODELS]
    names = _names("scene", cfg["scene"], allowed)
    options = {s: dict(defined[s]) if s in defined else {"named": s} for s in names}
    for s in names:  # a scene's options are checked now, not in a job
        try:
            _scene_kwargs("scene", s, options)
        except ValueError as error:
            raise ValueError(f"study {name!r}: scenes.{s}: {error}") from None
    return "scene", names, options


def plan_study(name: str, cfg: Mapping, *, chunk_size: int = 100) -> Study:
    """Check one study and cut it into jobs.

    Parameters
    ----------
    name : str
        Study name; the combined store is ``results/<name>.h5``.
    cfg : mapping
        The study as in the config (see the module docstring).
    chunk_size : int
        Parameter points per inflation job (the study's own ``chunk_size`` wins).

    Raises
    ------
    ValueError
        Naming the key, its value and what is allowed.
    """
    if name in RESERVED or not re.fullmatch(r"[A-Za-z0-9][A-Za-z0-9_.-]*", name):
        raise ValueError(
            f"study name {name!r} is not allowed: use letters, digits, '_', '-' and '.', "
            f"and none of {', '.join(RESERVED)}"
        )
    kind = check_choice(f"study {name!r}: kind", cfg.get("kind"), KINDS)
    family = KINDS[kind]["family"]
    allowed = ["kind", "description", "sweep", "chunk_size"]
    allowed += (
        ["geometry", "model", "scene", "scenes", "fixed", "rtol"] if family == "inflation" else ["patterns"]
    )
    _check_keys(f"study {name!r}", cfg, allowed)
    raw, cfg = dict(cfg), {**DEFAULTS, **dict(cfg)}
    chunk_size = cfg.get("chunk_size", chunk_size)
    if isinstance(chunk_size, bool) or not isinstance(chunk_size, int) or chunk_size < 1:
        raise ValueError(f"chunk_size = {chunk_size!r} is not allowed: must be an integer >= 1")
    sweep = dict(cfg["sweep"])
    _check_keys(f"study {name!r}: sweep", sweep, _allowed_sweep(kind))
    axis = KINDS[kind]["axis"]
    if axis and axis not in sweep:
        raise ValueError(f"study {name!r}: kind {kind!r} needs sweep.{axis}")
    values = {p: sweep_values(p, spec) for p, spec in sweep.items()}
    if family == "origami":
        return _plan_origami(name, kind, raw, values)

    _check_keys(f"study {name!r}: fixed", cfg["fixed"], INFLATION_PARAMETERS)
    fixed = {p: real(f"fixed.{p}", v) for p, v in cfg["fixed"].items()}
    both = set(fixed) & set(values)
    if both:
        raise ValueError(f"study {name!r}: {sorted(both)[0]!r} is both swept and fixed; keep one")
    if "depth" in values:
        check_range("sweep.depth", values["depth"], lower=0.0, upper=1.0)
    if "ri" in values:
        check_range("sweep.ri", values["ri"], lower=0.0, lower_inclusive=False, unit="m")
    rtol = real("rtol", cfg["rtol"])
    check_range("rtol", rtol, lower=0.0, upper=1.0, lower_inclusive=False, upper_inclusive=False)
    geometries = _names("geometry", cfg.get("geometry", list(GEOMETRIES)), GEOMETRIES)
    scene_dim, scene_names, scenes = _scene_dim(name, cfg)
    dims = {"geometry": geometries, scene_dim: scene_names, **{p: v.tolist() for p, v in values.items()}}
    study = Study(name, kind, raw, dims, fixed, scenes)

    grid = [g.ravel() for g in np.meshgrid(*values.values(), indexing="ij")] if values else []
    # Physical ranges (Ro > Ri, Rbar_i >= Ri, ...) checked now, for the whole grid, not in a job.
    params = {**fixed, **{p: g for p, g in zip(values, grid) if p != KINDS[kind]["axis"]}}
    for geometry in geometries:
        try:
            _effective_parameters(geometry, params)
        except ValueError as error:
            raise ValueError(f"study {name!r}, {geometry}: {error}") from None
    # The whole grid (categories included) in C order, cut into chunks of chunk_size points;
    # a job solves each (geometry, model/scene) of its chunk in one vectorised call.
    full = [list(col) for col in zip(*itertools.product(*dims.values()))]
    for number, start in enumerate(range(0, len(full[0]), chunk_size)):
        stop = min(start + chunk_size, len(full[0]))
        spec = {
            "kind": kind,
            "scene_dim": scene_dim,
            "scene_options": scenes,
            "points": {d: col[start:stop] for d, col in zip(dims, full)},
            "fixed": fixed,
            "rtol": rtol,
            "start": start,
            "stop": stop,
        }
        study.jobs.append(Job(name, f"{number:04d}-{job_hash(spec)}", spec))
    return study


def _plan_origami(name: str, kind: str, cfg: Mapping, values: Mapping) -> Study:
    patterns = _names("patterns", cfg.get("patterns", list(PATTERNS)), PATTERNS)
    if "Kstar" in values:
        check_range("sweep.Kstar", values["Kstar"], lower=0.0)
    kstars = values["Kstar"].tolist() if "Kstar" in values else [None]
    dims = {"pattern": patterns, **({"Kstar": kstars} if "Kstar" in values else {})}
    study = Study(name, kind, dict(cfg), dims, {})
    for pattern, kstar in itertools.product(patterns, kstars):
        spec = {"kind": kind, "pattern": pattern, "Kstar": kstar}
        label = f"{pattern}-{'default' if kstar is None else f'{kstar:.6g}'}-{job_hash(spec)}"
        study.jobs.append(Job(name, label, spec))
    return study


def _figures(study: Study):
    """(file stem, plot function of lasmp.plots, selection, x dimension) of a study's figures.

    The stem is the study's name followed by the values of the categories the figure
    selects, leaving out categories with a single value.
    """

    def stem(sel):
        return "_".join([study.name] + [str(v) for d, v in sel.items() if len(study.dims[d]) > 1])

    if study.family == "origami":
        if "Kstar" in study.dims:
            return [(study.name, "kstar_sweep", {}, "Kstar")]
        return [(stem({"pattern": p}), "origami_cycle", {"pattern": p}, None) for p in study.dims["pattern"]]
    scene_dim = study.category_dims[1]
    swept = study.sweep_dims
    out = []
    for g in study.dims["geometry"]:
        if study.kind in ("alpha_profile", "pressure_path") and len(swept) == 1:
            out.append((stem({"geometry": g}), study.kind, {"geometry": g}, swept[0]))
        elif study.kind == "temporary_radius" and len(swept) == 1:
            out.append((stem({"geometry": g}), "temporary_radius_curve", {"geometry": g}, swept[0]))
        elif study.kind == "temporary_radius" and len(swept) == 2:
            for s in study.dims[scene_dim]:
                sel = {"geometry": g, scene_dim: s}
                out.append((stem(sel), "temporary_radius_map", sel, swept[0]))
    return out


def figure_specs(studies: Mapping[str, Study]) -> dict[str, dict]:
    """Figure file stem -> ``{study, plot, sel, x}`` for every study that has a standard figure.

    Inflation: alpha against depth and the Delta P - ri path per geometry; the
    temporary radius against one swept parameter per geometry, or over two as a map
    per geometry and model/scene.  Origami: shapes and paths per pattern, or the
    temporary shape against K*.  Other shapes of study are stored, not drawn.
    """
    figures = {}
    for study in studies.values():
        for stem, plot, sel, x in _figures(study):
            if stem in figures:
                raise ValueError(f"figure name {stem!r} of study {study.name!r} is also a figure of study "
                                 f"{figures[stem]['study']!r}; rename one of the studies")
            figures[stem] = {"study": study.name, "plot": plot, "sel": sel, "x": x}
    return figures


def plan(config: Mapping, sweeps: Mapping[str, Mapping] = ()) -> dict[str, Study]:
    """All studies of a run: ``config["studies"]`` plus one per sweep file.

    Parameters
    ----------
    config : mapping
        The Snakemake config (config/config.yaml, merged with any ``--configfile``).
    sweeps : mapping of str to mapping
        Study name (the file's stem) to its contents, from config/sweeps/*.yaml.
    """
    chunk_size = int(config.get("chunk_size", 100))
    studies = dict(config.get("studies") or {})
    for sname in sweeps:
        if sname in studies:
            raise ValueError(f"study {sname!r} is defined twice: in the config and in config/sweeps/{sname}.yaml")
    studies.update(sweeps)
    return {n: plan_study(n, s, chunk_size=chunk_size) for n, s in studies.items()}


# --- running one job ------------------------------------------------------------------


def _scene_kwargs(scene_dim: str, name: str, options: Mapping) -> dict:
    """``model=`` for a model dimension, ``scene=`` (a lasmp.scene.Scene) for a scene one."""
    if scene_dim == "model":
        return {"model": name}
    from lasmp.scene import Scene

    opts = options[name]
    return {"scene": Scene.named(opts["named"]) if "named" in opts else Scene(opts)}


def _effective_parameters(geometry: str, params: Mapping) -> dict:
    """Every inflation parameter's value at each point, as the library resolves defaults."""
    from lasmp.params.inflation import inflation_parameters

    resolved = inflation_parameters(geometry, INFLATION_PARAMETERS, params)
    return {p: resolved[p] for p in INFLATION_PARAMETERS}


def _solve_group(kind: str, geometry: str, scene: Mapping, x, params: Mapping, rtol: float, n: int) -> dict:
    """Results for the ``n`` points of one (geometry, model/scene), in one vectorised call each."""
    from lasmp import inflation

    data = {}
    if kind == "alpha_profile":
        data["alpha"] = inflation.alpha_profile(geometry, x, **scene, **params)
    if kind == "pressure_path":
        for network in ("original", "second", "total"):
            data[f"dP_{network}"] = inflation.pressure_difference(geometry, x, network=network, **scene, **params)
    if kind in ("temporary_radius", "pressure_path"):
        # A path's temporary radius depends on the other parameters only: solve each once.
        rows = np.stack([params[p] for p in params], axis=-1) if params else np.zeros((n, 0))
        unique, inverse = np.unique(rows, axis=0, return_inverse=True) if params else (rows[:1], np.zeros(n, int))
        res = inflation.temporary_radius_result(
            geometry, rtol=rtol, **scene, **{p: unique[:, i] for i, p in enumerate(params)}
        )
        for name, value in (("ri_temp", res.x), ("status", res.status), ("error", res.error), ("nfev", res.nfev)):
            data[name] = np.broadcast_to(np.asarray(value), unique.shape[:1])[inverse.reshape(-1)]
    return {k: np.broadcast_to(v, (n,)) for k, v in data.items()}


def run_inflation_batch(spec: Mapping):
    """Solve one batch of inflation points; return it as a Dataset over ``point``.

    The Dataset holds, along ``point`` (the flat index into the study's grid), every
    dimension's value (geometry, model/scene, swept parameters), the results and, as
    ``<name>_used``, the value each non-swept inflation parameter took (the thesis
    default where the study gives none).
    """
    import xarray as xr

    from lasmp.store import attrs_for

    kind, scene_dim, points = spec["kind"], spec["scene_dim"], spec["points"]
    n = spec["stop"] - spec["start"]
    axis = KINDS[kind]["axis"]
    swept = [p for p in points if p not in ("geometry", scene_dim)]
    numbers = {p: np.asarray(points[p], dtype=float) for p in swept}
    geometry, scene = np.asarray(points["geometry"]), np.asarray(points[scene_dim])
    out: dict = {}
    used = {p: np.full(n, np.nan) for p in INFLATION_PARAMETERS if p not in swept}
    for g, sc in dict.fromkeys(zip(geometry.tolist(), scene.tolist())):
        on = (geometry == g) & (scene == sc)
        params = {**spec["fixed"], **{p: v[on] for p, v in numbers.items() if p != axis}}
        params = {p: np.broadcast_to(v, (int(on.sum()),)) for p, v in params.items()}
        group = _solve_group(kind, g, _scene_kwargs(scene_dim, sc, spec["scene_options"]),
                             numbers[axis][on] if axis else None, params, spec["rtol"], int(on.sum()))
        for name, value in group.items():
            out.setdefault(name, np.zeros(n, dtype=value.dtype))[on] = value
        for p, value in _effective_parameters(g, params).items():
            if p in used:
                used[p][on] = value
    coords = {"point": np.arange(spec["start"], spec["stop"]), "geometry": ("point", geometry),
              scene_dim: ("point", scene), **{p: ("point", v, attrs_for(p)) for p, v in numbers.items()},
              **{f"{p}_used": ("point", v, attrs_for(p)) for p, v in used.items()}}
    variables = {name: ("point", v, attrs_for(name)) for name, v in out.items()}
    return xr.Dataset(variables, coords=coords, attrs={"job": json.dumps(dict(spec), sort_keys=True)})


def run_origami_cycle(spec: Mapping):
    """Run one shape-memory cycle of one (pattern, K*); return it as a Dataset.

    The Dataset holds the cycle's history over ``step`` (``load_factor``, ``phase``
    0 = loading the original structure, 1 = unloading the irradiated one,
    ``displacement``, ``fold_angle``, ``response``), the original, irradiated
    (loaded) and temporary node coordinates over (node, xyz), the triangulated
    panels, and the cycle's ``status``, ``message`` and response at the loaded and
    temporary states.
    """
    import xarray as xr

    from lasmp.origami import patterns, shape_memory_cycle
    from lasmp.store import attrs_for

    problem = getattr(patterns, spec["pattern"])()
    result = shape_memory_cycle(problem, Kstar=spec["Kstar"])
    history = result.history
    response = history["response"]
    loaded = history["phase"].values == 0
    ds = history.drop_attrs(deep=False)
    ds["response"].attrs = {k: response.attrs[k] for k in ("units", "long_name") if k in response.attrs}
    xyz = ("node", "xyz")
    ds["nodes_original"] = (xyz, problem.nodes, {"units": "m", "long_name": "original (stress-free) shape"})
    ds["nodes_loaded"] = (xyz, result.nodes_loaded, {"units": "m", "long_name": "irradiated shape (loaded, eps = 1)"})
    ds["nodes_temporary"] = (xyz, result.nodes_temporary, {"units": "m", "long_name": "temporary shape"})
    ds["triangles"] = (("triangle", "corner"), np.asarray(problem.triangles, dtype=np.int64),
                       {"long_name": "node indices of the panels' triangles (-1 pads)"})
    ok = result.status == 0
    ds["response_loaded"] = ((), response.values[loaded][-1] if loaded.any() else np.nan, ds["response"].attrs)
    ds["response_temporary"] = ((), response.values[-1] if ok else np.nan, ds["response"].attrs)
    ds["response_name"] = ((), response.attrs.get("response_name", "response"))
    ds["response_units"] = ((), response.attrs.get("units", ""))
    ds["response_long_name"] = ((), response.attrs.get("long_name", "response"))
    ds["status"] = ((), result.status, attrs_for("status"))
    ds["message"] = ((), result.message)
    ds["n_increments"] = ((), result.n_increments, {"long_name": "converged increments of both phases"})
    ds["n_iterations"] = ((), result.n_iterations, {"long_name": "Newton iterations of both phases"})
    ds["irradiation_residual"] = ((), result.irradiation_residual,
                                  {"units": "N", "long_name": "out-of-balance force removed after irradiation"})
    coords = {"pattern": spec["pattern"], "triangle": np.arange(ds.sizes["triangle"]), "corner": np.arange(3),
              "Kstar_used": ((), float(history.attrs["Kstar"]), attrs_for("Kstar")),
              "KF_used": ((), float(problem.KF), {"units": "N", "long_name": "rotational modulus per length KF"})}
    if spec["Kstar"] is not None:
        coords["Kstar"] = ((), float(spec["Kstar"]), attrs_for("Kstar"))
    return ds.assign_coords(coords).assign_attrs(job=json.dumps(dict(spec), sort_keys=True))


def run_job(spec: Mapping):
    """Run one planned job (inflation batch or origami cycle); return its Dataset."""
    if KINDS[spec["kind"]]["family"] == "origami":
        return run_origami_cycle(spec)
    return run_inflation_batch(spec)


# --- combining a study ----------------------------------------------------------------


def scene_provenance(study_plan: Mapping) -> dict:
    """Scene name -> all its options, for each model/scene of the study."""
    from lasmp.scene import Scene

    dims = study_plan["dims"]
    if "model" in dims:
        return {m: Scene.named(m).to_dict() for m in dims["model"]}
    if "scene" in dims:
        return {s: _scene_kwargs("scene", s, study_plan["scenes"])["scene"].to_dict() for s in dims["scene"]}
    return {}


def _one_temporary_radius_per_path(ds, rtol: float):
    """Drop ``ri`` from a path study's temporary radius, status, error and nfev.

    The temporary shape does not depend on the path's ri, but each batch holding part
    of a path solved it again; the batches agree within the solver's tolerance
    (checked).  The solve kept is the first along ri that did not converge, if any
    (a failure is never hidden), else the first.
    """
    ri_temp = ds["ri_temp"]
    first = ri_temp.isel(ri=0)
    ok = (ds["status"] == 0) & (ds["status"].isel(ri=0) == 0)
    spread = (abs(ri_temp - first) / abs(first)).where(ok)
    if float(spread.max(skipna=True).fillna(0.0)) > 10 * rtol:
        raise ValueError(f"the batches' temporary radii of one path differ by more than 10 rtol ({rtol:g})")
    pick = (ds["status"] != 0).argmax("ri")
    for name in ("ri_temp", "status", "error", "nfev"):
        ds[name] = ds[name].isel(ri=pick, drop=True)
    return ds


def combine_study(study_plan: Mapping, paths) -> "xr.Dataset":
    """One labelled Dataset for a study from its per-job files.

    Parameters
    ----------
    study_plan : mapping
        ``name``, ``kind``, ``dims`` (dimension -> values), ``fixed``, ``config`` and
        ``scenes`` of the study (see workflow/rules/common.smk).
    paths : iterable of path
        The study's per-job files.
    """
    from lasmp import store

    parts = [store.open_store(p) for p in paths]
    dims = study_plan["dims"]
    if KINDS[study_plan["kind"]]["family"] == "origami":
        ints = {v: -1 for p in parts for v in p.data_vars if p[v].dtype.kind in "iu" and p[v].ndim}
        ds = store.pad_concat(parts, list(dims), fill_value=ints)
        for d, values in dims.items():
            if ds[d].values.tolist() != list(values):
                raise ValueError(f"the cycles' {d!r} values {ds[d].values.tolist()} are not the plan's {list(values)}")
        ds = store.squeeze_constant(ds, ["KF_used"] + (["Kstar_used"] if "Kstar" in dims else []))
    else:
        ds = store.combine_points(parts, dims)
        ds = store.squeeze_constant(ds, [v for v in ds.coords if v.endswith("_used")])
        if study_plan["kind"] == "pressure_path":
            ds = _one_temporary_radius_per_path(ds, real("rtol", study_plan["config"].get("rtol", DEFAULTS["rtol"])))
    ds.attrs = store.provenance(study_plan["config"], scenes=scene_provenance(study_plan))
    ds.attrs["study"] = json.dumps(study_plan["name"])
    ds.attrs["kind"] = json.dumps(study_plan["kind"])
    return store.label(ds)
