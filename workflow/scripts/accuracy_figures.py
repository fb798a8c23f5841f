"""Draw the work-precision figures (lasmp.plots.accuracy) as PNG and SVG."""
import sys

from lasmp.plots import save
from lasmp.plots.accuracy import work_precision_figure
from lasmp.store import open_store

sys.stderr = open(snakemake.log[0], "w", buffering=1)  # tracebacks go to the log
ds = open_store(snakemake.input[0])
for (problem, error), png, svg in zip(snakemake.params.figures, snakemake.output.png, snakemake.output.svg):
    save(work_precision_figure(ds, problem, error), png, svg)
