"""Keep Python's cyclic garbage collector off the objects a process keeps for good.

A job (workflow/scripts/*.py) imports xarray, matplotlib, scipy …: some hundreds of thousands of
objects (modules, functions, classes) that live as long as the process, and Snakemake's own
process holds its modules and the plan of every study once the workflow is parsed. CPython's
collector traverses every tracked object at each full collection, and work that allocates many
objects — drawing a figure, building the DAG of jobs — triggers such collections again and
again. :func:`gc.freeze` moves the objects alive now to a permanent generation that collections
skip; the collector stays on for everything allocated afterwards, so the work's own reference
cycles are still freed. Objects frozen are never freed: only what the process keeps to its end
anyway should be frozen.

Measured (this host, 2026-12-17; collection time from ``gc.callbacks``): a draw job spent
0.17–0.52 s in the collector, 0.015–0.25 s with its imports frozen; an origami solve job 0.088 s
against 0.004 s; the no-op rerun of the default study (Snakemake's process, the workflow
frozen once parsed) took 1.50–1.83 s (mean 1.62 s) against 1.70–2.06 s (mean 1.86 s), alternating.

Library code need not call this: it is for the processes' entry points, the job scripts (the
Snakefile calls :func:`gc.freeze` itself once the workflow is parsed).
"""

from __future__ import annotations

import gc
from collections.abc import Iterator
from contextlib import contextmanager


@contextmanager
def frozen_imports() -> Iterator[None]:
    """Run the block (a job's imports) with the collector paused, then freeze what is alive.

    The collector is on again after the block, whatever the block raised.
    """
    was_enabled = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        gc.freeze()
        if was_enabled:
            gc.enable()

