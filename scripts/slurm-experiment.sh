#!/bin/bash
# One shard of an mvpm experiment per Slurm array task.
#
#   sbatch --array=0-7 scripts/slurm-experiment.sh MAP N_AGENTS PRESET SHARDS [PROFILE]
#
# runs shard $SLURM_ARRAY_TASK_ID of SHARDS of `mvpm experiment MAP --agents
# N_AGENTS --preset PRESET --profile PROFILE`: every SHARDS-th run of the
# sorted (algorithm, seed) grid. The shard count is an argument, not the
# array's size, so one shard can be resubmitted alone (`--array=3`). All tasks
# share one run directory on the shared filesystem; each run is locked while
# it runs, and a rerun resumes what was interrupted and skips what is done.
#
# The job runs where it was submitted (or in `sbatch --chdir DIR`), which must
# hold the built binary: `cargo build --release -p runner` once, on any node
# with cargo; compute nodes need only the binary (or set MVPM=/path/to/mvpm).
#
# Five minutes before its time limit Slurm sends the task SIGUSR1
# (`--signal=B:USR1@300`; SIGTERM is scancel's): mvpm stops its runs at
# their next checkpoint and the task requeues itself, to resume where it
# stopped. A scancel stops the runs the same way, without the requeue.
# Run directories go under $MVPM_RUNS (default runs/).
#
# The time limit, measured (docs/BENCHMARKS.md, one learner per core): a
# paper-preset run is 25,000 episodes (25 M environment steps on map2); at
# about 1,000 steps/s KAN-Mix takes about 7 h, QMIX about 3.5 h and IQL/VDN
# about 2.5 h, plus a few minutes of evaluation; the quick preset is
# 160,000 steps (1-4 min). With 2 CPUs a shard runs two at a time, so 24 h
# holds up to about six paper runs; a shard that runs longer is requeued at
# the limit and resumes from its checkpoints, so the limit costs nothing
# but the queue's patience. Pass `--time` to sbatch to change it.
#
#SBATCH --job-name=mvpm
#SBATCH --cpus-per-task=2
#SBATCH --mem=8G
#SBATCH --time=24:00:00
#SBATCH --requeue
#SBATCH --signal=B:USR1@300
set -euo pipefail

usage="usage: sbatch --array=0-(SHARDS-1) scripts/slurm-experiment.sh MAP N_AGENTS PRESET SHARDS [PROFILE]"
MAP=${1:?$usage}
AGENTS=${2:?$usage}
PRESET=${3:?$usage}
SHARDS=${4:?$usage}
PROFILE=${5:-spec}
SHARD=${SLURM_ARRAY_TASK_ID:?run through sbatch --array ($usage)}
if ! [[ $SHARDS =~ ^[0-9]+$ && $SHARD =~ ^[0-9]+$ ]] || ((SHARD >= SHARDS)); then
    echo "slurm-experiment: array index $SHARD is not a shard of $SHARDS ($usage)" >&2
    exit 2
fi
MVPM=${MVPM:-target/release/mvpm}
if [[ ! -x $MVPM ]]; then
    echo "slurm-experiment: no mvpm binary at $PWD/$MVPM: run \`cargo build --release -p runner\` there first (or set MVPM)" >&2
    exit 2
fi

# sbatch runs a copy of this script from its spool, in --chdir (the checkout).
. scripts/lib.sh
name=$(spec_field name "$MVPM" "$MAP" --agents "$AGENTS" --preset "$PRESET" --profile "$PROFILE")
out=${MVPM_RUNS:-runs}/$name

# mvpm reads SLURM_CPUS_PER_TASK to size its threads; one run at a time per task.
"$MVPM" experiment "$MAP" --agents "$AGENTS" --preset "$PRESET" --profile "$PROFILE" \
    --shard "$SHARD/$SHARDS" --jobs 1 --out "$out" &
child=$!
stop() {
    kill -TERM "$child" 2>/dev/null || true
    wait "$child" || true
}
requeue() {
    echo "slurm-experiment: near the time limit; checkpointing and requeueing" >&2
    stop
    scontrol requeue "${SLURM_ARRAY_JOB_ID:-$SLURM_JOB_ID}_${SLURM_ARRAY_TASK_ID}" 2>/dev/null \
        || scontrol requeue "$SLURM_JOB_ID"
    exit 0
}
cancelled() {
    echo "slurm-experiment: cancelled; stopping the runs at their next checkpoint" >&2
    stop
    exit 143
}
trap requeue USR1
trap cancelled TERM
wait "$child"
