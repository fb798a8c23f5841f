"""Draw one figure from a combined store (see lasmp.plots.draw) as PNG and SVG."""
import sys

from lasmp import plots
from lasmp.store import open_store

sys.stderr = open(snakemake.log[0], "w", buffering=1)  # tracebacks go to the log
figure = plots.draw(open_store(snakemake.input[0]), snakemake.params.spec)
plots.save(figure, snakemake.output.png, snakemake.output.svg)
