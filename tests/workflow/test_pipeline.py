"""The Snakemake pipeline end to end on a tiny config in a temporary directory.

Each snakemake invocation costs seconds, so the local run happens once per module
(``workdir`` fixture) and later tests build on its results in order: the stores
are checked against direct library calls, then a rerun must be a no-op, an added
study must compute only its own jobs, and a failed job must leave no partial file
and be completed by the next run.  The cluster-generic executor runs a second tiny
workflow through a stand-in submit/status script pair.
"""

import json
import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import xarray as xr
import yaml

from lasmp import inflation
from lasmp.origami import patterns, shape_memory_cycle

REPO = Path(__file__).resolve().parents[2]
CLUSTER = Path(__file__).resolve().parent / "cluster"

GRID = {
    "kind": "temporary_radius",
    "geometry": ["cylinder", "ball"],
    "model": ["general", "simple"],
    "sweep": {"T": [60.0, 6000.0], "sigma0": {"start": 1000.0, "stop": 9000.0, "num": 3}, "mu2": [5.0e6]},
}
PATH = {"kind": "pressure_path", "geometry": "ball", "model": ["general", "simple"],
        "sweep": {"ri": {"start": 0.03, "stop": 0.06, "num": 7}}}
CYCLE = {"kind": "origami_cycle", "patterns": "bird"}
TINY = {"chunk_size": 5, "threads": 1, "studies": {"grid": GRID, "path": PATH, "cycle": CYCLE}}


def snakemake(workdir: Path, *args: str, check: bool = True) -> subprocess.CompletedProcess:
    """Run the repository's workflow in ``workdir`` (its workflow profile applies)."""
    cmd = [sys.executable, "-m", "snakemake", "--snakefile", str(REPO / "Snakefile"), "--directory", str(workdir),
           *args]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    if check and proc.returncode != 0:
        raise AssertionError(f"snakemake {' '.join(args)} failed:\n{proc.stdout[-4000:]}\n{proc.stderr[-4000:]}")
    return proc


def write_config(workdir: Path, config: dict, sweeps: dict | None = None) -> None:
    (workdir / "config" / "sweeps").mkdir(parents=True, exist_ok=True)
    (workdir / "config" / "config.yaml").write_text(yaml.safe_dump(config, sort_keys=False))
    for name, study in (sweeps or {}).items():
        (workdir / "config" / "sweeps" / f"{name}.yaml").write_text(yaml.safe_dump(study, sort_keys=False))


def open_h5(path: Path) -> xr.Dataset:
    with xr.open_dataset(path, engine="h5netcdf") as ds:
        return ds.load()


@pytest.fixture(scope="module")
def workdir(tmp_path_factory):
    work = tmp_path_factory.mktemp("pipeline")
    write_config(work, TINY)
    snakemake(work, "--cores", "2")
    return work


def test_grid_store_matches_direct_library_calls(workdir):
    ds = open_h5(workdir / "results" / "grid.h5")
    assert ds["ri_temp"].dims == ("geometry", "model", "T", "sigma0", "mu2")
    assert ds["geometry"].values.tolist() == ["cylinder", "ball"]
    assert ds["model"].values.tolist() == ["general", "simple"]
    np.testing.assert_array_equal(ds["T"], [60.0, 6000.0])
    np.testing.assert_array_equal(ds["sigma0"], [1000.0, 5000.0, 9000.0])
    assert ds["T"].dtype == np.float64
    assert {v: ds[v].attrs["units"] for v in ("T", "sigma0", "mu2", "ri_temp", "error")} == {
        "T": "s", "sigma0": "m-1", "mu2": "Pa", "ri_temp": "m", "error": "m"}
    assert ds["T"].attrs["long_name"] == "irradiation time"
    # the thesis defaults the study did not set, as the library resolved them
    assert ds["Rbar_i_used"].sel(geometry="cylinder").item() == pytest.approx(0.09)
    assert ds["Rbar_i_used"].sel(geometry="ball").item() == pytest.approx(0.06)
    assert ds["mu1_used"].item() == 1e6
    T, s = np.meshgrid(ds["T"].values, ds["sigma0"].values, indexing="ij")
    for g in ("cylinder", "ball"):
        for m in ("general", "simple"):
            direct = inflation.temporary_radius_result(g, model=m, T=T, sigma0=s, mu2=5e6)
            stored = ds.sel(geometry=g, model=m, mu2=5e6)
            # within the solver's rtol: a batch's rule may differ from the direct call's
            np.testing.assert_allclose(stored["ri_temp"].values, direct.x, rtol=1e-10)
            np.testing.assert_array_equal(stored["status"].values, direct.status)
            np.testing.assert_array_equal(stored["nfev"].values, direct.nfev)
            # an estimate (~1e-13 m here) whose last digits depend on the batch's quadrature rule
            np.testing.assert_allclose(stored["error"].values, direct.error, rtol=1e-3, atol=1e-16)
    # the README's query
    ball = ds["ri_temp"].sel(geometry="ball", model="general")
    assert ball.dims == ("T", "sigma0", "mu2")
    assert json.loads(ds.attrs["config"]) == GRID
    assert json.loads(ds.attrs["lasmp_version"])
    assert json.loads(ds.attrs["git_commit"])
    assert json.loads(ds.attrs["scene"])["simple"]["photochemistry"] == "saturated"


def test_path_and_cycle_stores_match_direct_library_calls(workdir):
    ds = open_h5(workdir / "results" / "path.h5")
    ri = np.linspace(0.03, 0.06, 7)
    np.testing.assert_array_equal(ds["ri"], ri)
    for m in ("general", "simple"):
        for network in ("original", "second", "total"):
            np.testing.assert_allclose(
                ds[f"dP_{network}"].sel(geometry="ball", model=m).values,
                inflation.pressure_difference("ball", ri, network=network, model=m), rtol=1e-10, atol=1e-6)
        assert ds["ri_temp"].sel(geometry="ball", model=m).item() == pytest.approx(
            float(inflation.temporary_radius("ball", model=m)), rel=1e-10, abs=0)
    assert ds["ri_temp"].dims == ("geometry", "model")
    assert ds["dP_total"].attrs["units"] == "Pa"

    cycle = open_h5(workdir / "results" / "cycle.h5").sel(pattern="bird")
    direct = shape_memory_cycle(patterns.bird())
    assert cycle["status"].item() == direct.status == 0
    np.testing.assert_allclose(cycle["nodes_temporary"].values, direct.nodes_temporary, rtol=1e-10, atol=1e-15)
    np.testing.assert_allclose(cycle["nodes_loaded"].values, direct.nodes_loaded, rtol=1e-10, atol=1e-15)
    steps = direct.history.sizes["step"]
    np.testing.assert_allclose(cycle["load_factor"].values[:steps], direct.history["load_factor"].values)
    assert cycle["Kstar_used"].item() == 2.0  # Table 4.1
    assert cycle["response_temporary"].item() == pytest.approx(direct.history["response"].values[-1])


def test_solver_jobs_threads_are_bounded_by_the_rule(workdir):
    logs = sorted((workdir / "logs" / "grid" / "jobs").glob("*.log"))
    assert logs
    for log in logs:
        assert "threads=1 OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1" in log.read_text()


def test_figures_are_drawn(workdir):
    figures = workdir / "results" / "figures"
    maps = [f"grid_{g}_{m}.{ext}" for g in ("ball", "cylinder") for m in ("general", "simple") for ext in ("png", "svg")]
    # (the grid sweeps mu2 over one value: a map over T × sigma0, as if mu2 were fixed)
    assert sorted(p.name for p in figures.iterdir()) == ["cycle.gif", "cycle.png", "cycle.svg", *maps, "path.png",
                                                         "path.svg"]
    assert (figures / "path.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    svg = (figures / "path.svg").read_text()
    assert "<svg" in svg and "original network" in svg


def test_summary_is_written_and_printed(workdir):
    summary = json.loads((workdir / "results" / "summary.json").read_text())
    assert set(summary) == {"grid", "path", "cycle"}
    grid = summary["grid"]
    assert grid["points"] == 2 * 2 * 2 * 3 * 1 and grid["converged"] == grid["outcomes"] == 24
    assert grid["failed"] == {} and grid["store"] == "results/grid.h5"
    assert summary["cycle"]["kind"] == "origami_cycle" and summary["cycle"]["converged"] == 1
    assert "results/figures/path.png" in summary["path"]["figures"]
    assert (workdir / "results" / "summary.tsv").read_text().startswith("study\tkind\tpoints")


def test_report_has_every_figure_with_its_caption(workdir):
    """`snakemake --report`: a self-contained HTML file with each figure, its caption and the summary."""
    snakemake(workdir, "--report", "report.html")
    html = (workdir / "report.html").read_text()
    figures = sorted(p.name for p in (workdir / "results" / "figures").glob("*.png"))
    assert figures == ["cycle.png", *(f"grid_{g}_{m}.png" for g in ("ball", "cylinder") for m in ("general", "simple")),
                       "path.png"]
    for name in figures:
        assert name in html
    assert "Reproduces Fig. 4.2 of the thesis" in html  # the Bird's caption
    assert "shape-memory cycle in the pressure difference" in html  # the path's caption
    assert "summary.tsv" in html
    assert "data:image/png;base64" in html or "image/png" in html  # figures embedded, not linked


def test_rerun_is_a_no_op(workdir, heavy_imports):
    assert "Nothing to be done" in snakemake(workdir, "-n").stdout
    # and Snakemake, checking every job's recorded params, imports no pandas (0.35 s of its start;
    # lasmp.pipeline.serialize_params_without_pandas): the same no-op in a process that lists its modules
    code = ("import runpy, sys\n"
            f"sys.argv = ['snakemake', '--snakefile', {str(REPO / 'Snakefile')!r}, '--cores', '1']\n"
            "try:\n    runpy.run_module('snakemake', run_name='__main__')\n"
            "except SystemExit as end:\n    assert not end.code, end.code\n")
    assert heavy_imports(code, ("pandas", "xarray"), cwd=workdir) == []


def test_added_study_runs_only_its_jobs_and_a_failed_job_is_completed_later(workdir):
    before = {p: p.stat().st_mtime_ns for p in (workdir / "results").rglob("*.h5")}
    extra = {"kind": "temporary_radius", "geometry": "cylinder", "model": "general",
             "sweep": {"Rbar_i": {"start": 0.035, "stop": 0.09, "num": 8}}}
    write_config(workdir, TINY, {"extra": extra})
    dry = snakemake(workdir, "-n").stdout
    assert re.search(r"^solve\s+2$", dry, re.M)  # the two new batches, no origami cycle
    assert "results/grid.h5" not in dry.split("Job stats")[0].split("rule all")[0]

    # one of the two new jobs dies while writing: the other completes, nothing is half-written
    from lasmp.studies import plan

    jobs = plan(yaml.safe_load((workdir / "config" / "config.yaml").read_text()), {"extra": extra})["extra"].jobs
    blocked = workdir / jobs[0].path
    blocker = blocked.with_name(blocked.name + ".tmp")
    blocker.mkdir(parents=True)  # the job's temporary file cannot be created
    failed = snakemake(workdir, check=False)
    assert failed.returncode != 0
    assert not blocked.exists() and (workdir / jobs[1].path).exists()
    assert not (workdir / "results" / "extra.h5").exists()
    assert list(blocked.parent.glob("*.tmp")) == [blocker]
    blocker.rmdir()

    dry = snakemake(workdir, "-n").stdout
    assert re.search(r"^solve\s+1$", dry, re.M)
    snakemake(workdir)
    assert {p: p.stat().st_mtime_ns for p in before} == before  # nothing old recomputed
    ds = open_h5(workdir / "results" / "extra.h5")
    np.testing.assert_allclose(ds["ri_temp"].sel(geometry="cylinder", model="general").values,
                               inflation.temporary_radius("cylinder", Rbar_i=np.linspace(0.035, 0.09, 8)), rtol=1e-10)
    assert (workdir / "results" / "figures" / "extra.png").exists()
    assert "Nothing to be done" in snakemake(workdir, "-n").stdout


def test_a_truncated_job_file_is_named_and_recomputed_and_the_store_ends_correct(workdir):
    """A damaged job file is found when the study is combined, named in the output, recomputed,
    and the study's store comes out as before; nothing else is recomputed."""
    store_path = workdir / "results" / "grid.h5"
    good = open_h5(store_path)
    jobs = sorted((workdir / "results" / "grid" / "jobs").glob("*.h5"))
    victim = jobs[1]
    others = {p: p.stat().st_mtime_ns for p in jobs if p != victim}
    data = victim.read_bytes()
    victim.write_bytes(data[: len(data) // 2])  # truncated, as by a full disk or a killed copy

    dry = snakemake(workdir, "-n").stdout
    assert not re.search(r"^solve\s+\d+$", dry, re.M) and re.search(r"^combine_grid\s+1$", dry, re.M)
    proc = snakemake(workdir)
    text = proc.stdout + proc.stderr
    assert f"job file results/grid/jobs/{victim.name} cannot be read" in text and "recomputed" in text
    assert {p: p.stat().st_mtime_ns for p in others} == others
    new = open_h5(store_path)
    for v in ("ri_temp", "status", "nfev"):
        np.testing.assert_array_equal(new[v].values, good[v].values)
    assert "Nothing to be done" in snakemake(workdir, "-n").stdout


def test_a_failed_combine_keeps_the_previous_store(workdir):
    """The combine's output is marked `update`: Snakemake neither deletes the old store before the
    job nor leaves a broken one after a failure; nor does it copy the store to keep it."""
    store_path = workdir / "results" / "grid.h5"
    good = open_h5(store_path)
    before = store_path.stat()
    jobs = sorted((workdir / "results" / "grid" / "jobs").glob("*.h5"))
    saved = jobs[0].read_bytes()
    jobs[0].write_bytes(b"not an HDF5 file")
    (workdir / "results" / "grid" / "jobs" / (jobs[0].name + ".tmp")).mkdir()  # recomputing it fails
    try:
        failed = snakemake(workdir, check=False)
        assert failed.returncode != 0
        xr.testing.assert_identical(open_h5(store_path), good)
        # the very file, never rewritten: Snakemake kept it by a hard link, not by copying it away and back
        # (lasmp.pipeline.keep_stores_by_link), and left no backup
        after = store_path.stat()
        assert (after.st_ino, after.st_mtime_ns, after.st_nlink) == (before.st_ino, before.st_mtime_ns, 1)
        assert not [p for p in (workdir / ".snakemake" / "backups").rglob("*") if p.is_file()]
    finally:
        (workdir / "results" / "grid" / "jobs" / (jobs[0].name + ".tmp")).rmdir()
        jobs[0].write_bytes(saved)
    snakemake(workdir)
    np.testing.assert_array_equal(open_h5(store_path)["ri_temp"].values, good["ri_temp"].values)


def test_on_a_cluster_a_failed_combine_keeps_its_previous_store_and_fails_no_other_study(workdir, monkeypatch):
    """Through the cluster-generic executor with profiles/slurm's groups: study grid's combine fails while study
    path recombines. grid keeps its previous store (the job's own process put it back; the submitting process
    then found no backup and Snakemake removed the store, lasmp.pipeline.keep_stores_by_link); path's new store
    stays and is drawn in the same run (in a group of combines, the failed group had removed it too)."""
    groups = yaml.safe_load((REPO / "profiles" / "slurm" / "config.yaml").read_text())["group-components"]
    stores = {s: (workdir / "results" / f"{s}.h5").stat() for s in ("grid", "path")}
    figure = workdir / "results" / "figures" / "path.png"
    drawn = figure.stat().st_mtime_ns
    jobs = sorted((workdir / "results" / "grid" / "jobs").glob("*.h5"))
    saved = jobs[0].read_bytes()
    jobs[0].write_bytes(b"not an HDF5 file")
    blocker = jobs[0].with_name(jobs[0].name + ".tmp")
    blocker.mkdir()  # recomputing it fails: grid's combine fails
    monkeypatch.setenv("CLUSTER_STANDIN_SPOOL", str(workdir / "spool"))
    try:
        failed = snakemake(workdir, "--executor", "cluster-generic", "--jobs", "4", "--forcerun", "combine_path",
                           "--cluster-generic-submit-cmd", str(CLUSTER / "submit.sh"),
                           "--cluster-generic-status-cmd", str(CLUSTER / "status.sh"),
                           "--groups", "solve=solve", "--group-components", *(f"{k}={v}" for k, v in groups.items()),
                           "--max-status-checks-per-second", "5", "--seconds-between-status-checks", "1",
                           "--latency-wait", "5", check=False)
        assert failed.returncode != 0 and "Error in rule combine_grid" in failed.stdout + failed.stderr
        grid = (workdir / "results" / "grid.h5").stat()
        assert (grid.st_ino, grid.st_mtime_ns) == (stores["grid"].st_ino, stores["grid"].st_mtime_ns)
        assert (workdir / "results" / "path.h5").stat().st_ino != stores["path"].st_ino  # the new store
        assert figure.stat().st_mtime_ns > drawn
    finally:
        blocker.rmdir()
        jobs[0].write_bytes(saved)
    snakemake(workdir)
    assert "Nothing to be done" in snakemake(workdir, "-n").stdout


def test_a_figure_that_fails_leaves_the_new_store_complete_and_only_its_draw_to_redo(workdir):
    """The store and the figures are two jobs: a figure that cannot be drawn fails its draw job (the run
    fails, naming it), while the store written just before is kept, complete and readable; the rerun
    after the fix draws again without recombining."""
    import lasmp
    from lasmp import store

    store_path = workdir / "results" / "extra.h5"
    figure = workdir / "results" / "figures" / "extra.png"
    store_path.unlink()  # the study's store is combined again in this run, then drawn
    blocker = figure.with_name(figure.name + ".tmp")
    blocker.mkdir()  # the figure's temporary file cannot be created: its drawing fails
    try:
        failed = snakemake(workdir, check=False)
        assert failed.returncode != 0
        text = failed.stdout + failed.stderr
        assert "Error in rule draw_extra" in text and "Error in rule combine_extra" not in text
        assert "figure 'extra' (lasmp.plots:temporary_radius_curve) could not be drawn" in text
        assert not figure.exists()
        store.verify([store_path])  # every array reads back with its checksum
        with lasmp.open_study(store_path) as ds:
            np.testing.assert_allclose(ds["ri_temp"].sel(geometry="cylinder", model="general").values,
                                       inflation.temporary_radius("cylinder", Rbar_i=np.linspace(0.035, 0.09, 8)),
                                       rtol=1e-10)
        assert json.loads((workdir / "results" / "summary.json").read_text())["extra"]["converged"] == 8
    finally:
        blocker.rmdir()
    dry = snakemake(workdir, "-n").stdout
    assert re.search(r"^draw_extra\s+1$", dry, re.M) and "combine_extra" not in dry
    snakemake(workdir)
    assert figure.read_bytes()[:4] == b"\x89PNG"
    assert "Nothing to be done" in snakemake(workdir, "-n").stdout


@pytest.mark.parametrize(
    "config, sweeps, expected",
    [
        ({**TINY, "chunksize": 5}, {}, ["chunksize", "was unexpected"]),
        (TINY, {"bad": {**GRID, "sweep": {"sigma_0": [1.0]}}}, ["config/sweeps/bad.yaml", "sigma_0", "sigma0"]),
        (TINY, {"bad": {**GRID, "sweep": {"T": {"start": 1, "stop": 2, "num": 3, "spacing": "logarithmic"}}}},
         ["config/sweeps/bad.yaml", "logarithmic", "'linear', 'log'"]),
        (TINY, {"bad": {**GRID, "fixed": {"Ro": 0.02}}}, ["study 'bad'", "'Ro' = 0.02 m is out of range: must be > Ri"]),
        (TINY, {"bad": {**GRID, "model": ["general", "simpel"]}}, ["simpel", "'general', 'simple'"]),
        (TINY, {"a-b": PATH, "a_b": PATH}, ["config/sweeps/a-b.yaml", "config/sweeps/a_b.yaml", "'combine_a_b'"]),
        # names: lasmp's one check of the config's and the sweep files' names (the config schema leaves them to it)
        ({**TINY, "studies": {"my study": PATH}}, {}, ["config.yaml: study name 'my study' is not allowed",
                                                       "letters, digits, '_', '-' and '.'"]),
        (TINY, {"Path": PATH}, ["config/sweeps/Path.yaml: study 'Path' and ", "study 'path' differ only in case"]),
    ],
)
def test_bad_config_fails_before_any_job_naming_the_key(tmp_path, config, sweeps, expected):
    write_config(tmp_path, config, sweeps)
    proc = snakemake(tmp_path, "--cores", "1", check=False)
    assert proc.returncode != 0
    for text in expected:
        assert text in proc.stderr + proc.stdout
    assert not (tmp_path / "results").exists()


def test_lint_is_clean():
    proc = subprocess.run([sys.executable, "-m", "snakemake", "--lint"], cwd=REPO, capture_output=True, text=True,
                          timeout=300)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert "Congratulations" in proc.stdout + proc.stderr


def test_cluster_generic_executor_runs_the_workflow_end_to_end(tmp_path):
    config = {"chunk_size": 12, "studies": {"grid": GRID}}  # 24 points: two batches, one group
    write_config(tmp_path, config)
    env_spool = tmp_path / "spool"
    args = ["--executor", "cluster-generic", "--jobs", "4",
            "--cluster-generic-submit-cmd", str(CLUSTER / "submit.sh"),
            "--cluster-generic-status-cmd", str(CLUSTER / "status.sh"),
            "--groups", "solve=solve", "--group-components", "solve=2",
            "--max-status-checks-per-second", "5", "--seconds-between-status-checks", "1", "--latency-wait", "5"]
    os.environ["CLUSTER_STANDIN_SPOOL"] = str(env_spool)
    try:
        proc = snakemake(tmp_path, *args)
    finally:
        del os.environ["CLUSTER_STANDIN_SPOOL"]
    submitted = sorted(env_spool.glob("*.exit"))
    assert len(submitted) == 3  # the group of both batches, then the combine job, then the draw job
    assert all(p.read_text().strip() == "0" for p in submitted)
    assert "group job" in proc.stdout + proc.stderr
    ds = open_h5(tmp_path / "results" / "grid.h5")
    T, s = np.meshgrid(ds["T"].values, ds["sigma0"].values, indexing="ij")
    direct = inflation.temporary_radius_result("ball", model="simple", T=T, sigma0=s, mu2=5e6)
    np.testing.assert_allclose(ds["ri_temp"].sel(geometry="ball", model="simple", mu2=5e6).values, direct.x,
                               rtol=1e-10)


def test_readme_query_example_runs(workdir):
    """The README's querying example, on this module's store with a T dimension."""
    readme = (REPO / "README.md").read_text()
    block = readme.split("## Querying results", 1)[1].split("```python", 1)[1].split("```", 1)[0]
    assert 'lasmp.open_study("results/ri_vs_T.h5")' in block
    proc = subprocess.run([sys.executable, "-c", block.replace("results/ri_vs_T.h5", "results/grid.h5")],
                          cwd=workdir, capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert "m s 0.03" in proc.stdout
