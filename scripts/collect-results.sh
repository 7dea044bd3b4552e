#!/usr/bin/env bash
# Copies the finished cells of the local grid (runs/, see full-grid-local.sh)
# into docs/results/<profile>/<map>-a<N>/ — experiment.toml (map, agents,
# profile, preset, seeds), env.toml, summary.{md,csv,json} and the pictures
# that matter, no checkpoints — with each cell's wall time, and the classic
# planners' cells of scripts/classic-grid.sh where no full cell is, then rebuilds
# docs/results/tables.md and its plots from everything committed there.
#
#   scripts/collect-results.sh
set -euo pipefail
cd "$(dirname "$0")/.."

times=runs/grid-times.csv
[ -f "$times" ] || { echo "collect-results: no $times yet (run scripts/full-grid-local.sh)" >&2; exit 1; }
out=docs/results
mkdir -p "$out"
[ -f "$out/grid-times.csv" ] || echo "cell,profile,seconds,status,machine" > "$out/grid-times.csv"
machine="$(nproc) cores $(uname -m)"
tail -n +2 "$times" | while IFS=, read -r cell profile seconds status; do
  [ "$status" = 0 ] || continue
  suffix=""
  [ "$profile" = spec ] || suffix="-$profile"
  src="runs/$cell-quick$suffix"
  dst="$out/$profile/$cell"
  [ -f "$src/summary.json" ] || continue
  mkdir -p "$dst"
  cp "$src"/{experiment.toml,env.toml,summary.md,summary.csv,summary.json} "$dst/"
  for png in training_return eval_return model_cost trajectories_kan-mix entropy_kan-mix trajectories_qmix trajectories_darp; do
    if [ -f "$src/$png.png" ]; then cp "$src/$png.png" "$dst/"; fi
  done
  grep -q "^$cell,$profile," "$out/grid-times.csv" || echo "$cell,$profile,$seconds,$status,$machine" >> "$out/grid-times.csv"
done
# The classic planners' cells (scripts/classic-grid.sh) stand in where the
# full cell has not run yet, in <map>-a<N>-classic/.
for src in runs/classic/*/map*-a*; do
  [ -f "$src/summary.json" ] || continue
  profile=$(basename "$(dirname "$src")")
  cell=$(basename "$src")
  dst="$out/$profile/$cell-classic"
  if [ -d "$out/$profile/$cell" ]; then
    rm -rf "$dst"
    continue
  fi
  mkdir -p "$dst"
  cp "$src"/{experiment.toml,env.toml,summary.md,summary.csv,summary.json} "$dst/"
done
cargo build --release -q -p runner --bin mvpm
# One argument per committed cell directory.
# shellcheck disable=SC2046
target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
echo "collect-results: $(ls -d "$out"/*/map*-a* | wc -l) cells in $out, tables in $out/tables.md"
