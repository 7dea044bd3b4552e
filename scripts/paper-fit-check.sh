#!/usr/bin/env bash
# SPEC §13's check of the paper-fit profile: the random team on every cell of
# the paper's grid, 1000 episodes each (the experiments' evaluation seed), beside the
# paper's random rows (Tables 2-4) and the profile's predictions where §13
# gives them. Prints a Markdown table (docs/REPRODUCTION.md holds its output).
#
#   scripts/paper-fit-check.sh [EPISODES]
set -euo pipefail
cd "$(dirname "$0")/.."
episodes=${1:-1000}
cargo build --release -q -p runner --bin mvpm
. scripts/lib.sh
seed=$(spec_field spec.eval_seed target/release/mvpm map2 --agents 3)
echo "| map | agents | profile | total reward | coverage rate | catch rate | catch step | paper (Tables 2–4) | §13's prediction |"
echo "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"
for map in map1 map2 map3; do
  for n in 3 6 9; do
    for profile in spec paper-fit; do
      config=()
      [ "$profile" = paper-fit ] && config=(--config configs/paper-fit.toml)
      target/release/mvpm eval --map "maps/$map.txt" --agents "$n" --algo random --episodes "$episodes" \
        --seed "$seed" "${config[@]}" --json |
        python3 -c "
import csv, json, sys
d = json.load(sys.stdin)
ci = lambda c, p: 'n/a' if c is None else '%.*f' % (p, c)
f = lambda k, p: '%.*f ± %s' % (p, d[k]['mean'], ci(d[k]['ci95'], p)) if d[k] else 'n/a'
paper = {(r['map'], r['n_agents']): r for r in csv.DictReader(open('data/paper/paper_tables.csv')) if r['algorithm'] == 'Random'}
p = paper[('${map#map}', '$n')]
predicted = {('map2', 6): '705 / 0.73 / 0.979 / 48', ('map1', 3): '636 / 0.59 / 0.990 / 95', ('map3', 6): '859 / 0.74 / 0.979 / 47'}
pred = predicted.get(('$map', $n), '') if '$profile' == 'paper-fit' else ''
print('| $map | $n | $profile | %s | %s | %s | %s | %s / %s / %s / %s | %s |' % (
    f('total_reward', 1), f('coverage_rate', 3), f('catch_rate', 3), f('catch_step', 1),
    p['total_reward'], p['coverage_rate'], p['catch_rate'], p['catch_step'], pred))
"
    done
  done
done
