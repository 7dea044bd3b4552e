#!/bin/bash
# The cluster path on a real Slurm: a one-node cluster on this machine
# (Debian's slurmctld, slurmd, slurm-client and munge, installed if missing;
# daemons started directly, no systemd, and stopped by pid at the end, also
# on failure), the smoke grid of one map submitted as the docs say with two
# shards, one shard cancelled while it runs, what is missing resubmitted with
# slurm-resume.sh, and every summary compared with a single-machine run.
# Needs root (to install packages and run the daemons). .ci/run runs it.
#
#   scripts/slurm-local-test.sh
set -euo pipefail
cd "$(dirname "$0")/.."
repo=$PWD
export MVPM=$repo/target/release/mvpm
[[ -x $MVPM ]] || cargo build --release -p runner
say() { echo "slurm-test: $*"; }

missing=()
for package in slurmctld slurmd slurm-client munge; do
    dpkg -s "$package" >/dev/null 2>&1 || missing+=("$package")
done
if ((${#missing[@]})); then
    say "installing ${missing[*]}"
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}" >/dev/null
fi

work=$(mktemp -d /tmp/mvpm-slurm.XXXXXX)
pids=()
cleanup() {
    local status=$?
    if ((status != 0)); then
        say "FAILED; daemon logs:"
        tail -n 20 "$work"/*.log 2>/dev/null || true
    fi
    scancel --user=root >/dev/null 2>&1 || true
    for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
    for pid in "${pids[@]}"; do wait "$pid" 2>/dev/null || true; done
    rm -rf "$work"
    exit "$status"
}
trap cleanup EXIT

# munge: the authentication every Slurm daemon and client uses.
mkdir -p /run/munge /var/log/munge /var/lib/munge
chown munge:munge /run/munge /var/log/munge /var/lib/munge
runuser -u munge -- /usr/sbin/munged --foreground >"$work/munged.log" 2>&1 &
pids+=($!)
for _ in $(seq 100); do [[ -S /run/munge/munge.socket.2 ]] && break; sleep 0.1; done

host=$(hostname -s)
cpus=$(nproc)
memory=$(awk '/MemTotal/ {print int($2 / 1024 * 0.8)}' /proc/meminfo)
mkdir -p "$work/state" "$work/spool"
export SLURM_CONF=$work/slurm.conf
cat >"$SLURM_CONF" <<CONF
ClusterName=mvpm-test
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
KillWait=5
NodeName=$host CPUs=$cpus RealMemory=$memory State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
slurmctld -D -i >"$work/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D >"$work/slurmd.out" 2>&1 &
pids+=($!)
for _ in $(seq 300); do
    [[ $(sinfo -h -N -o %T 2>/dev/null) == idle ]] && break
    sleep 0.2
done
[[ $(sinfo -h -N -o %T) == idle ]] || { say "the node did not come up"; exit 1; }
say "one-node Slurm up on $host ($cpus CPUs)"

export MVPM_RUNS=$work/runs
. scripts/lib.sh
name2=$(spec_field name "$MVPM" map2 --agents 3 --preset smoke)
name1=$(spec_field name "$MVPM" map1 --agents 3 --preset smoke)
dir=$MVPM_RUNS/$name2
wait_queue() {
    for _ in $(seq 1800); do
        [[ -z $(squeue -h -o %i) ]] && return 0
        sleep 0.2
    done
    say "jobs still queued after 6 minutes:"; squeue; return 1
}

# 1. The grid of one map as the docs submit it, with two shards of one CPU each.
submitted=$(scripts/slurm-full-grid.sh --preset smoke --shards 2 --maps map2 --agents 3 -- --cpus-per-task=1 --mem=1G)
say "$submitted"
array=$(sed -n 's/.*shards \([0-9]*\),.*/\1/p' <<<"$submitted")
# 2. Cancel shard 1 once it has started a run.
for _ in $(seq 600); do
    grep -q "started" "$MVPM_RUNS/logs/$name2/shard-1.log" 2>/dev/null && break
    sleep 0.05
done
scancel "${array}_1"
say "cancelled shard 1 of job $array"
wait_queue
# The report job is gone rather than pending forever; shard 1's runs are not all done.
if "$MVPM" experiment map2 --agents 3 --preset smoke --shard 1/2 --out "$dir" --check 2>/dev/null; then
    say "note: shard 1 had finished before the cancel reached it"
fi
# 3. Resubmit what is missing, as REPRODUCTION.md says.
scripts/slurm-resume.sh "$dir" 2 --cpus-per-task=1 --mem=1G
wait_queue
"$MVPM" experiment map2 --agents 3 --preset smoke --out "$dir" --check
[[ -s $dir/summary.json ]] || { say "no summary after the resubmission"; exit 1; }

# 4. The same experiment on one machine gives the same table.
"$MVPM" experiment map2 --agents 3 --preset smoke --out "$work/single" >/dev/null 2>"$work/single.log" \
    || { say "the single-machine run failed:"; cat "$work/single.log"; exit 1; }
strip() {
    python3 -c 'import json,sys; rows=json.load(open(sys.argv[1])); [r.pop("decision_us") for r in rows]; print(json.dumps(rows, sort_keys=True, indent=1))' "$1"
}
if [[ "$(strip "$dir/summary.json")" != "$(strip "$work/single/summary.json")" ]]; then
    say "the cluster's summary differs from a single machine's:"
    diff <(strip "$dir/summary.json") <(strip "$work/single/summary.json") || true
    exit 1
fi
for f in "$work/single/eval"/*.json; do
    name=$(basename "$f")
    per() { python3 -c 'import json,sys; print(json.dumps(json.load(open(sys.argv[1]))["per_episode"]))' "$1"; }
    [[ "$(per "$f")" == "$(per "$dir/eval/$name")" ]] || { say "eval/$name differs"; exit 1; }
done
say "cancelled shard resubmitted, every summary equal to a single machine's"

# 5. The time-limit warning (SIGUSR1, as --signal=B:USR1@300 sends it): the
# task checkpoints, requeues itself and finishes on its second start.
submitted=$(scripts/slurm-submit.sh map1 3 smoke 1 spec "" --cpus-per-task=1 --mem=1G)
array=$(sed -n 's/.*shards \([0-9]*\),.*/\1/p' <<<"$submitted")
log=$MVPM_RUNS/logs/$name1/shard-0.log
for _ in $(seq 600); do grep -q "started" "$log" 2>/dev/null && break; sleep 0.05; done
scancel --batch --signal=USR1 "${array}_0"
wait_queue
grep -q "requeueing" "$log" || { say "the warned task did not requeue itself:"; cat "$log"; exit 1; }
"$MVPM" experiment map1 --agents 3 --preset smoke --out "$MVPM_RUNS/$name1" --check
[[ -s $MVPM_RUNS/$name1/summary.json ]] || { say "no report after the requeued task"; exit 1; }
say "a warned task requeued itself and finished"

# 6. Submitting without a built binary says how to build one.
if MVPM=/nonexistent/mvpm scripts/slurm-submit.sh map1 3 smoke 1 spec 2>"$work/nobinary.log"; then
    say "a missing binary was not noticed"; exit 1
fi
grep -q "cargo build --release -p runner" "$work/nobinary.log"
say "ok"
