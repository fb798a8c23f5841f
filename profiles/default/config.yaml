# Local runs: `snakemake` (this workflow profile is picked up automatically) or `make run`.
cores: 2
keep-going: true
show-failed-logs: true
rerun-incomplete: true
printshellcmds: false
# Rerun a job when its output is missing or older than its inputs, when its params (what it
# computes) change or its set of inputs changes -- but not merely because a script or the
# package's code was edited (the default `code` and `software-env` triggers). Solver jobs are
# named by a hash of their parameters, so editing one study never reruns another's jobs.
# After changing the physics, force a rerun: `snakemake --forcerun solve`.
rerun-triggers: [mtime, params, input]
# Many small jobs: the greedy scheduler decides at once where the ILP solver would spend
# a noticeable fraction of a second per scheduling round.
scheduler: greedy
