#!/bin/bash
# Submits one experiment: its shard array (all shards, or the listed ones)
# and a report job after it. Used by slurm-full-grid.sh and slurm-resume.sh.
#
#   scripts/slurm-submit.sh MAP N_AGENTS PRESET SHARDS PROFILE [ARRAY] [SBATCH_ARGS...]
#
# ARRAY is an sbatch --array list ("" for 0-(SHARDS-1)). Prints the job ids.
set -euo pipefail
usage="usage: scripts/slurm-submit.sh MAP N_AGENTS PRESET SHARDS PROFILE [ARRAY] [SBATCH_ARGS...]"
MAP=${1:?$usage} AGENTS=${2:?$usage} PRESET=${3:?$usage} SHARDS=${4:?$usage} PROFILE=${5:?$usage}
ARRAY=${6:-}
shift $(($# < 6 ? $# : 6))
[[ -n $ARRAY ]] || ARRAY=0-$((SHARDS - 1))
# slurmd opens the log files before the job starts: their directory must exist.
runs=${MVPM_RUNS:-runs}
MVPM=${MVPM:-target/release/mvpm}
if [[ ! -x $MVPM ]]; then
    echo "slurm-submit: no mvpm binary at $PWD/$MVPM: run \`cargo build --release -p runner\` first (or set MVPM)" >&2
    exit 2
fi
. "$(dirname "$0")/lib.sh"
name=$(spec_field name "$MVPM" "$MAP" --agents "$AGENTS" --preset "$PRESET" --profile "$PROFILE")
logs=$runs/logs/$name
mkdir -p "$logs"
array=$(sbatch --parsable --chdir="$PWD" --array="$ARRAY" --job-name="mvpm-$name" \
    --output="$logs/shard-%a.log" --open-mode=append "$@" scripts/slurm-experiment.sh "$MAP" "$AGENTS" "$PRESET" "$SHARDS" "$PROFILE")
report=$(sbatch --parsable --chdir="$PWD" --dependency=afterok:"$array" --kill-on-invalid-dep=yes \
    --job-name="mvpm-report-$name" --cpus-per-task=1 --mem=2G --time=00:30:00 \
    --output="$logs/report.log" "$@" --wrap="$MVPM report $runs/$name")
echo "$name: shards $array, report $report"
