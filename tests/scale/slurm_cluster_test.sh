#!/usr/bin/env bash
# A one-node Slurm cluster on localhost (munged, slurmctld, slurmd; everything in a scratch
# folder, on ports of its own): the script `rtplan experiment --emit slurm` writes is submitted
# with its submit.sh, the job array and the dependent merge job run, and the merged records
# equal a single unsharded run's. Needs root and Debian's slurm-wlm and munge; otherwise it
# exits 77, which ctest reports as skipped (docs/cluster.md).
# usage: slurm_cluster_test.sh RTPLAN CANONICAL_TRIALS SUITE
if [[ $(id -u) -ne 0 ]]; then
  echo "SKIPPED: not root (the test starts munged, slurmctld and slurmd)"
  exit 77
fi
for program in munged mungekey slurmctld slurmd sbatch squeue sinfo scontrol; do
  if ! command -v "$program" >/dev/null; then
    echo "SKIPPED: $program not found (apt-get install slurm-wlm munge)"
    exit 77
  fi
done
source "$(dirname "$0")/common.sh"
pids=()
cleanup() {
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do wait "$pid" 2>/dev/null || true; done
  rm -rf "$tmp"
}
trap cleanup EXIT
show_logs() {
  for log in "$tmp"/slurm/*.log "$tmp"/munge/munged.log; do
    [[ -f $log ]] && { echo "--- $log"; tail -n 20 "$log"; } >&2
  done
}
die() {
  show_logs
  fail "$@"
}
# wait_until SECONDS COMMAND...: polls COMMAND every half second.
wait_until() {
  local deadline=$((SECONDS + $1))
  shift
  until "$@" >/dev/null 2>&1; do
    ((SECONDS < deadline)) || return 1
    sleep 0.5
  done
}

free_port() {
  python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'
}

# munge: a key and a socket of our own.
mkdir -p "$tmp/munge" "$tmp/slurm/state" "$tmp/slurm/spool"
chmod 700 "$tmp/munge"
mungekey --create --keyfile="$tmp/munge/munge.key" >/dev/null 2>&1 ||
  die "mungekey could not create a key"
munge_socket="$tmp/munge/munge.socket"
munged --foreground --force --socket="$munge_socket" --key-file="$tmp/munge/munge.key" \
  --pid-file="$tmp/munge/munged.pid" --log-file="$tmp/munge/munged.log" \
  --seed-file="$tmp/munge/munged.seed" 2>"$tmp/munge/stderr.log" &
pids+=($!)
wait_until 10 test -S "$munge_socket" || die "munged did not start"

host=$(hostname -s)
cpus=$(nproc)
export SLURM_CONF="$tmp/slurm/slurm.conf"
cat >"$SLURM_CONF" <<CONF
ClusterName=rtplantest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$(free_port)
SlurmdPort=$(free_port)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$munge_socket
CredType=cred/munge
StateSaveLocation=$tmp/slurm/state
SlurmdSpoolDir=$tmp/slurm/spool
SlurmctldPidFile=$tmp/slurm/slurmctld.pid
SlurmdPidFile=$tmp/slurm/slurmd.pid
SlurmctldLogFile=$tmp/slurm/slurmctld.log
SlurmdLogFile=$tmp/slurm/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SlurmdParameters=config_overrides
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=rtplan Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
slurmctld -D -i -f "$SLURM_CONF" >"$tmp/slurm/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" >"$tmp/slurm/slurmd.out" 2>&1 &
pids+=($!)
node_idle() { [[ $(sinfo -h -N -o '%T' 2>/dev/null) == idle* ]]; }
wait_until 60 node_idle || die "the node did not become idle: $(sinfo -N 2>&1)"

run_single
"$rtplan" experiment "$suite" --emit slurm --out "$tmp/sweep" --shards 4 >/dev/null
bash "$tmp/sweep/submit.sh" >"$tmp/submit.txt" || die "submit.sh failed: $(cat "$tmp/submit.txt")"
read -r array merge < <(sed -n 's/^submitted job array \([0-9]*\) .* merge job \([0-9]*\)$/\1 \2/p' \
  "$tmp/submit.txt")
[[ -n ${merge:-} ]] || die "unexpected submit.sh output: $(cat "$tmp/submit.txt")"
jobs_gone() { [[ -z $(squeue -h -j "$array,$merge" 2>/dev/null) ]]; }
wait_until 300 jobs_gone || die "the jobs did not finish in 300 s: $(squeue 2>&1)"
state=$(scontrol show job "$merge" 2>/dev/null | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p')
[[ $state == COMPLETED ]] || die "the merge job ended $state; logs: $(cat "$tmp"/sweep/logs/* 2>&1)"
for ((k = 0; k < 4; k++)); do
  [[ -s $tmp/sweep/shard-$k/trials.jsonl ]] || die "array task $k left no trials"
done
same_as_single "$tmp/sweep/merged"
echo "PASS: a one-node Slurm ran the emitted job array and merge; equal to the unsharded run"
