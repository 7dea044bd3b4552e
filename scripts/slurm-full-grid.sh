#!/bin/bash
# The paper's grid on a cluster: each (map, agent count) an array of shards
# (scripts/slurm-experiment.sh), then one report job per experiment that
# waits for its array (and is removed, not left pending, if a shard fails or
# is cancelled: rerun scripts/slurm-resume.sh for it).
#
#   scripts/slurm-full-grid.sh [--preset P] [--shards N] [--profile spec|paper-fit]
#                              [--maps "map1 map2 map3"] [--agents "3 6 9"] [-- SBATCH_ARGS...]
#
# Arguments after `--` go to every sbatch (a partition, an account, a QOS);
# sbatch also reads SBATCH_PARTITION and SBATCH_ACCOUNT from the environment.
# Logs: runs/logs/<experiment>/shard-<i>.log and report.log.
set -euo pipefail
PRESET=paper SHARDS=8 PROFILE=spec MAPS="map1 map2 map3" AGENT_COUNTS="3 6 9"
while [[ $# -gt 0 ]]; do
    case $1 in
        --preset) PRESET=$2; shift 2 ;;
        --shards) SHARDS=$2; shift 2 ;;
        --profile) PROFILE=$2; shift 2 ;;
        --maps) MAPS=$2; shift 2 ;;
        --agents) AGENT_COUNTS=$2; shift 2 ;;
        --) shift; break ;;
        *) echo "slurm-full-grid: unknown option $1 (see the comment at the top)" >&2; exit 2 ;;
    esac
done
cd "$(dirname "$0")/.."
if [[ -z ${MVPM:-} ]]; then
    cargo build --release -p runner
fi
for map in $MAPS; do
    for agents in $AGENT_COUNTS; do
        scripts/slurm-submit.sh "$map" "$agents" "$PRESET" "$SHARDS" "$PROFILE" "" "$@"
    done
done
