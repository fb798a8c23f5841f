"""What every study kind is: the protocol of :mod:`lasmp.studies`' plug-ins.

A kind says which parameters it sweeps, how it cuts a study into jobs, how one job runs, how
the jobs combine and which figures it draws.  The generic pieces (grid, chunks, hashing)
are :mod:`lasmp.sweep`'s.  Kind modules import only light modules at their top (numpy,
the vocabulary, the registries): the Snakefile plans every study at parse time and must not
pay for the solvers, matplotlib or mpmath; those are imported inside :meth:`StudyKind.run`,
:meth:`StudyKind.combine` and the drawing functions.
"""

from __future__ import annotations

import json
from collections.abc import Mapping

from lasmp.studies._names import check_name
from lasmp.sweep import Study, check_keys, real

#: keys every study may have
COMMON_KEYS = ("kind", "description", "sweep", "chunk_size", "max_points")


class StudyKind:
    """Base of the study kinds.

    Attributes
    ----------
    name : str
        The ``kind:`` of a study config.
    family : str
        ``"inflation"``, ``"origami"`` or ``"benchmark"`` (what the jobs run).
    description : str
        One line: what each point computes.
    keys : tuple of str
        Config keys of this kind besides :data:`COMMON_KEYS`.
    categories : tuple of str
        Category dimensions of its stores (``geometry``, ``model``/``scene``, ``pattern``…).
    store_variables : tuple of str
        Variables every store of this kind holds (``lasmp.open_study`` refuses a store of the kind
        without them, as no complete store).
    axis : str or None
        A sweep key the kind needs (``depth``, ``ri``), or None.
    default_target : bool
        Whether ``snakemake`` (``make run``) computes its studies by default; a kind that
        times things (the work-precision study) runs only when asked for by name.
    priority : int
        Snakemake's priority of its studies' jobs (solves and combine): of the jobs ready to run,
        those of higher priority start first.  The longest work first (origami cycles, whose
        figures are animated) keeps the 2 cores busy to the end of a run: the many short jobs fill
        the gaps, instead of one long combine running alone after them.
    run_imports : tuple of str
        The modules :meth:`run` imports (it imports them itself, on first use): a solve job imports
        them first, with the cyclic garbage collector paused and then frozen out of the way of its
        work (:func:`lasmp.gcfreeze.frozen_imports`, workflow/scripts/job.py).
    """

    name = ""
    family = ""
    description = ""
    keys: tuple = ()
    categories: tuple = ()
    store_variables: tuple = ()
    axis: str | None = None
    default_target = True
    priority = 0
    run_imports: tuple = ()
    seconds_per_point = 1e-5
    settings: dict = {}

    # -- planning -------------------------------------------------------------------------
    def sweepable(self) -> list[str]:
        """Parameter names a study of this kind may sweep."""
        return [self.axis] if self.axis else []

    def check_study(self, name: str, cfg: Mapping) -> None:
        """The checks every kind shares: the study's name and keys."""
        check_name(name)
        check_keys(f"study {name!r}", cfg, COMMON_KEYS + self.keys)
        chunk = cfg.get("chunk_size")
        if chunk is not None and (isinstance(chunk, bool) or not isinstance(chunk, int) or chunk < 1):
            raise ValueError(f"chunk_size = {chunk!r} is not allowed: must be an integer >= 1")
        if "sweep" in cfg and not isinstance(cfg["sweep"], Mapping):
            raise ValueError(f"study {name!r}: sweep = {cfg['sweep']!r} is not allowed: give a mapping "
                             "parameter -> values (or leave the key out for a single point)")
        if "sweep" in cfg and not cfg["sweep"]:
            raise ValueError(f"study {name!r}: sweep is empty: give at least one parameter -> values "
                             "(or leave the key out for a single point)")
        check_keys(f"study {name!r}: sweep", dict(cfg.get("sweep") or {}), self.sweepable())
        if self.axis and self.axis not in (cfg.get("sweep") or {}):
            raise ValueError(f"study {name!r}: kind {self.name!r} needs sweep.{self.axis}")

    def plan(self, name: str, cfg: Mapping, *, chunk_size: int | None = None, max_points: int | None = None) -> Study:
        """Check one study and cut it into jobs (ValueError naming the key at fault)."""
        raise NotImplementedError

    # -- running, combining, drawing --------------------------------------------------------
    def run(self, spec: Mapping):
        """Run one job (its spec from :meth:`plan`); return its Dataset, or a :class:`lasmp.jobfile.PointTable`
        (a grid kind's points along ``point``, written without importing xarray)."""
        raise NotImplementedError

    def combine(self, plan: Mapping, paths, out):
        """Write the study's labelled store ``out`` from its job files (``plan``: :meth:`Study.plan`)."""
        raise NotImplementedError

    def combines_in_memory(self, plan: Mapping, paths) -> bool:
        """Whether :meth:`combine` holds the study in memory, without dask (default: it does).

        Asked by the combine job before xarray is imported, which then hides dask from it (importing
        dask.array costs a combine about 1 s; workflow/scripts/combine.py): so this reads the job
        files with h5py only, if at all.
        """
        return True

    def describe(self, spec: Mapping) -> str:
        """One line: what a job of this kind computes (for its log)."""
        return f"{self.name} job"

    def figures(self, study: Study) -> list[dict]:
        """The study's figures: ``{stem, plot, sel, x, options}`` each (``plot`` = "module:function")."""
        return []

    # -- the config schema ---------------------------------------------------------------------
    def schema(self) -> dict:
        """JSON-schema properties of :attr:`keys` (see :mod:`lasmp.config_schema`)."""
        return {}


def figure_stem(study: Study, selection: Mapping) -> str:
    """The study's name followed by the selected categories' values (single-valued ones left out)."""
    return "_".join([study.name] + [str(v) for d, v in selection.items() if len(study.dims[d]) > 1])


def figure(stem: str, plot: str, sel: Mapping | None = None, x: str | None = None, *, caption: str = "",
           category: str = "", **options) -> dict:
    """One figure spec (plain data: it goes into the Snakefile's params).

    ``caption`` (reStructuredText: what the figure shows, which thesis figure it reproduces)
    and ``category`` (``inflation``, ``origami``, ``accuracy``) are for the Snakemake report.
    """
    out = {"stem": stem, "plot": plot, "sel": dict(sel or {}), "x": x}
    if options:
        out["options"] = options
    if caption:
        out["caption"] = caption
    if category:
        out["category"] = category
    return out


def study_line(study: Study) -> str:
    """The study's description from its config, as a caption's last sentence (or "")."""
    text = str(study.config.get("description", "")).strip()
    return f" Study ``{study.name}``" + (f": {text}" if text else "") + "."


#: thesis figures drawn by a curve over a swept parameter: parameter → {geometry: figure}
THESIS_CURVES = {
    "Rbar_i": {"cylinder": "2.4", "ball": "2.9"},
    "T": {"cylinder": "2.5", "ball": "2.10"},
    "sigma0": {"cylinder": "2.6", "ball": "2.11"},
}


def thesis(figure_number: str | None) -> str:
    """``" Reproduces Fig. N of the thesis."`` or, without a number, that it goes beyond it."""
    return f" Reproduces Fig. {figure_number} of the thesis." if figure_number else " Beyond the thesis's figures."


def provenance_attrs(plan: Mapping, scenes: Mapping | None = None, config: Mapping | None = None) -> dict:
    """A combined store's attrs: provenance (:func:`lasmp.store.provenance`), the study and its kind.

    ``config``: the configuration to record, if not the plan's (``lasmp.open_study`` knows a store
    by its ``study`` and ``kind``, so every kind's combine writes them here).
    """
    from lasmp import store

    attrs = store.provenance(plan["config"] if config is None else config, scenes=scenes)
    attrs["study"] = json.dumps(plan["name"])
    attrs["kind"] = json.dumps(plan["kind"])
    return attrs


def check_program(study: str, program, numbers: tuple[str, ...], choices: Mapping | None = None) -> list[dict] | None:
    """A study's ``program`` key as plain data (a multi-stage programme; ValueError naming the stage).

    Parameters
    ----------
    study : str
        The study's name, for the messages.
    program : list of mapping or None
        The stages as the config gives them; None: no programme (the study's own parameters).
    numbers : tuple of str
        Keys a stage may give as a number, or as the key itself (a reference to the study's swept
        or fixed parameter of that name at each point).
    choices : mapping, optional
        Keys a stage may give as one of a few names (key → allowed names), e.g. the strip's face.
    """
    if program is None:
        return None
    choices = dict(choices or {})
    keys = ", ".join(repr(k) for k in (*numbers, *choices))
    if not isinstance(program, (list, tuple)) or not program:
        raise ValueError(f"study {study!r}: program = {program!r} is not allowed: give a non-empty list of stages, "
                         f"mappings of {keys}")
    out = []
    for j, stage in enumerate(program, 1):
        where = f"study {study!r}: program stage {j}"
        if not isinstance(stage, Mapping):
            raise ValueError(f"{where} = {stage!r} is not a mapping of {keys}")
        one = {}
        for key, value in stage.items():
            if key in choices:
                if value not in choices[key]:
                    raise ValueError(f"{where}: {key} = {value!r} is not allowed; allowed values: "
                                     f"{', '.join(map(repr, choices[key]))}")
                one[key] = value
            elif key not in numbers:
                raise ValueError(f"{where}: unknown key {key!r}; allowed keys: {keys}")
            elif value == key:  # a reference to the study's own parameter
                one[key] = key
            else:
                try:
                    one[key] = real(f"{where}: {key}", value)
                except ValueError:
                    raise ValueError(f"{where}: {key} = {value!r} is not allowed: give a number or {key!r} (the "
                                     f"study's {key} at each point)") from None
        out.append(one)
    return out
