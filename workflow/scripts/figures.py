"""Draw a study's figures from its combined store as PNG and SVG (and GIF), and write its
exports (lasmp.pipeline.draw_figures)."""
import sys

from lasmp.pipeline import draw_figures

sys.stderr = open(snakemake.log[0], "w", buffering=1)  # tracebacks go to the log
draw_figures(snakemake.input[0], snakemake.params.figures, snakemake.params.exports)
