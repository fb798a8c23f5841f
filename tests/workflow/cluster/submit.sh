#!/usr/bin/env bash
# Stand-in for a cluster's submit command (sbatch, qsub), for the cluster-generic executor:
# run the jobscript (the last argument) in the background on this machine, record its exit
# code when it ends, and print a job id at once, as a scheduler would.
set -euo pipefail
jobscript="${!#}"
spool="${CLUSTER_STANDIN_SPOOL:-.cluster-standin}"
mkdir -p "$spool"
id="job$(date +%s%N)$RANDOM"
( bash "$jobscript" > "$spool/$id.log" 2>&1; echo $? > "$spool/$id.exit" ) > /dev/null 2>&1 < /dev/null &
echo "$id"
