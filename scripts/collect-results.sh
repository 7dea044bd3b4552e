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
header="cell,profile,seconds,status,machine,train_seconds,note"
[ -f "$out/grid-times.csv" ] || echo "$header" > "$out/grid-times.csv"
machine="$(nproc) cores $(uname -m)"
# Training time summed over a cell's runs: the last wall_s (column 10) of each
# run's metrics.csv, which its checkpoints carry across resumes, so it is the
# one time a resumed cell still has.
train_seconds() {
  awk -F, 'FNR > 1 { last[FILENAME] = $10 } END { for (f in last) total += last[f]; printf "%d", total }' \
    "$1"/train/*/metrics.csv
}
tail -n +2 "$times" | while IFS=, read -r cell profile seconds status note; do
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
  grep -q "^$cell,$profile," "$out/grid-times.csv" ||
    echo "$cell,$profile,$seconds,$status,$machine,$(train_seconds "$src"),$note" >> "$out/grid-times.csv"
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
# docs/REPRODUCTION.md quotes two generated blocks, each between its markers
# (`<!-- NAME: source -->` ... `<!-- /NAME -->`): the cells-run table and the
# claims by outcome of tables.md.
doc=docs/REPRODUCTION.md
splice() {
  local name=$1 content=$2
  grep -q "^<!-- $name" "$doc" || return 0
  awk -v content="$content" -v name="$name" '
    $0 ~ "^<!-- /" name " -->" { while ((getline line < content) > 0) print line; skip = 0 }
    !skip { print }
    $0 ~ "^<!-- " name { skip = 1 }
  ' "$doc" > "$doc.new" && mv "$doc.new" "$doc"
}
table=$(mktemp)
{
  echo "| cell | profile | wall time | training, summed over the 15 runs |"
  echo "| --- | --- | --- | --- |"
  tail -n +2 "$out/grid-times.csv" | while IFS=, read -r cell profile seconds _ _ train note; do
    wall=$(printf '%d min %02d s' $((seconds / 60)) $((seconds % 60)))
    [ "$note" = resumed ] && wall="$wall (resumed: this sitting's share)"
    summed=""
    [ -n "$train" ] && summed=$(printf '%d min %02d s' $((train / 60)) $((train % 60)))
    printf '| %s × %s | %s | %s | %s |\n' "${cell%-a*}" "${cell##*-a}" "$profile" "$wall" "$summed"
  done
  awk -F, 'NR > 1 { n++; wall += $3; train += $6; resumed += ($7 == "resumed") }
    END {
      note = resumed ? sprintf(" (%d resumed cell%s: the last sitting only)", resumed, resumed > 1 ? "s" : "") : ""
      printf "| all %d cells | | %d h %02d min%s | %d h %02d min |\n", n, wall / 3600, wall % 3600 / 60, note, train / 3600, train % 3600 / 60
    }' \
    "$out/grid-times.csv"
} > "$table"
splice grid-times "$table"
grep '^|' "$out/random-check.md" > "$table"
splice random-check "$table"
# The catch check (scripts/paper-fit-catch-check.sh) read per cell: the catch
# rate most of the cell's algorithms share, the algorithms that differ from
# it, and the range of their catch steps beside random's.
if [ -f "$out/paper-fit-catch.md" ]; then
  {
    echo "| cell | catch rate shared | algorithms sharing it | the others | catch steps, lowest – highest | random's catch step |"
    echo "| --- | --- | --- | --- | --- | --- |"
    awk -F' [|] ' '
      $1 ~ /^[|] map[0-9]/ {
        cell = substr($1, 3) " × " $2
        if (!(cell in seen)) { seen[cell] = 1; order[++n] = cell }
        split($5, rate, " "); split($6, step, " ")
        rates[cell, rate[1]] = rates[cell, rate[1]] " " $3
        count[cell, rate[1]]++
        if (index(distinct[cell], " " rate[1] " ") == 0) distinct[cell] = distinct[cell] " " rate[1] " "
        if (!(cell in low) || step[1] + 0 < low[cell] + 0) low[cell] = step[1]
        if (!(cell in high) || step[1] + 0 > high[cell] + 0) high[cell] = step[1]
        if ($3 == "random") random[cell] = step[1]
        total[cell]++
      }
      END {
        for (i = 1; i <= n; i++) {
          c = order[i]; best = ""; others = ""
          m = split(distinct[c], rs, " ")
          for (j = 1; j <= m; j++) if (best == "" || count[c, rs[j]] > count[c, best]) best = rs[j]
          for (j = 1; j <= m; j++) if (rs[j] != best) others = others (others == "" ? "" : "; ") substr(rates[c, rs[j]], 2) " " rs[j]
          printf "| %s | %s | %d of %d | %s | %s – %s | %s |\n", c, best, count[c, best], total[c], (others == "" ? "none" : others), low[c], high[c], random[c]
        }
      }' "$out/paper-fit-catch.md"
  } > "$table"
  splice catch-summary "$table"
fi
awk '/^<!-- \/claims-by-outcome -->/ { keep = 0 } keep; /^<!-- claims-by-outcome -->/ { keep = 1 }' \
  "$out/tables.md" > "$table"
splice claims-by-outcome "$table"
rm -f "$table"
echo "collect-results: $(ls -d "$out"/*/map*-a* | wc -l) cells in $out, tables in $out/tables.md"
