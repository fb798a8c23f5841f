"""The study kind pressure_map (one module, lasmp/studies/pressure_map.py): ΔP over (ri, T)."""

import numpy as np
import pytest

import lasmp
from lasmp import inflation, plots, studies
from lasmp.config_schema import study_schema

STUDY = {"kind": "pressure_map", "geometry": "cylinder", "model": ["general", "simple"],
         "sweep": {"ri": {"start": 0.03, "stop": 0.09, "num": 13}, "T": [60.0, 600.0, 6000.0]}}


def _store(tmp_path, cfg=STUDY):
    study = studies.plan_study("pm", cfg, chunk_size=25)
    return study, lasmp.open_study(studies.compute(study, tmp_path), lazy=False)  # (checked as a store)


def test_registered_and_in_the_schema():
    assert "pressure_map" in studies.KINDS
    assert "pressure_map" in study_schema()["properties"]["kind"]["enum"]


def test_needs_ri_and_one_other_parameter():
    with pytest.raises(ValueError, match="needs sweep.ri"):
        studies.plan_study("pm", {"kind": "pressure_map", "sweep": {"T": [1.0]}})
    with pytest.raises(ValueError, match="exactly one other swept parameter"):
        studies.plan_study("pm", {"kind": "pressure_map", "sweep": {"ri": [0.04]}})
    with pytest.raises(ValueError, match="exactly one other swept parameter"):
        studies.plan_study("pm", {"kind": "pressure_map", "sweep": {"ri": [0.04], "T": [1.0], "mu2": [1e6]}})


def test_store_equals_the_library_and_zero_contour_is_the_temporary_shape(tmp_path):
    study, ds = _store(tmp_path)
    assert ds["dP_total"].dims == ("geometry", "model", "ri", "T")
    assert ds["ri_temp"].dims == ("geometry", "model", "T")
    ri, T = np.meshgrid(ds["ri"].values, ds["T"].values, indexing="ij")
    for m in ("general", "simple"):
        direct = inflation.pressure_difference("cylinder", ri, T=T, model=m)
        np.testing.assert_allclose(ds["dP_total"].sel(geometry="cylinder", model=m).values, direct,
                                   rtol=1e-10, atol=1e-6)
        # the zero contour is the temporary shape: the irradiated body must be held in (ΔP < 0)
        # below ri_temp, where its second network pulls out towards R̄i, and pushed out above
        temp = ds["ri_temp"].sel(geometry="cylinder", model=m).values
        radii = ds["ri"].values
        for j, r0 in enumerate(temp):
            dP = ds["dP_total"].sel(geometry="cylinder", model=m).values[:, j]
            assert np.all(dP[radii < r0] < 0) and np.all(dP[radii > r0] > 0)
        np.testing.assert_allclose(temp, inflation.temporary_radius("cylinder", T=ds["T"].values, model=m),
                                   rtol=1e-10)


def test_figure_is_a_filled_contour(tmp_path):
    study, ds = _store(tmp_path)
    specs = {k: v for k, v in studies.figure_specs({"pm": study}).items()}
    assert sorted(specs) == ["pm_general", "pm_simple"]
    fig = plots.draw(ds, specs["pm_general"])
    ax = fig.axes[0]
    filled = [c for c in ax.collections if getattr(c, "filled", False)]
    assert filled, "no filled contour"
    assert "irradiation time" in ax.get_xlabel() and "inner radius" in ax.get_ylabel()
    plots.save(fig, tmp_path / "pm.png")
    assert (tmp_path / "pm.png").read_bytes()[:4] == b"\x89PNG"
