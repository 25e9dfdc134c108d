#!/usr/bin/env bash
# A real scheduler (issue 19): install and start a single-node SLURM on this machine (Debian's
# slurmctld, slurmd and munge; as root, loopback only), submit cluster/slurm.sbatch on a small
# configuration with --ntasks=2, cancel it (scancel) mid-run, submit it again, and check that the
# resumed run equals local mode (stats.jsonl, best.ctl, checkpoint.bin byte for byte).
# Not a CI test (a few minutes); its output is quoted in cluster/README.md. The daemons it
# started are stopped at the end (by their pid files); the packages stay installed.
#
#   scripts/slurm_local.sh
#
# Knobs: OUT (folder for the runs, the logs and the SLURM state; default target/slurm-local),
# GENS, POP, WALK (the configuration's size).
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$(pwd)
OUT=${OUT:-$ROOT/target/slurm-local}
GENS=${GENS:-12}
POP=${POP:-16}
WALK=${WALK:-1.0}

if [ "$(id -u)" != 0 ]; then
  echo "needs root (it installs packages and runs the SLURM daemons)" >&2
  exit 1
fi
if ! command -v slurmctld >/dev/null || ! command -v munged >/dev/null; then
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
    slurmctld slurmd slurm-client munge >/dev/null
fi

export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMPI_MCA_rmaps_base_oversubscribe=1
export OMPI_MCA_btl=self,vader OMPI_MCA_oob_tcp_if_include=lo OMPI_MCA_btl_tcp_if_include=lo
export EVOBIPED_LOG=warn
nice -n 5 cargo build --release -p evobiped --features mpi --quiet

rm -rf "$OUT"
mkdir -p "$OUT"/{state,spool,log}
STATE=$OUT/state

# munge: the key Debian's package made, a socket and pid file of our own.
mkdir -p "$STATE/munge"
chown munge: "$STATE/munge" 2>/dev/null || true
MUNGE_SOCKET=$STATE/munge/munge.socket
munged --force --socket="$MUNGE_SOCKET" --pid-file="$STATE/munge/munged.pid" \
  --log-file="$OUT/log/munged.log" --seed-file="$STATE/munge/munge.seed"

# SLURM: one node, localhost, 2 CPUs; every daemon bound to 127.0.0.1 (NoInAddrAny).
CPUS=$(nproc)
cat >"$STATE/slurm.conf" <<EOF
ClusterName=evobiped-local
SlurmctldHost=localhost(127.0.0.1)
CommunicationParameters=NoInAddrAny
AuthType=auth/munge
AuthInfo=socket=$MUNGE_SOCKET
CredType=cred/munge
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$STATE/slurmctld
SlurmdSpoolDir=$STATE/slurmd
SlurmctldPidFile=$STATE/slurmctld.pid
SlurmdPidFile=$STATE/slurmd.pid
SlurmctldLogFile=$OUT/log/slurmctld.log
SlurmdLogFile=$OUT/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
SchedulerType=sched/builtin
KillWait=5
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$CPUS State=UNKNOWN
PartitionName=local Nodes=localhost Default=YES MaxTime=INFINITE State=UP OverSubscribe=NO
EOF
export SLURM_CONF=$STATE/slurm.conf
mkdir -p "$STATE/slurmctld" "$STATE/slurmd"

stop() {
  for p in slurmd slurmctld; do
    [ -f "$STATE/$p.pid" ] && kill "$(cat "$STATE/$p.pid")" 2>/dev/null || true
  done
  [ -f "$STATE/munge/munged.pid" ] && kill "$(cat "$STATE/munge/munged.pid")" 2>/dev/null || true
}
trap stop EXIT

slurmctld -i
slurmd -N localhost
for _ in $(seq 1 60); do
  sinfo -h -o %t 2>/dev/null | grep -q idle && break
  sleep 1
done
echo "SLURM $(sinfo -V | cut -d' ' -f2): $(sinfo -h -o '%P %D node(s) %c CPUs %t')"

# The small configuration: smoke.toml, larger so that a run lasts long enough to cancel.
CONFIG=$OUT/small.toml
sed -e "s/^population_size = .*/population_size = $POP/" -e "s/^generations = .*/generations = $GENS/" \
  -e "s/^seconds = .*/seconds = $WALK/" configs/smoke.toml >"$CONFIG"
RUN=$OUT/run

echo "local:   evobiped evolve --config $CONFIG"
nice -n 5 target/release/evobiped evolve --config "$CONFIG" --out "$OUT/local" >/dev/null
total=$(wc -l <"$OUT/local/stats.jsonl")

submit() {
  (cd "$OUT" && RUN=$RUN CONFIG=$CONFIG BIN=$ROOT/target/release \
    sbatch --parsable --ntasks=2 --time=30:00 --output="$OUT/job-%j.log" \
    --chdir="$OUT" "$ROOT/cluster/slurm.sbatch")
}
state_of() { scontrol show job "$1" 2>/dev/null | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p'; }
lines() { [ -f "$RUN/stats.jsonl" ] && wc -l <"$RUN/stats.jsonl" || echo 0; }

job=$(submit)
echo "sbatch:  job $job (--ntasks=2), $total generations to run"
for _ in $(seq 1 600); do
  [ "$(lines)" -ge 3 ] && break
  sleep 0.2
done
scancel "$job"
at_cancel=$(lines)
for _ in $(seq 1 120); do
  s=$(state_of "$job")
  case "$s" in PENDING | RUNNING | COMPLETING | "") sleep 0.5 ;; *) break ;; esac
done
sleep 1
echo "scancel: job $job $(state_of "$job") after $at_cancel of $total generations saved; on disk now $(lines)"
[ "$at_cancel" -lt "$total" ] || { echo "FAILED: the job finished before it was cancelled"; exit 1; }

job2=$(submit)
echo "sbatch:  job $job2 again"
for _ in $(seq 1 1200); do
  s=$(state_of "$job2")
  case "$s" in COMPLETED | FAILED | CANCELLED | TIMEOUT | NODE_FAIL) break ;; esac
  sleep 0.5
done
echo "job $job2: $(state_of "$job2")"
grep -h "job " "$OUT"/job-*.log | sed 's/^/  log: /'

fail=0
for f in stats.jsonl best.ctl checkpoint.bin config.toml; do
  if cmp -s "$OUT/local/$f" "$RUN/$f"; then
    echo "same     $f ($(wc -c <"$RUN/$f") bytes)"
  else
    echo "DIFFERENT $f"
    fail=1
  fi
done
if [ $fail = 0 ]; then
  echo "OK: submitted, cancelled, resubmitted: the resumed SLURM run equals local mode"
else
  echo "FAILED"
  exit 1
fi
