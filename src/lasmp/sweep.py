"""The generic part of a study: swept values, the grid, chunks of it, and job names.

A *study* is one entry of ``config["studies"]`` (config/config.yaml) or one file
config/sweeps/<name>.yaml.  Its kind (a module of :mod:`lasmp.studies`) says what one point
computes; this module only knows what every kind shares:

* :func:`sweep_values` — the values of one swept parameter: a list, or a range
  ``{start, stop, num, spacing: linear|log}``;
* :func:`category` — a category key (``geometry``, ``model``, ``patterns``): one name or a list;
* :class:`Study` and :class:`Job` — a validated study's dimensions and its jobs; a job's spec
  is plain data (JSON-serialisable) and its file is named by a hash of it (:func:`job_hash`),
  so a job is recomputed only when what it computes changes;
* :func:`grid_columns` and :func:`chunks` — the outer-product grid of the dimensions in C
  order, cut into consecutive chunks.
"""

from __future__ import annotations

import hashlib
import json
import re
from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np

from lasmp.params.checks import check_choice, check_range, suggest

SPACINGS = ("linear", "log")

_FLOAT = re.compile(r"^\s*[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?\s*$")


def real(name: str, value) -> float:
    """A config number as float; accepts YAML's ``1e5`` (a string in YAML 1.1)."""
    if isinstance(value, bool) or not (
        isinstance(value, (int, float)) or (isinstance(value, str) and _FLOAT.match(value))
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
        for key, end in (("start", start), ("stop", stop)):  # (a range to ±inf has no points to give)
            check_range(f"sweep.{name}.{key}", end)
        num = spec["num"]
        if isinstance(num, bool) or not isinstance(num, int) or num < 1:
            raise ValueError(f"sweep.{name}.num = {num!r} is not allowed: must be an integer >= 1")
        spacing = check_choice(f"sweep.{name}.spacing", spec.get("spacing", "linear"), SPACINGS)
        if spacing == "log":
            check_range(f"sweep.{name}.start", start, lower=0.0, lower_inclusive=False)
            check_range(f"sweep.{name}.stop", stop, lower=0.0, lower_inclusive=False)
            values = np.geomspace(start, stop, num)
        else:
            values = np.linspace(start, stop, num)
        if np.any(np.diff(values) == 0):  # (monotone: start == stop, or ends too close for num doubles)
            raise ValueError(f"sweep.{name} = {dict(spec)} gives repeated values ({values[1:][np.diff(values) == 0][0]:g}); "
                             "each value must appear once: give start != stop, or num: 1")
        return values
    if isinstance(spec, (list, tuple)) and spec:
        values = np.array([real(f"sweep.{name}[{i}]", v) for i, v in enumerate(spec)])
        if len(np.unique(values)) != len(values):
            raise ValueError(f"sweep.{name} = {list(spec)} has repeated values; each value must appear once")
        return values
    raise ValueError(
        f"sweep.{name} = {spec!r} is not allowed: give a non-empty list of numbers or "
        "{start, stop, num, spacing: linear|log}"
    )


def sweep_size(name: str, spec) -> int:
    """How many values :func:`sweep_values` would give, without making them (for the size guard)."""
    if isinstance(spec, Mapping) and isinstance(spec.get("num"), int) and not isinstance(spec.get("num"), bool):
        return max(int(spec["num"]), 0)
    if isinstance(spec, (list, tuple)):
        return len(spec)
    return len(sweep_values(name, spec))  # (raises the error that names what is wrong)


#: largest grid a study may have unless its config says otherwise (``max_points``): about what
#: this project's 2-core machine solves in a few minutes (inflation ~10 µs a point) and stores
#: in a few hundred MB; raise it in the config for a bigger study.
MAX_POINTS = 5_000_000


#: seconds of work a job is sized for when the study gives no ``chunk_size``: large enough that a
#: job's start-up (importing xarray and the solvers, ~1 s) is a small part of it, small enough that
#: a study still spreads over the cores
JOB_SECONDS = 3.0


def points_per_job(seconds_per_point: float, job_seconds: float | None = None) -> int:
    """Points per job for a kind that costs ``seconds_per_point`` (measured on this machine)."""
    target = JOB_SECONDS if job_seconds is None else float(job_seconds)
    return max(1, int(target / max(seconds_per_point, 1e-12)))


def check_size(study: str, sizes: Mapping[str, int], max_points) -> int:
    """The grid's number of points; a ValueError with the size and how to raise the limit if too big."""
    total = 1
    for n in sizes.values():
        total *= int(n)
    limit = MAX_POINTS if max_points is None else max_points
    if isinstance(limit, bool) or not isinstance(limit, int) or limit < 1:
        raise ValueError(f"study {study!r}: max_points = {limit!r} is not allowed: must be an integer >= 1")
    if total > limit:
        shape = " x ".join(f"{n} {d}" for d, n in sizes.items())
        raise ValueError(
            f"study {study!r} has {total:,} points ({shape}), more than max_points = {limit:,}; "
            "make the sweep coarser, or raise the limit with `max_points: <n>` in the study (or in "
            "config/config.yaml for every study)"
        )
    return total


def category(key: str, value, choices) -> list[str]:
    """A category key (``geometry``, ``model``, ``patterns``): one name or a list of distinct names."""
    names = [value] if isinstance(value, str) else list(value)
    if not names:
        raise ValueError(f"{key} is empty; allowed values: {', '.join(map(repr, choices))}")
    for name in names:
        check_choice(key, name, choices)
    if len(set(names)) != len(names):
        raise ValueError(f"{key} = {names} has repeated names")
    return names


def check_keys(where: str, mapping: Mapping, allowed) -> None:
    """Reject keys of ``mapping`` that are not ``allowed``, with a "did you mean"."""
    for key in mapping:
        if key not in allowed:
            raise ValueError(
                f"{where}: unknown key {key!r}{suggest(key, allowed)}; allowed keys: "
                f"{', '.join(map(repr, allowed))}"
            )


def job_hash(spec: Mapping) -> str:
    """Ten hex digits of SHA-1 over the job's canonical JSON: same work, same name."""
    return hashlib.sha1(json.dumps(spec, sort_keys=True).encode()).hexdigest()[:10]


@dataclass(frozen=True)
class Job:
    """One solver job: the file it writes and everything its script needs (``spec``, plain data)."""

    study: str
    name: str
    spec: dict

    @property
    def path(self) -> str:
        """``results/<study>/jobs/<name>.h5``."""
        return f"results/{self.study}/jobs/{self.name}.h5"


@dataclass
class Study:
    """A validated study: its kind, dimensions (in order, with their values) and its jobs.

    ``dims`` maps each dimension of the combined Dataset to its coordinate values:
    first the categories (``geometry`` and ``model``/``scene``, or ``pattern``),
    then the swept parameters in the order the config gives them.
    """

    name: str
    kind: str
    config: dict
    dims: dict
    fixed: dict = field(default_factory=dict)
    scenes: dict = field(default_factory=dict)
    jobs: list = field(default_factory=list)
    categories: tuple = ()
    settings: dict = field(default_factory=dict)

    @property
    def category_dims(self) -> list[str]:
        return [d for d in self.dims if d in self.categories]

    @property
    def sweep_dims(self) -> list[str]:
        """The swept dimensions a figure can run along: those of two values or more (a parameter
        swept over one value is, for the figures, a fixed one: :attr:`single_dims`)."""
        return [d for d in self.dims if d not in self.categories and len(self.dims[d]) > 1]

    @property
    def single_dims(self) -> dict:
        """Swept dimensions of one value, with it: each figure selects them (its data then has none)."""
        return {d: v[0] for d, v in self.dims.items() if d not in self.categories and len(v) == 1}

    @property
    def path(self) -> str:
        return f"results/{self.name}.h5"

    @property
    def size(self) -> int:
        """Number of grid points."""
        return int(np.prod([len(v) for v in self.dims.values()], dtype=np.int64))

    def plan(self) -> dict:
        """What a combine job needs, as plain data."""
        return {"name": self.name, "kind": self.kind, "dims": self.dims, "fixed": self.fixed,
                "config": self.config, "scenes": self.scenes, "settings": self.settings}


def grid_columns(dims: Mapping[str, list], start: int = 0, stop: int | None = None) -> dict[str, list]:
    """The points ``start:stop`` of the outer-product grid of ``dims`` (C order), one list per dimension.

    Computed from the flat indices (``numpy.unravel_index``), so a chunk costs its own size,
    whatever the size of the grid.
    """
    shape = tuple(len(v) for v in dims.values())
    total = int(np.prod(shape, dtype=np.int64))
    stop = total if stop is None else min(stop, total)
    flat = np.arange(start, stop, dtype=np.int64)
    index = np.unravel_index(flat, shape) if shape else ()
    return {d: np.asarray(values)[i].tolist() for (d, values), i in zip(dims.items(), index)}


def chunks(total: int, size: int):
    """``(number, start, stop)`` of consecutive chunks of ``size`` points covering ``range(total)``."""
    return [(n, start, min(start + size, total)) for n, start in enumerate(range(0, total, size))]
