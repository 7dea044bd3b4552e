#!/bin/bash
# Resubmits what an experiment on Slurm still lacks: the shards whose runs
# are not all done (after a cancel, a node failure, a time limit without
# requeue) and a new report job after them.
#
#   scripts/slurm-resume.sh runs/<map>-a<N>-<preset>[-<profile>] SHARDS [SBATCH_ARGS...]
#
# Finished runs are skipped, interrupted ones resume from their checkpoints.
set -euo pipefail
DIR=${1:?usage: scripts/slurm-resume.sh RUN_DIR SHARDS [SBATCH_ARGS...]}
SHARDS=${2:?usage: scripts/slurm-resume.sh RUN_DIR SHARDS [SBATCH_ARGS...]}
shift 2
cd "$(dirname "$0")/.."
MVPM=${MVPM:-target/release/mvpm}
spec=$DIR/experiment.toml
[[ -f $spec ]] || { echo "slurm-resume: $spec does not exist (was the experiment submitted?)" >&2; exit 2; }
field() { sed -n "s/^$1 = \"\{0,1\}\([^\"]*\)\"\{0,1\}\$/\1/p" "$spec" | head -1; }
MAP=$(field map_path) AGENTS=$(field n_agents) PRESET=$(field preset) PROFILE=$(field profile)
PROFILE=${PROFILE:-spec}
# The shards with a run not done: ask mvpm, which knows what "done" means.
todo=()
for ((i = 0; i < SHARDS; i++)); do
    if ! "$MVPM" experiment "$MAP" --agents "$AGENTS" --preset "$PRESET" --profile "$PROFILE" \
        --shard "$i/$SHARDS" --out "$DIR" --check >/dev/null 2>&1; then
        todo+=("$i")
    fi
done
if [[ ${#todo[@]} -eq 0 ]]; then
    echo "slurm-resume: every run of $DIR is done; reporting"
    exec "$MVPM" report "$DIR"
fi
array=$(IFS=,; echo "${todo[*]}")
echo "slurm-resume: resubmitting shards $array of $SHARDS"
scripts/slurm-submit.sh "$MAP" "$AGENTS" "$PRESET" "$SHARDS" "$PROFILE" "$array" "$@"
