# SLURM: `snakemake --profile profiles/slurm` on the cluster's login node.
# Needs snakemake-executor-plugin-slurm: `pip install -e ".[slurm]"` (README). Set your account and
# partition below (or with --default-resources slurm_account=... slurm_partition=...).
executor: slurm
jobs: 100                   # SLURM jobs in flight at once
keep-going: true
show-failed-logs: true
rerun-incomplete: true
rerun-triggers: [mtime, params, input]
latency-wait: 60            # seconds to wait for outputs on a shared filesystem
retries: 1
# Jobs sized by their cost (lasmp.sweep.points_per_job): half a minute of estimated work each
# on a cluster instead of the 3 s of config/config.yaml, so a job's start-up (0.5-0.8 s: its
# imports and a first solve, benchmarks/bench_startup.py) is a few per cent of it and a
# 1e9-point study is hundreds of jobs, not hundreds of thousands (README: "A study of 10^7
# points end to end, and one of 10^9"). An inflation job of 3e6 points peaks at about 1.6 GB
# (about 510 bytes a point: the results with each point's coordinates, and their writing).
config:
  - job_seconds=30
default-resources:
  slurm_account: "your_account"
  slurm_partition: "your_partition"
  runtime: 30               # minutes per SLURM job: a group of 20 half-minute jobs, with room
  mem_mb: 3000
  cpus_per_task: 1
# Small jobs ride together: one SLURM job runs up to 20 solver jobs (about 10-15 min). A group is submitted
# as one job and runs its members with the group's resources; a group that fails fails all of its members,
# and Snakemake removes every member's outputs. So each study's combine (group "combine") and each study's
# draw (figures and exports from its store; group "draw") is a SLURM job of its own. In a group of
# combines, one study whose combine failed failed the others: their new stores were not drawn in that run,
# and with `retries` they were all combined again, to fail again (before lasmp.pipeline.keep_stores_by_link
# kept them, Snakemake removed them all, seen with the cluster-generic executor); the members also ran one
# after another within the group's `runtime`, where one combine of 10^9 points alone is estimated at about
# 30 minutes. A draw shares no group with a combine, where a figure that cannot be drawn would fail the new
# store; in a group of draws one figure that could not be drawn removed the figures of every other study in
# the group. A run has one combine and one draw per study, each of seconds to minutes: a SLURM job each
# costs little.
groups:
  solve: solve
group-components:
  solve: 20
  combine: 1
  draw: 1
