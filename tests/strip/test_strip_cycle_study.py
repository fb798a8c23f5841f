"""The study kind ``strip_cycle``: planned, run, combined and drawn as the pipeline does it."""

from pathlib import Path

import matplotlib
import numpy as np
import pytest
import yaml

from lasmp import plots, store, studies
from lasmp.config_schema import study_schema, validate_study
from lasmp.strip import recovered_shape_result

matplotlib.use("Agg")

REPO = Path(__file__).resolve().parents[2]
T_REC = [0.0, 10.0, 100.0, 1000.0]
SMALL = {"kind": "strip_cycle", "model": ["general", "simple"], "shapes": {"length": 0.01, "at": [10.0, 1000.0]},
         "sweep": {"T_recovery": T_REC, "T": [60.0, 600.0]}, "fixed": {"mu2": 2e6}}
TWO_FACES = {"kind": "strip_cycle", "face": "back", "program": [{"face": "front", "stretch": 1.8},
                                                                {"face": "back", "T": "T", "stretch": 1.4}],
             "sweep": {"T_recovery": T_REC, "T": [60.0, 600.0]}, "fixed": {"B": 4e-5}}


def compute(name, cfg, tmp_path):
    study = studies.plan_study(name, cfg, chunk_size=5)
    return study, store.open_store(studies.compute(study, tmp_path))


def test_store_holds_the_library_values_with_units(tmp_path):
    study, ds = compute("small", SMALL, tmp_path)
    assert len(study.jobs) == 4  # 16 points in chunks of 5
    assert ds["curvature_rec"].dims == ("geometry", "model", "T_recovery", "T")
    direct = recovered_shape_result(T_recovery=np.array(T_REC)[:, None], T=np.array([60.0, 600.0]), mu2=2e6)
    general = ds.sel(model="general").squeeze("geometry")
    for name, value in (("curvature", direct.temporary.curvature), ("curvature_rec", direct.curvature),
                        ("stretch_mid_rec", direct.stretch_mid), ("thickness_rec", direct.thickness),
                        ("fixity", direct.fixity), ("recovery", direct.recovery),
                        ("recovery_curvature", direct.recovery_curvature), ("stretch_programmed", direct.programmed)):
        np.testing.assert_array_equal(general[name], np.broadcast_to(value, (4, 2)), err_msg=name)
    simple = ds.sel(model="simple").squeeze("geometry")
    np.testing.assert_array_equal(simple["curvature"], 0.0)  # α uniform: released flat ...
    assert np.all(simple["curvature_rec"][1:] < 0)  # ... the cleaving light takes the lit face's bonds first
    assert np.all(ds["status"] == 0) and np.all(ds["status_rec"] == 0)
    units = {v: ds[v].attrs.get("units") for v in ("curvature_rec", "stretch_mid_rec", "T_recovery", "fixity",
                                                   "recovery_curvature", "curvature_error_rec")}
    assert units == {"curvature_rec": "m-1", "stretch_mid_rec": "1", "T_recovery": "s", "fixity": "1",
                     "recovery_curvature": "1", "curvature_error_rec": "m-1"}
    # the recovery light: B = A, sigma0_recovery = sigma0, I0_recovery = I0 (one number each)
    assert float(ds["B_used"]) == 2e-5 and float(ds["sigma0_recovery_used"]) == 5000.0
    assert float(ds["I0_recovery_used"]) == 1000.0 and "T_recovery_used" not in ds.coords
    assert float(ds["mu2_used"]) == 2e6 and ds["mode"].item() == "plane_strain"
    assert studies.job_outcome(studies.run_job(study.jobs[0].spec)) == "all 5 solve(s) converged"


def test_a_programme_from_the_two_faces_and_recovery_through_the_back(tmp_path):
    study, ds = compute("two", TWO_FACES, tmp_path)
    prog = [{"face": "front", "stretch": 1.8}, {"face": "back", "stretch": 1.4}]  # the reference to T: the point's T
    direct = recovered_shape_result(T_recovery=np.array(T_REC)[:, None], T=np.array([60.0, 600.0]), B=4e-5,
                                    face="back", program=prog)
    one = ds.sel(model="general").squeeze("geometry")
    np.testing.assert_array_equal(one["curvature_rec"], direct.curvature)
    np.testing.assert_array_equal(one["curvature"], np.broadcast_to(direct.temporary.curvature, (4, 2)))
    np.testing.assert_array_equal(one["stretch_programmed"], 1.4)
    assert float(ds["B_used"]) == 4e-5
    assert "program of 2 stages" in studies.describe_job(study.jobs[0].spec)
    assert "back face" in studies.describe_job(study.jobs[0].spec)


def test_figures_draw_from_the_store(tmp_path):
    study, ds = compute("small", SMALL, tmp_path)
    specs = studies.figure_specs({"small": study})
    assert list(specs) == ["small_cycle", "small_general_recovery_shapes", "small_simple_recovery_shapes"]
    assert all(s["category"] == "strip" and s["caption"] for s in specs.values())
    cycle = plots.draw(ds, specs["small_cycle"])
    curv, lam, ratios = cycle.axes
    assert len([t for t in curv.get_xticklabels()]) == 4 and "(1/m)" in curv.get_ylabel()
    assert {line.get_label() for line in curv.get_lines()} >= {"T_rec = 0 s", "T_rec = 1e+03 s"}
    assert ratios.get_xlabel().startswith("recovery irradiation time")
    shapes = plots.draw(ds, specs["small_general_recovery_shapes"])
    ax = shapes.axes[0]
    assert ax.get_aspect() == 1.0
    texts = [t.get_text() for t in ax.texts]
    assert any(t.startswith("released") for t in texts) and any(t.startswith("T_recovery = 1000 s") for t in texts)
    for fig in (cycle, shapes):
        plots.save(fig, tmp_path / "f.png")


@pytest.mark.parametrize("change, words", [
    ({"face": "side"}, ["face = 'side'", "'front', 'back'"]),
    ({"program": []}, ["program = []", "non-empty"]),
    ({"program": [{"time": 1.0}]}, ["program stage 1", "unknown key 'time'"]),
    ({"program": [{"face": "top"}]}, ["program stage 1: face", "'top'"]),
    ({"program": [{"T": -1.0}]}, ["program stage 1", "'T' = -1", ">= 0"]),
    ({"program": [{"stretch": "H"}]}, ["program stage 1", "stretch = 'H'"]),
    ({"sweep": {"T_recovery": [-1.0, 2.0]}}, ["parameter 'T_recovery' = -1 s", "must be >= 0"]),
    ({"fixed": {"B": -1.0}}, ["parameter 'B'", "must be >= 0"]),
    ({"sweep": {"T": [1.0, 2.0]}}, ["shapes needs T_recovery swept"]),
])
def test_bad_studies_are_refused_before_any_job(change, words):
    cfg = {**SMALL, **change}
    with pytest.raises(ValueError) as err:
        studies.plan_study("bad", cfg)
    for w in words:
        assert w in str(err.value), str(err.value)


def test_schema_accepts_the_cycle_studies_and_names_bad_keys():
    validate_study("small", SMALL)
    validate_study("two", TWO_FACES)
    for path in sorted((REPO / "config" / "sweeps").glob("strip_*.yaml")):
        validate_study(path.stem, yaml.safe_load(path.read_text()), str(path))
    with pytest.raises(ValueError, match="face"):
        validate_study("x", {**SMALL, "face": "top"})
    with pytest.raises(ValueError, match="program"):
        validate_study("x", {**TWO_FACES, "program": [{"dose": 1.0}]})
    (branch,) = [b for b in study_schema()["allOf"] if b["if"]["properties"]["kind"]["const"] == "strip_cycle"]
    assert {"T_recovery", "sigma0_recovery", "I0_recovery", "B"} <= set(branch["then"]["properties"]["sweep"]
                                                                        ["propertyNames"]["enum"])
    (shape,) = [b for b in study_schema()["allOf"] if b["if"]["properties"]["kind"]["const"] == "strip_shape"]
    assert "T_recovery" not in shape["then"]["properties"]["sweep"]["propertyNames"]["enum"]
