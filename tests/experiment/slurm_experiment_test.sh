#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Sharding on a real single-node Slurm: starts munged, slurmctld and slurmd on localhost with a
# generated slurm.conf (proctrack/linuxproc, task/none, select/cons_tres, state in a temp dir), submits
# the array job script for a tiny experiment with sbatch --wait, merges the shards, and checks the
# merged summary equals a local run's, seed for seed. Installs nothing: needs Debian's slurm-wlm and
# munge (FC_BOOTSTRAP_EXTRA=slurm toolchain/bootstrap) and root; otherwise skipped (exit 77).
# Usage: slurm_experiment_test.sh <fwsim> <experiment.sbatch> <work dir>
set -euo pipefail
fwsim=$(realpath "$1")
script=$(realpath "$2")
work=$3
skip() { echo "SKIP: $*"; exit 77; }
fail() { echo "FAIL: $*" >&2; exit 1; }
[ "$(id -u)" -eq 0 ] || skip "needs root to start munged, slurmctld and slurmd"
for p in munged slurmctld slurmd sbatch sinfo scontrol; do
  command -v "$p" >/dev/null 2>&1 || skip "$p not found (Debian slurm-wlm and munge: FC_BOOTSTRAP_EXTRA=slurm toolchain/bootstrap)"
done

rm -rf "$work"
mkdir -p "$work"
T=$(mktemp -d "$(realpath "$work")/slurm.XXXX")
chmod 700 "$T"
mkdir -p "$T/state" "$T/spool" "$T/munge" "$T/out"
chmod 700 "$T/munge"
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  for p in "${pids[@]}"; do
    for _ in $(seq 1 50); do kill -0 "$p" 2>/dev/null || break; sleep 0.1; done
    kill -KILL "$p" 2>/dev/null || true
  done
}
trap cleanup EXIT

# munge: a fresh key and socket in the temp dir.
dd if=/dev/urandom of="$T/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$T/munge/munge.key"
munged --foreground --force --key-file="$T/munge/munge.key" --socket="$T/munge/munge.sock" \
  --pid-file="$T/munge/munged.pid" --log-file="$T/munge/munged.log" --seed-file="$T/munge/munge.seed" &
pids+=($!)
for _ in $(seq 1 100); do [ -S "$T/munge/munge.sock" ] && break; sleep 0.1; done
[ -S "$T/munge/munge.sock" ] || fail "munged did not start: $(cat "$T/munge/munged.log" 2>/dev/null)"

host=$(hostname -s)
cpus=$(nproc)
port=$((16817 + RANDOM % 1000))
export SLURM_CONF="$T/slurm.conf"
cat > "$SLURM_CONF" <<CONF
ClusterName=fwsimtest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1000))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$T/munge/munge.sock
CredType=cred/munge
StateSaveLocation=$T/state
SlurmdSpoolDir=$T/spool
SlurmctldPidFile=$T/slurmctld.pid
SlurmdPidFile=$T/slurmd.pid
SlurmctldLogFile=$T/slurmctld.log
SlurmdLogFile=$T/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
SlurmctldTimeout=30
SlurmdTimeout=30
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
slurmctld -D -c -f "$SLURM_CONF" > "$T/slurmctld.stdout" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" -N "$host" > "$T/slurmd.stdout" 2>&1 &
pids+=($!)
ready=0
for _ in $(seq 1 120); do
  if sinfo -h -N -o "%T" 2>/dev/null | grep -qE "^idle"; then ready=1; break; fi
  sleep 0.5
done
if [ "$ready" -ne 1 ]; then
  tail -20 "$T/slurmctld.log" "$T/slurmd.log" "$T/slurmctld.stdout" "$T/slurmd.stdout" >&2 || true
  fail "the Slurm node did not come up idle within 60 s"
fi
echo "slurm up: node $host, $cpus cpus, port $port"

# The tiny experiment, 3 shards over Slurm, with the options given to every array task.
args=(--quick --no-report)
export FWSIM="$fwsim" FWSIM_OUT="$T/out"
timeout 600 sbatch --wait --array=0-2 --cpus-per-task=1 --output="$T/out/slurm-%A_%a.out" "$script" "${args[@]}" \
  || { cat "$T"/out/slurm-*.out >&2 || true; fail "the array job failed"; }
for k in 0 1 2; do [ -s "$T/out/shard-$k/experiment.json" ] || fail "shard $k wrote nothing"; done
"$fwsim" merge --output "$T/merged" --no-report "$T"/out/shard-* > "$T/merge.txt"
"$fwsim" experiment "${args[@]}" --output "$T/local" --no-progress > "$T/local.txt"

cmp "$T/merged/summary.json" "$T/local/summary.json" || fail "merged summary.json differs from the local run's"
cmp "$T/merged/summary.csv" "$T/local/summary.csv" || fail "merged summary.csv differs from the local run's"
n=0
for f in "$T"/local/flights/*.json; do
  cmp "$f" "$T/merged/flights/$(basename "$f")" || fail "flight $(basename "$f") differs between Slurm and local"
  n=$((n + 1))
done
[ "$n" -eq 6 ] || fail "expected 6 flights, found $n"
cat "$T/merge.txt"
echo "slurm: 3 array tasks merged; summary and all $n flights equal the local run's, seed for seed"
