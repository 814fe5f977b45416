#!/usr/bin/env bash
# Slurm sweep end to end (benchmarks/slurm): starts munged, slurmctld and slurmd on localhost
# with a config in a temp dir, submits a small sweep as an array job + dependent merge job, and
# checks that the merged database equals a single-process `wmrnav bench` of the same config
# (same experiments, planners, runs and solved counts). Stops every daemon it started.
# Usage: slurm_sweep.sh CLI CONFIG WORKDIR SHARDS. Exit 77 (ctest: skipped) when not root.
set -euo pipefail
cli=$(readlink -f "$1")
config=$(readlink -f "$2")
work=$3
shards=$4
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
if [[ $(id -u) -ne 0 ]]; then
  echo "SKIP: the Slurm test starts slurmctld/slurmd/munged itself and needs root"
  exit 77
fi
for b in munged slurmctld slurmd sbatch squeue sinfo scontrol; do
  command -v "$b" >/dev/null || PATH=$PATH:/usr/sbin
  command -v "$b" >/dev/null ||
    { echo "FAIL: $b not installed (tools/install-deps.sh installs slurm-wlm and munge)"; exit 1; }
done
rm -rf "$work"
mkdir -p "$work"/{state,spool,log,munge,out}
work=$(readlink -f "$work")
tmp=$work
pids=()  # daemons run in the foreground as our children: killed by PID and reaped here
cleanup() {
  set +e
  [[ -n "${SLURM_CONF:-}" ]] && scancel --quiet --user=root 2>/dev/null
  for ((i = ${#pids[@]} - 1; i >= 0; i--)); do
    kill "${pids[i]}" 2>/dev/null
    wait "${pids[i]}" 2>/dev/null
  done
}
trap cleanup EXIT

# munge with its own key and socket (never the system's daemon).
dd if=/dev/urandom of="$tmp/munge/munge.key" bs=1024 count=1 status=none
chmod 700 "$tmp/munge"
chmod 400 "$tmp/munge/munge.key"
sock=$tmp/munge/munge.socket
munged --foreground --force --key-file="$tmp/munge/munge.key" --socket="$sock" \
  --pid-file="$tmp/munge/munged.pid" --log-file="$tmp/munge/munged.log" \
  --seed-file="$tmp/munge/munged.seed" &
pids+=($!)
for _ in $(seq 50); do [[ -S "$sock" ]] && break; sleep 0.1; done

# Ports from the test's PID so parallel checkouts do not collide.
port=$((20000 + ($$ % 20000)))
host=$(hostname -s)
cpus=$(nproc)
cat > "$tmp/slurm.conf" <<CONF
ClusterName=wmrnavtest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$sock
CredType=cred/munge
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/log/slurmctld.log
SlurmdLogFile=$tmp/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
SlurmdTimeout=30
# Start dependent jobs right away, not at the next periodic scheduling pass.
SchedulerParameters=sched_min_interval=0
MessageTimeout=10
InactiveLimit=0
MinJobAge=300
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$tmp/slurm.conf
slurmctld -D -f "$SLURM_CONF" &
pids+=($!)
slurmd -D -f "$SLURM_CONF" &
pids+=($!)
for i in $(seq 100); do
  state=$(sinfo -h -N -o %T 2>/dev/null | head -1 || true)
  [[ "$state" == idle* ]] && break
  sleep 0.2
done
if [[ "$state" != idle* ]]; then
  echo "FAIL: the node did not come up (state '$state')"
  tail -20 "$tmp/log/slurmctld.log" "$tmp/log/slurmd.log"
  exit 1
fi
echo "slurm up: node $host idle, $cpus CPUs (config $SLURM_CONF)"

# The sweep, as a user would submit it.
export WMRNAV_BIN=$cli
t0=$(date +%s)
"$root/benchmarks/slurm/submit.sh" "$config" "$tmp/out" "$shards" --partition=test
for i in $(seq 600); do
  [[ -z "$(squeue -h -o %i)" ]] && break
  sleep 0.5
done
echo "slurm jobs finished in $(($(date +%s) - t0)) s"
if [[ -n "$(squeue -h -o %i)" ]]; then
  echo "FAIL: jobs still queued after 300 s"; squeue; exit 1
fi
for f in "$tmp"/out/*.out; do echo "== $f"; cat "$f"; done
[[ -f "$tmp/out/benchmark.db" && -f "$tmp/out/report/index.html" ]] ||
  { echo "FAIL: the merge job wrote no database or report"; exit 1; }

# The same config in one process.
"$cli" bench "$config" --out "$tmp/single" --quiet >/dev/null
/usr/bin/python3 /usr/bin/ompl_benchmark_statistics -d "$tmp/single.db" "$tmp"/single/*.log >/dev/null
/usr/bin/python3 - "$tmp/out/benchmark.db" "$tmp/single.db" "$shards" <<'PY'
import sqlite3, sys
def totals(db):
    con = sqlite3.connect(db)
    rows = con.execute("SELECT e.name, p.name, COUNT(*), SUM(r.solved) FROM runs r "
                       "JOIN experiments e ON r.experimentid = e.id "
                       "JOIN plannerConfigs p ON r.plannerid = p.id GROUP BY e.name, p.name")
    return {(e, p): (n, s) for e, p, n, s in rows}
merged, single = totals(sys.argv[1]), totals(sys.argv[2])
print("merged:", sorted(merged.items()))
print("single:", sorted(single.items()))
shard_logs = sqlite3.connect(sys.argv[1]).execute("SELECT COUNT(*) FROM experiments").fetchone()[0]
assert merged == single, "merged database differs from the single-process run"
assert shard_logs >= int(sys.argv[3]), "fewer experiments than shards: did every task run?"
print("OK: %d (experiment, planner) pairs, %d runs, %d solved, from %d shard logs"
      % (len(merged), sum(n for n, _ in merged.values()), sum(s for _, s in merged.values()),
         shard_logs))
PY
