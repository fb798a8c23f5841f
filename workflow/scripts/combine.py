"""Combine a study's per-job files into results/<study>.h5 (lasmp.studies.combine_study).

Every job file is read back first (checksums verified); one that cannot be read — truncated,
damaged — is named in the log, removed and recomputed (lasmp.studies.heal) before the study
is combined, streaming the job files one at a time into a chunked, compressed store. The
study's previous store is not touched until the new one is complete (written beside it and
renamed; the rule marks its output `update`, so Snakemake does not delete it first, and
restores it if this job fails: from a hard link to it, lasmp.pipeline.keep_stores_by_link). Its figures are drawn by the study's draw job (draw.py), so a
figure that fails never takes the store with it.
"""
import sys

sys.stderr = open(snakemake.log[0], "w", buffering=1)  # tracebacks go to the log

from lasmp.studies import kind  # noqa: E402 - (imports neither xarray nor dask)

# A study combined in memory (every one but a large grid) is combined with dask hidden from xarray,
# as job.py does: importing dask.array costs about 1 s. Decided from the job files by h5py, before
# xarray is imported (xarray notes at its import whether dask is installed). A first job file that
# h5py cannot read goes the streaming way, and heal() below names and recomputes it.
try:
    in_memory = kind(snakemake.params.plan["kind"]).combines_in_memory(snakemake.params.plan, snakemake.input)
except (OSError, KeyError):
    in_memory = False
if in_memory:
    sys.modules.setdefault("dask", None)

from lasmp.gcfreeze import frozen_imports  # noqa: E402

with frozen_imports():  # the imports kept out of the collector's way while the study is combined
    import netCDF4  # noqa: E402, F401  (the engine job files and stores are read and written with)
    import lasmp.streaming  # noqa: E402, F401  (xarray, h5py: what every kind's combine uses)
    from lasmp.studies import combine_study, heal  # noqa: E402


def log(text):
    print(text, file=sys.stderr)
    print(f"[{snakemake.params.plan['name']}] {text}", file=sys.__stderr__)


healed = heal(snakemake.params.plan, snakemake.input, log=log)
if healed:
    log(f"recomputed {len(healed)} damaged job file(s)")
combine_study(snakemake.params.plan, snakemake.input, snakemake.output[0])
if not snakemake.params.draws:  # say so: a sweep its kind draws no figure of gets its store only
    plan = snakemake.params.plan
    swept = [d for d in plan["config"].get("sweep") or {} if len(plan["dims"].get(d, ())) > 1]
    log(f"no figure for this study (kind {plan['kind']!r}, swept: {', '.join(swept) or 'nothing'}): this kind draws "
        "none for such a sweep (which sweeps get figures: README, 'Adding a study'); the store holds every point")
