#!/usr/bin/env bash
# The ablation behind docs/GENERALISATION.md's "What would close the gaps":
# the universal KAN-Mix (spec profile) retrained, at a budget of one's choice,
# with one thing changed at a time (the training maps, the team sizes, the
# window radius, the pooled resolution R), each evaluated on the same probe
# cells, episodes and [env] files as the benchmark, so the planners' numbers
# in the benchmark's summary.csv stand beside every variant.
#
#   scripts/universal-ablation.sh [--bench DIR] [--out DIR] [--steps S] [--episodes E] [--jobs J]
#                                 [--variants A,B,..] [--seeds K] [--previous DIR]
#
# Every variant changes one thing of the recipe the ablation started from
# (the 28-map pool, team sizes 2..8: the benchmark's until the winner here,
# small-maps-teams-2-12, became the benchmark's own on 2026-12-24, and then
# gamma-0.5 did), but move-gains, kan-width-16, kan-width-8, kan-grid-10 and
# the gamma-* lines, which each change one thing of small-maps-teams-2-12
# (gamma-0.5-kan-width-16 changes gamma-0.5's width, gamma-0.5-warehouses its
# map mix, gamma-0.5-warehouses-mazes-caves and -large-rooms that mix,
# gamma-0.4-warehouses its discount, gamma-0.5-warehouses-r-12 its R; kan-grid-10's two keys keep
# the width at 7, which a larger grid would otherwise shrink to match the
# MLP's parameters; a variant's key replaces the recipe's own, as gamma-*'s
# train.gamma does).
# --previous DIR adds the line `previous`: the KAN-Mix (`spec`) evaluations
# of a benchmark directory made with that recipe (every seed it trained),
# on the same probe cells; nothing is trained for it.
#
# --seeds K trains each variant with seeds 0..K-1 (default 1) and pools their
# episodes per cell, as the benchmark pools its runs.
# --variants runs only the named ones (e.g. one variant at a larger --steps,
# into its own --out; the two ablation.csv files concatenate, header once).
# DIR (default runs/universal) is a `mvpm universal` directory whose maps and
# env files exist (its trainings need not be done). Resumable: a finished
# training (its DONE) or evaluation (its JSON) is never redone. Writes
# OUT/ablation.csv (default OUT: runs/universal-ablation); copy it to
# docs/results/universal/ and run scripts/build-docs.sh.
set -euo pipefail
cd "$(dirname "$0")/.."

bench=runs/universal out=runs/universal-ablation steps=100000 episodes=10 jobs=2 only= seeds=1 previous=
while [ $# -gt 0 ]; do
  case "$1" in
    --bench) bench=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --steps) steps=$2; shift 2 ;;
    --episodes) episodes=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    --variants) only=$2; shift 2 ;;
    --seeds) seeds=$2; shift 2 ;;
    --previous) previous=$2; shift 2 ;;
    *) echo "universal-ablation: unknown argument $1" >&2; exit 2 ;;
  esac
done
mvpm=${MVPM:-target/release/mvpm}
[ -x "$mvpm" ] || cargo build --release -p runner
for f in "$bench/universal.toml" "$bench/spec/env/training.toml" "$bench/maps/training-eval.txt"; do
  [ -f "$f" ] || { echo "universal-ablation: $f is missing (run mvpm universal --out $bench first)" >&2; exit 2; }
done
pool="rooms:48x48*4,rooms:40x32*2,caves:48x48*4,caves:56x40*2,maze:49x49*2,maze:41x33*2,random:48x48*4,warehouse:48x48*2,warehouse:64x40*2,open:48x48*4"
teams=2..8
eval_seed=$(sed -n 's/^eval_seed = \([0-9]*\)$/\1/p' "$bench/universal.toml")
# Small maps of every family at sizes no held-out map has (warehouse and
# open ignore the seed, so each size appears once); appended, so the
# benchmark pool's maps keep their seeds.
# Warehouses of eight more sizes (the family ignores the seed, so a size is
# a map), none a held-out map's or another training map's.
warehouses="warehouse:36x36,warehouse:44x32,warehouse:56x56,warehouse:30x42,warehouse:52x36,warehouse:72x48,warehouse:26x30,warehouse:40x60"
# Small mazes and caves (24-45 a side; seeded families, so odd seeds keep
# them apart from the held-out maps of the same size).
mazes_caves="maze:25x25,maze:31x31,maze:37x29,maze:45x45,caves:26x26,caves:30x36,caves:40x40,caves:36x28"
# Large rooms maps (80-120 a side, none a held-out size): the family and
# sizes where greedy's frontier search beats the team by 16-25 % with 2-8
# agents (rooms 96 x 64 and 128 x 128), while the pool stops at 72 a side.
large_rooms="rooms:112x112,rooms:100x80,rooms:88x88,rooms:120x96"
small="rooms:28x28*2,rooms:32x24,caves:28x28*2,caves:32x24,maze:29x29*2,maze:33x25,random:28x28*2,random:32x24,warehouse:32x24,warehouse:28x28,open:28x28,open:32x24"

# name | what changed | --maps | --team-sizes | extra --set
variants=(
  "base|the recipe before this ablation|$pool|$teams|"
  "small-maps|+ 16 small maps (24-33 a side)|$pool,$small|$teams|"
  "teams-2-12|team sizes 2..12|$pool|2..12|"
  "window-3|window radius 3 (7 x 7)|$pool|$teams|env.observation.window_radius=3"
  "window-7|window radius 7 (15 x 15)|$pool|$teams|env.observation.window_radius=7"
  "r-4|pooled maps R = 4|$pool|$teams|env.observation.resolution=4"
  "small-maps-teams-2-12|small maps and team sizes 2..12 together|$pool,$small|2..12|"
  "move-gains|small-maps-teams-2-12 + each move's footprint gains (584 floats)|$pool,$small|2..12|env.observation.move_gains=true"
  "kan-width-16|small-maps-teams-2-12 with KAN layers 16 wide (7 matches the MLP's parameters)|$pool,$small|2..12|agent.kan_width=16"
  "kan-width-8|small-maps-teams-2-12 with KAN layers 8 wide (the widest the row-wise kernels take)|$pool,$small|2..12|agent.kan_width=8"
  "kan-grid-10|small-maps-teams-2-12 with G = 10 grid intervals and width 7 (a decision still adds 4 bases per input)|$pool,$small|2..12|agent.kan_grid_size=10 agent.kan_width=7"
  "gamma-0.9|small-maps-teams-2-12 with the discount γ = 0.9 (the recipe's 0.8: a longer horizon for the larger maps)|$pool,$small|2..12|train.gamma=0.9"
  "gamma-0.7|small-maps-teams-2-12 with the discount γ = 0.7 (the recipe's 0.8: a shorter horizon)|$pool,$small|2..12|train.gamma=0.7"
  "gamma-0.6|small-maps-teams-2-12 with the discount γ = 0.6 (the recipe's 0.8: a shorter horizon still)|$pool,$small|2..12|train.gamma=0.6"
  "gamma-0.5|small-maps-teams-2-12 with the discount γ = 0.5 (the recipe's 0.8)|$pool,$small|2..12|train.gamma=0.5"
  "gamma-0.4|small-maps-teams-2-12 with the discount γ = 0.4 (the recipe's 0.8; the benchmark's 0.5 since 2026-12-24)|$pool,$small|2..12|train.gamma=0.4"
  "gamma-0.5-kan-width-16|gamma-0.5 with KAN layers 16 wide (the two best levers together)|$pool,$small|2..12|train.gamma=0.5 agent.kan_width=16"
  "gamma-0.5-warehouses|gamma-0.5 with 8 more warehouses (14 of 52 maps; where GBNN wins; the benchmark's mix since 2026-12-25)|$pool,$small,$warehouses|2..12|train.gamma=0.5"
  "gamma-0.5-warehouses-mazes-caves|gamma-0.5-warehouses with 8 more small mazes and caves (60 maps; where greedy wins)|$pool,$small,$warehouses,$mazes_caves|2..12|train.gamma=0.5"
  "gamma-0.4-warehouses|gamma-0.5-warehouses with the discount γ = 0.4 (gamma-0.4 had the fewest losses to greedy before the warehouses)|$pool,$small,$warehouses|2..12|train.gamma=0.4"
  "gamma-0.5-warehouses-r-12|gamma-0.5-warehouses with pooled maps R = 12 (blocks 10-11 cells a side on a 128 x 128 map; 806 floats)|$pool,$small,$warehouses|2..12|train.gamma=0.5 env.observation.resolution=12"
  "gamma-0.5-warehouses-large-rooms|gamma-0.5-warehouses with 4 large rooms maps (80-120 a side; 56 maps; where greedy wins with few agents)|$pool,$small,$warehouses,$large_rooms|2..12|train.gamma=0.5"
)
if [ -n "$only" ]; then
  chosen=()
  for v in "${variants[@]}"; do
    case ",$only," in *",${v%%|*},"*) chosen+=("$v") ;; esac
  done
  [ ${#chosen[@]} -gt 0 ] || { echo "universal-ablation: --variants $only names no variant" >&2; exit 2; }
  variants=("${chosen[@]}")
fi
# The probe: every family at the three sizes where the benchmark's losses
# and wins lie, with a team size trained on and one beyond training.
probe_maps=()
for family in rooms caves maze random warehouse open; do
  for m in "$bench"/maps/"$family"-24x24-s*.txt "$bench"/maps/"$family"-40x28-s*.txt "$bench"/maps/"$family"-96x64-s*.txt; do
    probe_maps+=("$(basename "$m" .txt)")
  done
done
probe_teams=(4 12)

mkdir -p "$out"
# Seed 0 is named by the variant alone, so a run of one seed needs no suffix.
run_name() { if [ "$2" = 0 ]; then echo "$1"; else echo "$1-s$2"; fi; }
train_one() {
  IFS='|' read -r name _ maps sizes extra <<<"$1"
  local seed=$2 run
  run=$(run_name "$name" "$seed")
  local dir="$out/train/$run"
  [ -f "$dir/DONE" ] && return 0
  local sets=(--set "train.env_steps=$steps" --set train.n_envs=8 --set train.buffer_transitions=100000
    --set train.epsilon_anneal_steps=20000 --set train.eval_interval=25000 --set train.eval_episodes=4
    --set train.checkpoint_interval=50000 --set train.lr_finish=0.0001 --set train.gamma=0.8
    --set mixer.form=agents)
  # Several keys apart by spaces (no value holds one); a key the recipe
  # sets above (the discount, say) takes the variant's value instead.
  for key in $extra; do
    local kept=() i
    for ((i = 0; i < ${#sets[@]}; i += 2)); do
      [ "${sets[i + 1]%%=*}" = "${key%%=*}" ] || kept+=("${sets[i]}" "${sets[i + 1]}")
    done
    sets=("${kept[@]}" --set "$key")
  done
  mkdir -p "$out/train"
  RAYON_NUM_THREADS=1 nice -n 5 "$mvpm" train --algo kan-mix --map "$bench/maps/training-eval.txt" --agents 6 \
    --config "$bench/spec/env/training.toml" --maps "$maps" --team-sizes "$sizes" --seed "$seed" \
    --out "$dir" --resume --drop-final-replay "${sets[@]}" >>"$out/train/$run.log" 2>&1
  echo "universal-ablation: trained $run"
}
eval_one() {
  local run=$1 map=$2 n=$3
  local json="$out/eval/$run/$map-a$n.json"
  [ -f "$json" ] && return 0
  mkdir -p "$out/eval/$run"
  RAYON_NUM_THREADS=1 nice -n 5 "$mvpm" eval --algo kan-mix --checkpoint "$out/train/$run" \
    --map "$bench/maps/$map.txt" --agents "$n" --config "$bench/spec/env/$map.toml" \
    --episodes "$episodes" --seed "$eval_seed" --json >"$json.part" 2>>"$out/eval/$run.log"
  mv "$json.part" "$json"
}
export -f run_name train_one eval_one
export out steps bench mvpm episodes eval_seed

# One line per (variant, seed): the seed after the last '|'.
for v in "${variants[@]}"; do
  for ((seed = 0; seed < seeds; seed++)); do echo "$v|$seed"; done
done | xargs -d '\n' -P "$jobs" -I{} bash -c 'train_one "${1%|*}" "${1##*|}"' _ {}
for v in "${variants[@]}"; do
  for ((seed = 0; seed < seeds; seed++)); do
    run=$(run_name "${v%%|*}" "$seed")
    for map in "${probe_maps[@]}"; do
      for n in "${probe_teams[@]}"; do echo "$run $map $n"; done
    done
  done
done | xargs -P "$jobs" -L1 bash -c 'eval_one "$1" "$2" "$3"' _

# One CSV line: a variant's runs on one probe cell, their episodes pooled
# (with FIRST set, each run's first FIRST episodes only).
pooled() {
  FIRST=${FIRST:-0} python3 - "$@" <<'PY'
import json, math, os, sys
name, change, steps, cell, n, *paths = sys.argv[1:]
first = int(os.environ["FIRST"]) or None
# The runs' episodes pooled, the interval as the benchmark's (1.96 s / sqrt(n)).
rewards = [e["total_reward"] for p in paths for e in json.load(open(p))["per_episode"][:first]]
k = len(rewards)
mean = sum(rewards) / k
ci = "" if k < 2 else f"{1.96 * math.sqrt(sum((r - mean) ** 2 for r in rewards) / (k - 1) / k):.4f}"
assert "," not in change, change
print(f"{name},{change},{steps},{len(paths)},{cell},{n},{k},{mean:.4f},{ci}")
PY
}
# One CSV line: the KAN-Mix (`spec`) of the benchmark directory DIR, every
# seed it trained and at its budget, on one probe cell (FIRST as pooled's).
benchmark_line() {
  local name=$1 change=$2 dir=$3 map=$4 n=$5 seeds steps seed files=()
  seeds=$(sed -n 's/^seeds = \([0-9]*\)$/\1/p' "$dir/universal.toml")
  steps=$(sed -n 's/^env_steps = \([0-9]*\)$/\1/p' "$dir/spec/train/kan-mix-s0/config.toml")
  for ((seed = 0; seed < seeds; seed++)); do
    files+=("$dir/spec/eval/$map-a$n/kan-mix-s$seed.json")
  done
  pooled "$name" "$change" "$steps" "$map" "$n" "${files[@]}"
}
{
  echo "variant,change,env_steps,runs,map,n_agents,episodes,mean,ci95"
  if [ -n "$previous" ]; then
    for map in "${probe_maps[@]}"; do
      for n in "${probe_teams[@]}"; do
        benchmark_line previous "the benchmark's KAN-Mix on that recipe" "$previous" "$map" "$n"
      done
    done
  fi
  for v in "${variants[@]}"; do
    IFS='|' read -r name change _ _ _ <<<"$v"
    for map in "${probe_maps[@]}"; do
      for n in "${probe_teams[@]}"; do
        files=()
        for ((seed = 0; seed < seeds; seed++)); do
          files+=("$out/eval/$(run_name "$name" "$seed")/$map-a$n.json")
        done
        pooled "$name" "$change" "$steps" "$map" "$n" "${files[@]}"
      done
    done
  done
  # Variants that play fewer episodes than the benchmark's held-out cells
  # are counted against the planners and the benchmark's KAN-Mix over the
  # same (first) episodes: the yardstick rows the report reads in place of
  # summary.csv's, so that no line wins or loses by its number of episodes.
  bench_episodes=$(sed -n 's/^held_out_episodes = \([0-9]*\)$/\1/p' "$bench/universal.toml")
  if [ "$episodes" -lt "$bench_episodes" ]; then
    for map in "${probe_maps[@]}"; do
      for n in "${probe_teams[@]}"; do
        for planner in greedy gbnn darp; do
          FIRST=$episodes pooled "$planner" "" 0 "$map" "$n" "$bench/spec/eval/$map-a$n/$planner.json"
        done
        FIRST=$episodes benchmark_line benchmark "" "$bench" "$map" "$n"
      done
    done
  fi
} >"$out/ablation.csv.part"
mv "$out/ablation.csv.part" "$out/ablation.csv"
echo "universal-ablation: wrote $out/ablation.csv ($(($(wc -l <"$out/ablation.csv") - 1)) rows)"
