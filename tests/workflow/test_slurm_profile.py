"""The SLURM profile sizes its jobs and groups from the cost model of the plan and a job's measured memory."""

import math
import subprocess
import sys
from pathlib import Path

import yaml

from lasmp import studies
from lasmp.pipeline import load_run
from lasmp.sweep import points_per_job

REPO = Path(__file__).resolve().parents[2]
PROFILE = REPO / "profiles" / "slurm" / "config.yaml"


def profile():
    cfg = yaml.safe_load(PROFILE.read_text())
    overrides = dict(item.split("=", 1) for item in cfg.get("config", []))
    return cfg, {k: float(v) for k, v in overrides.items()}


#: peak memory of an inflation job per point (MB): ~510 bytes measured at 3e5 and 2e6 points (the results
#: with each point's coordinates, and their writing), over ~100 MB of imports
JOB_MB_PER_POINT, JOB_BASE_MB = 510e-6, 100.0


def test_the_profile_gives_jobs_that_fit_its_memory_and_groups_that_fit_its_runtime():
    cfg, overrides = profile()
    job_seconds = overrides["job_seconds"]
    assert job_seconds >= 30  # a job's start-up (0.5-0.8 s, benchmarks/bench_startup.py) stays a few per cent
    group = cfg["group-components"]["solve"]
    resources = cfg["default-resources"]
    assert group * job_seconds <= 0.8 * 60 * resources["runtime"]  # room for slow nodes
    points = points_per_job(studies.kind("temporary_radius").seconds_per_point, job_seconds)
    assert JOB_BASE_MB + JOB_MB_PER_POINT * points <= 0.9 * resources["mem_mb"]
    assert cfg["groups"]["solve"] == "solve" and cfg["executor"] == "slurm"


def test_a_1e8_point_study_plans_into_jobs_of_the_profiles_size():
    _, overrides = profile()
    study = {"kind": "temporary_radius", "geometry": "ball", "max_points": 10**8,
             "sweep": {"T": {"start": 1.0, "stop": 1e6, "num": 10_000, "spacing": "log"},
                       "sigma0": {"start": 1e2, "stop": 1e5, "num": 10_000, "spacing": "log"}}}
    run = load_run({"studies": {"big": study}, **overrides}, sweeps={})
    jobs = run.studies["big"].jobs
    per_job = points_per_job(studies.kind("temporary_radius").seconds_per_point, overrides["job_seconds"])
    assert len(jobs) == math.ceil(10**8 / per_job)
    sizes = [job.spec["stop"] - job.spec["start"] for job in jobs]
    assert max(sizes) == per_job and sum(sizes) == 10**8
    # the same study at the laptop's job size: ten times as many jobs
    laptop = load_run({"studies": {"big": study}, "job_seconds": 3}, sweeps={})
    assert len(laptop.studies["big"].jobs) >= 9.5 * len(jobs)


def test_the_combine_and_draw_jobs_are_in_the_groups_the_profile_sizes(forced_dry_run):
    """The profile's group-components name the groups the rules declare: solve by the profile, each
    study's combine and its draw (figures, exports) by their rules (one rule per study, so not by name),
    in two groups: a failed group fails all of its members, so a figure never shares one with a store."""
    cfg, _ = profile()
    assert set(cfg["group-components"]) == {"solve", "combine", "draw"}
    rules = [line.strip() for line in forced_dry_run.splitlines() if line.strip().startswith("rule ")]
    combines = len([line for line in rules if line.startswith("rule combine_")])
    draws = len([line for line in rules if line.startswith("rule draw_")])
    assert forced_dry_run.count("Group job combine") == combines > 0
    assert forced_dry_run.count("Group job draw") == draws > 0


def test_each_study_combines_and_draws_in_slurm_jobs_of_its_own():
    """A group that fails fails all of its members and Snakemake removes all of their outputs: in a group of
    draws one figure that could not be drawn removed every other study's figures (seen with the cluster-generic
    executor: "Removing output files of failed job draw_good"), in a group of combines one that failed removed
    (now: left undrawn, and with `retries` combined again) the other studies' new stores
    (test_pipeline.py, on a cluster). The profile's groups on the repository's plan: every combine and every
    draw a group job alone."""
    cfg, _ = profile()
    args = ["--groups", *(f"{k}={v}" for k, v in cfg["groups"].items()),
            "--group-components", *(f"{k}={v}" for k, v in cfg["group-components"].items())]
    out = subprocess.run([sys.executable, "-m", "snakemake", "-n", "--forceall", "--nolock", *args], cwd=REPO,
                         capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr[-3000:]
    rules = [line.strip() for line in out.stdout.splitlines() if line.strip().startswith("rule ")]
    draws = len([line for line in rules if line.startswith("rule draw_")])
    combines = len([line for line in rules if line.startswith("rule combine_")])
    assert out.stdout.count("Group job draw") == draws > 1
    assert out.stdout.count("Group job combine") == combines > 1


def test_jobs_are_sized_by_the_cost_of_their_scenes():
    """A scene that integrates in time (the current recovery light, the coupled extinction) costs a
    point hundreds of times what the temporary light does: its study gets proportionally smaller jobs."""
    sweep = {"T": {"start": 1.0, "stop": 1e4, "num": 40, "spacing": "log"},
             "T_recovery": {"start": 1.0, "stop": 1e5, "num": 50, "spacing": "log"}}

    def jobs(kind, scenes):
        study = {"kind": kind, "geometry": "cylinder", "scene": list(scenes), "scenes": scenes, "sweep": sweep}
        if kind != "shape_memory_cycle":
            study["sweep"] = {"T": sweep["T"] | {"num": 100}, "sigma0": {"start": 1e3, "stop": 1e5, "num": 50,
                                                                          "spacing": "log"}}
        run = load_run({"studies": {"s": study}, "job_seconds": 3}, sweeps={})
        return [job.spec["stop"] - job.spec["start"] for job in run.studies["s"].jobs]

    cycle = studies.kind("shape_memory_cycle")
    assert jobs("shape_memory_cycle", {"lit": {"recovery_light": "temporary"}}) == [2000]  # 3 s a job: all in one
    current = jobs("shape_memory_cycle", {"lit": {"recovery_light": "current"}})
    assert max(current) == points_per_job(cycle.seconds_per_point + 1.5e-2, 3) == 199 and sum(current) == 2000
    both = jobs("shape_memory_cycle", {"a": {}, "b": {"recovery_light": "current", "attenuation": "coupled"}})
    assert max(both) == points_per_job(cycle.seconds_per_point + 1.5e-2 + 4e-3, 3) and sum(both) == 4000
    coupled = jobs("temporary_radius", {"c": {"attenuation": "coupled"}})
    assert max(coupled) == points_per_job(studies.kind("temporary_radius").seconds_per_point + 1e-3, 3) == 2970
    assert sum(coupled) == 5000 and jobs("temporary_radius", {"h": {}}) == [5000]
