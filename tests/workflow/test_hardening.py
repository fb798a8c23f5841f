"""Bad values are stopped before any job, by the same declarations the library uses.

One test per finding of the hardening issue (each failed before its fix): empty inputs to the
library, origami scene options, empty and malformed config files, tolerances and non-finite or
non-numeric values in a config, errors that name the file, the study and the key, the size guard;
and a hypothesis fuzz of the planner: every config is a valid plan or such an error — never
another exception. (A truncated job file, the report and the summary: tests/workflow/test_pipeline.py.)
"""

import json
import re

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from lasmp import inflation, studies
from lasmp.pipeline import load_run


def plan_file(study, name="x", path="config/sweeps/x.yaml", config=None):
    """Plan a run whose only study comes from the sweep file ``path``."""
    return load_run(config or {"studies": {}}, {name: (path, study)})


# --- the library ------------------------------------------------------------------------------


@pytest.mark.parametrize("scene", ["general", "simple", {"light_source": "none"}, {"photochemistry": "kinetics"},
                                   {"attenuation": "none"}])
@pytest.mark.parametrize("quadrature", ["gauss_legendre", "tanhsinh", "quad"])
def test_an_empty_array_gives_an_empty_result_for_every_scene(scene, quadrature):
    if quadrature == "quad" and scene == {"photochemistry": "kinetics"}:
        quadrature = "gauss_legendre"
    res = inflation.temporary_radius_result("ball", T=[], scene=scene, quadrature=quadrature)
    assert res.x.shape == res.status.shape == res.error.shape == (0,)
    assert inflation.temporary_radius("cylinder", T=np.zeros((0, 3)), scene=scene).shape == (0, 3)
    assert inflation.pressure_difference("ball", [], scene=scene).shape == (0,)
    assert inflation.alpha_profile("ball", [], scene=scene).shape == (0,)


@pytest.mark.parametrize("value, words", [
    (np.inf, ["'T'", "inf", "finite"]), (-np.inf, ["'T'", ">= 0"]), ("abc", ["'T'", "'abc'", "not a number"]),
    ([1.0, np.nan], ["'T'", "nan"]), (None, ["'T'", "None", "not a number"]),
])
def test_library_rejects_non_finite_and_non_numeric_values_by_name(value, words):
    with pytest.raises(ValueError) as err:
        inflation.temporary_radius("ball", T=value)
    for w in words:
        assert w in str(err.value)


@pytest.mark.parametrize("rtol", [0.5, 0.0, 1e-16, np.nan])
def test_library_and_planner_share_the_tolerance_range(rtol):
    with pytest.raises(ValueError, match=r"'rtol' = .* must be >= 1e-15 and <= 0.1"):
        inflation.temporary_radius("ball", rtol=rtol)
    with pytest.raises(ValueError, match=r"config/sweeps/x.yaml: study 'x': parameter 'rtol' = .* <= 0.1"):
        plan_file({"kind": "temporary_radius", "rtol": rtol})


def test_origami_rejects_unknown_scene_options_and_bad_kstar():
    from lasmp.origami import patterns, shape_memory_cycle

    bird = patterns.bird()
    with pytest.raises(ValueError, match="unknown scene option 'colour'"):
        shape_memory_cycle(bird, scene={"colour": "red"})
    with pytest.raises(ValueError, match="did you mean 'light_reactive'"):
        shape_memory_cycle(bird, scene={"light_reactiv": "bars"})
    with pytest.raises(ValueError, match=r"parameter 'Kstar' = 'abc' is not a number"):
        shape_memory_cycle(bird, Kstar="abc")
    with pytest.raises(ValueError, match=r"parameter 'Kstar' = inf N is out of range: must be >= 0 N and <= 1e\+15 N"):
        shape_memory_cycle(bird, Kstar=np.inf)


# --- the planner ----------------------------------------------------------------------------------


@pytest.mark.parametrize("content, words", [
    (None, ["config/sweeps/x.yaml", "study 'x'", "empty"]),
    ([], ["config/sweeps/x.yaml", "study 'x'", "not a mapping"]),
    ("kind: temporary_radius", ["config/sweeps/x.yaml", "not a mapping"]),
    ({"kind": "temporary_radius", "sweep": {}}, ["config/sweeps/x.yaml", "study 'x'", "sweep is empty"]),
    ({"kind": "temporary_radius", "sweep": None}, ["config/sweeps/x.yaml", "study 'x'", "sweep"]),
    ({"kind": "temporary_radius", "sweep": {"T": []}}, ["config/sweeps/x.yaml", "study 'x'", "sweep.T"]),
    ({"kind": "temporary_radius", "geometry": []}, ["config/sweeps/x.yaml", "study 'x'", "geometry"]),
    ({"kind": "origami_cycle", "sweep": {"Kstar": [np.inf]}}, ["config/sweeps/x.yaml", "'Kstar' = inf", "<= 1e+15 N"]),
    ({"kind": "origami_cycle", "sweep": {"Kstar": ["abc"]}}, ["config/sweeps/x.yaml", "Kstar", "'abc'"]),
    ({"kind": "temporary_radius", "sweep": {"T": {"start": 0, "stop": 1e3, "num": 3, "spacing": "log"}}},
     ["config/sweeps/x.yaml", "study 'x'", "sweep.T.start", "must be > 0"]),
    ({"kind": "temporary_radius", "fixed": {"Ro": 0.02}}, ["config/sweeps/x.yaml", "study 'x'", "'Ro' = 0.02 m",
                                                           "must be > Ri"]),
    ({"kind": "temporary_radius", "sweep": {"T": ["ten", 2.0]}}, ["config/sweeps/x.yaml", "sweep.T.0: 'ten' is not a number"]),
    # the library's range of ri (a job's ΔP overflowed at 1e300 m and was −inf at 1e-300 m)
    ({"kind": "pressure_path", "sweep": {"ri": [0.04, 1e300]}},
     ["config/sweeps/x.yaml", "study 'x'", "'sweep.ri' = 1e+300 m", "<= 1e+09 m"]),
    ({"kind": "temporary_radius", "sweep": {"T": {"start": 1.0, "stop": np.inf, "num": 5}}},
     ["config/sweeps/x.yaml", "'sweep.T.stop' = inf", "finite"]),
    ({"kind": "temporary_radius", "scene": ["general", "foo"]},  # (the hint that a new scene is defined under scenes:)
     ["config/sweeps/x.yaml", "study 'x'", "scene 'foo' is not allowed", "'general', 'simple'",
      "or define it under 'scenes:'"]),
    # an origami study's stages and options, which its jobs used to be the first to read
    ({"kind": "origami_cycle", "patterns": ["bird"], "stages": [{"load_factr": 1.0}]},
     ["config/sweeps/x.yaml", "study 'x'", "pattern 'bird'", "unknown key 'load_factr'", "'load_factor'"]),
    ({"kind": "origami_cycle", "patterns": ["kresling"], "stages": [{"load_factor": 1.0, "mask": {"folds": [999]}}]},
     ["config/sweeps/x.yaml", "pattern 'kresling'", "mask 'folds': element 999 is out of range"]),
    ({"kind": "origami_cycle", "patterns": ["bird"], "stages": [{"load_factor": 1.0, "T": -5.0}]},
     ["config/sweeps/x.yaml", "pattern 'bird'", "-5"]),
])
def test_every_plan_error_names_the_file_the_study_and_the_key(content, words):
    with pytest.raises(ValueError) as err:
        plan_file(content)
    for w in words:
        assert w in str(err.value), str(err.value)


def test_errors_of_studies_in_the_config_name_the_config():
    with pytest.raises(ValueError, match=r"^config: study 'a': parameter 'rtol' = 0.5"):
        load_run({"studies": {"a": {"kind": "temporary_radius", "rtol": 0.5}}}, {})


def test_errors_of_studies_in_a_config_file_name_the_file(tmp_path):
    """`--configfile my.yaml`: the message names the file that defines the study (the last that does)."""
    import yaml

    bad = {"kind": "temporary_radius", "rtol": 0.5}
    base, mine = tmp_path / "config.yaml", tmp_path / "my.yaml"
    base.write_text(yaml.safe_dump({"studies": {"b": {"kind": "temporary_radius"}}}))
    mine.write_text(yaml.safe_dump({"studies": {"a": bad}}))
    with pytest.raises(ValueError, match=rf"^{re.escape(str(mine))}: study 'a': parameter 'rtol' = 0.5"):
        load_run({"studies": {"a": bad, "b": {"kind": "temporary_radius"}}}, {}, config_files=[base, mine])


@pytest.mark.parametrize("first, second", [("a-b", "a_b"), ("a.b", "a-b"), ("a_b", "a.b")])
def test_two_studies_whose_names_give_the_same_rule_names_are_refused_naming_both_files(first, second):
    """`a-b` and `a_b` would both be combined by rule `combine_a_b` (a rule's name is an identifier): Snakemake
    stopped with "The name combine_a_b is already used by another rule", naming neither study nor file."""
    study = {"kind": "temporary_radius", "geometry": "ball"}
    sweeps = {first: (f"config/sweeps/{first}.yaml", study), second: (f"config/sweeps/{second}.yaml", study)}
    with pytest.raises(ValueError) as err:
        load_run({"studies": {}}, sweeps)
    for words in (f"config/sweeps/{second}.yaml: study {second!r}", f"config/sweeps/{first}.yaml: study {first!r}",
                  "'combine_a_b'", "'draw_a_b'", "letters, digits, '_', '-' and '.'"):
        assert words in str(err.value), str(err.value)
    with pytest.raises(ValueError, match=r"^config/sweeps/a-b\.yaml: study 'a-b' and config: study 'a_b'"):
        load_run({"studies": {"a_b": study}}, {"a-b": ("config/sweeps/a-b.yaml", study)})
    assert set(load_run({"studies": {}}, {first: sweeps[first], "a_c": sweeps[second]}).studies) == {first, "a_c"}
    # planning from Python makes the same check, before any study is planned
    with pytest.raises(ValueError, match=rf"^config/sweeps/{re.escape(second)}\.yaml: study {second!r} and "
                                         rf"config: study {first!r} would share the Snakemake rules 'combine_a_b'"):
        studies.plan({"studies": {first: study}}, {second: study})
    with pytest.raises(ValueError, match=rf"^config: study {second!r} and config: study {first!r} would share"):
        studies.plan({"studies": {first: study, second: study}})


@pytest.mark.parametrize("names, words", [
    # results/A.h5 and results/a.h5 are one file on macOS and Windows (a run there combined one study onto the other)
    (("A", "a"), ["config/sweeps/a.yaml: study 'a' and config: study 'A' differ only in case", "results/a.h5",
                  "results/A.h5", "case-insensitive file system (macOS, Windows)"]),
    (("Grid-1", "grid-1"), ["study 'grid-1' and config: study 'Grid-1' differ only in case"]),
    # a study's folder of job files is another's store
    (("x", "x.h5"), ["config/sweeps/x.h5.yaml: study 'x.h5': its folder of job files and exports results/x.h5/",
                     "the store results/x.h5 of config: study 'x'"]),
    (("x.h5", "X"), ["config/sweeps/X.yaml: study 'X': its store results/X.h5", "results/x.h5/ of config: study "
                     "'x.h5' (on a case-insensitive file system"]),
])
def test_two_studies_whose_files_would_be_one_are_refused_naming_both(names, words):
    study = {"kind": "temporary_radius", "geometry": "ball"}
    first, second = names
    for plan in (lambda: load_run({"studies": {first: study}}, {second: (f"config/sweeps/{second}.yaml", study)}),
                 lambda: studies.plan({"studies": {first: study}}, {second: study})):
        with pytest.raises(ValueError) as err:
            plan()
        for w in words:
            assert w in str(err.value), str(err.value)


@pytest.mark.parametrize("name, words", [
    ("my study", ["study name 'my study' is not allowed", "letters, digits, '_', '-' and '.', starting with a letter "
                  "or digit"]),
    ("-x", ["study name '-x' is not allowed"]), ("a/b", ["study name 'a/b' is not allowed"]),
    ("é", ["study name 'é' is not allowed"]),
    # YAML reads a key `1:` or `yes:` as a number or a truth value: no name at all (a TypeError deep in planning)
    (1, ["study name 1 (int) is not allowed", "quote"]), (True, ["study name True (bool) is not allowed"]),
    # a folder that would be a file of the run
    ("summary.json", ["study 'summary.json': its folder of job files and exports results/summary.json/ would be "
                      "the run's summary results/summary.json: rename the study"]),
    ("Summary.log", ["its folder of logs logs/Summary.log/ would be the run's summary log logs/summary.log (on a "
                     "case-insensitive"]),

    # a name Windows cannot give a file or a folder (a run's results read or rerun there)
    ("aux", ["study name 'aux' is not allowed: Windows keeps 'aux' for a device", "results/aux.h5"]),
    ("Com1.x", ["study name 'Com1.x' is not allowed: Windows keeps 'Com1' for a device"]),
    ("NUL", ["Windows keeps 'NUL' for a device"]), ("lpt9", ["Windows keeps 'lpt9'"]),
    ("x.", ["study name 'x.' is not allowed: it ends in '.'", "results/x./ would be results/x/"]),
])
def test_a_study_name_that_is_not_allowed_is_refused_saying_what_is(name, words):
    study = {"kind": "temporary_radius", "geometry": "ball"}
    attempts = [("config", lambda: studies.plan({"studies": {name: study}}))]
    if isinstance(name, str) and "/" not in name:  # (a file's stem)
        path = f"config/sweeps/{name}.yaml"
        attempts += [(path, lambda: load_run({"studies": {}}, {name: (path, study)})),
                     (path, lambda: studies.plan({"studies": {}}, {name: study}))]
    for source, attempt in attempts:
        with pytest.raises(ValueError) as err:
            attempt()
        assert str(err.value).startswith(f"{source}: "), str(err.value)
        for w in words:
            assert w in str(err.value), str(err.value)


@pytest.mark.parametrize("settings, words", [
    ({"chunk_size": -3}, ["'chunk_size' = -3", "integer >= 1"]),  # (planned 0 jobs, silently)
    ({"chunk_size": 2.5}, ["'chunk_size' = 2.5"]),
    ({"max_points": 0}, ["'max_points' = 0"]),
    ({"job_seconds": np.nan}, ["'job_seconds' = nan", "> 0 s"]),
    ({"job_seconds": -1.0}, ["'job_seconds' = -1 s"]),  # (gave one point a job, silently)
])
def test_the_planners_settings_are_checked(settings, words):
    with pytest.raises(ValueError) as err:
        studies.plan_study("x", {"kind": "temporary_radius", "geometry": "cylinder", "sweep": {"T": [1.0, 10.0]}},
                           **settings)
    for w in words:
        assert w in str(err.value)


def test_heal_refuses_a_damaged_file_that_is_no_job_of_the_study_and_keeps_it(tmp_path):
    study = studies.plan_study("x", {"kind": "temporary_radius", "geometry": "cylinder", "sweep": {"T": [1.0, 10.0]}})
    stranger = tmp_path / "9999-deadbeef.h5"
    stranger.write_bytes(b"not an HDF5 file")
    with pytest.raises(ValueError, match=r"9999-deadbeef\.h5' cannot be read .* is not a job file of study 'x'"):
        studies.heal(study.plan(), [str(stranger)])
    assert stranger.exists()


def test_the_size_guard_stops_a_huge_study_at_plan_time_without_making_its_grid():
    big = {"kind": "temporary_radius", "sweep": {"T": {"start": 1, "stop": 2, "num": 100_000_000}}}
    with pytest.raises(ValueError, match=r"has 200,000,000 points .* more than max_points = 5,000,000; .*max_points"):
        plan_file(big)
    # raised in the study or the config, the limit lets it plan (a 1e7-point study, chunked)
    ok = {"kind": "temporary_radius", "geometry": "ball", "max_points": 10_000_000, "chunk_size": 2_500_000,
          "sweep": {"T": {"start": 1, "stop": 2, "num": 1000}, "sigma0": {"start": 1, "stop": 2, "num": 10_000}}}
    run = plan_file(ok)
    assert run.studies["x"].size == 10_000_000 and len(run.studies["x"].jobs) == 4
    assert len(json.dumps(run.studies["x"].jobs[0].spec)) < 400_000  # a job names its slice, not its points
    with pytest.raises(ValueError, match="max_points = 5,000,000"):
        plan_file({k: v for k, v in ok.items() if k != "max_points"})
    assert load_run({"max_points": 10_000_000, "studies": {}},
                    {"x": ("x.yaml", {k: v for k, v in ok.items() if k != "max_points"})}).studies["x"].size


# --- the fuzz -------------------------------------------------------------------------------------

KEYS = ["kind", "sweep", "fixed", "geometry", "model", "scene", "scenes", "rtol", "patterns", "chunk_size",
        "max_points", "description", "problems", "T", "sigma0", "colour", "Kstar"]
PARAMS = ["T", "sigma0", "Ri", "Ro", "Rbar_i", "mu1", "mu2", "A", "B", "power", "alpha0", "Kstar", "depth", "ri",
          "sigma_0", "x"]
leaf = st.one_of(
    st.none(), st.booleans(), st.integers(-10, 10**9), st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from(["temporary_radius", "alpha_profile", "pressure_path", "pressure_map", "origami_cycle",
                     "work_precision", "cylinder", "ball", "bird", "general", "simple", "log", "linear", "1e5",
                     "abc", "", "inflation_ball_defaults"]),
)
ranges = st.fixed_dictionaries({}, optional={"start": leaf, "stop": leaf, "num": leaf, "spacing": leaf,
                                             "nmu": leaf})
values = st.one_of(leaf, st.lists(leaf, max_size=4), ranges)
studies_strategy = st.recursive(
    st.dictionaries(st.sampled_from(KEYS), st.one_of(values, st.dictionaries(st.sampled_from(PARAMS), values,
                                                                            max_size=3)), max_size=6),
    lambda inner: st.dictionaries(st.sampled_from(KEYS), inner, max_size=3), max_leaves=12)
edges = st.fixed_dictionaries({"kind": st.sampled_from(["temporary_radius", "alpha_profile", "pressure_path",
                                                        "origami_cycle"])},
                              optional={"sweep": st.dictionaries(st.sampled_from(PARAMS), values, max_size=3),
                                        "fixed": st.dictionaries(st.sampled_from(PARAMS), leaf, max_size=2),
                                        "rtol": leaf, "geometry": st.one_of(leaf, st.lists(leaf, max_size=3))})


@settings(max_examples=250, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(study=st.one_of(studies_strategy, edges, leaf, st.lists(leaf, max_size=3)))
def test_fuzz_every_config_is_a_plan_or_an_error_naming_file_and_key(study):
    try:
        run = plan_file(study)
    except ValueError as error:
        text = str(error)
        assert text.startswith("config/sweeps/x.yaml: "), text
        assert "study 'x'" in text, text
        # the key: a quoted name or a dotted path into the study, or the study itself being malformed
        assert re.search(r"'[^']+'|\bsweep\b|\bnum\b|\bempty\b|not a mapping|points", text), text
    else:
        assert run.studies["x"].size >= 1 and run.studies["x"].jobs


def test_help_orients_a_newcomer():
    import doctest
    import pydoc

    import lasmp

    text = pydoc.render_doc(lasmp, renderer=pydoc.plaintext)
    for words in ("temporary_radius", "shape_memory_cycle", "Scene", "make run", "docs/architecture.md",
                  "lasmp.status", "results/<study>.h5"):
        assert words in text
    assert doctest.testmod(lasmp).failed == 0
