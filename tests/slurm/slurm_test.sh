#!/usr/bin/env bash
# deploy/slurm/crashsweep-workers.sbatch on a single-node Slurm of Debian's slurm-wlm: munged,
# slurmctld and slurmd of this test's own (its own configuration, key, sockets and spool in the
# output folder), all in a network namespace of the test's own with nothing but loopback. A
# coordinator runs there too; the batch script starts the worker on the node; a job runs to the
# end with every case run by that worker; scancel stops it. Needs root (CI has it); fails, never
# skips, without Slurm or root.
#   slurm_test.sh BIN_DIR SOURCE_DIR OUT_DIR DOMAIN
set -euo pipefail
bin=$1
source_dir=$2
out=$3
domain=$4
test_name=slurm
source "$(dirname "$0")/../support/shell_checks.sh"

require_root "to run slurmd and a network namespace"
require_tools munged:slurm-wlm slurmctld:slurm-wlm slurmd:slurm-wlm sbatch:slurm-wlm \
  squeue:slurm-wlm scancel:slurm-wlm unshare:util-linux sqlite3
rm -rf "$out"
mkdir -p "$out/state" "$out/spool" "$out/munge"
out=$(cd "$out" && pwd)
node=$(hostname -s)

export OUT=$out BIN=$bin SOURCE_DIR=$source_dir DOMAIN=$domain NODE=$node
# a network of its own: only this namespace's loopback is reachable, the daemons' ports free
unshare -n bash -euo pipefail -c '
  fail() { echo "slurm: $*" >&2; exit 1; }
  ip link set lo up
  # an address that is not loopback, or getaddrinfo(AI_ADDRCONFIG) finds none and the daemons
  # cannot bind: a TEST-NET-1 address on a veth pair whose both ends are in here (it leads
  # nowhere else)
  ip link add crashsweep0 type veth peer name crashsweep1
  ip addr add 192.0.2.250/24 dev crashsweep0
  ip link set crashsweep0 up
  ip link set crashsweep1 up
  pids=()
  cleanup() {
    timeout 5 scancel --full "$(cat "$OUT/job_id" 2> /dev/null)" 2> /dev/null || true
    for pid in "${pids[@]}"; do kill "$pid" 2> /dev/null || true; done
    sleep 1
    for pid in "${pids[@]}"; do kill -9 "$pid" 2> /dev/null || true; done
    for pid in "${pids[@]}"; do wait "$pid" 2> /dev/null || true; done
  }
  trap cleanup EXIT

  # munge with a key of its own
  head -c 1024 /dev/urandom > "$OUT/munge/munge.key"
  chmod 400 "$OUT/munge/munge.key"
  munged --foreground --force --key-file="$OUT/munge/munge.key" --socket="$OUT/munge/socket" \
    --pid-file="$OUT/munge/pid" --log-file="$OUT/munge/log" --seed-file="$OUT/munge/seed" &
  pids+=($!)
  for _ in $(seq 50); do [ -S "$OUT/munge/socket" ] && break; sleep 0.1; done
  [ -S "$OUT/munge/socket" ] || fail "munged did not start: $(cat "$OUT/munge/log" 2> /dev/null)"

  cat > "$OUT/slurm.conf" <<CONF
ClusterName=crashsweep-test
SlurmctldHost=$NODE(127.0.0.1)
SlurmctldPort=6817
SlurmdPort=6818
AuthType=auth/munge
AuthInfo=socket=$OUT/munge/socket
CredType=cred/munge
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$OUT/state
SlurmdSpoolDir=$OUT/spool
SlurmctldPidFile=$OUT/slurmctld.pid
SlurmdPidFile=$OUT/slurmd.pid
SlurmctldLogFile=$OUT/slurmctld.log
SlurmdLogFile=$OUT/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SwitchType=switch/none
MpiDefault=none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
NodeName=$NODE NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
  export SLURM_CONF=$OUT/slurm.conf
  slurmctld -D -i -f "$SLURM_CONF" > "$OUT/slurmctld.out" 2>&1 &
  pids+=($!)
  slurmd -D -N "$NODE" -f "$SLURM_CONF" > "$OUT/slurmd.out" 2>&1 &
  pids+=($!)
  for _ in $(seq 100); do
    timeout 5 sinfo -h -o %T 2> /dev/null | grep -q idle && break
    sleep 0.2
  done
  timeout 5 sinfo -h -o %T | grep -q idle || { cat "$OUT"/slurm*.log "$OUT"/*.out >&2; fail "the node never came up idle"; }

  # the pool: a coordinator here, the worker through the batch script, unicast to 127.0.0.1
  export CYCLONEDDS_URI="file://$SOURCE_DIR/deploy/cyclonedds/unicast.xml" CRASHSWEEP_PEER=127.0.0.1
  export CRASHSWEEP_DOMAIN=$DOMAIN
  "$BIN/crashsweep-coordinator" --store "$OUT/store.db" > "$OUT/coordinator.log" 2>&1 &
  pids+=($!)
  cd "$OUT"
  CRASHSWEEP_BIN_DIR=$BIN timeout 20 sbatch --parsable --nodes=1 \
    "$SOURCE_DIR/deploy/slurm/crashsweep-workers.sbatch" 127.0.0.1 > "$OUT/job_id"
  job=$(cat "$OUT/job_id")
  echo "batch job $job submitted"
  cat > "$OUT/slurm-job.toml" <<TOML
name = "slurm"
scenario = "head-drop"
[sweep]
impact_speed_mps = [2.0, 2.5, 3.0, 3.5, 4.0, 4.5]
TOML
  "$BIN/crashsweep" submit "$OUT/slurm-job.toml" --wait --timeout-s 60 > "$OUT/submit.out" 2> "$OUT/submit.err" ||
    { cat "$OUT/submit.err" "$OUT/coordinator.log" "$OUT"/crashsweep-workers-*.log >&2; fail "the job did not finish"; }
  state=$(timeout 10 squeue -h -j "$job" -o %T)
  echo "batch job $job: $state"
  [ "$state" = RUNNING ] || fail "the batch job is $state, not RUNNING"
  workers=$(sqlite3 -readonly "$OUT/store.db" "SELECT group_concat(DISTINCT worker) FROM results")
  results=$(sqlite3 -readonly "$OUT/store.db" "SELECT count(*) FROM results WHERE status = '"'"'ok'"'"'")
  echo "results: $results ok, run by $workers"
  [ "$results" -eq 6 ] || fail "expected 6 ok results, got $results"
  [ "$workers" = "slurm-$job-$NODE" ] || fail "the cases were run by $workers, not the batch job'"'"'s worker"
  scancel "$job"
  for _ in $(seq 100); do [ -z "$(timeout 5 squeue -h -j "$job" 2> /dev/null)" ] && break; sleep 0.2; done
  [ -z "$(timeout 5 squeue -h -j "$job" 2> /dev/null)" ] || fail "the batch job did not end on scancel"
  grep -q "stopping after 6 case" "$OUT"/crashsweep-workers-"$job".log ||
    { cat "$OUT"/crashsweep-workers-"$job".log >&2; fail "the worker did not stop cleanly on scancel"; }
  echo "slurm: ok"
'
