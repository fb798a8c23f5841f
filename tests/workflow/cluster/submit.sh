#!/usr/bin/env bash
# Stand-in for a cluster's submit command (sbatch, qsub), for the cluster-generic executor:
# run the jobscript (the last argument) in the background on this machine, record its exit
# code when it ends, and print a job id at once, as a scheduler would.
set -euo pipefail
jobscript="${!#}"
spool="${CLUSTER_STANDIN_SPOOL:-.cluster-standin}"
mkdir -p "$spool"
id="job$(date +%s%N)$RANDOM"
# (the exit code kept with `|| rc=$?`: under the inherited `set -e` a failed job would end the
# subshell before its exit code is recorded, and the status command would report it running forever)
( rc=0; bash "$jobscript" > "$spool/$id.log" 2>&1 || rc=$?; echo "$rc" > "$spool/$id.exit" ) > /dev/null 2>&1 < /dev/null &
echo "$id"
