"""Cycles of one problem share their first loading path (lasmp.origami.cycle.shared_loading).

The first phase of a cycle depends on the problem, the first stage's load factor and the path
options only; inside ``shared_loading`` it is followed once and the later cycles take that path.
Their results must be those of the cycles run alone, bit for bit, and the path must be followed
again whenever one of the three differs.
"""

import numpy as np
import pytest
import xarray as xr

from lasmp.origami import cycle, patterns, shape_memory_cycle
from lasmp.studies import kind

#: cycles of one problem that differ after the loading: K*, the light, the recovery
PROGRAMMES = ({"Kstar": 1.0}, {"Kstar": 4.0}, {"light": {"T": 30.0}}, {"Kstar": 2.0, "recovery": 50.0})


def assert_same_cycle(a, b):
    xr.testing.assert_identical(a.history, b.history)
    for name in ("nodes_loaded", "nodes_temporary", "nodes_recovered"):
        assert np.array_equal(getattr(a, name), getattr(b, name), equal_nan=True), name
    assert (a.status, a.message, a.n_iterations) == (b.status, b.message, b.n_iterations)
    assert np.array_equal([a.fixity, a.recovery], [b.fixity, b.recovery], equal_nan=True)


@pytest.fixture
def loadings(monkeypatch):
    """The first loading paths actually followed (follow_path from the stress-free state), counted."""
    calls = []
    follow = cycle.follow_path

    def counted(model, u, eps, *args, **kwargs):
        if u is None:
            calls.append(kwargs.get("target"))
        return follow(model, u, eps, *args, **kwargs)

    monkeypatch.setattr(cycle, "follow_path", counted)
    return calls


def test_cycles_sharing_the_loading_equal_the_cycles_alone(loadings):
    problem = patterns.beelze()
    alone = [shape_memory_cycle(problem, **p) for p in PROGRAMMES]
    assert len(loadings) == len(PROGRAMMES)
    with cycle.shared_loading():
        shared = [shape_memory_cycle(problem, **p) for p in PROGRAMMES]
    assert len(loadings) == len(PROGRAMMES) + 1  # followed once for the four
    for a, b in zip(alone, shared):
        assert a.ok, a.message
        assert_same_cycle(a, b)
    assert alone[0].fixity != alone[1].fixity  # the cycles do differ after the loading


def test_the_loading_is_followed_again_for_another_problem_target_or_options(loadings):
    bird = patterns.bird()
    with cycle.shared_loading():
        shape_memory_cycle(bird, Kstar=1.0)
        shape_memory_cycle(bird, Kstar=2.0)  # shared
        shape_memory_cycle(patterns.bird(), Kstar=1.0)  # an equal problem, but another object
        shape_memory_cycle(bird, Kstar=1.0, stages=[{"load_factor": 0.5}])  # another first load factor
        shape_memory_cycle(bird, Kstar=1.0, initial_step=0.05)  # other path options
        shape_memory_cycle(bird, Kstar=1.0, initial_step=0.05)  # shared
    assert loadings == [1.0, 1.0, 0.5, 1.0]
    shape_memory_cycle(bird, Kstar=1.0)  # outside the context nothing is kept
    assert len(loadings) == 5


def test_a_study_job_shares_its_patterns_loading_and_equals_its_cycles_run_alone(loadings, caplog):
    job = kind("origami_cycle")
    cycles = [{"pattern": "bird", "Kstar": k, "label": f"bird-{k}", "point": {"Kstar": k}} for k in (0.5, 1.0, 2.0)]
    cycles.append({"pattern": "beelze", "Kstar": 1.0, "label": "beelze-1", "point": {"Kstar": 1.0}})
    with caplog.at_level("INFO", logger="lasmp.origami.cycle"):
        together = job.run({"kind": "origami_cycle", "cycles": cycles})
    assert loadings == [1.0, 1.0]  # one for the birds, one for the beelze
    assert sum("shared" in r.getMessage() for r in caplog.records) == 2
    for i, c in enumerate(cycles):
        alone = job.run({"kind": "origami_cycle", "cycles": [c]}).isel(cycle=0)
        # (the job pads its cycles to the longest history and the largest pattern: cut to this cycle's sizes)
        mine = together.isel(cycle=i).isel({d: slice(0, n) for d, n in alone.sizes.items()}).drop_vars("cycle")
        xr.testing.assert_identical(mine.drop_attrs(), alone.drop_vars("cycle").drop_attrs())


def test_a_shared_loading_that_passes_closed_counts_its_intersections_as_alone():
    # linear folds pushed past 180° (tests/origami/test_intersections.py): the panels pass through
    # each other during the loading, whose counts the later cycles take from the first
    problem = patterns.bird(offset=300.0, theta1=0.0)
    alone = [shape_memory_cycle(problem, Kstar=k) for k in (0.5, 2.0)]
    with cycle.shared_loading():
        unchecked = shape_memory_cycle(problem, Kstar=1.0, check_intersections=False)
        shared = [shape_memory_cycle(problem, Kstar=k) for k in (0.5, 2.0)]
    assert np.all(unchecked.history.intersecting_pairs.values == 0)
    for a, b in zip(alone, shared):
        assert_same_cycle(a, b)
        loading = a.history.phase.values == 0
        assert a.history.intersecting_pairs.values[loading].max() == 1 and a.first_intersection_step is not None
