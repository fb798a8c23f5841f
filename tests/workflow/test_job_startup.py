"""What a job pays before its work: the jobs' start-up choices of workflow/scripts/job.py and the rules.

* A solve job hides dask from xarray (it writes NumPy arrays only): every kind of the default study
  must then still run, and must not have imported dask or matplotlib.
* So does a combine job of a study combined in memory (lasmp.files.grid_in_memory, decided by h5py): every
  kind of the default study combines so, into the same store as with dask visible.
* The scheduler starts the longest work first: an origami study's solve, combine and draw jobs carry a
  higher priority than the inflation studies' (lasmp.studies.StudyKind.priority).
"""

import json
import re
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from lasmp.pipeline import load_run
from lasmp.studies import kind

REPO = Path(__file__).resolve().parents[2]
JOB_SCRIPT = (REPO / "workflow" / "scripts" / "job.py").read_text()
RUN = load_run(yaml.safe_load((REPO / "config" / "config.yaml").read_text()))


def first_jobs():
    """The first job's spec of each kind of the default study."""
    out = {}
    for name in RUN.default_studies():
        for job in RUN.studies[name].jobs:
            out.setdefault(job.spec["kind"], job.spec)
    return out


FIRST_JOBS = first_jobs()


def test_job_script_hides_dask_before_it_imports_xarray():
    hide = JOB_SCRIPT.index('sys.modules.setdefault("dask", None)')
    assert hide < JOB_SCRIPT.index("from lasmp.studies import")


def test_draw_script_hides_dask_for_a_small_store_before_it_imports_xarray(tmp_path, heavy_imports):
    """A draw job reads a store of at most lasmp.files.IN_MEMORY_BYTES (lasmp.streaming's) whole, with dask
    hidden (decided by h5py through lasmp.files, before xarray is imported); the pipeline's runs draw that way."""
    from lasmp import files, streaming

    script = (REPO / "workflow" / "scripts" / "draw.py").read_text()
    # one threshold, imported (the script had its own copy of the number, which this test compared)
    assert streaming.IN_MEMORY_BYTES is files.IN_MEMORY_BYTES
    assert "from lasmp.files import IN_MEMORY_BYTES, stored_bytes" in script and "<< 20" not in script
    assert script.index("from lasmp.files import") < script.index('sys.modules.setdefault("dask", None)')
    assert script.index('sys.modules.setdefault("dask", None)') < script.index("from lasmp.pipeline")
    # what the script imports and runs before it hides dask imports neither xarray nor dask
    import h5py
    import numpy as np

    small = tmp_path / "small.h5"
    with h5py.File(small, "w") as f:
        f["x"] = np.zeros((3, 4))
    code = ("import sys\nfrom lasmp.files import IN_MEMORY_BYTES, stored_bytes\n"
            "assert stored_bytes(sys.argv[1]) == 96 <= IN_MEMORY_BYTES")
    assert heavy_imports(code, ("xarray", "dask"), args=[small]) == []


def test_combine_script_decides_to_hide_dask_before_it_imports_xarray():
    script = (REPO / "workflow" / "scripts" / "combine.py").read_text()
    decide = script.index(".combines_in_memory(")
    assert script.index("from lasmp.studies import kind") < decide < script.index('sys.modules.setdefault("dask", None)')
    assert script.index('sys.modules.setdefault("dask", None)') < script.index("from lasmp.studies import combine_study")


def test_grid_in_memory_counts_the_variables_the_combine_holds_and_imports_no_xarray(tmp_path, heavy_imports):
    """8 bytes a point for each data variable along the points, counted by h5py as xarray reads them (for the
    first job of every grid study of the config, the variables combine_grid holds), against the limit."""
    import numpy as np
    import xarray as xr

    from lasmp.files import grid_in_memory, point_variables
    from lasmp.studies import solve_job, write_job

    for name, study in RUN.studies.items():
        spec = study.jobs[0].spec
        if spec["kind"] in ("origami_cycle", "work_precision"):
            continue
        job = write_job(solve_job(spec), tmp_path / f"{name}.h5")
        with xr.open_dataset(job, engine="netcdf4") as ds:
            held = [v for v in ds.data_vars if ds[v].dims == ("point",) and v not in study.dims]
        assert point_variables(job) == len(held) > 0, name
        n = len(held)
        assert grid_in_memory(1000, job, limit=8 * n * 1000) and not grid_in_memory(1001, job, limit=8 * n * 1000)
    code = f"import sys\nfrom lasmp.files import grid_in_memory\nassert grid_in_memory(10, sys.argv[1])"
    assert heavy_imports(code, ("xarray", "dask"), args=[job]) == []
    with pytest.raises(OSError):
        grid_in_memory(10, tmp_path / "missing.h5")


def smallest_study_of_each_kind():
    """Of each kind of the default study but the timed one (work_precision), its study of fewest jobs."""
    out = {}
    for name in RUN.default_studies():
        k = RUN.studies[name].kind
        if k != "work_precision" and (k not in out or len(RUN.studies[name].jobs) < len(RUN.studies[out[k]].jobs)):
            out[k] = name
    return list(out.values())


@pytest.mark.parametrize("study", smallest_study_of_each_kind())
def test_every_kind_is_combined_with_dask_hidden_as_it_says(study, tmp_path):
    """The default study's kinds all combine in memory (their job files are small), and do so in a process
    where dask is hidden, never importing it: the same store as combined here, where dask can be imported."""
    import xarray as xr

    from lasmp.studies import combine_study, solve_job, write_job

    plan = RUN.studies[study].plan()
    paths = [str(write_job(solve_job(job.spec), tmp_path / "jobs" / f"{i}.h5"))
             for i, job in enumerate(RUN.studies[study].jobs)]
    combine_study(plan, paths, tmp_path / "visible.h5")
    code = (
        "import json, sys\n"
        "sys.modules.setdefault('dask', None)  # as workflow/scripts/combine.py does for such a study\n"
        "from lasmp.studies import combine_study, kind\n"
        f"plan, paths = {plan!r}, {paths!r}\n"
        "in_memory = kind(plan['kind']).combines_in_memory(plan, paths)\n"
        f"combine_study(plan, paths, {str(tmp_path / 'hidden.h5')!r})\n"
        "print(json.dumps({'in_memory': in_memory, 'dask': sys.modules.get('dask.array') is not None}))\n"
    )
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=REPO, timeout=300)
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert json.loads(proc.stdout.strip().splitlines()[-1]) == {"in_memory": True, "dask": False}
    with xr.open_dataset(tmp_path / "hidden.h5", engine="h5netcdf") as hidden, \
            xr.open_dataset(tmp_path / "visible.h5", engine="h5netcdf") as visible:
        assert hidden.identical(visible)
        assert {k: v.encoding.get("chunksizes") for k, v in hidden.variables.items()} == \
            {k: v.encoding.get("chunksizes") for k, v in visible.variables.items()}


def test_a_large_grid_streams_through_dask(tmp_path):
    """A grid beyond the limit is not combined in memory: the combine job leaves dask visible for it."""
    import h5py
    import numpy as np

    from lasmp.files import IN_MEMORY_BYTES

    plan = RUN.studies["ri_map_T_sigma0"].plan()
    study = kind(plan["kind"])
    job = tmp_path / "job.h5"
    with h5py.File(job, "w") as f:
        f["point"] = np.arange(3)
        f["ri_temp"] = np.ones(3)
    big = {**plan, "dims": {**plan["dims"], "T": range(IN_MEMORY_BYTES // 8 + 1)}}  # (one variable, 8 bytes a point)
    assert study.combines_in_memory(plan, [job]) and not study.combines_in_memory(big, [job])


@pytest.mark.parametrize("spec", list(FIRST_JOBS.values()), ids=list(FIRST_JOBS))
def test_every_kind_of_job_runs_with_dask_hidden(spec, tmp_path):
    """As workflow/scripts/job.py: dask hidden, the kind's ``run_imports`` imported first (frozen out of the
    collector's way, lasmp.gcfreeze), so that solving imports no heavy package they left out; a grid
    kind's job imports neither xarray nor scipy at all (nor matplotlib or dask: no kind's does)."""
    code = (
        "import importlib, sys, json\n"
        'sys.modules.setdefault("dask", None)\n'
        "from lasmp.studies import job_outcome, kind, solve_job, write_job  # as workflow/scripts/job.py\n"
        f"for module in kind({spec['kind']!r}).run_imports:\n"
        "    importlib.import_module(module)\n"
        "before = {m for m in sys.modules if sys.modules[m] is not None}\n"
        f"result = solve_job({spec!r})\n"
        f"write_job(result, {str(tmp_path / 'job.h5')!r})\n"
        "print(json.dumps({'outcome': job_outcome(result), 'loaded': sorted(m for m in sys.modules\n"
        "    if sys.modules[m] is not None and m.split('.')[0] in ('dask', 'matplotlib')),\n"
        "    'late': sorted({m.split('.')[0] for m in sys.modules if sys.modules[m] is not None and m not in before}),\n"
        "    'heavy': sorted(m for m in ('xarray', 'scipy') if m in sys.modules)}))\n"
    )
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=REPO, timeout=300)
    assert proc.returncode == 0, proc.stderr[-3000:]
    report = json.loads(proc.stdout.strip().splitlines()[-1])
    assert report["loaded"] == []
    assert set(report["late"]) <= {"lasmp", "numpy"}  # what solving imported itself: no heavy package
    from lasmp.studies._inflation import InflationStudy

    if isinstance(kind(spec["kind"]), InflationStudy):  # a grid kind (inflation, strip): solved and written
        assert report["heavy"] == []  # without xarray (lasmp.jobfile) and without scipy
    assert (tmp_path / "job.h5").stat().st_size > 0


def dry_run_jobs(stdout):
    """(rule, study, priority) of every job in a dry run's ``stdout``."""
    jobs = []
    for block in re.split(r"\n(?=\s*(?:local)?rule \S+:)", stdout):  # (a group's jobs are indented)
        head = re.match(r"\s*(?:local)?rule (\S+):", block)
        if not head:
            continue
        study = re.search(r"wildcards: study=([^,\s]+)", block)
        priority = re.search(r"priority: (\d+)", block)
        rule = head.group(1)
        per_study = rule.startswith(("combine_", "draw_"))
        name = study.group(1) if study else rule.split("_", 1)[1] if per_study else None
        jobs.append((rule, name, int(priority.group(1)) if priority else 0))
    return jobs


def test_origami_jobs_are_scheduled_before_the_inflation_studies(forced_dry_run):
    assert kind("origami_cycle").priority > kind("temporary_radius").priority == 0
    jobs = [(rule, study, priority) for rule, study, priority in dry_run_jobs(forced_dry_run) if study in RUN.studies]
    assert {rule for rule, _, _ in jobs} >= {"solve", "combine_origami", "draw_origami", "combine_ri_vs_T", "draw_ri_vs_T"}
    for rule, study, priority in jobs:
        assert priority == kind(RUN.studies[study].kind).priority, (rule, study, priority)
    assert any(priority > 0 for *_, priority in jobs) and any(priority == 0 for *_, priority in jobs)


def test_params_are_recorded_without_pandas_as_snakemake_records_them():
    """The Snakefile replaces Snakemake's choice of param serialiser (which imports pandas, 0.35 s a start) by its
    plain-repr one (lasmp.pipeline.serialize_params_without_pandas): for the default study's real params (every
    kind's job spec, every combine's plan) both give the same text, so a workflow run before keeps its recorded
    params and reruns nothing. On a stand-in class, so that Snakemake's own stays as it is in this process."""
    from types import SimpleNamespace

    from snakemake.persistence import PersistenceBase

    from lasmp.pipeline import serialize_params_without_pandas

    cls = type("Persistence", (), {name: vars(PersistenceBase)[name] for name in
                                   ("_serialize_param", "_serialize_param_pandas", "_serialize_param_builtin")})
    params = [*FIRST_JOBS.values(), *(RUN.studies[name].plan() for name in RUN.default_studies()), True, "text", None]
    own = cls()._serialize_param  # Snakemake's choice here: pandas is installed (xarray needs it)
    assert own.__name__ == "_serialize_param_pandas"
    serialize_params_without_pandas(cls)
    plain = cls()._serialize_param
    assert plain.__name__ == "_serialize_param_builtin"
    assert [plain(p) for p in params] == [own(p) for p in params]
    assert all(isinstance(plain(p), str) for p in params)  # (none unrepresentable: each counts for the trigger)
    serialize_params_without_pandas(SimpleNamespace)  # a class without Snakemake's property is left alone
    assert not hasattr(SimpleNamespace, "_serialize_param")
