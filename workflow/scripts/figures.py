"""Draw a study's figures from its combined store (lasmp.plots.draw) as PNG and SVG."""
import sys

from lasmp import plots
from lasmp.store import open_store

sys.stderr = open(snakemake.log[0], "w", buffering=1)  # tracebacks go to the log
store = open_store(snakemake.input[0])
for i, spec in enumerate(snakemake.params.specs):
    plots.save(plots.draw(store, spec), snakemake.output[2 * i], snakemake.output[2 * i + 1])
