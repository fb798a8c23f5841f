"""Draw a study's figures from its store results/<study>.h5 as PNG and SVG (and GIF), and write
its exports (lasmp.pipeline.draw_figures).

A job of its own after the combine: if a figure cannot be drawn this job fails (Snakemake reports
it, shows this log and removes this job's files), while the store, the combine job's output,
stays complete and readable; after a fix the rerun draws again without recombining.
"""
import sys

sys.stderr = open(snakemake.log[0], "w", buffering=1)  # tracebacks go to the log

# (lasmp.files imports neither xarray nor dask: the decision below is made before either is imported)
from lasmp.files import IN_MEMORY_BYTES, stored_bytes  # noqa: E402

# A small store is read whole and drawn with dask hidden from xarray, as job.py does (importing
# dask.array costs a draw job about 0.5 s); a large one lazily, through dask. Decided before xarray
# is imported (xarray notes at its import whether dask is installed). A store that h5py cannot open
# goes the lazy way, where lasmp.open_study names what is wrong with it.
try:
    in_memory = stored_bytes(snakemake.input[0]) <= IN_MEMORY_BYTES
except OSError:
    in_memory = False
if in_memory:
    sys.modules.setdefault("dask", None)

from lasmp.gcfreeze import frozen_imports  # noqa: E402

with frozen_imports():  # the imports kept out of the collector's way while the figures are drawn
    import netCDF4  # noqa: E402, F401  (the engine the store is read with, lasmp.store.ENGINE)
    import lasmp.plots  # noqa: E402, F401  (xarray, matplotlib: what draw_figures uses)
    from lasmp.pipeline import draw_figures  # noqa: E402

draw_figures(snakemake.input[0], snakemake.params.figures, snakemake.params.exports, in_memory=in_memory)
