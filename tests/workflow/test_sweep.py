"""lasmp.sweep and lasmp.studies: config -> grid -> jobs, and the checks that run before any job."""

from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from lasmp import studies, sweep
from lasmp.studies.pressure_path import one_temporary_radius_per_path

REPO = Path(__file__).resolve().parents[2]


def test_sweep_values_lists_and_ranges():
    np.testing.assert_array_equal(sweep.sweep_values("T", [60, "6e2", 6000.0]), [60.0, 600.0, 6000.0])
    np.testing.assert_allclose(sweep.sweep_values("T", {"start": 0, "stop": 1, "num": 5}), [0, 0.25, 0.5, 0.75, 1])
    np.testing.assert_allclose(
        sweep.sweep_values("T", {"start": 1, "stop": "1e4", "num": 5, "spacing": "log"}), [1, 10, 100, 1e3, 1e4]
    )


@pytest.mark.parametrize(
    "spec, message",
    [
        ({"start": 0, "stop": 1, "num": 3, "spacing": "logarithmic"}, r"sweep.T.spacing 'logarithmic'.*'log'"),
        ({"start": 0, "stop": 1e3, "num": 3, "spacing": "log"}, r"'sweep.T.start' = 0 .*must be > 0"),
        ({"start": 0, "stop": 1, "nmu": 3}, r"unknown key 'nmu' \(did you mean 'num'\?\)"),
        ({"start": 0, "stop": 1}, r"missing 'num'"),
        ([1, 1], r"repeated values"),
        # (a range of equal ends gave the same value num times: a coordinate with repeated labels)
        ({"start": 5.0, "stop": 5.0, "num": 3}, r"sweep.T = \{'start': 5.0, 'stop': 5.0, 'num': 3\} gives repeated "
                                                r"values \(5\); each value must appear once"),
        ({"start": 1.0, "stop": 1.0 + 1e-15, "num": 20, "spacing": "log"}, r"gives repeated values"),
        ([], r"non-empty list"),
        (["ten"], r"sweep.T\[0\] = 'ten' is not a number"),
        ({"start": 1.0, "stop": 0.0, "num": 3, "spacing": "log"}, r"'sweep.T.stop' = 0 .*must be > 0"),
        *[({"start": 0, "stop": 1, "num": n}, rf"sweep.T.num = {n!r} is not allowed: must be an integer >= 1")
          for n in (0, -1, True, 2.0, "3")],
    ],
)
def test_sweep_values_bad_input_names_the_key(spec, message):
    with pytest.raises(ValueError, match=message):
        sweep.sweep_values("T", spec)


def test_a_range_of_one_or_two_values_is_its_start_or_its_ends():
    """num: 1 is allowed (the smallest range: its start, as numpy.linspace/geomspace give), num: 2 the two ends;
    a log range may end below its start, if both are > 0."""
    assert sweep.sweep_values("T", {"start": 60.0, "stop": 600.0, "num": 1}).tolist() == [60.0]
    assert sweep.sweep_values("T", {"start": 60.0, "stop": 600.0, "num": 2}).tolist() == [60.0, 600.0]
    np.testing.assert_allclose(sweep.sweep_values("T", {"start": 1.0, "stop": 0.5, "num": 2, "spacing": "log"}),
                               [1.0, 0.5], rtol=1e-15, atol=0)


STUDY = {
    "kind": "temporary_radius",
    "geometry": ["cylinder", "ball"],
    "model": ["general", "simple"],
    "sweep": {"T": [60.0, 600.0, 6000.0], "sigma0": {"start": 1000.0, "stop": 9000.0, "num": 3}},
}


def test_plan_cuts_the_whole_grid_into_batches():
    study = studies.plan_study("s", STUDY, chunk_size=5)
    assert list(study.dims) == ["geometry", "model", "T", "sigma0"]
    assert len(study.jobs) == 8  # 2 * 2 * 3 * 3 = 36 points in chunks of 5
    g, m, T, s = np.meshgrid(*[np.asarray(v) for v in study.dims.values()], indexing="ij")
    points = {d: np.concatenate([sweep.grid_columns(j.spec["dims"], j.spec["start"], j.spec["stop"])[d]
                                 for j in study.jobs]) for d in study.dims}
    np.testing.assert_array_equal(np.concatenate([np.arange(j.spec["start"], j.spec["stop"]) for j in study.jobs]),
                                  np.arange(36))
    for d, expected in zip(study.dims, (g, m, T, s)):
        np.testing.assert_array_equal(points[d], expected.ravel())
    assert len({j.path for j in study.jobs}) == len(study.jobs)


def test_job_names_depend_only_on_what_they_compute():
    a = studies.plan_study("s", STUDY, chunk_size=4)
    b = studies.plan_study("s", {**STUDY, "description": "same work, other words"}, chunk_size=4)
    assert [j.path for j in a.jobs] == [j.path for j in b.jobs]
    c = studies.plan_study("s", {**STUDY, "fixed": {"mu2": 4e6}}, chunk_size=4)
    assert not {j.name for j in a.jobs} & {j.name for j in c.jobs}


def test_plan_of_a_config_keeps_old_jobs_when_a_study_is_added():
    config = {"chunk_size": 4, "studies": {"s": STUDY}}
    before = studies.plan(config)
    after = studies.plan(config, {"extra": {"kind": "alpha_profile", "sweep": {"depth": [0.0, 0.5, 1.0]}}})
    assert [j.path for j in after["s"].jobs] == [j.path for j in before["s"].jobs]
    assert after["extra"].dims["geometry"] == ["cylinder", "ball"] and after["extra"].dims["model"] == ["general"]


@pytest.mark.parametrize(
    "change, message",
    [
        ({"kind": "temporary_radii"}, r"kind 'temporary_radii' is not allowed \(did you mean 'temporary_radius'\?\)"),
        ({"sweeep": {}}, r"unknown key 'sweeep' \(did you mean 'sweep'\?\)"),
        ({"sweep": {"sigma_0": [1.0]}}, r"sweep: unknown key 'sigma_0' \(did you mean 'sigma0'\?\).*'Rbar_i'"),
        ({"sweep": {"depth": [0.5]}}, r"unknown key 'depth'"),
        ({"geometry": ["cylinder", "sphere"]}, r"geometry 'sphere' is not allowed.*'cylinder', 'ball'"),
        ({"model": "genral"}, r"model 'genral' is not allowed \(did you mean 'general'\?\)"),
        ({"scene": ["general"]}, r"either 'model' or 'scene'"),
        ({"fixed": {"Ro": 0.02}}, r"'Ro' = 0.02 m is out of range: must be > Ri"),
        ({"fixed": {"T": 60.0}}, r"'T' is both swept and fixed"),
        ({"rtol": 0.0}, r"'rtol' = 0 is out of range"),
        ({"patterns": ["bird"]}, r"unknown key 'patterns'"),
        ({"chunk_size": 0}, r"chunk_size = 0 is not allowed"),
    ],
)
def test_bad_study_fails_at_plan_time_naming_the_key(change, message):
    with pytest.raises(ValueError, match=message):
        studies.plan_study("s", {**STUDY, **change})


def test_pressure_path_needs_its_axis_and_origami_takes_patterns():
    with pytest.raises(ValueError, match=r"kind 'pressure_path' needs sweep.ri"):
        studies.plan_study("p", {"kind": "pressure_path", "sweep": {"T": [1.0]}})
    study = studies.plan_study("o", {"kind": "origami_cycle", "patterns": ["bird", "kresling"],
                                   "sweep": {"Kstar": [1.0, 2.0]}})
    assert study.dims == {"pattern": ["bird", "kresling"], "Kstar": [1.0, 2.0]}
    from lasmp.studies.origami_cycle import OrigamiCycle

    assert [c["Kstar"] for c in OrigamiCycle.cycles(study)] == [1.0, 2.0, 1.0, 2.0]
    assert [len(j.spec["cycles"]) for j in study.jobs] == [4]  # cheap patterns share a job (cycle_batches)
    with pytest.raises(ValueError, match=r"patterns 'brid' is not allowed \(did you mean 'bird'\?\)"):
        studies.plan_study("o", {"kind": "origami_cycle", "patterns": "brid"})
    with pytest.raises(ValueError, match=r"unknown key 'geometry'"):
        studies.plan_study("o", {"kind": "origami_cycle", "geometry": "ball"})


def test_scenes_are_a_dimension_with_their_options():
    study = studies.plan_study("sc", {"kind": "temporary_radius", "scene": ["general", "clear"],
                                    "scenes": {"clear": {"attenuation": "none"}}, "sweep": {"T": [600.0]}})
    assert study.dims["scene"] == ["general", "clear"]
    (job,) = study.jobs
    assert sweep.grid_columns(job.spec["dims"], job.spec["start"], job.spec["stop"])["scene"] == [
        "general", "clear", "general", "clear"]
    assert job.spec["scene_options"] == {"general": {"named": "general"}, "clear": {"attenuation": "none"}}
    with pytest.raises(ValueError, match=r"scenes.fog: unknown scene option 'attenuaton' \(did you mean 'attenuation'\?\)"):
        studies.plan_study("sc", {"kind": "temporary_radius", "scene": ["fog"], "scenes": {"fog": {"attenuaton": "none"}}})
    with pytest.raises(ValueError, match=r"scene 'murky' is not allowed.*'general', 'simple', 'clear'"):
        studies.plan_study("sc", {"kind": "temporary_radius", "scene": ["murky"],
                                "scenes": {"clear": {"attenuation": "none"}}})


def test_figure_names():
    planned = studies.plan({"studies": {
        "curve": STUDY | {"sweep": {"T": [1.0, 2.0]}},
        "map": STUDY | {"model": "general"},
        "path": {"kind": "pressure_path", "geometry": "ball", "sweep": {"ri": [0.03, 0.04]}},
        "cycles": {"kind": "origami_cycle", "patterns": ["bird", "beelze"]},
        "kstar": {"kind": "origami_cycle", "sweep": {"Kstar": [1.0, 2.0]}},
    }})
    figures = studies.figure_specs(planned)
    assert sorted(figures) == sorted([
        "curve_cylinder", "curve_ball", "map_cylinder", "map_ball", "path", "cycles_bird", "cycles_beelze", "kstar"])
    assert {k: figures["map_ball"][k] for k in ("study", "plot", "sel", "x")} == {
        "study": "map", "plot": "lasmp.plots:temporary_radius_map", "sel": {"geometry": "ball", "model": "general"},
        "x": "T"}
    assert figures["map_ball"]["category"] == "inflation" and "ball" in figures["map_ball"]["caption"]
    clash = studies.plan({"studies": {"a_ball": STUDY | {"sweep": {"T": [1.0, 2.0]}, "geometry": "cylinder"},
                                    "a": STUDY | {"sweep": {"T": [1.0, 2.0]}}}})
    with pytest.raises(ValueError, match="'a_ball' of study 'a' is also a figure of study 'a_ball'"):
        studies.figure_specs(clash)
    # names that differ only in case: one file on a case-insensitive file system (macOS, Windows)
    clash = studies.plan({"studies": {"a_Ball": STUDY | {"sweep": {"T": [1.0, 2.0]}, "geometry": "cylinder"},
                                    "a": STUDY | {"sweep": {"T": [1.0, 2.0]}}}})
    with pytest.raises(ValueError, match=r"figure name 'a_ball' of study 'a' and figure 'a_Ball' of study 'a_Ball' "
                                         r"differ only in case: .* results/figures/a_ball\.png and "
                                         r"results/figures/a_Ball\.png are one file"):
        studies.figure_specs(clash)


def test_a_point_that_does_not_converge_is_stored_with_its_status(monkeypatch, tmp_path):
    """The solver's per-point status reaches the store; the batch does not fail."""
    from lasmp import inflation, store

    real = inflation.temporary_radius_result

    def one_fails(geometry, **kwargs):
        res = real(geometry, **kwargs)
        res.status = res.status.copy()
        res.status[1] = -2  # as find_root reports "maximum number of iterations reached"
        return res

    monkeypatch.setattr(inflation, "temporary_radius_result", one_fails)
    study = studies.plan_study("s", {"kind": "temporary_radius", "geometry": "ball", "model": "general",
                                   "sweep": {"T": [60.0, 600.0, 6000.0]}})
    (job,) = study.jobs
    path = store.write_atomic(studies.run_job(job.spec), tmp_path / job.path)
    ds = xr.open_dataset(studies.combine_study(study.plan(), [path], tmp_path / study.path), engine="h5netcdf")
    np.testing.assert_array_equal(ds["status"].sel(geometry="ball", model="general"), [0, -2, 0])
    np.testing.assert_allclose(ds["ri_temp"].sel(geometry="ball", model="general").values,
                               real("ball", T=np.array([60.0, 600.0, 6000.0])).x)


def test_readme_and_example_studies_are_valid():
    from pathlib import Path

    import yaml

    repo = Path(__file__).resolve().parents[2]
    readme = (repo / "README.md").read_text()
    block = readme.split("## Adding a study", 1)[1].split("```yaml", 1)[1].split("```", 1)[0]
    study = studies.plan_study("readme", yaml.safe_load(block))
    assert list(study.dims) == ["geometry", "model", "T", "Rbar_i"] and len(study.dims["T"]) == 50
    example = studies.plan_study("example_mu2", yaml.safe_load((repo / "config/sweeps/example_mu2.yaml").read_text()))
    assert example.dims["scene"] == ["general", "transparent"]
    default = studies.plan(yaml.safe_load((repo / "config/config.yaml").read_text()))
    figures = studies.figure_specs(default)
    # the default run's (17 of the thesis's studies, 4 of shape_memory_cycle: cycle and ratio maps per geometry)
    assert len([f for f in figures.values() if f["study"] != "accuracy"]) == 21
    # work-precision figures (12 of the thesis's solvers, 14 of the shape-memory cycle's problems)
    assert len([f for f in figures.values() if f["study"] == "accuracy"]) == 26


def test_pattern_names_are_the_pattern_functions():
    from lasmp.origami import patterns
    from lasmp.studies.origami_cycle import pattern_names

    for name in pattern_names():
        assert callable(getattr(patterns, name))


def test_a_path_keeps_one_temporary_radius_and_never_hides_a_failure():
    import xarray as xr

    ri = [0.03, 0.04, 0.05]
    ds = xr.Dataset(
        {"ri_temp": (("model", "ri"), [[0.045, 0.045 * (1 + 1e-12), 0.045], [0.05, 0.05, 0.051]]),
         "status": (("model", "ri"), [[0, 0, 0], [0, 0, -2]]),
         "error": (("model", "ri"), np.full((2, 3), 1e-13)), "nfev": (("model", "ri"), [[4, 5, 4], [4, 4, 9]])},
        coords={"model": ["general", "simple"], "ri": ri})
    out = one_temporary_radius_per_path(ds.copy(), 1e-10)
    assert out["ri_temp"].dims == ("model",)
    assert out["ri_temp"].values.tolist() == [0.045, 0.051]
    assert out["status"].values.tolist() == [0, -2] and out["nfev"].values.tolist() == [4, 9]
    bad = ds.copy()
    bad["ri_temp"][0, 1] = 0.046
    with pytest.raises(ValueError, match="differ by more than 10 rtol"):
        one_temporary_radius_per_path(bad, 1e-10)


def test_a_temporary_radius_study_passes_its_solver_settings(tmp_path):
    """nodes reaches the solves (3 nodes a panel: less accurate than rtol asks, status -5, as the library says)."""
    import xarray as xr

    cfg = {"kind": "temporary_radius", "geometry": "cylinder", "model": "general", "sweep": {"T": [600.0, 6000.0]}}
    coarse = studies.plan_study("coarse", cfg | {"nodes": 3})
    ds = xr.open_dataset(studies.compute(coarse, tmp_path), engine="h5netcdf").load()
    from lasmp.inflation import temporary_radius_result

    lib = temporary_radius_result("cylinder", T=[600.0, 6000.0], nodes=3)
    assert list(ds["status"].values.ravel()) == list(lib.status) == [-5, -5]
    assert list(ds["ri_temp"].values.ravel()) == list(lib.x)
    assert [j.name for j in studies.plan_study("fine", cfg).jobs] != [j.name for j in coarse.jobs]


def test_the_size_guard_counts_the_grid_and_holds_its_limit():
    """check_size: the product of the dimensions' sizes (3 × 4 = 12), refused above max_points (default
    5,000,000: README), allowed at it; max_points must be an integer >= 1.  sweep_size counts without making
    the values (a bool num is none); points_per_job sizes a job for JOB_SECONDS = 3 s, at least one point."""
    assert sweep.check_size("s", {"T": 3, "sigma0": 4}, None) == 12
    assert sweep.check_size("s", {"T": 3, "sigma0": 4}, 12) == 12 and sweep.check_size("s", {"T": 1}, 1) == 1
    with pytest.raises(ValueError, match=r"study 's' has 12 points \(3 T x 4 sigma0\), more than max_points = 11"):
        sweep.check_size("s", {"T": 3, "sigma0": 4}, 11)
    assert sweep.check_size("s", {"T": 5_000_000}, None) == 5_000_000
    with pytest.raises(ValueError, match="more than max_points = 5,000,000"):
        sweep.check_size("s", {"T": 5_000_001}, None)
    for limit in (0, -1, True, 2.5):
        with pytest.raises(ValueError, match=rf"max_points = {limit!r} is not allowed: must be an integer >= 1"):
            sweep.check_size("s", {"T": 1}, limit)
    assert sweep.sweep_size("T", {"start": 0, "stop": 1, "num": 7}) == 7 and sweep.sweep_size("T", [1, 2, 3]) == 3
    with pytest.raises(ValueError, match="sweep.T.num = True is not allowed"):
        sweep.sweep_size("T", {"start": 0, "stop": 1, "num": True})
    assert sweep.points_per_job(0.25) == 12 and sweep.points_per_job(0.25, job_seconds=1.0) == 4
    assert sweep.points_per_job(10.0) == 1 and sweep.points_per_job(0.0) > 1e12  # (no division by zero)


def test_categories_job_names_and_the_grid():
    """category refuses no names and repeated ones; a job's name is 10 hex digits that do not depend on the
    spec's key order; a study's swept dims are those of 2 values or more, the others single; grid_columns
    gives points start:stop (clipped to the grid) in C order, and nothing for no dims."""
    with pytest.raises(ValueError, match="geometry is empty"):
        sweep.category("geometry", [], ("cylinder", "ball"))
    with pytest.raises(ValueError, match="repeated names"):
        sweep.category("geometry", ["ball", "ball"], ("cylinder", "ball"))
    name = sweep.job_hash({"a": 1, "b": [2, 3]})
    assert name == sweep.job_hash({"b": [2, 3], "a": 1}) and len(name) == 10 and int(name, 16) >= 0
    st = sweep.Study("s", "temporary_radius", {}, {"geometry": ["cylinder"], "T": [60.0], "sigma0": [1.0, 2.0]},
                     categories=("geometry",))
    assert st.sweep_dims == ["sigma0"] and st.single_dims == {"T": 60.0} and st.category_dims == ["geometry"]
    dims = {"a": [1, 2], "b": [10, 20, 30]}
    assert sweep.grid_columns(dims) == {"a": [1, 1, 1, 2, 2, 2], "b": [10, 20, 30, 10, 20, 30]}
    assert sweep.grid_columns(dims, 4, 100) == {"a": [2, 2], "b": [20, 30]}
    assert sweep.grid_columns({}) == {}


def test_cycles_are_cut_into_jobs_by_cost_keeping_each_pattern_whole_where_it_fits():
    """cycle_batches: cheap registered patterns share a job up to the budget; a dear pattern is cut
    where its jobs reach the budget; a FOLD file's cycles and a fixed chunk_size keep jobs of one pattern."""
    from lasmp.studies.origami_cycle import CYCLE_SECONDS, cycle_batches

    def cycles(**counts):
        return [{"pattern": p, "i": i} for p, n in counts.items() for i in range(n)]

    def patterns(batches):
        return [[(c["pattern"], c["i"]) for c in b] for b in batches]

    assert CYCLE_SECONDS["bird"] == 0.15 and CYCLE_SECONDS["kresling"] == 0.4  # the costs the cases below use
    # bird 7 x 0.15 = 1.05 s and kresling 4 x 0.4 = 1.6 s: one job of 3 s; 2 more kresling would pass it
    assert patterns(cycle_batches(cycles(bird=7, kresling=4), {}, None, 3.0)) == [
        [("bird", i) for i in range(7)] + [("kresling", i) for i in range(4)]]
    two = cycle_batches(cycles(bird=7, kresling=6), {}, None, 3.0)
    assert patterns(two) == [[("bird", i) for i in range(7)], [("kresling", i) for i in range(6)]]
    # kresling 11 x 0.4 = 4.4 s: cut when a job reaches 3 s (8 cycles), the bird job before it kept apart
    dear = cycle_batches(cycles(bird=2, kresling=11, beelze=1), {}, None, 3.0)
    assert [len(b) for b in dear] == [2, 8, 3, 1] and [b[0]["pattern"] for b in dear] == ["bird", "kresling",
                                                                                           "kresling", "beelze"]
    # a FOLD pattern (strip) never shares a job; nor does any pattern with a fixed chunk_size
    fold = cycle_batches(cycles(bird=1, strip=1, beelze=1), {"strip": {"fold": "strip.fold"}}, None, 3.0)
    assert patterns(fold) == [[("bird", 0)], [("strip", 0)], [("beelze", 0)]]
    assert [len(b) for b in cycle_batches(cycles(bird=3, kresling=3), {}, 2, 3.0)] == [2, 1, 2, 1]
    # every cycle once, in order
    many = cycles(bird=30, beelze=5, beelze_n=12, kresling=2)
    assert [c for b in cycle_batches(many, {}, None, 3.0) for c in b] == many


def test_sweep_files_read_as_safe_load_reads_them_and_a_malformed_one_is_named(tmp_path):
    """read_sweeps (PyYAML's C parser where built) gives what yaml.safe_load gives for every shipped sweep file
    and config; a file that is not YAML is named, with the line of the fault."""
    import yaml

    from lasmp.pipeline import config_sources, read_sweeps

    shipped = read_sweeps(str(REPO / "config" / "sweeps" / "*.yaml"))
    assert len(shipped) >= 5
    for name, (path, data) in shipped.items():
        assert data == yaml.safe_load(Path(path).read_text()), name
    config = REPO / "config" / "config.yaml"
    assert config_sources([config]) == {n: str(config) for n in yaml.safe_load(config.read_text())["studies"]}
    bad = tmp_path / "broken.yaml"
    bad.write_text("studies:\n  x:\n    kind: temporary_radius\n   sweep: {T: [1, 2]\n")
    with pytest.raises(ValueError, match=r"(?s)broken\.yaml: not valid YAML: .*line 4"):
        read_sweeps(str(tmp_path / "*.yaml"))
