#!/usr/bin/env bash
# The pretrained universal teams under models/universal/<algo>/: KAN-Mix,
# QMIX and IQL as issue 41's benchmark trains them (`mvpm universal`,
# docs/GENERALISATION.md): the universal observation layout, QMIX's mixer
# in its agents form, team sizes 2..12 drawn per batch, the `standard`
# recipe and budget (400K steps), on a pool of 52 generated maps (odd
# seeds; no paper map, no held-out map) under `spec`. The benchmark's seed-0
# runs are copied, each cut to its latest checkpoint (replay dropped) with
# its config.toml, metrics.csv and provenance.json (command, commit, CPU,
# times). Without a benchmark in --from, one is run there first (one seed).
#
#   scripts/pretrain-universal.sh [--from DIR] [--out DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
from=runs/universal
out=models/universal
while [ $# -gt 0 ]; do
  case $1 in
    --from) from=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    *) echo "pretrain-universal.sh: unknown argument $1" >&2; exit 2 ;;
  esac
done
cargo build --release --quiet -p runner --bin mvpm
mvpm=$PWD/target/release/mvpm
for algo in kan-mix qmix iql; do
  [ -f "$from/spec/train/$algo-s0/DONE" ] && continue
  "$mvpm" universal --out "$from" --preset standard --seeds 1
  break
done
mkdir -p "$out"
for algo in kan-mix qmix iql; do
  run=$from/spec/train/$algo-s0
  rm -rf "${out:?}/$algo"
  mkdir -p "$out/$algo"
  cp "$run"/{config.toml,metrics.csv,provenance.json,map.txt,DONE} "$out/$algo/"
  cp -r "$run/checkpoints" "$out/$algo/"
  # The latest checkpoint only.
  latest=$(cat "$run/checkpoints/latest")
  for ck in "$out/$algo/checkpoints"/*/; do
    [ "$(basename "$ck")" = "$latest" ] || rm -rf "$ck"
  done
done
du -sh "$out"
