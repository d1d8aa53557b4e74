#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Scale-out on the real engine: installs Debian's munge, slurmctld, slurmd and slurm-client (as
# root; otherwise skips, exit 77), starts a single-node Slurm for this machine, submits
# scripts/sweep-slurm.sbatch as a 3-task array of a sweep with starts plus its merge job, and
# checks that the merged folder equals the unsharded sweep and that the job logs are under OUT
# (none in the submit directory). The daemons are stopped on exit.
set -u
bin=$1; src=$2
if [ "$(id -u)" -ne 0 ]; then echo "SKIP: installing and starting Slurm needs root"; exit 77; fi
if ! command -v sbatch >/dev/null || ! command -v slurmctld >/dev/null || ! command -v slurmd >/dev/null || ! command -v munged >/dev/null; then
  export DEBIAN_FRONTEND=noninteractive
  if ! { apt-get install -y -qq munge slurmctld slurmd slurm-client >/dev/null 2>&1 ||
         { apt-get update -qq && apt-get install -y -qq munge slurmctld slurmd slurm-client >/dev/null; }; }; then
    echo "SKIP: cannot install munge/slurm from the Debian archive"; exit 77
  fi
fi
tmp=$(mktemp -d /tmp/crawlsim-slurm.XXXXXX); chmod 755 "$tmp"
host=$(hostname -s)
cleanup() {
  [ -f "$tmp/slurmd.pid" ] && kill "$(cat "$tmp/slurmd.pid")" 2>/dev/null
  [ -f "$tmp/slurmctld.pid" ] && kill "$(cat "$tmp/slurmctld.pid")" 2>/dev/null
  [ -n "${munge_pid:-}" ] && kill "$munge_pid" 2>/dev/null
  sleep 1; rm -rf "$tmp"
}
trap cleanup EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }

# munge: a key of our own, the daemon as the munge user, its socket in $tmp.
mkdir -p "$tmp/munge" && chown munge: "$tmp/munge" && chmod 700 "$tmp/munge"
dd if=/dev/urandom of="$tmp/munge/munge.key" bs=1024 count=1 2>/dev/null
chown munge: "$tmp/munge/munge.key" && chmod 400 "$tmp/munge/munge.key"
sock=$tmp/munge/munge.socket
runuser -u munge -- /usr/sbin/munged --key-file="$tmp/munge/munge.key" --socket="$sock" \
  --pid-file="$tmp/munge/munged.pid" --log-file="$tmp/munge/munged.log" --seed-file="$tmp/munge/seed" --force ||
  { echo "FAIL: munged did not start"; exit 1; }
munge_pid=$(cat "$tmp/munge/munged.pid")

cpus=$(nproc)
mkdir -p "$tmp/etc" "$tmp/state" "$tmp/spool"
cat > "$tmp/etc/slurm.conf" <<CONF
ClusterName=crawlsim-test
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$sock
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
MpiDefault=none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
ReturnToService=2
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
SlurmctldPort=36817
SlurmdPort=36818
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$tmp/etc/slurm.conf
slurmctld -i || { echo "FAIL: slurmctld did not start"; cat "$tmp/slurmctld.log"; exit 1; }
slurmd || { echo "FAIL: slurmd did not start"; cat "$tmp/slurmd.log"; exit 1; }
for _ in $(seq 1 60); do sinfo -h -o %T 2>/dev/null | grep -q idle && break; sleep 1; done
sinfo -h -o %T | grep -q idle || { echo "FAIL: the node is not idle after 60 s: $(sinfo 2>&1)"; tail -20 "$tmp/slurmctld.log" "$tmp/slurmd.log"; exit 1; }

sweep_args="--motion crab --angles 0:90deg:45deg --speeds 0.2:0.8:0.3 --duration 3 --gait all --starts 3 --seed 5 --quiet"
# shellcheck disable=SC2086
"$bin" sweep $sweep_args --jobs 1 --out "$tmp/whole" || { echo "FAIL: the unsharded sweep"; exit 1; }
mkdir -p "$tmp/submit"
cd "$tmp/submit" || exit 1
export N=3 OUT=$tmp/out SWEEP_ARGS="$sweep_args" CRAWLSIM=$bin
jid=$(sbatch --parsable --array=1-$N --export=ALL "$src/scripts/sweep-slurm.sbatch") || { echo "FAIL: sbatch of the array"; exit 1; }
mid=$(sbatch --parsable --dependency=afterok:"$jid" --export=ALL,MODE=merge "$src/scripts/sweep-slurm.sbatch") ||
  { echo "FAIL: sbatch of the merge"; exit 1; }
for _ in $(seq 1 300); do [ -z "$(squeue -h -j "$jid,$mid" 2>/dev/null)" ] && break; sleep 1; done
[ -z "$(squeue -h -j "$jid,$mid" 2>/dev/null)" ] || fail "jobs still queued or running after 300 s: $(squeue)"
for f in runs.csv max_velocity.csv success_rate.csv starts.csv sweep.json sweep-spec.json; do
  cmp -s "$tmp/whole/$f" "$OUT/$f" || fail "merged $f differs from the unsharded sweep's"
done
logs=$(find "$OUT/logs" -name '*.log' 2>/dev/null | wc -l)
[ "$logs" -eq 4 ] || fail "expected 4 job logs (3 shards + merge) under OUT/logs, found $logs"
[ -z "$(ls -A "$tmp/submit")" ] || fail "job output landed in the submit directory: $(ls -A "$tmp/submit")"
[ $fails -eq 0 ] && echo "slurm: 3-task array + merge equal the unsharded sweep; logs under OUT/logs"
exit $((fails > 0))
