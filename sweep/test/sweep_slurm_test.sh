#!/usr/bin/env bash
# Tests hexapod-sweep --slurm through a real Slurm: a single-node cluster on localhost
# (slurmctld and slurmd from Debian's slurm-wlm, auth/none: a throwaway test cluster in this
# test's private network namespace, reachable from nothing else) runs a 4-point sweep's job
# array, and --collect gathers the same CSV, byte for byte, as the same sweep run locally.
# Skips (exit 77, with the reason) where Slurm cannot run: not root, no slurm-wlm, or daemons
# that do not come up.
set -euo pipefail
bin=${HEXAPOD_BIN:?}
skip() { echo "SKIP: $*"; exit 77; }
fail() { echo "FAIL: $*" >&2; exit 1; }

[ "$(id -u)" -eq 0 ] || skip "slurmd must run as root"
for tool in slurmctld slurmd sbatch sinfo scontrol; do
  command -v "$tool" >/dev/null || skip "$tool not found (Debian packages slurmctld slurmd slurm-client)"
done
work=$(mktemp -d)
chmod 755 "$work"
export SLURM_CONF="$work/slurm.conf"
cleanup() {
  [ -s "$work/jobid" ] && scancel "$(cut -d';' -f1 "$work/jobid")" 2>/dev/null || true
  scontrol shutdown >/dev/null 2>&1 || true
  for daemon in slurmd slurmctld; do
    # The daemon may remove its pid file between the test and the read (scontrol shutdown).
    if pid=$(cat "$work/$daemon.pid" 2>/dev/null) && [ -n "$pid" ]; then
      for _ in $(seq 1 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
      kill -KILL "$pid" 2>/dev/null || true
    fi
  done
  rm -rf "$work"
}
trap cleanup EXIT

# glibc resolves with AI_ADDRCONFIG, which finds no IPv4 address in a namespace that has only
# 127.0.0.1: Slurm then cannot resolve even "127.0.0.1". One more address on lo fixes that.
ip addr add 10.254.254.1/32 dev lo 2>/dev/null || skip "cannot add an address to lo (not in a private namespace?)"

mkdir -p "$work/state" "$work/spool"
cat >"$SLURM_CONF" <<CONF
ClusterName=hexapodtest
SlurmctldHost=localhost(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/none
CredType=cred/none
SlurmctldPort=16817
SlurmdPort=16818
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
slurmctld -f "$SLURM_CONF" -i || skip "slurmctld did not start: $(tail -3 "$work/slurmctld.log" 2>/dev/null)"
slurmd -f "$SLURM_CONF" -N localhost || skip "slurmd did not start: $(tail -3 "$work/slurmd.log" 2>/dev/null)"
for _ in $(seq 1 100); do
  [ "$(sinfo -h -o %t 2>/dev/null)" = "idle" ] && break
  sleep 0.2
done
[ "$(sinfo -h -o %t 2>/dev/null)" = "idle" ] ||
  skip "the node never became idle: $(sinfo 2>&1 | tail -2); $(tail -3 "$work/slurmctld.log")"

cat >"$work/walk.txt" <<'SCRIPT'
0.0 neutral
0.2 walk vx=0.06
2.2 neutral
2.6 end
SCRIPT
axes=(--axis gait.stride=0.02,0.04 --axis gait.foot_height=0.01,0.02)
"$bin/hexapod-sweep" --script "$work/walk.txt" "${axes[@]}" --slurm --slurm-max-running 2 \
  --out "$work/cluster" >/dev/null
grep -q '^#SBATCH --array=0-3%2$' "$work/cluster/sweep.sbatch" || fail "array line"
timeout 180 sbatch --wait --parsable "$work/cluster/sweep.sbatch" >"$work/jobid" ||
  fail "the job array failed: $(cat "$work"/cluster/logs/* 2>/dev/null | tail -5)"
[ "$(ls "$work/cluster/logs" | wc -l)" -eq 4 ] || fail "expected 4 task logs: $(ls "$work/cluster/logs")"
"$bin/hexapod-sweep" --collect "$work/cluster" >/dev/null || fail "--collect found points missing"

"$bin/hexapod-sweep" --script "$work/walk.txt" "${axes[@]}" --out "$work/local" >/dev/null 2>&1
cmp "$work/cluster/results.csv" "$work/local/results.csv" || fail "Slurm's CSV differs from the local one"
echo "sweep_slurm_test: 4 array tasks through slurmctld + slurmd on localhost; CSV identical"
