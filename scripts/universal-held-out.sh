#!/usr/bin/env bash
# The pretrained universal teams (models/universal/) beside the planners on
# held-out generated maps: one map per family (even seeds, never trained
# on), sizes 32 × 24 to 96 × 48, 2, 4, 8 and 12 agents, 10 episodes each.
# Prints one line per (map, team size): each algorithm's total reward,
# mean ± 95 % CI.
#
#   scripts/universal-held-out.sh [--episodes E] [--seed S]
set -euo pipefail
cd "$(dirname "$0")/.."
episodes=10
seed=777
while [ $# -gt 0 ]; do
  case $1 in
    --episodes) episodes=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    *) echo "universal-held-out.sh: unknown argument $1" >&2; exit 2 ;;
  esac
done
cargo build --release --quiet -p runner --bin mvpm
mvpm=target/release/mvpm
work=runs/universal-held-out
mkdir -p "$work"
i=0
for spec in "rooms 32x24" "caves 64x64" "maze 49x33" "random 96x48" "warehouse 80x40" "open 72x56"; do
  read -r family size <<< "$spec"
  i=$((i + 1))
  map=$work/$family-$size.txt
  "$mvpm" maps generate --family "$family" --size "$size" --seed $((2 * i)) --out "$map" > /dev/null
  for n in 2 4 8 12; do
    line="$family $size $n"
    for algo in kan-mix qmix greedy gbnn darp; do
      checkpoint=()
      case $algo in kan-mix | qmix) checkpoint=(--checkpoint "models/universal/$algo") ;; esac
      reward=$("$mvpm" eval --algo "$algo" "${checkpoint[@]}" --map "$map" --agents "$n" --episodes "$episodes" \
        --seed "$seed" --json 2>/dev/null | python3 -c '
import json, sys
t = json.load(sys.stdin)["total_reward"]
mean, ci = t["mean"], t["ci95"]
print(f"{mean:.1f}±{ci:.1f}")')
      line="$line $algo=$reward"
    done
    echo "$line"
  done
done
