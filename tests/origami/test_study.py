"""The origami_cycle study kind with the light: sweeps of T and friends, their stores and figures."""

import numpy as np
import pytest
import xarray as xr

from lasmp import plots, store, studies
from lasmp.origami import patterns, shape_memory_cycle


def test_a_sweep_of_the_irradiation_time_plans_one_cycle_per_point():
    study = studies.plan_study("t", {"kind": "origami_cycle", "patterns": ["bird", "kresling"],
                                   "sweep": {"T": [10.0, 100.0]}, "fixed": {"sigma0": 2000.0},
                                   "scene": {"light_reactive": ["folds", "bars"]}})
    assert study.dims == {"pattern": ["bird", "kresling"], "T": [10.0, 100.0]}
    from lasmp.studies.origami_cycle import OrigamiCycle

    specs = OrigamiCycle.cycles(study)
    assert [s["light"] for s in specs] == [{"T": 10.0, "sigma0": 2000.0}, {"T": 100.0, "sigma0": 2000.0}] * 2
    assert all(s["Kstar"] is None and s["scene"] == {"light_reactive": ["folds", "bars"]} for s in specs)
    (fig,) = studies.figure_specs({"t": study}).values()
    assert {k: fig[k] for k in ("study", "plot", "sel", "x")} == {
        "study": "t", "plot": "lasmp.plots:origami_sweep", "sel": {}, "x": "T"}
    assert fig["category"] == "origami" and "``T``" in fig["caption"]


@pytest.mark.parametrize("cfg, message", [
    ({"sweep": {"Kstar": [1.0], "T": [1.0]}}, r"Kstar \(given directly\) and the light that makes it \(T\) exclude"),
    ({"sweep": {"T": [-1.0]}}, r"parameter 'T' = -1 s \(at index \(0,\)\) is out of range: must be >= 0 s"),
    ({"fixed": {"Tt": 1.0}}, r"fixed: unknown key 'Tt' \(did you mean 'T'\?\)"),
    ({"sweep": {"T": [1.0]}, "fixed": {"T": 2.0}}, r"'T' is both swept and fixed"),
    ({"scene": {"light_reactive": ["folds", "bar"]}}, r"scene: .*light_reactive'?:? 'bar' is not allowed \(did you mean 'bars'\?\)"),
    ({"sweep": {"mu2": [1.0]}}, r"unknown key 'mu2'"),
    ({"animate": "cycle"}, r"animate 'cycle' is not allowed \(did you mean 'cycles'\?\); allowed values: 'figures', "
                           r"'cycles', 'none'"),
])
def test_bad_origami_studies_fail_at_plan_time(cfg, message):
    with pytest.raises(ValueError, match=message):
        studies.plan_study("bad", {"kind": "origami_cycle", "patterns": "bird", **cfg})


def test_animate_chooses_which_cycles_get_a_gif():
    def plan(**cfg):
        study = studies.plan_study("a", {"kind": "origami_cycle", "patterns": ["bird", "kresling"], **cfg})
        figs = studies.figure_specs({"a": study}).values()
        gifs = [e["path"] for e in studies.kind("origami_cycle").exports(study) if e["path"].endswith(".gif")]
        return [bool(f.get("animation")) for f in figs], gifs

    assert plan() == ([True, True], [])  # each unswept cycle figure animated, no per-cycle GIFs
    assert plan(animate="none") == ([False, False], [])
    assert plan(animate="cycles") == ([True, True], [])  # unswept: the figures' GIFs are the cycles'
    figs, gifs = plan(animate="cycles", sweep={"Kstar": [0.5, 2.0]})
    assert figs == [False] and gifs == ["results/figures/a/bird-0.5.gif", "results/figures/a/bird-2.gif",
                                        "results/figures/a/kresling-0.5.gif", "results/figures/a/kresling-2.gif"]
    assert plan(sweep={"Kstar": [0.5, 2.0]})[1] == []


@pytest.fixture(scope="module")
def light_store(tmp_path_factory):
    study = studies.plan_study("lit", {"kind": "origami_cycle", "patterns": ["bird"], "sweep": {"T": [60.0, 600.0]},
                                     "fixed": {"T_recovery": 100.0}})
    return xr.open_dataset(studies.compute(study, tmp_path_factory.mktemp("lit")), engine="h5netcdf").load()


def test_the_store_of_a_light_sweep_holds_the_new_variables(light_store):
    ds = light_store
    assert ds["response_temporary"].dims == ("pattern", "T")
    assert ds["intersecting_pairs"].dims == ("pattern", "T", "step") and ds["stage"].dims == ("pattern", "T", "step")
    np.testing.assert_array_equal(ds["first_intersection_step"], [[-1, -1]])
    direct = shape_memory_cycle(patterns.bird(), light={"T": 600.0}, recovery=100.0)
    one = ds.sel(pattern="bird", T=600.0)
    assert float(one["Kstar_used"]) == pytest.approx(direct.Kstar[0], rel=1e-14, abs=0)
    assert float(one["fixity"]) == pytest.approx(direct.fixity, rel=1e-12, abs=0)
    assert float(one["recovery"]) == pytest.approx(direct.recovery, rel=1e-12, abs=0) and 0 < direct.recovery < 1
    np.testing.assert_allclose(one["nodes_recovered"].values, direct.nodes_recovered, rtol=1e-12, atol=1e-16)
    assert float(one["response_recovered"]) == pytest.approx(direct.history.response.values[-1], rel=1e-12, abs=0)
    assert ds["T"].attrs["units"] == "s" and ds["fixity"].attrs["long_name"].startswith("shape fixity")
    # more light, more fixity
    assert float(ds["fixity"].sel(pattern="bird", T=600.0)) > float(ds["fixity"].sel(pattern="bird", T=60.0))


def test_a_lit_study_records_the_light_it_did_not_sweep(light_store, tmp_path):
    """Every light parameter the study did not sweep is a ``<name>_used`` coordinate: the value the cycle read,
    the study's fixed one or the vocabulary's default.  Before, a lit study's store recorded only K* and KF,
    and could not tell which light had made them."""
    from lasmp.params.vocabulary import parameters

    declared = parameters("origami")
    ds = light_store
    assert "T_used" not in ds.coords  # swept
    assert float(ds["T_recovery_used"]) == 100.0  # fixed
    for name in ("I0", "A", "sigma0", "t_hinge", "I_recovery", "B"):  # defaults
        assert ds[f"{name}_used"].dims == ()
        assert float(ds[f"{name}_used"]) == declared[name].default_for("origami"), name
        assert ds[f"{name}_used"].attrs["units"] == declared[name].units
    assert float(ds["K2_used"]) == patterns.bird().Kstar  # the fully formed network: the pattern's K* (Table 4.1)
    # a recovery of no time reads no cleaving light: NaN there, not a value it did not use
    study = studies.plan_study("rec", {"kind": "origami_cycle", "patterns": ["bird"],
                                       "sweep": {"T_recovery": [0.0, 100.0]}})
    rec = xr.open_dataset(studies.compute(study, tmp_path), engine="h5netcdf").load()
    assert rec["I_recovery_used"].dims == ("T_recovery",)
    assert np.isnan(rec["I_recovery_used"].sel(T_recovery=0.0)) and float(rec["B_used"].sel(T_recovery=100.0)) > 0
    assert np.isnan(rec["I0_used"]) and np.isnan(rec["K2_used"])  # K* given directly: no formation light read


def test_a_cycle_says_which_light_it_read():
    """T is the light's where every stage takes it, and no single value where the stages name their own."""
    bird = patterns.bird()
    one = shape_memory_cycle(bird, light={"T": 300.0}, stages=[{"load_factor": 1.0}, {"load_factor": 0.5}])
    assert one.light_used["T"] == 300.0 and one.light_used["I0"] == 1000.0
    own = shape_memory_cycle(bird, light={"T": 300.0}, stages=[{"T": 100.0}, {"T": 200.0, "load_factor": 0.5}])
    assert np.isnan(own.light_used["T"]) and own.light_used["I0"] == 1000.0
    assert own.light_used["T_recovery"] == 0.0 and np.isnan(own.light_used["B"])


def test_a_study_of_k_star_given_directly_records_no_light(tmp_path):
    study = studies.plan_study("k", {"kind": "origami_cycle", "patterns": ["bird"], "sweep": {"Kstar": [0.5, 2.0]}})
    ds = xr.open_dataset(studies.compute(study, tmp_path), engine="h5netcdf").load()
    assert not [c for c in ds.coords if c.endswith("_used") and c not in ("KF_used", "Kstar_used")]


def _texts(fig):
    return " ".join(t.get_text() for t in fig.texts)


def test_the_cycle_figure_draws_the_recovery_and_warns_of_intersections(light_store):
    one = light_store.sel(pattern="bird", T=600.0)
    one = one.isel(step=np.flatnonzero(np.isfinite(one["load_factor"].values)))
    fig = plots.origami_cycle(one)
    assert [ax.get_title() for ax in fig.axes[:4]] == ["original shape", "irradiated shape", "temporary shape",
                                                       "recovered shape"]
    labels = [line.get_label() for line in fig.axes[4].get_lines()]
    assert "recovery (cleaving light, ε = 0)" in labels and "warning" not in _texts(fig)
    flagged = one.copy()
    flagged["intersecting_pairs"] = flagged["intersecting_pairs"].where(flagged["step"] < 3, 2)
    flagged["first_intersection_step"] = xr.DataArray(3)
    fig = plots.origami_cycle(flagged)
    assert "warning: panels pass through each other from step 3 (2 pair(s) at most)" in _texts(fig)
    assert "panels pass through each other" in [line.get_label() for line in fig.axes[4].get_lines()]


def test_the_sweep_figure_marks_the_points_whose_panels_intersect(light_store):
    ds = light_store.copy()
    assert "panels pass through each other" not in [ln.get_label() for ln in plots.origami_sweep(ds, "T").axes[0].lines]
    ds["first_intersection_step"] = ds["first_intersection_step"].copy(data=[[-1, 4]])
    lines = {ln.get_label(): ln for ln in plots.origami_sweep(ds, "T").axes[0].lines}
    np.testing.assert_array_equal(lines["panels pass through each other"].get_xdata(), [600.0])
    assert "recovered shape" in lines
