#!/usr/bin/env bash
# The classic planners (random, gbnn, darp, greedy) on every cell of the
# paper's grid under both profiles, with the experiment's evaluation protocol
# (quick preset: the same 10 evaluation episodes as the learners), into
# runs/classic/<profile>/<map>-a<N>/. Seconds per cell: their rows stand in
# the tables (scripts/collect-results.sh) wherever the full cell has not run.
#
#   scripts/classic-grid.sh
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release -q -p runner --bin mvpm
for profile in spec paper-fit; do
  for map in map1 map2 map3; do
    for n in 3 6 9; do
      target/release/mvpm experiment "$map" --agents "$n" --profile "$profile" \
        --algos random,gbnn,darp,greedy --out "runs/classic/$profile/$map-a$n" > /dev/null
    done
  done
done
