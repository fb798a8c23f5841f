"""Write results/summary.json and results/summary.tsv: per study, points, converged, failed (lasmp.summary)."""
import sys

from lasmp import summary
from lasmp.pipeline import load_run

sys.stderr = open(snakemake.log[0], "w", buffering=1)  # tracebacks go to the log
run = load_run(snakemake.config)
table = summary.run_summary(run)
summary.write({n: table[n] for n in snakemake.params.studies if n in table}, snakemake.output.json,
              snakemake.output.tsv)
