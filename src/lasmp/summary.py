"""What a run produced, per study: points, how many converged, which failed and why, where it is.

:func:`study_summary` reads one combined store (lazily: only its ``status``) and counts its
solver outcomes with the codes of :mod:`lasmp.status`; :func:`run_summary` does it for every
study of a run whose store exists.  The workflow writes the result as results/summary.json
(and a table, results/summary.tsv, for the Snakemake report) and prints
:func:`format_table` when a run ends, so points or cycles that did not converge are never
silent.
"""

from __future__ import annotations

import json
from collections.abc import Mapping
from pathlib import Path

from lasmp import status as codes

#: outcomes that are not failures: converged, and the work-precision study's "not measured"
NOT_FAILURES = (codes.CONVERGED, codes.code("work_precision", "not_measured"))


def study_summary(study, figures=(), results: str | Path = ".") -> dict:
    """Summary of one study's store (it must exist).

    Parameters
    ----------
    study : lasmp.sweep.Study
    figures : sequence of str
        The study's figure stems.
    results : path
        The directory the ``results/`` paths are relative to.

    Returns
    -------
    dict
        ``study``, ``kind``, ``points`` (grid size), ``store``, ``figures``, and where the
        store has a ``status``: ``outcomes`` (how many solver outcomes it holds and what
        they are of), ``converged``, ``failed`` (code → count and message), ``not_measured``.

    Raises
    ------
    lasmp.store.CorruptFiles
        Naming the store, if its status cannot be read.
    """
    import netCDF4
    import numpy as np

    path = Path(results) / study.path
    out = {"study": study.name, "kind": study.kind, "points": study.size, "store": study.path,
           "figures": [f"results/figures/{stem}.png" for stem in figures]}
    from lasmp.files import reading

    # netCDF-C's own reader (netCDF4), not xarray's: only the status variables are read (integer codes, no CF
    # decoding to do: no masking either). With h5netcdf's (50 ms a store to resolve every variable's dimension
    # scales) and lasmp.store's xarray, the summary Snakemake prints at the end of a run took 0.5-1.0 s for the
    # default study's 16 stores; now 0.12-0.22 s
    with reading(path), netCDF4.Dataset(path, "r") as f:
        f.set_auto_mask(False)
        names = [v for v in f.variables if v == "status" or v.startswith("status_")]
        tallies = {}
        for name in names:  # status, and e.g. status_rec of the recovery solve
            values, counts = np.unique(np.asarray(f.variables[name][...]), return_counts=True)
            tallies[name] = ({int(v): int(c) for v, c in zip(values, counts)}, list(f.variables[name].dimensions))
    if not tallies:
        out["outcomes"] = 0
        out["note"] = "closed form or fixed quadrature: no solver status"
        return out
    tally, dims = tallies.pop("status") if "status" in tallies else tallies.pop(next(iter(tallies)))
    out.update(_counted(tally))
    out["outcome_dims"] = dims
    for name, (other, _) in tallies.items():  # further solves of each point, counted the same way
        out[name] = _counted(other)
    return out


def _counted(tally: Mapping[int, int]) -> dict:
    """outcomes, converged, not_measured and failed (code → count and message) of a tally."""
    return {"outcomes": int(sum(tally.values())), "converged": tally.get(codes.CONVERGED, 0),
            "not_measured": tally.get(NOT_FAILURES[1], 0),
            "failed": {str(c): {"count": n, "message": codes.describe(c)} for c, n in sorted(tally.items())
                       if c not in NOT_FAILURES}}


def run_summary(run, results: str | Path = ".") -> dict:
    """Study name → :func:`study_summary` for every study of ``run`` whose store exists."""
    return {name: study_summary(study, run.figures_of(name), results)
            for name, study in run.studies.items() if (Path(results) / study.path).exists()}


def failures(entry: Mapping) -> int:
    """Failed solves of a study, its further solves (``status_*``) included."""
    extra = [v for k, v in entry.items() if k.startswith("status_") and isinstance(v, Mapping)]
    return sum(f["count"] for e in (entry, *extra) for f in e.get("failed", {}).values())


def format_table(summary: Mapping) -> str:
    """The run's summary as a few lines of text, one per study (failures spelled out)."""
    lines = ["lasmp run summary (results/summary.json):",
             f"  {'study':<20} {'kind':<18} {'points':>9} {'converged':>10} {'failed':>7}  store"]
    for name, e in summary.items():
        converged = e.get("converged", "-") if e.get("outcomes") else "-"
        if e.get("outcomes") and e["outcomes"] != e["points"]:  # fewer solves than points (a pressure path)
            converged = f"{converged} of {e['outcomes']}"
        lines.append(f"  {name:<20} {e['kind']:<18} {e['points']:>9,} {converged!s:>10} {failures(e):>7}  {e['store']}")
        for code, f in e.get("failed", {}).items():
            lines.append(f"      status {code}: {f['count']} x {f['message']}")
        for key, extra in e.items():
            if key.startswith("status_") and isinstance(extra, Mapping):
                for code, f in extra.get("failed", {}).items():
                    lines.append(f"      {key} {code}: {f['count']} x {f['message']}")
    figures = sum(len(e["figures"]) for e in summary.values())
    lines.append(f"  figures: {figures} in results/figures/ (PNG and SVG)")
    return "\n".join(lines)


def write(summary: Mapping, json_path, tsv_path=None) -> None:
    """results/summary.json, and a table (TSV) of the same for the report; both written atomically."""
    from lasmp.store import atomic_path

    with atomic_path(json_path) as tmp:
        tmp.write_text(json.dumps(summary, indent=2, sort_keys=False))
    if tsv_path is not None:
        rows = ["study\tkind\tpoints\toutcomes\tconverged\tfailed\tfailed by status\tstore"]
        for name, e in summary.items():
            by = "; ".join(f"{c}: {f['count']} ({f['message']})" for c, f in e.get("failed", {}).items())
            rows.append("\t".join(str(v) for v in (name, e["kind"], e["points"], e.get("outcomes", 0),
                                                    e.get("converged", ""), failures(e), by or "-", e["store"])))
        with atomic_path(tsv_path) as tmp:
            tmp.write_text("\n".join(rows) + "\n")
