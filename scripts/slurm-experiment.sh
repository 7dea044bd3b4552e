#!/bin/bash
# One shard of an mvpm experiment per Slurm array task.
#
#   sbatch --array=0-7 scripts/slurm-experiment.sh map2 6 paper
#
# runs shard $SLURM_ARRAY_TASK_ID of 8 of `mvpm experiment map2 --agents 6
# --preset paper`: every 8th run of the sorted (algorithm, seed) grid. All
# tasks share one run directory on the shared filesystem (runs/<map>-a<N>-<preset>),
# each run writes only its own files, and a rerun of the array resumes what
# was interrupted. When every task has finished, rebuild the tables and plots:
#
#   target/release/mvpm report runs/map2-a6-paper
#
# Build once on a login node first: cargo build --release -p runner
#
#SBATCH --job-name=mvpm
#SBATCH --cpus-per-task=2
#SBATCH --mem=8G
#SBATCH --time=24:00:00
#SBATCH --output=runs/slurm-%A_%a.log
set -euo pipefail

MAP=${1:?usage: sbatch --array=0-(n-1) scripts/slurm-experiment.sh MAP N_AGENTS [PRESET]}
AGENTS=${2:?number of agents}
PRESET=${3:-paper}
SHARDS=${SLURM_ARRAY_TASK_COUNT:?run through sbatch --array}
SHARD=${SLURM_ARRAY_TASK_ID:?run through sbatch --array}

cd "${SLURM_SUBMIT_DIR:-.}"
# mvpm reads SLURM_CPUS_PER_TASK to size its threads; one run at a time per task.
exec target/release/mvpm experiment "$MAP" --agents "$AGENTS" --preset "$PRESET" \
    --shard "$SHARD/$SHARDS" --jobs 1
