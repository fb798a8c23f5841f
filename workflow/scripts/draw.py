"""Draw a study's figures from its store results/<study>.h5 as PNG and SVG (and GIF), and write
its exports (lasmp.pipeline.draw_figures).

A job of its own after the combine: if a figure cannot be drawn this job fails (Snakemake reports
it, shows this log and removes this job's files), while the store, the combine job's output,
stays complete and readable; after a fix the rerun draws again without recombining.
"""
import sys

sys.stderr = open(snakemake.log[0], "w", buffering=1)  # tracebacks go to the log

import h5py  # noqa: E402

#: a store of at most this many bytes in memory is drawn from memory (lasmp.streaming.IN_MEMORY_BYTES,
#: not imported: that would import xarray, see below)
IN_MEMORY_BYTES = 64 << 20


def stored_bytes(path):
    """Bytes of all of the file's arrays once read (h5py: shapes and types only, no data read)."""
    sizes = []
    with h5py.File(path, "r") as f:
        f.visititems(lambda _, item: sizes.append(item.size * item.dtype.itemsize)
                     if isinstance(item, h5py.Dataset) else None)
    return sum(sizes)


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

from lasmp.pipeline import draw_figures  # noqa: E402

draw_figures(snakemake.input[0], snakemake.params.figures, snakemake.params.exports, in_memory=in_memory)
