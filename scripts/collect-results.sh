#!/usr/bin/env bash
# Copies the finished cells of the local grid (runs/, see full-grid-local.sh)
# into docs/results/<profile>/<map>-a<N>/ — experiment.toml (map, agents,
# profile, preset, seeds), env.toml, summary.{md,csv,json} and the pictures
# that matter, no checkpoints — with each cell's wall time, and the classic
# planners' cells of scripts/classic-grid.sh where no full cell is, then rebuilds
# docs/results/tables.md, its plots and REPRODUCTION's generated blocks from
# everything committed there (scripts/build-docs.sh).
#
# With --preset P (not quick), the cells of `full-grid-local.sh --preset P`
# (runs/grid-times-P.csv) go to docs/results/P/<profile>/<map>-a<N>/ instead,
# with their own tables (docs/results/P/tables.md), so the quick results
# stay beside them.
#
#   scripts/collect-results.sh [--preset standard]
set -euo pipefail
cd "$(dirname "$0")/.."
. scripts/lib.sh
preset=quick
case "${1:-}" in
  --preset) preset=$2 ;;
  "") ;;
  *) echo "collect-results: unknown argument $1" >&2; exit 2 ;;
esac
cargo build --release -q -p runner --bin mvpm

times=runs/grid-times.csv out=docs/results
[ "$preset" = quick ] || { times=runs/grid-times-$preset.csv; out=docs/results/$preset; }
[ -f "$times" ] || { echo "collect-results: no $times yet (run scripts/full-grid-local.sh)" >&2; exit 1; }
mkdir -p "$out"
header="cell,profile,seconds,status,machine,train_seconds,note"
[ -f "$out/grid-times.csv" ] || echo "$header" > "$out/grid-times.csv"
machine="$(nproc) cores $(uname -m)"
# Training time summed over a cell's runs (`mvpm report --json`: the last
# wall_s of each run's metrics, which its checkpoints carry across resumes,
# so it is the one time a resumed cell still has), in whole seconds.
train_seconds() {
  report_field train_seconds target/release/mvpm "$1" | python3 -c 'import sys; print(int(float(sys.stdin.read())))'
}
tail -n +2 "$times" | while IFS=, read -r cell profile seconds status note; do
  [ "$status" = 0 ] || continue
  src=$(spec_field dir target/release/mvpm "${cell%-a*}" --agents "${cell##*-a}" --seeds 3 --ablation --profile "$profile" --preset "$preset")
  dst="$out/$profile/$cell"
  [ -f "$src/summary.json" ] || continue
  mkdir -p "$dst"
  cp "$src"/{experiment.toml,env.toml,summary.md,summary.csv,summary.json} "$dst/"
  # The pictures the binary keeps beside a summary (`report --json`'s summary_pictures).
  report_field summary_pictures target/release/mvpm "$src" | while read -r png; do
    cp "$src/$png" "$dst/"
  done
  grep -q "^$cell,$profile," "$out/grid-times.csv" ||
    echo "$cell,$profile,$seconds,$status,$machine,$(train_seconds "$src"),$note" >> "$out/grid-times.csv"
done
if [ "$preset" = standard ]; then
  # Its tables, with the claims beside the quick grid's, and REPRODUCTION's blocks.
  scripts/build-docs.sh
  echo "collect-results: $(ls -d "$out"/*/map*-a* | wc -l) $preset cells in $out, tables in $out/tables.md"
  exit 0
fi
if [ "$preset" != quick ]; then
  # shellcheck disable=SC2046
  target/release/mvpm report --tables $(ls -d "$out"/*/map*-a*) --out "$out" > /dev/null
  echo "collect-results: $(ls -d "$out"/*/map*-a* | wc -l) $preset cells in $out, tables in $out/tables.md"
  exit 0
fi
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
scripts/build-docs.sh
echo "collect-results: $(ls -d "$out"/*/map*-a* | wc -l) cells in $out, tables in $out/tables.md"
