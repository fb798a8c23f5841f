"""Measure one problem of the work-precision study (lasmp.accuracy.measure) and store it."""
import sys

from lasmp.accuracy import PROBLEMS, measure
from lasmp.store import provenance, write_atomic

sys.stderr = open(snakemake.log[0], "w", buffering=1)  # tracebacks go to the log
spec = snakemake.params.spec
ds = measure(spec["name"], repeats=spec["repeats"], warmup=spec["warmup"], tolerances=spec["tolerances"])
ds.attrs.update(provenance(spec, scenes={spec["name"]: PROBLEMS[spec["name"]].scene}))
write_atomic(ds, snakemake.output[0])
