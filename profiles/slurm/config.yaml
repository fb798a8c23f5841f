# SLURM: `snakemake --profile profiles/slurm` on the cluster's login node.
# Needs snakemake-executor-plugin-slurm (pinned in requirements.lock). Set your account and
# partition below (or with --default-resources slurm_account=... slurm_partition=...).
executor: slurm
jobs: 100                   # SLURM jobs in flight at once
keep-going: true
show-failed-logs: true
rerun-incomplete: true
rerun-triggers: [mtime, params, input]
latency-wait: 60            # seconds to wait for outputs on a shared filesystem
retries: 1
# Jobs sized by their cost (lasmp.sweep.points_per_job): a minute of work each on a cluster
# instead of the 3 s of config/config.yaml, so a job's start-up (1.2-1.7 s: its imports and a
# first solve, benchmarks/bench_startup.py) is 2-3 % of it and a 1e9-point study is thousands of
# jobs, not hundreds of thousands (README: "A study of 10^9 points").
config:
  - job_seconds=60
default-resources:
  slurm_account: "your_account"
  slurm_partition: "your_partition"
  runtime: 30               # minutes per SLURM job: a group of 20 one-minute jobs, with room
  mem_mb: 2000
  cpus_per_task: 1
# Small jobs ride together: one SLURM job runs up to 20 solver jobs (about 20 min), or up to 10 of the
# studies' combine jobs (a group is submitted as one job and runs its members with the
# group's resources). Each study's figures are one job already.
groups:
  solve: solve
  combine: combine
group-components:
  solve: 20
  combine: 10
