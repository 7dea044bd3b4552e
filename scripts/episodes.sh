#!/usr/bin/env bash
# The episodes committed under docs/episodes/: on each paper map with 6
# agents, KAN-Mix (the standard preset's seed-0 run, trained here unless it
# is already there) beside greedy on the same episode, as a GIF and as a
# page. Training a map's team takes about 6 minutes on one core (Zen 3).
#
#   scripts/episodes.sh [--maps "map1 map2 map3"] [--seed S] [--runs DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
. scripts/lib.sh

maps="map1 map2 map3"
seed=0
runs=runs/episodes
while [ $# -gt 0 ]; do
  case $1 in
    --maps) maps=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    --runs) runs=$2; shift 2 ;;
    *) echo "episodes.sh: unknown argument $1" >&2; exit 2 ;;
  esac
done

cargo build --release --quiet -p runner --bin mvpm
mvpm=target/release/mvpm
mkdir -p docs/episodes
for map in $maps; do
  args=("$map" --agents 6 --preset standard --algos kan-mix --seeds 1 --out "$runs/$map-a6")
  "$mvpm" experiment "${args[@]}" > /dev/null
  run="$(spec_field dir "$mvpm" "${args[@]}")/train/$(spec_field runs "$mvpm" "${args[@]}" | python3 -c 'import ast, sys; print(ast.literal_eval(sys.stdin.read())[0])')"
  "$mvpm" render --algo kan-mix --checkpoint "$run" --compare greedy --map "$map" --agents 6 \
    --seed "$seed" --gif "docs/episodes/$map.gif" --html "docs/episodes/$map.html"
done
