#!/usr/bin/env bash
# Rebuilds what the documentation generates from the committed results:
# docs/results/tables.md and its plots (`mvpm report --tables` over the
# cells trained at `standard`, docs/results/standard/<profile>/<map>-a<N>/,
# with the quick cells as `--before`: which claims changed with training),
# docs/results/quick/tables.md the same way over the quick cells
# (docs/results/<profile>/<map>-a<N>/, before training to the plateau), the
# same for the grid trained at `standard` with γ = 0.99 before its discount
# became 0.8 (docs/results/standard-gamma-0.99/, kept as what the discount
# changed), and the blocks docs/REPRODUCTION.md and
# docs/REPRODUCTION-APPENDIX.md quote between their markers
# (`<!-- NAME: source -->` ... `<!-- /NAME -->`): the headline and the claims
# counted, the claims by outcome, the claims and total rewards before and
# after, the random check, the cells-run tables with their totals and the
# per-cell reading of the paper-fit catch check; and docs/GENERALISATION.md
# from docs/results/universal/ (`mvpm universal --report-only`).
# scripts/collect-results.sh runs it after copying finished cells.
#
#   scripts/build-docs.sh           # rewrite them in place
#   scripts/build-docs.sh --check   # rebuild into a scratch copy and fail if
#                                   # a tables.md or either document differs
#                                   # (CI); the plots are rebuilt but not compared
set -euo pipefail
cd "$(dirname "$0")/.."
check=false
case "${1:-}" in
  --check) check=true ;;
  "") ;;
  *) echo "build-docs: unknown argument $1 (expected --check or nothing)" >&2; exit 2 ;;
esac
src=docs/results
cargo build --release -q -p runner --bin mvpm
if $check; then
  scratch=$(mktemp -d)
  trap 'rm -rf "$scratch"' EXIT
  out=$scratch/results
  doc=$scratch/REPRODUCTION.md
  appendix=$scratch/REPRODUCTION-APPENDIX.md
  cp docs/REPRODUCTION.md "$doc"
  cp docs/REPRODUCTION-APPENDIX.md "$appendix"
else
  out=$src
  doc=docs/REPRODUCTION.md
  appendix=docs/REPRODUCTION-APPENDIX.md
fi
# The cells trained at `standard` are the results: docs/results/tables.md,
# each claim beside the quick grid's.
# shellcheck disable=SC2046
target/release/mvpm report --tables $(ls -d "$src"/standard/*/map*-a*) \
  --before $(ls -d "$src"/spec/map*-a* "$src"/paper-fit/map*-a*) --out "$out" > /dev/null
# The document names the command that made it; a check's scratch output
# names the committed one.
if $check; then sed -i "s#--out $out\`#--out $src\`#" "$out/tables.md"; fi
# The quick grid, before training to the plateau (the appendix).
quick=$out/quick
# shellcheck disable=SC2046
target/release/mvpm report --tables $(ls -d "$src"/spec/map*-a* "$src"/paper-fit/map*-a*) --out "$quick" > /dev/null
if $check; then sed -i "s#--out $quick\`#--out $src/quick\`#" "$quick/tables.md"; fi
archive=""
if compgen -G "$src/standard-gamma-0.99/*/map*-a*" > /dev/null; then
  archive=$out/standard-gamma-0.99
  # shellcheck disable=SC2046
  target/release/mvpm report --tables $(ls -d "$src"/standard-gamma-0.99/*/map*-a*) \
    --before $(ls -d "$src"/spec/map*-a* "$src"/paper-fit/map*-a*) --out "$archive" > /dev/null
  if $check; then sed -i "s#--out $archive\`#--out $src/standard-gamma-0.99\`#" "$archive/tables.md"; fi
fi
# splice DOC NAME CONTENT: replaces DOC's block NAME with the file CONTENT.
splice() {
  local doc=$1 name=$2 content=$3
  grep -q "^<!-- $name" "$doc" || return 0
  awk -v content="$content" -v name="$name" '
    $0 ~ "^<!-- /" name " -->" { while ((getline line < content) > 0) print line; skip = 0 }
    !skip { print }
    $0 ~ "^<!-- " name { skip = 1 }
  ' "$doc" > "$doc.new" && mv "$doc.new" "$doc"
}
minutes() { printf '%d min %02d s' $(($1 / 60)) $(($1 % 60)); }
# A grid's wall times from its grid-times.csv, a row per cell and their sum;
# with `notes`, each cell's note (two sittings, a .ci/run beside it) in a
# last column, as the standard grid's table gives it.
grid_times_table() {
  local csv=$1 notes=${2:-}
  local head="| cell | profile | wall time | training, summed over the 15 runs |" rule="| --- | --- | --- | --- |"
  [ -n "$notes" ] && { head="$head note |"; rule="$rule --- |"; }
  echo "$head"
  echo "$rule"
  tail -n +2 "$csv" | while IFS=, read -r cell profile seconds _ _ train note; do
    wall=$(minutes "$seconds")
    [ "$note" = resumed ] && wall="$wall (resumed: this sitting's share)"
    summed=""
    [ -n "$train" ] && summed=$(minutes "$train")
    extra=""
    [ -n "$notes" ] && extra=" $note |"
    printf '| %s × %s | %s | %s | %s |%s\n' "${cell%-a*}" "${cell##*-a}" "$profile" "$wall" "$summed" "$extra"
  done
  awk -F, -v notes="$notes" 'NR > 1 { n++; wall += $3; train += $6; resumed += ($7 == "resumed") }
    END {
      note = resumed ? sprintf(" (%d resumed cell%s: the last sitting only)", resumed, resumed > 1 ? "s" : "") : ""
      printf "| all %d cells | | %d h %02d min%s | %d h %02d min |%s\n", n, wall / 3600, wall % 3600 / 60, note, train / 3600, train % 3600 / 60, notes ? " |" : ""
    }' \
    "$csv"
}
table=$(mktemp)
grid_times_table "$src/grid-times.csv" > "$table"
splice "$appendix" grid-times "$table"
# The standard grid's, the issue asking for the figure per cell.
if [ -f "$src/standard/grid-times.csv" ]; then
  grid_times_table "$src/standard/grid-times.csv" notes > "$table"
  splice "$doc" standard-grid-times "$table"
fi
grep '^|' "$src/random-check.md" > "$table"
splice "$doc" random-check "$table"
# The catch check (scripts/paper-fit-catch-check.sh) read per cell: the catch
# rate most of the cell's algorithms share, the algorithms that differ from
# it, and the range of their catch steps beside random's.
if [ -f "$src/paper-fit-catch.md" ]; then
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
      }' "$src/paper-fit-catch.md"
  } > "$table"
  splice "$doc" catch-summary "$table"
fi
# quote DOC NAME SOURCE [INTO]: copies block NAME (between its markers) of
# a generated document into DOC's block of the same name, or of the name
# given fourth (no block's name may begin another's: splice finds a block
# by its start).
quote() {
  local doc=$1 name=$2 source=$3 into=${4:-$2}
  awk -v name="$name" '$0 == "<!-- /" name " -->" { keep = 0 } keep; $0 == "<!-- " name " -->" { keep = 1 }' \
    "$source" > "$table"
  splice "$doc" "$into" "$table"
}
for block in headline claims-verdicts claims-by-outcome claims-changed totals-before-after; do
  quote "$doc" "$block" "$out/tables.md"
done
quote "$appendix" claims-by-outcome "$quick/tables.md" quick-claims-by-outcome
if [ -n "$archive" ]; then
  quote "$appendix" claims-changed "$archive/tables.md" gamma-0.99-claims-changed
  quote "$appendix" totals-before-after "$archive/tables.md" gamma-0.99-totals-before-after
fi
rm -f "$table"
# docs/GENERALISATION.md (issue 41's benchmark, `mvpm universal`): rebuilt
# from the committed docs/results/universal/summary.csv, training.csv,
# ablation.csv and decision.jsonl
# (the figures beside them are redrawn, not compared).
universal=""
if [ -f "$src/universal/summary.csv" ]; then
  if $check; then
    universal=$scratch/docs/results/universal
    mkdir -p "$universal"
    cp "$src/universal/universal.toml" "$src/universal/summary.csv" "$universal/"
    for extra in training.csv curves.csv ablation.csv decision.jsonl; do
      [ -f "$src/universal/$extra" ] && cp "$src/universal/$extra" "$universal/"
    done
    general=$scratch/docs/GENERALISATION.md
  else
    universal=$src/universal
    general=docs/GENERALISATION.md
  fi
  target/release/mvpm universal --report-only --out "$universal" --doc "$general" \
    --specialists "$src/standard" 2> /dev/null
fi
if $check; then
  pairs=("$out/tables.md:$src/tables.md" "$quick/tables.md:$src/quick/tables.md"
    "$doc:docs/REPRODUCTION.md" "$appendix:docs/REPRODUCTION-APPENDIX.md")
  [ -z "$archive" ] || pairs+=("$archive/tables.md:$src/standard-gamma-0.99/tables.md")
  [ -z "$universal" ] || pairs+=("$general:docs/GENERALISATION.md" "$universal/GENERALISATION.md:$src/universal/GENERALISATION.md")
  for pair in "${pairs[@]}"; do
    if ! cmp -s "${pair%%:*}" "${pair#*:}"; then
      echo "build-docs: ${pair#*:} is not what the committed results give (run scripts/build-docs.sh); the difference:" >&2
      diff "${pair#*:}" "${pair%%:*}" | head -20 >&2 || true
      exit 1
    fi
  done
  echo "build-docs: $src/tables.md, $src/quick/tables.md${archive:+, $src/standard-gamma-0.99/tables.md}${universal:+, docs/GENERALISATION.md}, docs/REPRODUCTION.md and docs/REPRODUCTION-APPENDIX.md are what the committed results give"
fi
