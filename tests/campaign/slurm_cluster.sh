#!/usr/bin/env bash
# A real single-node Slurm cluster on localhost (munged + slurmctld + slurmd from Debian, own
# slurm.conf, private ports, all state in SCRATCH) runs a 4-shard job array and the dependent
# merge (scripts/campaign/slurm/submit.sh); the merged tables must equal the unsharded run.
#   slurm_cluster.sh MORPHPLAN BENCH SCRATCH
# Exit 77 (ctest SKIP_RETURN_CODE) with the reason when the cluster cannot be brought up here.
set -euo pipefail
cli=$1 bench=$2 scratch=$3
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
. "$here/bench_args.sh"
skip() { echo "SKIP: $*" >&2; exit 77; }
for c in munged slurmctld slurmd sbatch sinfo; do
  command -v "$c" >/dev/null || [ -x "/usr/sbin/$c" ] || skip "$c not installed (Debian's slurm-wlm and munge)"
done
export PATH=$PATH:/usr/sbin
[ "$(id -u)" = 0 ] || skip "slurmd must run as root to launch jobs (this test runs as $(id -un))"
rm -rf "$scratch" && mkdir -p "$scratch"/{state,spool,log,munge}
scratch=$(cd "$scratch" && pwd)
chmod 700 "$scratch/munge"
pids=()
# Stopped in reverse order (slurmd, slurmctld, munged), each by its own process id; a daemon
# that ignores SIGTERM for 10 s gets SIGKILL, so the test never hangs on its way out.
cleanup() {
  local k p
  # Jobs first, while munge and slurmctld still answer, so no step daemon is left waiting.
  if [ -n "${SLURM_CONF:-}" ]; then
    scancel --full --quiet --partition campaign 2>/dev/null || true
    for _ in $(seq 50); do [ -z "$(squeue -h 2>/dev/null)" ] && break; sleep 0.2; done
  fi
  for ((k = ${#pids[@]} - 1; k >= 0; k--)); do
    p=${pids[k]}
    kill "$p" 2>/dev/null || continue
    for _ in $(seq 100); do kill -0 "$p" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$p" 2>/dev/null || true
    wait "$p" 2>/dev/null || true
  done
  # A step daemon (slurmstepd, detached from slurmd) still holding our spool folder: by its id.
  for p in $(fuser "$scratch"/spool/* 2>/dev/null || true); do kill -9 "$p" 2>/dev/null || true; done
}
trap cleanup EXIT

# munge with its own key and socket, so the machine's munge (if any) is left alone.
head -c 1024 /dev/urandom >"$scratch/munge/munge.key"
chmod 400 "$scratch/munge/munge.key"
munged --foreground --force --key-file "$scratch/munge/munge.key" --socket "$scratch/munge/munge.sock" \
  --pid-file "$scratch/munge/munged.pid" --log-file "$scratch/log/munged.log" \
  --seed-file "$scratch/munge/munge.seed" >"$scratch/log/munged.out" 2>&1 &
pids+=($!)
for _ in $(seq 50); do [ -S "$scratch/munge/munge.sock" ] && break; sleep 0.1; done
[ -S "$scratch/munge/munge.sock" ] || skip "munged did not start: $(tail -n 3 "$scratch/log/munged.out" "$scratch/log/munged.log" 2>/dev/null | tr '\n' ' ')"

node=$(hostname -s)
cpus=$(nproc)
mem=$(awk '/MemTotal/ {print int($2 / 1024 / 2)}' /proc/meminfo)
base=$((20000 + ($$ % 2000) * 4))
cat >"$scratch/slurm.conf" <<CONF
ClusterName=morphplan-test
SlurmctldHost=$node
SlurmUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$scratch/munge/munge.sock
SlurmctldPort=$base
SlurmdPort=$((base + 1))
StateSaveLocation=$scratch/state
SlurmdSpoolDir=$scratch/spool
SlurmctldPidFile=$scratch/slurmctld.pid
SlurmdPidFile=$scratch/slurmd.pid
SlurmctldLogFile=$scratch/log/slurmctld.log
SlurmdLogFile=$scratch/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
ReturnToService=2
SchedulerType=sched/backfill
SlurmctldTimeout=30
SlurmdTimeout=30
InactiveLimit=0
MinJobAge=300
KillWait=5
Waittime=0
NodeName=$node CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=campaign Nodes=$node Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$scratch/slurm.conf
slurmctld -D -c -f "$SLURM_CONF" >"$scratch/log/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" -N "$node" >"$scratch/log/slurmd.out" 2>&1 &
pids+=($!)
state=""
for _ in $(seq 100); do
  state=$(sinfo -h -N -o '%t' 2>/dev/null || true)
  [ "$state" = idle ] && break
  sleep 0.2
done
[ "$state" = idle ] || skip "node not idle after 20 s (state '$state'): $(tail -n 2 "$scratch"/log/slurm*.log 2>/dev/null | tr '\n' ' ')"
srun -n1 true || skip "srun -n1 true failed: $(tail -n 2 "$scratch/log/slurmd.log" | tr '\n' ' ')"

mapfile -t args < <(bench_args "$bench")
"$cli" bench "$bench" "${args[@]}" --out "$scratch/whole" >/dev/null 2>"$scratch/whole.err"
# From here on a failure is a failure, not a skip: the cluster is up.
timeout 300 bash "$repo/scripts/campaign/slurm/submit.sh" --shards 4 --out "$scratch/campaign" --morphplan "$cli" \
  --wait -- "$bench" "${args[@]}" || {
  echo "error: the Slurm campaign failed" >&2
  tail -n 5 "$scratch"/campaign/*.stderr "$scratch"/campaign/shard-*/bench.stderr "$scratch/log/slurmctld.log" >&2 || true
  exit 1
}
for i in 1 2 3 4; do
  grep -q "^shard: $i/4" "$scratch/campaign/shard-$i/shard.yaml" || { echo "error: shard $i/4 missing" >&2; exit 1; }
done
/usr/bin/python3 "$here/compare_tables.py" "$scratch/whole" "$scratch/campaign/merged"
