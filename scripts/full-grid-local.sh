#!/usr/bin/env bash
# The paper's full grid on one machine: maps 1-3 x 3, 6 and 9 agents, all
# eight algorithms plus KAN-Mix with the coverage reward (--ablation), at the
# quick preset (or --preset's) with 3 training seeds, under both profiles
# (SPEC section 13).
# Resumable: run it again and finished runs are skipped, interrupted ones
# resume from their checkpoints. Each cell's wall time is appended to
# runs/grid-times.csv (runs/grid-times-<preset>.csv for another preset:
# cell, profile, seconds, exit status, and `resumed` where it had started in
# an earlier sitting).
#
#   scripts/full-grid-local.sh [--maps map1,map2,map3] [--agents 3,6,9] [--profiles spec,paper-fit] [--preset standard] [--mvpm PATH]
#
# Without --mvpm it builds the release runner once and copies it to
# runs/bin/mvpm; with --mvpm it runs that binary and builds nothing (a grid
# spread over sittings stays on one binary while the sources change).
#
# One cell by hand is one command, e.g.
#   cargo xtask experiment map2 --agents 6 --seeds 3 --ablation --profile paper-fit
set -euo pipefail
cd "$(dirname "$0")/.."
. scripts/lib.sh

maps=map2,map1,map3
agents=6,3,9
profiles=spec,paper-fit
preset=quick
mvpm=""
while [ $# -gt 0 ]; do
  case "$1" in
    --maps) maps=$2; shift 2 ;;
    --agents) agents=$2; shift 2 ;;
    --profiles) profiles=$2; shift 2 ;;
    --preset) preset=$2; shift 2 ;;
    --mvpm) mvpm=$2; shift 2 ;;
    *) echo "full-grid-local: unknown argument $1" >&2; exit 2 ;;
  esac
done

mkdir -p runs/bin
times=runs/grid-times.csv
[ "$preset" = quick ] || times=runs/grid-times-$preset.csv
# The fifth column says whether the cell resumed from checkpoints.
[ -f "$times" ] || echo "cell,profile,seconds,status,note" > "$times"
# One binary for the whole grid, so editing the sources while it runs
# changes nothing (cargo xtask would rebuild before every cell).
if [ -z "$mvpm" ]; then
  cargo build --release -p runner --bin mvpm
  cp target/release/mvpm runs/bin/mvpm
  mvpm=runs/bin/mvpm
fi
[ -x "$mvpm" ] || { echo "full-grid-local: $mvpm is not an executable" >&2; exit 2; }
for map in ${maps//,/ }; do
  for n in ${agents//,/ }; do
    for profile in ${profiles//,/ }; do
      dir=$(spec_field dir "$mvpm" "$map" --agents "$n" --seeds 3 --ablation --profile "$profile" --preset "$preset")
      # A cell that had checkpoints already is resumed: its seconds are only
      # this sitting's share.
      resumed=""
      if compgen -G "$dir/train/*/checkpoints" > /dev/null; then resumed=resumed; fi
      start=$(date +%s)
      status=0
      "$mvpm" experiment "$map" --agents "$n" --seeds 3 --ablation --profile "$profile" --preset "$preset" || status=$?
      echo "$map-a$n,$profile,$(( $(date +%s) - start )),$status,$resumed" >> "$times"
    done
  done
done
