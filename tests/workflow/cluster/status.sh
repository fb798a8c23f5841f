#!/usr/bin/env bash
# Stand-in for a cluster's status command (sacct, qstat): "running" until the job has
# recorded its exit code, then "success" or "failed".
set -euo pipefail
spool="${CLUSTER_STANDIN_SPOOL:-.cluster-standin}"
exit_file="$spool/$1.exit"
if [[ ! -s "$exit_file" ]]; then
    echo running
elif [[ "$(cat "$exit_file")" == 0 ]]; then
    echo success
else
    echo failed
fi
