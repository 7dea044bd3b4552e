#!/usr/bin/env bash
# The classic planners' coverage table (docs/BENCHMARKS.md): for every paper
# map and team size, episodes that saw every free cell within T (of E) and
# the mean total reward, one CSV line per (map, agents, planner).
#
#   scripts/classic-coverage.sh            # E=50, darp gbnn greedy darp-cell
#   E=20 ALGOS="darp greedy" scripts/classic-coverage.sh
set -euo pipefail
cd "$(dirname "$0")/.."
E=${E:-50}
ALGOS=${ALGOS:-darp gbnn greedy darp-cell}
cargo build --release -q -p runner --bin mvpm
echo "map,agents,planner,mean_reward,mean_coverage,fully_covered"
for m in map1 map2 map3; do
  for n in 3 6 9; do
    for a in $ALGOS; do
      target/release/mvpm eval --map "maps/$m.txt" --agents "$n" --algo "$a" --episodes "$E" --seed 0 --json |
        python3 -c "
import json, sys
d = json.load(sys.stdin)
pe = d['per_episode']
full = sum(1 for e in pe if e['coverage_rate'] >= 1.0)
print('$m,$n,$a,%d,%.4f,%d/%d' % (round(d['total_reward']['mean']), d['coverage_rate']['mean'], full, len(pe)))"
    done
  done
done
