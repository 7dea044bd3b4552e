#!/bin/bash
# The paper's full grid on a cluster: 3 maps × 3 agent counts, each an
# array of shards (see slurm-experiment.sh), then one report per experiment.
#
#   scripts/slurm-full-grid.sh [PRESET] [SHARDS]
set -euo pipefail
PRESET=${1:-paper}
SHARDS=${2:-8}
cd "$(dirname "$0")/.."
cargo build --release -p runner
mkdir -p runs
for map in map1 map2 map3; do
  for agents in 3 6 9; do
    job=$(sbatch --parsable --array=0-$((SHARDS - 1)) scripts/slurm-experiment.sh "$map" "$agents" "$PRESET")
    sbatch --dependency=afterok:"$job" --job-name=mvpm-report --cpus-per-task=1 --time=00:30:00 \
      --output="runs/report-$map-a$agents.log" \
      --wrap="target/release/mvpm report runs/$map-a$agents-$PRESET"
  done
done
