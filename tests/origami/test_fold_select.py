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


def test_a_configuration_entry_gives_the_problem_its_response_and_light(tmp_path):
    V = 20.0 / np.sqrt(1 + np.cos(np.radians(30.0)) ** 2 * np.tan(np.radians(60.0)) ** 2)
    (tmp_path / "miura.fold").write_text(json.dumps(miura_fold(2, 2, 20.0, 20.0, 60.0, V)))
    entry = {
        "fold": "miura.fold", "scheme": "N4B5", "KB": 10.0,
        "materials": {"mu": 0.25e9, "KF": 1.0, "Kstar": 1.0, "theta1": 10.0},
        "supports": [{"nodes": {"z": "min"}, "fix": "z"}, {"nodes": {"nearest": [0, 0, 0]}, "fix": "xyz"},
                     {"nodes": {"x": "max", "y": "min"}, "fix": "yz"}],
        "loads": [{"nodes": {"x": "min"}, "force": [2.0, 0, 0]}, {"nodes": {"x": "max"}, "force": [-2.0, 0, 0]}],
        "response": {"fold_angle": {"assignment": "V", "nearest": [0.02, 0.02, 0.0]}},
        "light": {"edges": {"assignment": "M"}},
        "options": {"initial_step": 0.2},
    }
    setup = fold.from_config(entry, base_dir=tmp_path)
    p, q = setup.pattern, setup.problem
    assert q.solver_options["initial_step"] == 0.2 and q.structure.theta1[0] == pytest.approx(np.radians(10.0))
    mountains = p.select_edges({"assignment": "M"})
    assert len(setup.light_folds) == len(mountains) and np.all(setup.light_folds >= 0)
    assert np.all(q.structure.hinge_modulus[setup.light_folds] == 1.0)
    # the response is the FOLD fold angle of the chosen valley (deg, valley > 0)
    e = p.select_edges({"assignment": "V", "nearest": [0.02, 0.02, 0.0]})[0]
    assert q.response(q.nodes, q.structure.hinge_rest_angle[: q.structure.n_folds]) == pytest.approx(p.fold_angle[e])
    r = shape_memory_cycle(q)
    assert r.ok and r.history["response"].values[-1] != pytest.approx(p.fold_angle[e], abs=1e-3)
    with pytest.raises(ValueError, match=r"unknown key 'load' \(did you mean 'loads'\?\)"):
        fold.from_config({**entry, "load": []}, base_dir=tmp_path)
    with pytest.raises(ValueError, match=r"light: edge \d+ \(B, boundary\) has no folding hinge"):
        fold.from_config({**entry, "light": {"edges": {"assignment": "B"}}}, base_dir=tmp_path)
    height = fold.response_from(p, q.structure, {"relative_height": {"top": {"z": "max"}, "bottom": {"z": "min"}}})
    assert height(q.nodes, None) == pytest.approx(1.0)
