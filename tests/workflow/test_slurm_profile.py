"""The SLURM profile sizes its jobs and groups from the cost model of the plan (issue 13 item 6)."""

import math
from pathlib import Path

import yaml

from lasmp import studies
from lasmp.pipeline import load_run
from lasmp.sweep import points_per_job

PROFILE = Path(__file__).resolve().parents[2] / "profiles" / "slurm" / "config.yaml"


def profile():
    cfg = yaml.safe_load(PROFILE.read_text())
    overrides = dict(item.split("=", 1) for item in cfg.get("config", []))
    return cfg, {k: float(v) for k, v in overrides.items()}


def test_the_profile_gives_jobs_of_a_minute_and_groups_that_fit_the_slurm_runtime():
    cfg, overrides = profile()
    job_seconds = overrides["job_seconds"]
    assert job_seconds >= 30  # a job's start-up (~1.5 s, benchmarks/bench_startup.py) stays a few per cent
    group = cfg["group-components"]["solve"]
    assert group * job_seconds <= 0.8 * 60 * cfg["default-resources"]["runtime"]  # room for slow nodes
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
    # the same study at the laptop's job size: twenty times as many jobs
    laptop = load_run({"studies": {"big": study}, "job_seconds": 3}, sweeps={})
    assert len(laptop.studies["big"].jobs) >= 19 * len(jobs)
