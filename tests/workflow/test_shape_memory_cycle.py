"""The study kind shape_memory_cycle (one module, lasmp/studies/shape_memory_cycle.py): the whole cycle."""

from pathlib import Path

import numpy as np
import pytest
import yaml

import lasmp
from lasmp import inflation, plots, studies
from lasmp.config_schema import study_schema, validate_study

STUDY = {"kind": "shape_memory_cycle", "geometry": ["cylinder", "ball"], "model": ["general", "simple"],
         "sweep": {"T": [10.0, 600.0, 6000.0], "T_recovery": [0.0, 100.0, 1e4, 1e12]},
         "fixed": {"sigma0_recovery": 300.0}}
PROGRAM = {"kind": "shape_memory_cycle", "geometry": "cylinder",
           "program": [{"Rbar_i": 0.09, "T": 600}, {"Rbar_i": 0.06, "T": "T"}],
           "sweep": {"T": [10.0, 1000.0], "T_recovery": [100.0, 1e4]}, "fixed": {"B": 1e-5}}


def _store(tmp_path, cfg=STUDY, name="smc"):
    study = studies.plan_study(name, cfg, chunk_size=10)
    return study, lasmp.open_study(studies.compute(study, tmp_path), lazy=False)  # (checked as a store)


def test_registered_in_the_schema_and_the_default_study():
    assert "shape_memory_cycle" in study_schema()["properties"]["kind"]["enum"]
    config = yaml.safe_load((Path(__file__).resolve().parents[2] / "config" / "config.yaml").read_text())
    assert config["studies"]["shape_memory_cycle"]["kind"] == "shape_memory_cycle"
    validate_study("p", PROGRAM)
    with pytest.raises(ValueError, match="program"):
        validate_study("p", {**PROGRAM, "program": [{"Rbar_i": "T"}]})


def test_store_equals_the_library_and_the_ratios_are_bounded(tmp_path):
    _, ds = _store(tmp_path)
    assert ds["ri_rec"].dims == ("geometry", "model", "T", "T_recovery")
    assert np.all(ds["status"] == 0) and np.all(ds["status_rec"] == 0)
    T, T_rec = np.meshgrid(ds["T"].values, ds["T_recovery"].values, indexing="ij")
    for g in ("cylinder", "ball"):
        for m in ("general", "simple"):
            one = ds.sel(geometry=g, model=m)
            direct = inflation.recovered_radius_result(g, model=m, T=T, T_recovery=T_rec, sigma0_recovery=300.0)
            np.testing.assert_allclose(one["ri_rec"].values, direct.x, rtol=1e-12)
            np.testing.assert_allclose(one["ri_temp"].values, direct.temporary.x, rtol=1e-12)
            np.testing.assert_allclose(one["recovery"].values, direct.recovery, rtol=1e-10, atol=1e-13)
            np.testing.assert_allclose(one["recovery_error"].values, direct.recovery_error, rtol=1e-10)
            np.testing.assert_allclose(one["fixity_error"].values, direct.fixity_error, rtol=1e-10)
    assert float(ds["fixity"].min()) > 0 and float(ds["fixity"].max()) < 1
    assert float(ds["recovery"].min()) == 0.0 and float(ds["recovery"].max()) <= 1.0
    assert float(ds["B_used"]) == float(ds["A_used"])  # B defaults to A, and the store says so
    assert float(ds["sigma0_recovery_used"]) == 300.0 and "T_recovery_used" not in ds.coords
    assert ds["ri_rec"].attrs["units"] == "m" and ds["fixity"].attrs["units"] == "1"
    assert ds["fixity_error"].attrs["long_name"] == "error estimate of fixity"
    assert 0 < float(ds["fixity_error"].max()) < 1e-8 and float(ds["recovery_error"].min()) > 0


def test_a_program_with_a_swept_stage(tmp_path):
    study, ds = _store(tmp_path, PROGRAM, "smc_prog")
    assert all(job.spec["program"] == PROGRAM["program"] for job in study.jobs)
    direct = inflation.recovered_radius_result(
        "cylinder", T_recovery=np.array([100.0, 1e4]), B=1e-5,
        program=[{"Rbar_i": 0.09, "T": 600.0}, {"Rbar_i": 0.06, "T": np.array([[10.0], [1000.0]])}])
    np.testing.assert_allclose(ds["ri_rec"].sel(geometry="cylinder", model="general").values, direct.x, rtol=1e-12)
    fixity = ds["fixity"].values
    np.testing.assert_allclose(fixity, (ds["ri_temp"].values - 0.03) / (0.06 - 0.03), rtol=1e-9)


@pytest.mark.parametrize("program, words", [
    ([{"Rbar_i": 0.02, "T": 600}], ["program stage 1", "'Rbar_i' = 0.02", ">= Ri (0.03 m)"]),
    ([{"Rbar_i": 0.09, "T": -1}], ["program stage 1", "'T' = -1", ">= 0 s"]),
    ([{"Rbar_i": 0.09, "t": 1}], ["program stage 1", "unknown key 't'"]),
    ([{"Rbar_i": "T"}], ["program stage 1", "give a number or 'Rbar_i'"]),
    ([], ["program", "non-empty list"]),
])
def test_bad_programs_are_named_before_any_job(program, words):
    with pytest.raises(ValueError) as info:
        studies.plan_study("p", {**PROGRAM, "program": program})
    for w in words:
        assert w in str(info.value)


def test_figures_cycle_and_ratio_maps(tmp_path):
    study, ds = _store(tmp_path)
    specs = studies.figure_specs({"smc": study})
    assert sorted(specs) == ["smc_ball_cycle", "smc_ball_general_ratios", "smc_ball_simple_ratios",
                             "smc_cylinder_cycle", "smc_cylinder_general_ratios", "smc_cylinder_simple_ratios"]
    fig = plots.draw(ds, specs["smc_cylinder_cycle"])
    cycle, curve = fig.axes
    paths = [ln for ln in cycle.get_lines() if len(ln.get_xdata()) == 4]
    assert len(paths) == 2 * 4  # both models, every recovery time (up to five)
    assert all(ln.get_ydata()[0] == 1.0 and ln.get_ydata()[1] == 3.0 for ln in paths)  # a) Ri, b) R̄i = 3 Ri
    assert curve.get_xscale() == "linear" and "recovery" in curve.get_xlabel()
    maps = plots.draw(ds, specs["smc_ball_general_ratios"])
    assert len(maps.axes) == 4  # two maps, two colour bars
    plots.save(maps, tmp_path / "m.png")
    assert (tmp_path / "m.png").read_bytes()[:4] == b"\x89PNG"


def test_solver_settings_reach_every_solve(tmp_path):
    """nodes and time_rtol, as the library takes them: the README's remedy for a strongly bleaching material."""
    bleaching = {"eps_B": 0.0, "eps_UB": 200.0, "C0": 100.0, "A_matrix": 100.0}
    cfg = {"kind": "shape_memory_cycle", "geometry": "cylinder", "scene": ["c"], "scenes": {"c": {"attenuation": "coupled"}},
           "fixed": bleaching, "sweep": {"T": [600.0, 3600.0], "T_recovery": [600.0]}, "nodes": 30}
    validate_study("smc", cfg, "smc.yaml")
    for settings in ({"nodes": 30}, {"nodes": 30, "time_rtol": 1e-6}):
        _, ds = _store(tmp_path / str(len(settings)), cfg | settings)
        one = ds.sel(geometry="cylinder", scene="c", T=3600.0, T_recovery=600.0)
        lib = inflation.recovered_radius_result("cylinder", T_recovery=600.0, T=3600.0,
                                                scene={"attenuation": "coupled"}, **settings, **bleaching)
        # (the coupled time integration serves a batch together: equal within the estimates, not bit for bit)
        assert abs(float(one["ri_rec"]) - float(lib.x)) <= float(one["error_rec"]) + float(lib.error)
        assert abs(float(one["ri_temp"]) - float(lib.temporary.x)) <= float(one["error"]) + float(lib.temporary.error)
        if "time_rtol" in settings:  # the integrator's error estimate is at least time_rtol |ri − Ri|
            assert float(one["error_rec"]) >= 1e-6 * float(one["ri_rec"] - 0.03) and int(one["status_rec"]) == -5
        else:  # (-5 at the default nodes)
            assert int(one["status"]) == 0 and int(one["status_rec"]) == 0
    default = inflation.recovered_radius_result("cylinder", T_recovery=600.0, T=3600.0, scene={"attenuation": "coupled"},
                                                **bleaching)
    assert default.status == -5
    with pytest.raises(ValueError, match=r"study 'bad': parameter 'nodes' = 0 is out of range: must be an integer >= 1"):
        studies.plan_study("bad", cfg | {"nodes": 0})
    with pytest.raises(ValueError, match=r"study 'bad': .*'time_rtol'"):
        studies.plan_study("bad", cfg | {"time_rtol": -1.0})
