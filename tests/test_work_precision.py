"""lasmp.accuracy (the work-precision study), its figure and its Snakemake target.

The study's numbers are checked against things that could disagree with them: the
Bird pattern's analytic temporary shape (4.3) for the origami reference, the
requested tolerance for the inflation errors against the mpmath reference, and
hand-made Datasets for the combination and the figure.  Timings are never
asserted (tests do not time anything); only that they are positive where a run
happened.
"""

import functools
import subprocess
from pathlib import Path

import numpy as np
import pytest

from lasmp import accuracy, bench
from lasmp.plots.accuracy import ERROR_FLOOR, work_precision_figure

ROOT = Path(__file__).resolve().parents[1]


@functools.lru_cache(maxsize=None)
def bird_newton():
    return accuracy.measure("origami_bird_newton_rtol", repeats=1, warmup=0, tolerances=(1e-1, 1e-8))


@functools.lru_cache(maxsize=None)
def cylinder_defaults():
    return accuracy.measure("inflation_cylinder_defaults", repeats=1, warmup=0, tolerances=(1e-4, 1e-10),
                            methods=("gauss_legendre", "quad"))


def test_problems_cover_the_issue():
    names = set(accuracy.PROBLEMS)
    for geometry in ("cylinder", "ball"):
        assert {f"inflation_{geometry}_defaults", f"inflation_{geometry}_sigma0_1e6"} <= names
    for pattern in ("bird", "kresling"):
        assert {f"origami_{pattern}_initial_step", f"origami_{pattern}_newton_rtol"} <= names
    rtols = accuracy.TOLERANCES["rtol"]
    assert max(rtols) == 1e-3 and min(rtols) == 1e-13 and len(rtols) == 11
    assert accuracy.PROBLEMS["inflation_ball_sigma0_1e6"].parameters == {"sigma0": 1e6}
    assert set(accuracy.PROBLEMS["inflation_cylinder_defaults"].methods) == {"gauss_legendre", "tanhsinh", "quad"}
    # the solvers' default effects, stored as provenance
    assert accuracy.PROBLEMS["inflation_ball_defaults"].scene["attenuation"] == "beer_lambert"


def test_bird_reference_is_the_analytic_temporary_shape():
    # (4.3): the Bird's wing tip ends rotated by θ̄ − θ0 = 90° about the hinge (the y axis):
    # node 0 from (R, 0, 0) to (0, 0, ±R); nodes 1–3 fixed.
    p = accuracy.PROBLEMS["origami_bird_newton_rtol"]
    u = accuracy.origami_reference("bird", p.parameters)
    R = 0.07
    assert u.shape == (4, 3)
    assert np.all(u[1:] == 0.0)
    assert u[0, 0] == pytest.approx(-R, abs=1e-12)
    assert abs(u[0, 2]) == pytest.approx(R, abs=1e-12)
    assert abs(u[0, 1]) <= 1e-13


def test_origami_measurement_loose_newton_tolerance_costs_accuracy():
    ds = bird_newton()
    assert dict(ds.sizes) == {"problem": 1, "method": 2, "tolerance": 2}
    assert list(ds["method"].values) == ["mgdcm", "load"]
    err = ds["error"].sel(problem="origami_bird_newton_rtol")
    assert (ds["status"] == 0).all()
    assert (ds["time"] > 0).all()
    for method in ("mgdcm", "load"):
        loose, tight = (float(err.sel({"method": method, "tolerance": t})) for t in (1e-1, 1e-8))
        # Newton's quadratic convergence: a 1e-8 tolerance leaves round-off, 1e-1 does not
        assert tight <= 1e-12
        assert loose > 10 * tight
        assert loose <= 1e-1
    assert str(ds["knob"].values[0]) == "newton_rtol"
    assert ds["error_displacement"].isnull().all()  # an inflation-only variable


def test_inflation_errors_meet_the_requested_tolerance():
    ds = cylinder_defaults()
    err = ds["error"].sel(problem="inflation_cylinder_defaults")
    assert (ds["status"] == 0).all()
    for method in ("gauss_legendre", "quad"):
        for rtol in (1e-4, 1e-10):
            e = float(err.sel({"method": method, "tolerance": rtol}))
            assert 0.0 <= e <= 10 * rtol
            # rtol is a tolerance on the displacement ri − Ri itself
            e_d = float(ds["error_displacement"].sel({"problem": "inflation_cylinder_defaults", "method": method,
                                                      "tolerance": rtol}))
            assert 0.0 <= e_d <= 10 * rtol
    assert "mpmath reference" in str(ds["reference"].values[0])


def test_mp_relative_error_sees_below_double_rounding():
    import mpmath as mp

    with mp.workdps(34):
        ref = mp.mpf(1) / 3
        exact = float(abs(mp.mpf(1 / 3) - ref) * 3)
    assert accuracy.mp_relative_error(1 / 3, ref) == pytest.approx(exact, rel=1e-12, abs=0)
    assert 0.0 < exact < 1e-16


def test_measure_checks_its_arguments():
    with pytest.raises(ValueError, match=r"problem.*did you mean 'origami_bird_newton_rtol'"):
        accuracy.measure("origami_bird_newton_rtl")
    with pytest.raises(ValueError, match=r"methods.*'fast'"):
        accuracy.measure("origami_bird_newton_rtol", methods=("fast",), tolerances=(1e-2,))
    with pytest.raises(ValueError, match=r"tolerances.*0"):
        accuracy.measure("origami_bird_newton_rtol", tolerances=(0.0,))
    with pytest.raises(ValueError, match=r"'repeats' = 0 is out of range: must be an integer >= 1"):
        accuracy.measure("inflation_cylinder_defaults", repeats=0, tolerances=(1e-6,))  # (was status −100 a method)
    with pytest.raises(ValueError, match=r"knob"):
        accuracy.origami_methods("bird", "rtol")


def fake_part(problem, methods, tolerances, fail=()):
    """A measured problem from lasmp.bench with exact values, one method failing where asked."""

    def method(name):
        def run(tol):
            if (name, tol) in fail:
                return np.nan, 2
            return 1.0 + tol, 0

        return run

    ds = bench.work_precision(problem, {m: method(m) for m in methods}, tolerances, 1.0, repeats=1, warmup=0)
    return ds.assign(knob=("problem", ["rtol"]), description=("problem", [problem]))


def test_combine_keeps_failures_apart_from_points_not_measured():
    a = fake_part("a", ["m2", "m1"], [1e-2, 1e-4], fail={("m1", 1e-4)})
    b = fake_part("b", ["m3"], [0.5])
    ds = accuracy.combine([a, b])
    assert list(ds["method"].values) == ["m2", "m1", "m3"]  # as measured, not sorted
    assert list(ds["tolerance"].values) == [0.5, 1e-2, 1e-4]
    assert ds["status"].dtype == np.int64
    pick = lambda v, p, m, t: ds[v].sel({"problem": p, "method": m, "tolerance": t}).item()  # noqa: E731
    assert pick("status", "a", "m1", 1e-4) == 2 and np.isnan(pick("error", "a", "m1", 1e-4))
    assert pick("time", "a", "m1", 1e-4) > 0  # a failed run keeps its time
    assert pick("status", "a", "m3", 0.5) == accuracy.STATUS_NOT_MEASURED
    assert pick("message", "b", "m1", 1e-2) == "not measured"
    assert pick("error", "a", "m2", 1e-2) == pytest.approx(1e-2)
    assert int(accuracy.measured(ds).sum()) == 5
    with pytest.raises(ValueError, match="parts"):
        accuracy.combine([])


def test_combined_store_round_trips(tmp_path):
    from lasmp.store import open_store, write_atomic

    ds = accuracy.combine([fake_part("a", ["m1"], [1e-2, 1e-3]), bird_newton()])
    back = open_store(write_atomic(ds, tmp_path / "accuracy.h5"))
    assert set(back.dims) == {"problem", "method", "tolerance"}
    assert back["time"].attrs["units"] == "s"
    np.testing.assert_array_equal(back["status"].values, ds["status"].values)
    np.testing.assert_array_equal(back["error"].values, ds["error"].values)


def test_figure_draws_one_line_per_method_and_marks_failures():
    ds = accuracy.combine([fake_part("a", ["m1", "m2"], [1e-2, 1e-4, 1e-6], fail={("m2", 1e-6)}),
                           fake_part("b", ["m3"], [0.5])])
    fig = work_precision_figure(ds, "a")
    ax = fig.axes[0]
    lines = {ln.get_label(): ln for ln in ax.get_lines()}
    assert len(lines["m1"].get_xdata()) == 3 and len(lines["m2"].get_xdata()) == 2
    assert "m3" not in lines  # not measured in problem a
    assert len(lines["failed (status ≠ 0)"].get_xdata()) == 1
    assert ax.get_xscale() == "log" and ax.get_yscale() == "log"
    np.testing.assert_allclose(lines["m1"].get_ydata(), [1e-2, 1e-4, 1e-6], rtol=1e-9)
    with pytest.raises(ValueError, match="problem"):
        work_precision_figure(ds)
    with pytest.raises(ValueError, match="'c'"):
        work_precision_figure(ds, "c")
    with pytest.raises(ValueError, match="'error_d'"):
        work_precision_figure(ds, "a", "error_d")


def test_figure_of_another_error_variable():
    ds = fake_part("a", ["m1"], [1e-2, 1e-4])
    ds["error_displacement"] = 2 * ds["error"]
    ds["error_displacement"].attrs["long_name"] = "relative error of the displacement"
    ax = work_precision_figure(accuracy.combine([ds]), "a", "error_displacement").axes[0]
    np.testing.assert_allclose(ax.get_lines()[0].get_ydata(), [2e-2, 2e-4], rtol=1e-9)
    assert ax.get_ylabel().startswith("relative error of the displacement")


def test_figure_puts_exact_results_on_the_floor():
    ds = accuracy.combine([fake_part("a", ["m1"], [0.0 + 1e-300, 1e-2])])
    line = work_precision_figure(ds).axes[0].get_lines()[0]
    assert min(line.get_ydata()) == ERROR_FLOOR


def snakemake_dry_run(*targets):
    out = subprocess.run([str(ROOT / ".venv/bin/snakemake"), *targets, "-n", "--forceall", "--nolock", "--quiet", "rules"], cwd=ROOT,
                         capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    return out.stdout + out.stderr


def test_snakemake_target_accuracy_and_not_in_the_default_run():
    plan = snakemake_dry_run("accuracy")
    assert "solve" in plan and "combine_accuracy" in plan and "draw_accuracy" in plan
    default = snakemake_dry_run()
    assert "combine_accuracy" not in default and "draw_accuracy" not in default


def test_the_cycle_problems_are_in_the_study():
    names = set(accuracy.PROBLEMS)
    assert {"recovery_cylinder_temporary", "recovery_ball_temporary", "recovery_cylinder_current_time_rtol",
            "recovery_cylinder_current_nodes", "coupled_cylinder_time_rtol", "coupled_cylinder_nodes",
            "coupled_cylinder_current_time_rtol"} <= names
    current = accuracy.PROBLEMS["recovery_cylinder_current_time_rtol"]
    assert current.methods == ("dop853",) and current.scene["recovery_light"] == "current"
    assert accuracy.PROBLEMS["coupled_cylinder_nodes"].scene["attenuation"] == "coupled"
    assert "after recovery" in accuracy.PROBLEMS["recovery_ball_temporary"].description
    assert min(accuracy.TOLERANCES["time_rtol"]) == 1e-12 and max(accuracy.TOLERANCES["nodes"]) == 16


def test_recovery_in_the_temporary_light_meets_rtol_against_mpmath():
    ds = accuracy.measure("recovery_cylinder_temporary", repeats=1, warmup=0, tolerances=(1e-5, 1e-10))
    err = ds["error"].sel({"problem": "recovery_cylinder_temporary", "method": "gauss_legendre"})
    assert (ds["status"] == 0).all()
    for rtol in (1e-5, 1e-10):
        assert 0.0 <= float(err.sel({"tolerance": rtol})) <= 10 * rtol
    assert "mpmath" in str(ds["reference"].values[0])


def test_depth_resolution_of_the_coupled_extinction_converges():
    ds = accuracy.measure("coupled_cylinder_nodes", repeats=1, warmup=0, tolerances=(3.0, 8.0))
    err = ds["error"].sel({"problem": "coupled_cylinder_nodes", "method": "gauss_legendre"})
    coarse, fine = (float(err.sel({"tolerance": n})) for n in (3.0, 8.0))
    assert fine <= 1e-10 and coarse > 10 * fine  # more nodes, fewer errors; measured (not failed) either way
    assert "method of lines in time" in str(ds["reference"].values[0])


def test_the_study_combines_into_a_store_its_figures_open(tmp_path):
    """The path of ``snakemake accuracy``: jobs, combine, then the figures from ``open_study``.  The combined
    store had no ``study`` and ``kind`` attrs, which ``open_study`` requires: the figure stage failed and
    Snakemake removed the store."""
    from lasmp import open_study, studies
    from lasmp.pipeline import draw_figures

    study = studies.plan_study("accuracy", {"kind": "work_precision", "problems": ["origami_bird_newton_rtol"]})
    for job in study.jobs:  # one timed run at two tolerances, not the study's repeats
        job.spec.update(repeats=1, warmup=0, tolerances=[1e-1, 1e-8])
    path = studies.compute(study, tmp_path)
    store = open_study(path)
    assert (store.attrs["study"], store.attrs["kind"]) == ('"accuracy"', '"work_precision"')  # (JSON)
    assert list(store["problem"].values) == ["origami_bird_newton_rtol"]
    specs = studies.figure_specs({"accuracy": study})
    assert specs
    draw_figures(path, [{**spec, "paths": [str(tmp_path / f"{stem}.png")]} for stem, spec in specs.items()])
    assert all((tmp_path / f"{stem}.png").read_bytes()[:4] == b"\x89PNG" for stem in specs)
