#!/usr/bin/env bash
# Issue #43's figures in one sitting, side by side (docs/BENCHMARKS.md,
# "Training at the hardware's limit"): the CPU and its measured FMA peak;
# where `mvpm train`'s time goes at 1 and 2 threads (`bench update
# --profile`); the fast path against the candle reference; the PyTorch
# peer before and after ours; kan-layer's [369, 64, 64, 9] against
# efficient-kan at 1 and 2 threads; and `mvpm train`'s environment steps/s
# at `standard`'s settings, this binary against an older one (--old),
# interleaved, at 1 and 2 threads. Run it with nothing else busy.
#
#   scripts/hardware-limit.sh [--old BIN] [--python PY --peers DIR] [--rounds R] [--steps K]
#
# PY is a scratch virtualenv's python with torch (never CI's); DIR holds
# efficient-kan's kan.py saved as effkan.py (see scripts/efficient-kan-timing.py).
set -euo pipefail
cd "$(dirname "$0")/.."
old="" python="" peers="" rounds=2 steps=24000
while [[ $# -gt 0 ]]; do
  case "$1" in
    --old) old=$2; shift 2 ;;
    --python) python=$2; shift 2 ;;
    --peers) peers=$2; shift 2 ;;
    --rounds) rounds=$2; shift 2 ;;
    --steps) steps=$2; shift 2 ;;
    *) echo "hardware-limit.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
cargo build --release --quiet -p runner --bin mvpm -p kan-layer --example timing -p fast-kernels --example peak
mvpm=$PWD/target/release/mvpm
lscpu | grep -E 'Model name|^CPU\(s\)|Thread\(s\) per core' || true
grep -o -w -E 'avx512f|avx2|fma' /proc/cpuinfo | sort -u | tr '\n' ' '; echo
target/release/examples/peak
peer() {
  if [[ -n "$python" && -n "$peers" ]]; then
    OMP_NUM_THREADS=1 "$python" ../shared/peers/qmix_torch_update.py "$peers" 1 2>/dev/null
  fi
}
peer
for threads in 1 2; do
  RAYON_NUM_THREADS=$threads "$mvpm" bench update --profile --map maps/map2.txt --agents 6 \
    --algos qmix,kan-mix --batches 3
done
RAYON_NUM_THREADS=1 "$mvpm" bench update --map maps/map2.txt --agents 6 --updates 200 --rounds 10
peer
for threads in 1 2; do
  RAYON_NUM_THREADS=$threads target/release/examples/timing --widths 369,64,64,9 --batch 768 --repeats 15
  if [[ -n "$python" && -n "$peers" ]]; then
    OMP_NUM_THREADS=$threads "$python" scripts/efficient-kan-timing.py "$peers" "$threads" 2>/dev/null
  fi
done
# `standard`'s settings on map2 x 6 (its recipe: γ 0.8, the falling learning rate).
train() {
  local bin=$1 algo=$2 threads=$3 out
  out=$(mktemp -d)
  local start end
  start=$(date +%s.%N)
  RAYON_NUM_THREADS=$threads "$bin" train --algo "$algo" --map maps/map2.txt --agents 6 --seed 0 --out "$out/run" \
    --set "train.env_steps=$steps" --set train.n_envs=8 --set train.buffer_transitions=100000 \
    --set train.epsilon_anneal_steps=20000 --set train.eval_interval=25000 --set train.eval_episodes=4 \
    --set train.checkpoint_interval=50000 --set train.lr_finish=0.0001 --set train.gamma=0.8 >/dev/null 2>&1
  end=$(date +%s.%N)
  rm -rf "$out"
  python3 -c "import sys; s = float(sys.argv[2]) - float(sys.argv[1]); print(f'{sys.argv[3]:<6} {sys.argv[4]:<8} {sys.argv[5]} thread(s): {int(sys.argv[6]) / s:7.0f} env steps/s ({s:.1f} s)')" \
    "$start" "$end" "$4" "$algo" "$threads" "$steps"
}
for round in $(seq "$rounds"); do
  echo "round $round"
  for algo in qmix kan-mix; do
    for threads in 1 2; do
      train "$mvpm" "$algo" "$threads" new
      if [[ -n "$old" ]]; then train "$old" "$algo" "$threads" old; fi
    done
  done
done
