"""Combine the work-precision problems into results/accuracy.h5 (lasmp.accuracy.combine)."""
import json
import sys

from lasmp.accuracy import combine
from lasmp.store import open_store, provenance, write_atomic

sys.stderr = open(snakemake.log[0], "w", buffering=1)  # tracebacks go to the log
parts = [open_store(path) for path in snakemake.input]
ds = combine(parts)
ds.attrs.update(provenance({"study": "accuracy", "problems": [json.loads(p.attrs["config"]) for p in parts]},
                          scenes={k: v for p in parts for k, v in json.loads(p.attrs["scene"]).items()}))
write_atomic(ds, snakemake.output[0])
