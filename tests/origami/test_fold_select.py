"""Selectors of supports, loads, response and light by index or geometry, and a pattern built
from a configuration entry."""

import json
from pathlib import Path

import numpy as np
import pytest
from fold_helpers import miura_fold

from lasmp.origami import fold, shape_memory_cycle
from lasmp.origami.loads import NodalLoad, PanelFollowerLoad

DATA = Path(__file__).parents[1] / "data" / "fold"


@pytest.fixture(scope="module")
def sampler():
    return fold.read(DATA / "sampler_2d.fold")  # 1 mm squares; vertex 10 cut in two (node 13)


def test_node_selectors(sampler):
    sel = sampler.select_nodes
    assert sel(3).tolist() == [3] and sel([0, 5]).tolist() == [0, 5] and len(sel("all")) == 14
    assert sel({"y": "min"}).tolist() == [0, 1, 2, 3]
    assert sel({"x": "max", "y": "min"}).tolist() == [3]  # criteria intersect
    assert sel({"x": 1e-3}).tolist() == [1, 5, 9]  # a value (m)
    assert sel({"box": [[0, 0, 0], [1e-3, 1e-3, 0]]}).tolist() == [0, 1, 4, 5]
    assert sel({"near": [2e-3, 2e-3, 0], "radius": 1e-9}).tolist() == [10, 13]  # the cut's two copies
    assert sel({"nearest": [1.4e-3, 2.7e-3, 0]}).tolist() == [12]
    assert sel({"y": "min", "nearest": [2.2e-3, 0, 0]}).tolist() == [2]  # nearest among the selected
    assert sel([{"index": 0}, {"y": "max"}]).tolist() == [0, 12]  # a list of mappings: union
    with pytest.raises(ValueError, match="index out of range; expected 0 … 13"):
        sel({"index": [14]})
    with pytest.raises(ValueError, match="'near' needs a 'radius'"):
        sel({"near": [0, 0, 0]})


def test_edge_selectors(sampler):
    sel = sampler.select_edges
    assert set(sampler.assignment[e] for e in sel("folds")) == {"V", "M", "U"}
    assert set(sampler.assignment[e] for e in sel("bends")) == {"F", "J"}
    assert [sampler.assignment[e] for e in sel({"assignment": "M"})] == ["M"]
    assert sorted(sampler.assignment[e] for e in sel({"assignment": ["M", "V"]})) == ["M", "V", "V"]
    e = sel({"nearest": [1e-3, 0.5e-3, 0]})  # midpoint of edge 1-5
    assert sampler.edges[e].tolist() == [[1, 5]]
    assert all(sampler.kind[e] == "boundary" for e in sel({"kind": "boundary", "y": "min"}))


def test_supports_and_loads_from_entries(sampler):
    rows = fold.supports_from(sampler, [{"nodes": {"y": "min"}, "fix": "xz"}, {"nodes": 4, "fix": [0, 1, 1]}, (7, 1, 0, 0)])
    assert rows == [(0, 1, 0, 1), (1, 1, 0, 1), (2, 1, 0, 1), (3, 1, 0, 1), (4, 0, 1, 1), (7, 1, 0, 0)]
    with pytest.raises(ValueError, match="expected a string of axes"):
        fold.supports_from(sampler, [{"nodes": 0, "fix": "w"}])
    nodal, follower = fold.loads_from(sampler, [
        {"nodes": {"y": "max"}, "force": [0, 0, 1.0]},
        {"nodes": [11], "follower": "face", "magnitude": 2.0, "direction": [0, 0, -1]}], sampler.nodes)
    assert isinstance(nodal, NodalLoad) and nodal.nodes.tolist() == [12]
    assert isinstance(follower, PanelFollowerLoad)
    np.testing.assert_allclose(follower.force(sampler.nodes), [[0, 0, -2.0]])  # normal to face 5, downwards
    with pytest.raises(ValueError, match=r"loads\[0\]"):
        fold.loads_from(sampler, [{"nodes": 0, "push": 1}], sampler.nodes)


@pytest.mark.parametrize("entry, words", [
    ({"follower": "face"}, ["loads[0]", "'magnitude'"]),  # was a silent zero load
    ({"follower": "fce", "magnitude": 1.0}, ["follower 'fce'", "expected 'face'"]),
    ({"follower": {"fase": 1}, "magnitude": 1.0}, ["follower {'fase': 1}"]),
    ({"follower": {"face": 99}, "magnitude": 1.0}, ["follower face 99 is out of range", "faces"]),
    ({"follower": {"face": 1.5}, "magnitude": 1.0}, ["'loads[0] follower face' = 1.5", "integer"]),
    ({"follower": "face", "magnitude": np.nan}, ["'loads[0] magnitude' = nan"]),
    ({"follower": "face", "magnitude": 1.0, "direction": [0, 1]}, ["loads[0] direction", "three numbers"]),
    ({"follower": "face", "magnitude": 1.0, "direction": [1, 0, 0]},  # in the (flat) face's plane
     ["loads[0] (direction [1.0, 0.0, 0.0], nodes [11])", "perpendicular to its force's line", "cannot fix"]),
    ({"force": [0, 0]}, ["loads[0] force [0, 0]", "three numbers"]),
    ({"force": [0, 0, np.inf]}, ["'loads[0] force'", "finite"]),
])
def test_a_bad_load_entry_is_named(sampler, entry, words):
    with pytest.raises(ValueError) as info:
        fold.loads_from(sampler, [{"nodes": [11], **entry}], sampler.nodes)
    for w in words:
        assert w in str(info.value)


def test_the_config_schema_asks_a_follower_load_for_its_magnitude():
    """A study whose FOLD pattern has a follower load without a magnitude is refused at planning."""
    import yaml

    from lasmp.config_schema import validate_study

    from pathlib import Path

    study = yaml.safe_load((Path(__file__).parents[2] / "config" / "sweeps" / "miura_fold.yaml").read_text())
    validate_study("miura_fold", study)
    study["pattern"]["loads"] = [{"nodes": {"x": "min"}, "follower": "face", "direction": [0, 0, 1]}]
    with pytest.raises(ValueError, match=r"loads\.0.*'magnitude' is a dependency of 'follower'"):
        validate_study("miura_fold", study)


@pytest.mark.parametrize("selector, words", [
    ({"nearest": [0, 0]}, ["nearest must be [x, y, z]"]),
    ({"box": [0, 1]}, ["box must be [[x, y, z], [x, y, z]]"]),
    ({"near": [0, 0, 0], "radius": np.nan}, ["'node selector radius' = nan"]),
    ({"nearest": [0, 0, np.inf]}, ["finite numbers"]),
])
def test_a_bad_point_in_a_selector_is_named(sampler, selector, words):
    with pytest.raises(ValueError) as info:
        sampler.select_nodes(selector)
    for w in words:
        assert w in str(info.value)


def test_a_fold_source_that_is_neither_a_path_nor_a_mapping_is_named():
    with pytest.raises(ValueError, match=r"FOLD source \[1, 2\]: expected a path to a .fold file or a FOLD mapping"):
        fold.read([1, 2])


def test_fold_indices_number_the_folding_hinges_only(sampler):
    """Each fold edge (V, M, U) maps to its own folding hinge, 0 … n_folds − 1; a bend (F, J) or boundary edge
    has no folding hinge (−1), though F and J edges carry bending hinges of the same structure."""
    from lasmp.origami.fold.select import fold_indices

    supports = [{"nodes": {"y": "min"}, "fix": "xyz"}, {"nodes": {"nearest": [0, 1e-3, 0]}, "fix": "z"}]
    q = sampler.problem(supports=supports, loads=[], materials={"mu": 0.25e9, "KF": 1.0, "Kstar": 1.0})
    folds = fold_indices(q, sampler.edges_of("fold"))
    assert sorted(folds.tolist()) == list(range(q.structure.n_folds))
    assert np.all(fold_indices(q, sampler.edges_of("bend")) == -1)
    assert np.all(fold_indices(q, sampler.edges_of("boundary")) == -1)
