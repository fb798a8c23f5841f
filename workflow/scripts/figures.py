"""Draw a study's figures from its combined store (lasmp.plots.draw) as PNG and SVG."""
import sys

from lasmp import open_study, plots

sys.stderr = open(snakemake.log[0], "w", buffering=1)  # tracebacks go to the log
store = open_study(snakemake.input[0])  # lazily: each figure reads only what it draws
for i, spec in enumerate(snakemake.params.specs):
    plots.save(plots.draw(store, spec), snakemake.output[2 * i], snakemake.output[2 * i + 1])
