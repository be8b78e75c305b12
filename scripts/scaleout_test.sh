#!/usr/bin/env bash
# The scale-out test of the README ("Running sweeps on a cluster"), called by scripts/test.sh
# after the unsharded shipped batch:
#   ./scripts/scaleout_test.sh UNSHARDED_DIR          # e.g. build/ci-run
# runs the shipped batch (scenarios/) in N shards, -j 1 each (N = LC3SIM_SCALEOUT_SHARDS,
# default 4), twice:
#  1. through GNU parallel, on this machine;
#  2. as a Slurm job array (scripts/shard.sbatch) on a one-node Slurm cluster that it starts
#     on localhost and stops again: munged with a key of its own, slurmctld and slurmd, all
#     as the current user, with configuration, state, sockets and logs in a temporary folder.
# Each time it merges the shards and requires the merged summary.csv to equal the unsharded
# one byte for byte and `lc3sim check` against results/baseline.json to pass.
# It installs GNU parallel, munge and Slurm through scripts/setup.sh; where they cannot be
# installed it prints "skipped: ..." and exits 0 (in CI, CI=true, that is a failure).
# A daemon that does not come up is a failure: its log is printed.
set -euo pipefail
cd "$(dirname "$0")/.."
# mungekey and the daemons are in /usr/sbin, which is on root's PATH and not on a user's
PATH=$PATH:/usr/sbin:/sbin
reference=${1:?usage: scripts/scaleout_test.sh UNSHARDED_BATCH_DIR}
shards=${LC3SIM_SCALEOUT_SHARDS:-4}
lc3sim=$PWD/build/lc3sim
[[ $shards =~ ^[1-9][0-9]*$ ]] || { echo "scale-out: LC3SIM_SCALEOUT_SHARDS: expected a count, got '$shards'" >&2; exit 2; }
[ -f "$reference/summary.csv" ] || { echo "scale-out: $reference/summary.csv is missing" >&2; exit 2; }

packages="parallel munge slurmctld slurmd slurm-client"
if ! EXTRA_PACKAGES="$packages" ./scripts/setup.sh; then
  if [ "${CI:-}" = true ]; then
    echo "scale-out: FAILED: cannot install $packages, which CI needs" >&2
    exit 1
  fi
  echo "scale-out: skipped: cannot install $packages (see setup's message above)"
  exit 0
fi

work=$(mktemp -d "${TMPDIR:-/tmp}/lc3sim-scaleout.XXXXXX")
# munged refuses a socket whose folders are not searchable by everyone.
chmod 755 "$work"
pids=()  # daemons in start order
trap stop_all EXIT

# Merges the shards OUT/0 … OUT/N-1 (exactly the full set) into OUT/merged and compares it
# with the unsharded batch.
merge_and_compare() {
  local label=$1 out=$2 start=$3 dirs=() i
  for ((i = 0; i < shards; i++)); do dirs+=("$out/$i"); done
  "$lc3sim" merge "${dirs[@]}" -o "$out/merged" > "$out/merge.log"
  if ! cmp "$reference/summary.csv" "$out/merged/summary.csv"; then
    echo "scale-out: FAILED: $label: merged summary.csv differs from $reference/summary.csv" >&2
    diff "$reference/summary.csv" "$out/merged/summary.csv" | head -20 >&2 || true
    return 1
  fi
  local check
  if ! check=$("$lc3sim" check "$out/merged" --baseline results/baseline.json); then
    echo "$check" >&2
    echo "scale-out: FAILED: $label: lc3sim check of the merged batch" >&2
    return 1
  fi
  echo "scale-out: $label: $shards shards run and merged in $((SECONDS - start)) s, summary.csv identical to" \
    "$reference/summary.csv; ${check##*$'\n'}"
  rm -rf "$out"  # 300 MB of traces per copy
}

run_parallel() {
  echo "== scale-out: $shards shards through GNU parallel"
  local out=$work/parallel start=$SECONDS
  mkdir -p "$out"
  # the README's recipe: no --halt, so that a shard with a failed run does not kill the others
  if ! seq 0 $((shards - 1)) | parallel --will-cite -j "$(nproc)" \
      "$lc3sim" run scenarios -j 1 --shard {}/"$shards" -o "$out"/{} > "$out/parallel.log" 2>&1; then
    tail -20 "$out/parallel.log" >&2
    echo "scale-out: FAILED: GNU parallel: a shard failed" >&2
    return 1
  fi
  merge_and_compare "GNU parallel" "$out" "$start"
}

# A TCP port on 127.0.0.1 that nothing listens on (two test runs at once must not collide).
free_port() {
  local port
  while :; do
    port=$((20000 + RANDOM % 40000))
    if ! (exec 3<> "/dev/tcp/127.0.0.1/$port") 2>/dev/null; then
      echo "$port"
      return
    fi
  done
}

# wait_for SECONDS PID WHAT COMMAND...: polls COMMAND until it succeeds; fails when the
# daemon PID has exited or after SECONDS.
wait_for() {
  local seconds=$1 pid=$2 what=$3 start=$SECONDS
  shift 3
  until "$@" > /dev/null 2>&1; do
    if ! kill -0 "$pid" 2>/dev/null; then
      echo "scale-out: FAILED: $what exited" >&2
      return 1
    fi
    if ((SECONDS - start >= seconds)); then
      echo "scale-out: FAILED: $what not ready after $seconds s" >&2
      return 1
    fi
    sleep 0.5
  done
}

node_idle() { [ "$(sinfo -h -n "$node" -o %T)" = idle ]; }
munge_works() { munge -n -S "$socket" | unmunge -S "$socket"; }
controller_up() { [[ $(scontrol ping) == *"is UP"* ]]; }

write_slurm_conf() {
  local user controller_port node_port
  user=$(id -un) controller_port=$(free_port) node_port=$(free_port)
  while [ "$node_port" = "$controller_port" ]; do node_port=$(free_port); done
  cat > "$SLURM_CONF" <<EOF
# A one-node cluster on localhost for scripts/scaleout_test.sh; every daemon runs as $user.
ClusterName=lc3sim-scaleout
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$controller_port
SlurmdPort=$node_port
SlurmUser=$user
SlurmdUser=$user
AuthType=auth/munge
AuthInfo=socket=$socket
CredType=cred/munge
MailProg=/bin/true
StateSaveLocation=$slurm/state
SlurmdSpoolDir=$slurm/spool
SlurmctldPidFile=$slurm/slurmctld.pid
SlurmdPidFile=$slurm/slurmd.pid
SlurmctldLogFile=$slurm/log/slurmctld.log
SlurmdLogFile=$slurm/log/slurmd.log
# No cgroups, no accounting: processes tracked by process group, tasks not bound.
ProctrackType=proctrack/pgid
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
# Trust the CPU count below over what slurmd detects (containers, cgroup limits).
SlurmdParameters=config_overrides
ReturnToService=2
# sbatch --wait polls after 2, 8, 32, 32 … s while the poll is under half of MinJobAge:
# 16 keeps it at 8 s (records of finished jobs are still kept longer than a poll).
MinJobAge=16
NodeName=$node NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=scaleout Nodes=$node Default=YES MaxTime=30 State=UP
EOF
}

start_slurm() {
  local start=$SECONDS
  slurm=$work/slurm socket=$work/slurm/munge/munge.socket node=$(hostname -s)
  export SLURM_CONF=$slurm/slurm.conf
  mkdir -p "$slurm"/{munge,state,spool,log}
  chmod 755 "$slurm" "$slurm/munge"
  mungekey --create --keyfile="$slurm/munge/munge.key"
  write_slurm_conf
  munged --foreground --key-file="$slurm/munge/munge.key" --socket="$socket" --pid-file="$slurm/munge/munged.pid" \
    --seed-file="$slurm/munge/munged.seed" > "$slurm/log/munged.out" 2>&1 &
  pids+=($!)
  wait_for 10 $! munged munge_works
  slurmctld -D > "$slurm/log/slurmctld.out" 2>&1 &
  pids+=($!)
  wait_for 30 $! slurmctld controller_up
  slurmd -D > "$slurm/log/slurmd.out" 2>&1 &
  pids+=($!)
  wait_for 30 $! "slurmd (node $node idle)" node_idle
  echo "scale-out: munged, slurmctld and slurmd up as $(id -un) in $((SECONDS - start)) s, node $node idle"
}

run_slurm() {
  echo "== scale-out: $shards shards as a Slurm job array (one-node cluster on localhost)"
  local out=$work/slurm/shards start=$SECONDS
  start_slurm
  mkdir -p "$out"
  # --wait returns the highest exit code of the array's tasks; timeout keeps a stuck
  # scheduler from hanging the test.
  local status=0 limit=300
  timeout "$limit" sbatch --quiet --wait --array=0-$((shards - 1)) --cpus-per-task=1 --time=10 \
    --output="$out/slurm-%A_%a.out" scripts/shard.sbatch "$shards" "$out" scenarios || status=$?
  if [ "$status" -ne 0 ]; then
    tail -n 5 "$out"/slurm-*.out >&2 || true
    squeue >&2 || true
    if [ "$status" -eq 124 ]; then
      echo "scale-out: FAILED: Slurm: the job array did not finish within $limit s" >&2
    else
      echo "scale-out: FAILED: Slurm: the job array failed (exit $status)" >&2
    fi
    return 1
  fi
  merge_and_compare "Slurm job array" "$out" "$start"
}

# Stops every daemon (last started first) and removes the temporary folder; on failure
# prints the daemons' logs first.
stop_all() {
  local status=$? pid i
  if [ -n "${SLURM_CONF:-}" ] && [ ${#pids[@]} -ge 2 ]; then
    # Jobs left by a failure or a time-out: cancel them and let slurmd end their processes.
    timeout 10 scancel --quiet --user="$(id -un)" 2>/dev/null || true
    for _ in {1..20}; do [ -z "$(squeue -h 2>/dev/null)" ] && break; sleep 0.5; done
  fi
  for ((i = ${#pids[@]} - 1; i >= 0; i--)); do
    pid=${pids[i]}
    kill "$pid" 2>/dev/null || continue
    for _ in {1..20}; do kill -0 "$pid" 2>/dev/null || break; sleep 0.5; done
    kill -KILL "$pid" 2>/dev/null || true
  done
  if [ "$status" -ne 0 ] && [ -d "${slurm:-/nonexistent}/log" ]; then
    # In the foreground (-D) slurmctld and slurmd log to stderr too, from the first line.
    for log in "$slurm"/log/*.out; do
      [ -s "$log" ] || continue
      echo "---- $log (last 40 lines)" >&2
      tail -n 40 "$log" >&2
    done
  fi
  rm -rf "$work"
  exit "$status"
}

run_parallel
run_slurm
