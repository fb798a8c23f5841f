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
default-resources:
  slurm_account: "your_account"
  slurm_partition: "your_partition"
  runtime: 15               # minutes per SLURM job
  mem_mb: 2000
  cpus_per_task: 1
# Small jobs ride together: one SLURM job runs up to 20 solver jobs, or up to 10 of the
# studies' combine jobs (a group is submitted as one job and runs its members with the
# group's resources). Each study's figures are one job already.
groups:
  solve: solve
  combine: combine
group-components:
  solve: 20
  combine: 10
