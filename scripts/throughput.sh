#!/usr/bin/env bash
# QMIX's and KAN-Mix's `mvpm train` environment steps per second, side by
# side (docs/BENCHMARKS.md, issue #24): both start together, one thread each,
# on map2 x 6 with 8 environments and one update per 8 steps; each rate is
# taken over the same window of wall time (from its 8th episode row until the
# first run ends). Run it with nothing else busy.
#
#   scripts/throughput.sh [--mvpm PATH] [--steps 48000]
set -euo pipefail
cd "$(dirname "$0")/.."
mvpm=target/release/mvpm steps=48000
while [[ $# -gt 0 ]]; do
  case "$1" in
    --mvpm) mvpm=$2; shift 2 ;;
    --steps) steps=$2; shift 2 ;;
    *) echo "throughput.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
out=runs/throughput
rm -rf "$out"; mkdir -p "$out"
pids=()
for algo in qmix kan-mix; do
  RAYON_NUM_THREADS=1 "$mvpm" train --algo "$algo" --map map2 --agents 6 --seed 0 --out "$out/$algo" \
    --set "train.env_steps=$steps" --set train.buffer_transitions=40000 \
    --set train.epsilon_anneal_steps=20000 --set train.eval_interval=0 --set train.eval_episodes=0 \
    --set train.checkpoint_interval=1000000 >"$out/$algo.log" 2>&1 &
  pids+=($!)
done
wait "${pids[@]}"
python3 - "$out" <<'PY'
import csv, pathlib, sys
out = pathlib.Path(sys.argv[1])
rows = {a: list(csv.DictReader((out / a / "metrics.csv").open())) for a in ("qmix", "kan-mix")}
end = min(float(r[-1]["wall_s"]) for r in rows.values())
def rate(rs):
    rs = [r for r in rs if float(r["wall_s"]) <= end]
    a, b = rs[7], rs[-1]
    return (int(b["env_steps"]) - int(a["env_steps"])) / (float(b["wall_s"]) - float(a["wall_s"]))
q, k = rate(rows["qmix"]), rate(rows["kan-mix"])
print(f"qmix {q:.0f} steps/s, kan-mix {k:.0f} steps/s, kan-mix / qmix {k / q:.2f} (same {end:.0f} s window)")
PY
