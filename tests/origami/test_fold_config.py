"""A FOLD pattern in a study config: checked in full when the study is planned, every error
naming the file, the study and the key; the job's spec pins the file's content."""

import copy
import json
import shutil
from pathlib import Path

import pytest

from lasmp.studies.origami_cycle import OrigamiCycle
from lasmp import studies
from lasmp.pipeline import load_run

DATA = Path(__file__).resolve().parents[1] / "data" / "fold"
ENTRY = {
    "fold": "patterns/strip.fold",
    "materials": {"mu": 2.5e8, "KF": 1.0, "Kstar": 1.0},
    "supports": [{"nodes": {"x": 0.0}, "fix": "xyz"}, {"nodes": {"nearest": [0.01, 0.0, 0.0]}, "fix": "z"}],
    "loads": [{"nodes": {"x": "max"}, "force": [0.0, 0.0, 0.1]}],
    "light": {"edges": {"kind": "fold", "x": 0.01}},
}
SOURCE = "config/sweeps/x.yaml"


@pytest.fixture(autouse=True)
def workdir(tmp_path, monkeypatch):
    (tmp_path / "patterns").mkdir()
    shutil.copy(DATA / "two_folds_strip.fold", tmp_path / "patterns" / "strip.fold")
    monkeypatch.chdir(tmp_path)
    return tmp_path


def plan(study):
    return load_run({"studies": {}}, {"x": (SOURCE, study)})


def entry(**changes):
    out = copy.deepcopy(ENTRY)
    for key, value in changes.items():
        if value is None:
            out.pop(key)
        else:
            out[key] = value
    return out


def test_a_fold_entry_plans_and_its_job_carries_the_resolved_file(workdir):
    run = plan({"kind": "origami_cycle", "patterns": ["bird", entry(name="two_folds")]})
    study = run.studies["x"]
    assert study.dims["pattern"] == ["bird", "two_folds"]
    cycles = OrigamiCycle.cycles(study)
    spec = cycles[1]
    assert spec["pattern"] == "two_folds" and spec["fold"]["fold"] == str(workdir / "patterns" / "strip.fold")
    assert len(spec["fold"]["sha256"]) == 64 and json.loads(json.dumps(spec)) == spec  # plain data
    assert "fold" not in cycles[0]  # the named pattern's cycle is as before
    assert [job.spec["cycles"] for job in study.jobs] == [cycles[:1], cycles[1:]]  # one pattern a job
    assert run.exports_of("x") == ["results/x/fold/bird-default.fold", "results/x/fold/two_folds-default.fold"]
    figures = {stem: run.figures[stem] for stem in run.figures_of("x")}
    assert sorted(figures) == ["x_bird", "x_two_folds"]
    assert "Reproduces Fig. 4.2" in figures["x_bird"]["caption"]
    assert "the FOLD pattern two_folds" in figures["x_two_folds"]["caption"]
    assert "Beyond the thesis" in figures["x_two_folds"]["caption"]
    animation = figures["x_two_folds"]["animation"]
    assert animation["plot"] == "lasmp.plots.origami:cycle_animation" and "load factor" in animation["caption"]
    # the file's stem names the pattern without name:
    assert plan({"kind": "origami_cycle", "pattern": entry()}).studies["x"].dims["pattern"] == ["strip"]


def test_editing_the_fold_file_renames_its_job_and_nothing_else(workdir):
    before = {j.name for j in plan({"kind": "origami_cycle", "patterns": ["bird", entry()]}).studies["x"].jobs}
    path = workdir / "patterns" / "strip.fold"
    data = json.loads(path.read_text())
    data["vertices_coords"][3] = [3.2, 0]
    path.write_text(json.dumps(data))
    after = {j.name for j in plan({"kind": "origami_cycle", "patterns": ["bird", entry()]}).studies["x"].jobs}
    assert before & after == {n for n in before if n.startswith("bird-")}
    assert len(after - before) == 1


@pytest.mark.parametrize("change, words", [
    (dict(supports=[{"nodes": {"x": 0.0, "zz": "min"}, "fix": "xyz"}]),
     ["pattern.supports.0.nodes", "'zz'"]),  # the schema: an unknown selector key
    (dict(supports=[{"nodes": {"x": 0.0}, "fix": "xyz"}, {"nodes": [], "fix": "z"}]),
     ["pattern.supports.1.nodes", "should be non-empty"]),  # an empty selection
    (dict(supports=[{"nodes": {"x": 0.0}, "fix": "xyz"}, {"nodes": {"x": 0.5}, "fix": "z"}]),
     ["pattern.supports[1].nodes: node selector {'x': 0.5} selects nothing"]),
    (dict(loads=[{"nodes": {"near": [1, 1, 1], "radius": 0.001}, "force": [0, 0, 1]}]),
     ["pattern.loads[0].nodes", "selects nothing"]),
    (dict(light={"edges": {"assignment": "M"}}), ["pattern.light.edges", "selects nothing"]),
    (dict(light={"edges": {"assignment": "B"}}), ["pattern.light: edge", "has no folding hinge"]),
    (dict(response={"fold_angle": {"x": 7.0}}), ["pattern.response.fold_angle", "selects nothing"]),
    (dict(fold="patterns/missing.fold"), ["pattern.fold: patterns/missing.fold: no such file"]),
    (dict(loads=None), ["pattern.loads: none given"]),
    (dict(materials=None), ["pattern.materials: none given"]),
    (dict(supports=[{"nodes": {"x": 0.0}, "fix": "z"}]), ["pattern.supports", "rigid-body"]),
    (dict(options={"initial_stp": 0.1}), ["pattern.options", "'initial_stp'", "initial_step"]),
    (dict(supprts=[]), ["pattern", "'supprts' was unexpected"]),
    (dict(name="two folds"), ["pattern.name", "two folds"]),
])
def test_a_bad_entry_stops_planning_naming_file_study_and_key(change, words):
    with pytest.raises(ValueError) as err:
        plan({"kind": "origami_cycle", "pattern": entry(**change)})
    text = str(err.value)
    assert text.startswith(f"{SOURCE}: study 'x': "), text
    for w in words:
        assert w in text, text


@pytest.mark.parametrize("content, words", [
    ("{not json", ["not valid JSON"]),
    (json.dumps({"vertices_coords": [[0, 0], [1, 0], [0, 1]], "faces_vertices": [[0, 1, 3]], "frame_unit": "cm"}),
     ["faces_vertices[0]", "vertex 3 is out of range"]),
    (json.dumps({"vertices_coords": [[0, 0], [1, 0], [0, 1]], "faces_vertices": [[0, 1, 2]]}),
     ["frame_unit", "give scale="]),
])
def test_a_malformed_fold_file_stops_planning(workdir, content, words):
    (workdir / "patterns" / "strip.fold").write_text(content)
    with pytest.raises(ValueError) as err:
        plan({"kind": "origami_cycle", "patterns": ["bird", entry()]})
    text = str(err.value)
    assert text.startswith(f"{SOURCE}: study 'x': patterns[1].fold: patterns/strip.fold: "), text
    for w in words:
        assert w in text


def test_a_fold_entry_sets_the_fold_angle_tolerance_of_a_3d_file(workdir):
    """The strip's third panel turned up by 90° about x = 2, the file stating 90.2°: 4 × the default
    angle_tol (0.05°) off, refused at planning; ``angle_tol: 0.5`` in the entry accepts it."""
    raw = json.loads((DATA / "two_folds_strip.fold").read_text())
    raw.update(frame_classes=["foldedForm"], frame_attributes=["3D"],
               vertices_coords=[[0, 0, 0], [1, 0, 0], [2, 0, 0], [2, 0, 1], [0, 1, 0], [1, 1, 0], [2, 1, 0], [2, 1, 1]])
    raw["edges_foldAngle"][9] = 90.2
    (workdir / "patterns" / "strip.fold").write_text(json.dumps(raw))
    with pytest.raises(ValueError, match=r"edges_foldAngle\[9\]: 90.2° but the geometry folds the edge to 90°"):
        plan({"kind": "origami_cycle", "pattern": entry()})
    assert plan({"kind": "origami_cycle", "pattern": entry(angle_tol=0.5)})
    with pytest.raises(ValueError, match=r"angle_tol"):
        plan({"kind": "origami_cycle", "pattern": entry(angle_tol=0)})


def test_pattern_names_must_be_distinct_and_pattern_excludes_patterns():
    with pytest.raises(ValueError, match=r"patterns\[1\]: the pattern name 'bird' is used twice"):
        plan({"kind": "origami_cycle", "patterns": ["bird", entry(name="bird")]})
    with pytest.raises(ValueError, match="give pattern .one. or patterns .a list., not both"):
        studies.plan_study("x", {"kind": "origami_cycle", "pattern": "bird", "patterns": ["bird"]})
    with pytest.raises(ValueError, match=r"patterns\[1\] 'brid' is not allowed \(did you mean 'bird'\?\)"):
        studies.plan_study("x", {"kind": "origami_cycle", "patterns": ["bird", "brid"]})


def test_a_job_refuses_a_file_changed_since_planning(workdir):
    (job,) = plan({"kind": "origami_cycle", "pattern": entry()}).studies["x"].jobs
    (workdir / "patterns" / "strip.fold").write_text((DATA / "two_folds_strip.fold").read_text() + "\n")
    with pytest.raises(ValueError, match=r"pattern 'strip'.fold: .*strip.fold changed since the study was planned"):
        studies.run_job(job.spec)


def test_planning_a_fold_study_imports_no_solver_or_plotting(workdir, heavy_imports):
    code = ("from lasmp.pipeline import load_run\n"
            f"load_run({{'studies': {{'x': {{'kind': 'origami_cycle', 'pattern': {ENTRY!r}}}}}}})")
    assert heavy_imports(code, cwd=workdir) == []
