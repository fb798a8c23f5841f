"""lasmp.plots on synthetic stores: what each figure shows, labels with units, legends."""

import json

import matplotlib
import numpy as np
import pytest
import xarray as xr

from lasmp import plots
from lasmp.store import label

matplotlib.use("Agg")


def _lines(ax):
    return {line.get_label(): line for line in ax.get_lines()}


def _config(**sweep):
    return {"config": json.dumps({"sweep": sweep})}


def test_alpha_profile_general_solid_simple_dashed():
    d = np.linspace(0, 1, 11)
    ds = label(xr.Dataset({"alpha": (("model", "depth"), np.stack([np.exp(-5 * d), np.ones_like(d)]))},
                          coords={"model": ["general", "simple"], "depth": d, "geometry": "ball"}))
    fig = plots.alpha_profile(ds)
    ax = fig.axes[0]
    lines = _lines(ax)
    assert lines["general"].get_linestyle() == "-" and lines["simple"].get_linestyle() == "--"
    np.testing.assert_array_equal(lines["simple"].get_ydata(), 1.0)
    assert "(–)" in ax.get_xlabel() and "depth" in ax.get_xlabel() and "(–)" in ax.get_ylabel()
    assert "ball" in ax.get_title()


def _path():
    ri = np.linspace(0.03, 0.06, 31)
    original = (ri - 0.03) * 1e7
    total = np.stack([original - (0.06 - ri) * 3e7, original - (0.06 - ri) * 9e7])
    return label(xr.Dataset(
        {"dP_original": (("model", "ri"), np.stack([original, original])), "dP_total": (("model", "ri"), total),
         "ri_temp": ("model", [0.045, 0.0525])},
        coords={"model": ["general", "simple"], "ri": ri, "geometry": "ball", "Ri_used": 0.03, "Rbar_i_used": 0.06,
                "mu1_used": 1e6},
    ))


def test_pressure_path_marks_a_b_c_d_where_the_store_puts_them():
    ax = plots.pressure_path(_path()).axes[0]
    marks = {t.get_text(): t.xy for t in ax.texts}
    assert marks["a)"] == pytest.approx((1.0, 0.0))
    assert marks["b)"] == pytest.approx((2.0, 0.03 * 1e7 / 1e6))
    assert marks["c)"] == pytest.approx((1.5, 0.0)) and marks["d)"] == pytest.approx((1.75, 0.0))
    lines = _lines(ax)
    assert lines["original network"].get_linestyle() == "-."
    assert lines["irradiated body, general"].get_linestyle() == "-"
    assert lines["irradiated body, simple"].get_linestyle() == "--"
    assert "r_i/R_i" in ax.get_xlabel() and "\\Delta P/\\mu_1" in ax.get_ylabel()


def _curve(status):
    T = np.geomspace(1, 1e4, 5)
    ri = np.stack([0.03 + 0.01 * np.log10(T) / 4, np.full(5, 0.072)])
    return label(xr.Dataset(
        {"ri_temp": (("model", "T"), ri), "status": (("model", "T"), status)},
        coords={"model": ["general", "simple"], "T": T, "geometry": "cylinder", "Ri_used": 0.03},
        attrs=_config(T={"start": 1, "stop": 1e4, "num": 5, "spacing": "log"}),
    ))


@pytest.mark.parametrize("values, log", [([60.0, 600.0, 3600.0], True), ([600.0, 1e5], True), ([1.0, 2.0, 20.0], False),
                                         ([0.0, 100.0, 1e4], False), ([1e-3, 1.0], True)])
def test_a_list_of_values_spanning_decades_is_drawn_on_a_log_axis(values, log):
    ds = xr.Dataset(coords={"T": values}, attrs=_config(T=values))
    assert plots._is_log(ds, "T") is log


def test_temporary_radius_curve_log_axis_and_failed_points_visible():
    status = np.zeros((2, 5), dtype=int)
    status[0, 2] = -2
    ax = plots.temporary_radius_curve(_curve(status), "T").axes[0]
    assert ax.get_xscale() == "log"
    assert ax.get_xlabel() == "irradiation time, $T$ (s)"
    lines = _lines(ax)
    np.testing.assert_allclose(lines["simple"].get_ydata(), 2.4)
    np.testing.assert_allclose(lines[plots.FAILED_LABEL].get_xdata(), [100.0])
    assert plots.ROUGH_LABEL not in lines
    assert plots.FAILED_LABEL not in _lines(plots.temporary_radius_curve(_curve(np.zeros((2, 5), int)), "T").axes[0])


def test_a_point_less_accurate_than_asked_is_marked_apart_from_the_failed_ones():
    # status −5 keeps its value (converged, estimate above 10 rtol): it is not drawn as "not converged"
    status = np.zeros((2, 5), dtype=int)
    status[0, 1], status[1, 3] = -5, -3
    lines = _lines(plots.temporary_radius_curve(_curve(status), "T").axes[0])
    np.testing.assert_allclose(lines[plots.ROUGH_LABEL].get_xdata(), [10.0])
    np.testing.assert_allclose(lines[plots.FAILED_LABEL].get_xdata(), [1000.0])


def test_a_point_is_failed_where_either_of_its_statuses_failed_and_rough_where_one_is_minus_5():
    failed, rough = plots._failed_and_rough(np.array([0, -5, 0, -2, -5]), np.array([0, 0, -5, -5, 3]))
    np.testing.assert_array_equal(failed, [False, False, False, True, True])
    np.testing.assert_array_equal(rough, [False, True, True, False, False])


def test_temporary_radius_map_is_a_colour_map_over_both_parameters():
    T, s = np.geomspace(1, 1e4, 4), np.linspace(0, 2e4, 3)
    field = 0.03 + 0.01 * np.add.outer(np.log10(T), -s / 2e4)
    ds = label(xr.Dataset(
        {"ri_temp": (("T", "sigma0"), field), "status": (("T", "sigma0"), np.zeros((4, 3), int))},
        coords={"T": T, "sigma0": s, "geometry": "ball", "model": "general", "Ri_used": 0.03},
        attrs=_config(T={"spacing": "log"}),
    ))
    fig = plots.temporary_radius_map(ds, "T")
    ax = fig.axes[0]
    assert ax.get_xscale() == "log" and ax.get_yscale() == "linear"
    assert "(1/m)" in ax.get_ylabel() and "(s)" in ax.get_xlabel()
    mesh = ax.collections[0]
    np.testing.assert_allclose(np.asarray(mesh.get_array()).reshape(3, 4), (field / 0.03).T)
    assert "r_i/R_i" in fig.axes[1].get_ylabel()  # colour bar


def test_a_dense_map_is_drawn_thinned_from_a_lazy_store(tmp_path):
    """A map of a big study draws every k-th value (at most plots.MAP_RESOLUTION a side)."""
    T, s = np.geomspace(1, 1e4, 1000), np.linspace(0, 2e4, 900)
    field = 0.03 + 0.01 * np.add.outer(np.log10(T), -s / 2e4)
    ds = label(xr.Dataset(
        {"ri_temp": (("T", "sigma0"), field), "status": (("T", "sigma0"), np.zeros(field.shape, int))},
        coords={"T": T, "sigma0": s, "geometry": "ball", "model": "general", "Ri_used": 0.03},
        attrs=_config(T={"spacing": "log"}),
    ))
    ds.to_netcdf(tmp_path / "big.h5", engine="h5netcdf")
    lazy = xr.open_dataset(tmp_path / "big.h5", engine="h5netcdf", chunks={})
    fig = plots.temporary_radius_map(lazy, "T")
    mesh = fig.axes[0].collections[0]
    values = np.asarray(mesh.get_array()).reshape(300, 334)  # every 3rd sigma0, every 3rd T
    np.testing.assert_allclose(values, (field[::3, ::3] / 0.03).T)
    assert "(drawn: one in 3 T, one in 3 sigma0)" in fig.axes[0].get_title() and mesh.get_rasterized()


def _cycle(pattern="bird", ok=True):
    nodes = np.array([[0.07, 0, 0], [0, 0.025, 0], [-0.07, 0, 0], [0, -0.025, 0]])
    moved = nodes + [[0, 0, 0.05], [0, 0, 0], [0, 0, 0], [0, 0, 0]]
    steps = 6
    return xr.Dataset(
        {"nodes_original": (("node", "xyz"), nodes), "nodes_loaded": (("node", "xyz"), moved),
         "nodes_temporary": (("node", "xyz"), moved if ok else np.full_like(nodes, np.nan)),
         "triangles": (("triangle", "corner"), [[0, 1, 3], [1, 2, 3]]),
         "load_factor": ("step", [0, 0.5, 1.0, 1.0, 0.5, 0.0]), "phase": ("step", [0, 0, 0, 1, 1, 1]),
         "response": ("step", [0, 67.5, 135, 135, 112.5, 90]),
         "response_temporary": ((), 90.0), "response_loaded": ((), 135.0),
         "response_units": ((), "degree"), "response_long_name": ((), "fold angle offset from flat"),
         "status": ((), 0 if ok else 1)},
        coords={"pattern": pattern, "step": np.arange(steps), "Kstar_used": 2.0},
    )


def test_origami_cycle_three_shapes_beside_both_paths():
    fig = plots.origami_cycle(_cycle())
    assert [ax.name for ax in fig.axes] == ["3d", "3d", "3d", "rectilinear"]
    assert [ax.get_title() for ax in fig.axes[:3]] == ["original shape", "irradiated shape", "temporary shape"]
    path = fig.axes[3]
    lines = _lines(path)
    np.testing.assert_array_equal(lines["original structure (loading)"].get_xdata(), [0, 67.5, 135])
    np.testing.assert_array_equal(lines["irradiated structure (unloading)"].get_xdata(), [135, 112.5, 90])
    assert lines["irradiated structure (unloading)"].get_linestyle() == "--"
    assert path.get_xlabel() == "fold angle offset from flat (°)" and "varepsilon" in path.get_ylabel()
    assert "K* = 2 N" in fig.texts[0].get_text()


def test_origami_cycle_that_failed_says_so():
    fig = plots.origami_cycle(_cycle(ok=False))
    assert fig.axes[2].get_title() == "temporary shape: not reached (status 1)"


def test_kstar_sweep_one_panel_per_pattern():
    runs = []
    for pattern in ("bird", "beelze"):
        for k in (1.0, 2.0, 4.0):
            runs.append(_cycle(pattern).assign(response_temporary=90.0 + k).assign_coords(Kstar=k))
    ds = xr.concat([xr.concat(runs[:3], "Kstar"), xr.concat(runs[3:], "Kstar")], "pattern")
    ds = label(ds).assign_attrs(_config(Kstar={"spacing": "log"}))
    fig = plots.kstar_sweep(ds)
    assert [ax.get_title() for ax in fig.axes] == ["bird", "beelze"]
    lines = _lines(fig.axes[0])
    np.testing.assert_array_equal(lines["temporary shape"].get_ydata(), [91.0, 92.0, 94.0])
    assert fig.axes[0].get_xscale() == "log" and "(N)" in fig.axes[0].get_xlabel()


def test_draw_and_save_write_png_and_svg(tmp_path):
    fig = plots.draw(_path().expand_dims("geometry"), {"plot": "lasmp.plots:pressure_path", "sel": {"geometry": "ball"},
                                                        "x": "ri"})
    plots.save(fig, tmp_path / "f.png", tmp_path / "f.svg")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["f.png", "f.svg"]
    assert (tmp_path / "f.png").read_bytes()[:4] == b"\x89PNG"
    assert "<svg" in (tmp_path / "f.svg").read_text()
