"""The study kind ``strip_shape``: planned, run, combined and drawn as the pipeline does it."""

from pathlib import Path

import matplotlib
import numpy as np
import pytest
import yaml

from lasmp import plots, store, studies
from lasmp.config_schema import validate_study
from lasmp.strip import temporary_shape_result

matplotlib.use("Agg")

REPO = Path(__file__).resolve().parents[2]
SMALL = {"kind": "strip_shape", "model": ["general", "simple"], "shapes": {"length": 0.01, "at": [60.0, 6000.0]},
         "sweep": {"T": [6.0, 60.0, 600.0, 6000.0]}, "fixed": {"mu2": 2e6}}
MAP = {"kind": "strip_shape", "sweep": {"sigma0": {"start": 100.0, "stop": 1e5, "num": 4, "spacing": "log"},
                                        "H": [5e-4, 1e-3]}}


def compute(name, cfg, tmp_path):
    study = studies.plan_study(name, cfg, chunk_size=5)
    return study, store.open_store(studies.compute(study, tmp_path))


def test_store_holds_the_library_values_with_units(tmp_path):
    study, ds = compute("small", SMALL, tmp_path)
    assert len(study.jobs) == 2  # 8 points in chunks of 5
    assert ds["curvature"].dims == ("geometry", "model", "T")
    direct = temporary_shape_result(T=np.array([6.0, 60.0, 600.0, 6000.0]), mu2=2e6)
    np.testing.assert_array_equal(ds["curvature"].sel(model="general").squeeze("geometry"), direct.curvature)
    np.testing.assert_array_equal(ds["stretch_mid"].sel(model="general").squeeze("geometry"), direct.stretch_mid)
    np.testing.assert_array_equal(ds["curvature"].sel(model="simple"), 0.0)  # α = 1 through: flat
    assert ds["status"].dtype.kind == "i" and np.all(ds["status"] == 0)
    units = {v: ds[v].attrs.get("units") for v in ("curvature", "angle_per_length", "thickness", "T", "stretch_mid",
                                                   "curvature_error")}
    assert units == {"curvature": "m-1", "angle_per_length": "rad m-1", "thickness": "m", "T": "s",
                     "stretch_mid": "1", "curvature_error": "m-1"}
    assert float(ds["mu2_used"]) == 2e6 and float(ds["H_used"]) == 1e-3 and float(ds["stretch_used"]) == 1.5
    assert ds["mode"].item() == "plane_strain"
    assert "strip_shape" in ds.attrs["kind"] and "shapes" in ds.attrs["config"]
    assert studies.job_outcome(studies.run_job(study.jobs[0].spec)) == "all 5 solve(s) converged"


def test_figures_draw_from_the_store(tmp_path):
    study, ds = compute("small", SMALL, tmp_path)
    specs = studies.figure_specs({"small": study})
    assert list(specs) == ["small", "small_general_shapes", "small_simple_shapes"]
    assert all(s["category"] == "strip" and s["caption"] for s in specs.values())
    curves = plots.draw(ds, specs["small"])
    left, right = curves.axes
    assert {line.get_label() for line in left.get_lines()} >= {"general", "simple"}
    assert left.get_xscale() == "log" and "(1/m)" in left.get_ylabel() and "lambda_m" in right.get_ylabel()  # T: 6 … 6000
    shapes = plots.draw(ds, specs["small_general_shapes"])
    ax = shapes.axes[0]
    assert ax.get_aspect() == 1.0  # to scale
    texts = [t.get_text() for t in ax.texts]
    assert any(t.startswith("T = 60 s") for t in texts) and any(t.startswith("T = 6000 s") for t in texts)
    assert any("stretched by 1.5" in t for t in texts)
    for fig in (curves, shapes):
        plots.save(fig, tmp_path / "f.png")


def test_a_map_over_sigma0_and_H_collapses_on_the_optical_thickness(tmp_path):
    study, ds = compute("map", MAP, tmp_path)
    (spec,) = studies.figure_specs({"map": study}).values()
    fig = plots.draw(ds, spec)
    left = fig.axes[0]
    assert "sigma_0 H" in left.get_xlabel() and left.get_xscale() == "log"
    lines = [line for line in left.get_lines() if line.get_label().startswith("H = ")]
    assert len(lines) == 2
    np.testing.assert_allclose(lines[0].get_xdata(), 0.5 * lines[1].get_xdata(), rtol=1e-14)


def test_the_default_run_has_the_strip_studies():
    from lasmp.pipeline import load_run

    run = load_run(yaml.safe_load((REPO / "config" / "config.yaml").read_text()))
    assert run.figures_of("strip_T") == ["strip_T", "strip_T_general_shapes", "strip_T_simple_shapes"]
    assert run.figures_of("strip_sigma0H") == ["strip_sigma0H"]
    assert {"strip_T", "strip_sigma0H"} <= set(run.default_studies())
    assert run.studies["strip_T"].dims["T"][0] == 1.0 and len(run.studies["strip_T"].dims["T"]) == 121


@pytest.mark.parametrize("change, words", [
    ({"sweep": {"T": [1.0, 2.0], "H": [1e-3]}}, ["shapes needs exactly one swept parameter"]),
    ({"shapes": {"at": [1.0]}}, ["shapes.length"]),
    ({"shapes": {"length": 0.01, "at": list(range(1, 10))}}, ["at most 8 values"]),
    ({"shapes": {"length": 0.01, "at": [60.0, 1e5]}}, ["shapes.at[1] = 100000.0 is outside the swept T [6, 6000]"]),
    ({"mode": "plane"}, ["mode 'plane' is not allowed"]),
    ({"fixed": {"Ri": 0.03}}, ["fixed: unknown key 'Ri'"]),
    ({"fixed": {"T": 10.0}}, ["'T' is both swept and fixed"]),
    ({"sweep": {"T": [-1.0, 2.0]}}, ["parameter 'T' = -1 s", "must be >= 0"]),
    ({"fixed": {"H": 0.0}}, ["parameter 'H' = 0 m", "must be >= 1e-09 m"]),
    ({"scene": ["lit"], "scenes": {"lit": {"light_source": "line"}}}, ["light_source 'line' does not fit"]),
    ({"geometry": "ball"}, ["geometry 'ball' is not allowed", "'strip'"]),
    ({"scene": ["c"], "scenes": {"c": {"attenuation": "coupled"}}},
     ["study 'bad': scenes.c: attenuation 'coupled' is not implemented for the strip", "allowed: 'beer_lambert'"]),
])
def test_bad_studies_are_refused_before_any_job(change, words):
    cfg = {**SMALL, **change}
    cfg.pop("model") if "scene" in change else None
    with pytest.raises(ValueError) as err:
        studies.plan_study("bad", cfg)
    for w in words:
        assert w in str(err.value), str(err.value)


def test_schema_accepts_the_strip_studies():
    for path in sorted((REPO / "config" / "sweeps").glob("strip_*.yaml")):
        validate_study(path.stem, yaml.safe_load(path.read_text()), str(path))
    validate_study("small", SMALL)
    with pytest.raises(ValueError, match="shapes"):
        validate_study("x", {**SMALL, "shapes": {"length": 0.01, "colour": "red"}})


def test_a_cycle_in_a_light_the_strip_does_not_have_is_refused_before_any_job():
    cfg = {"kind": "strip_cycle", "scene": ["cur"], "scenes": {"cur": {"recovery_light": "current"}},
           "sweep": {"T_recovery": [600.0, 6000.0]}}
    with pytest.raises(ValueError, match=r"study 'bad': scenes.cur: recovery_light 'current' is not implemented for "
                                         r"the strip \(a light that follows the uncurling strip\); allowed: "
                                         r"'temporary' \(the light frozen in the temporary shape\)"):
        studies.plan_study("bad", cfg)
