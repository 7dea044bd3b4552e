#!/usr/bin/env bash
# The pretrained universal teams under models/universal/<algo>/: KAN-Mix,
# QMIX and IQL under the universal observation layout, 6 agents, trained on
# a pool of 20 generated 48 × 48 maps (odd seeds; no paper map), with the
# `standard` preset's recipe and budget (400K steps). Each model keeps its
# run directory with the latest checkpoint only (replay dropped), its
# config.toml and provenance.json (command, commit, CPU, times).
#
#   scripts/pretrain-universal.sh [--jobs J] [--out DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=2
out=models/universal
while [ $# -gt 0 ]; do
  case $1 in
    --jobs) jobs=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    *) echo "pretrain-universal.sh: unknown argument $1" >&2; exit 2 ;;
  esac
done
cargo build --release --quiet -p runner --bin mvpm
mvpm=$PWD/target/release/mvpm
work=runs/pretrain-universal
mkdir -p "$work" "$out"
# Evaluations during training play a held-out map (an even seed).
"$mvpm" maps generate --family rooms --size 48x48 --seed 2 --out "$work/eval-rooms-48.txt"
cat > "$work/universal.toml" <<'TOML'
[env.observation]
layout = "universal"
TOML
pool="rooms:48x48*4,caves:48x48*4,maze:49x49*2,random:48x48*4,warehouse:48x48*2,open:48x48*4"
train() {
  local algo=$1
  shift
  RAYON_NUM_THREADS=1 "$mvpm" train --algo "$algo" --map "$work/eval-rooms-48.txt" --agents 6 \
    --config "$work/universal.toml" --maps "$pool" --seed 0 --out "$work/$algo" --resume --drop-final-replay \
    --set train.env_steps=400000 --set train.n_envs=8 --set train.buffer_transitions=100000 \
    --set train.epsilon_anneal_steps=20000 --set train.eval_interval=25000 --set train.eval_episodes=4 \
    --set train.checkpoint_interval=50000 --set train.lr_finish=0.0001 --set train.gamma=0.8 "$@" \
    > "$work/$algo.log" 2>&1
}
pids=()
for spec in "kan-mix" "qmix" "iql --set train.agent_rewards=true"; do
  # shellcheck disable=SC2086
  train $spec &
  pids+=($!)
  while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do sleep 5; done
done
for pid in "${pids[@]}"; do wait "$pid"; done
# A finished run keeps its latest checkpoint only, its replay dropped.
for algo in kan-mix qmix iql; do
  run=$work/$algo
  rm -rf "${out:?}/$algo"
  mkdir -p "$out/$algo"
  cp "$run"/{config.toml,metrics.csv,provenance.json,map.txt,DONE} "$out/$algo/"
  cp -r "$run/checkpoints" "$out/$algo/"
done
du -sh "$out"
