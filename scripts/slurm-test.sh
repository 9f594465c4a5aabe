#!/usr/bin/env bash
# A sweep campaign on a real single-node Slurm cluster, end to end.
#
# Usage: scripts/slurm-test.sh [BUILD_DIR]      (default: build; needs BUILD_DIR/mrmp)
#
# Starts munged, slurmctld and slurmd (Debian's munge and slurm-wlm) directly, not through
# systemd, with a configuration of its own in a temporary folder: a 2-CPU node named after this
# host, loopback address and free loopback ports only, no cgroups, no accounting. Generates a
# tiny sweep (two 16x16 maps, 720 instances that all solve in well under a second), submits it
# with experiments/slurm/submit.sh as a 3-task job array, cancels array task 1 while it is
# running (after its first rows, before its last), requeues it (`scontrol requeue`; when Slurm
# refuses, resubmits index 1 with `submit.sh --only 1`), waits for every task, merges the
# shards and compares the merged rows with a single-machine run of the same sweep on the
# instance key and the outcome columns (status, cost, soc_steps, makespan, valid), checking that
# no row is lost or duplicated and that the requeued task resumed where it was cancelled.
# Stops every daemon it started on exit and fails if any process of the cluster is left.
#
# Exit codes: 0 passed, 1 failed, 77 skipped (Slurm or munge not installed, or not root: slurmd
# starts jobs as their user). About 30 s on an idle 2-core machine, 75 s under load.
# MRMP_SLURM_TEST_KEEP=1 keeps the temporary folder (configuration, daemon logs, shards) for
# inspection; MRMP_SLURM_TEST_RESUME=resubmit resumes by resubmitting index 1, not requeueing.
set -euo pipefail
export PATH="$PATH:/usr/sbin:/sbin"

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build}"
mrmp="$build/mrmp"
submit="$root/experiments/slurm/submit.sh"

say() { printf 'slurm-test [%3ds] %s\n' "$SECONDS" "$*"; }
skip() {
  echo "slurm-test: skipped: $*"
  exit 77
}
fail() {
  echo "slurm-test: FAIL: $*" >&2
  exit 1
}

for tool in munged slurmctld slurmd sbatch squeue sinfo scontrol scancel; do
  command -v "$tool" > /dev/null || skip "$tool not found (apt-get install slurm-wlm munge)"
done
(($(id -u) == 0)) || skip "needs root (slurmd starts jobs as their user)"
[[ -x "$mrmp" ]] || fail "$mrmp not found; build first"

tmp="$(mktemp -d /tmp/mrmp-slurm.XXXXXX)"
chmod 755 "$tmp"  # munged requires every folder above its socket to be searchable by all
conf="$tmp/slurm.conf"
mkdir -p "$tmp/munge-key" "$tmp/munge-run" "$tmp/state" "$tmp/spool" "$tmp/log"
chmod 700 "$tmp/munge-key"
chmod 755 "$tmp/munge-run"
socket="$tmp/munge-run/munge.socket"
munged_pid=""
ctld_pid=""
slurmd_pid=""

# Runs a Slurm command against this cluster. SLURM_CONF is passed to every process the test
# starts and exported nowhere else, so the cleanup finds all of them (jobs included) by it.
slurm() { SLURM_CONF="$conf" "$@"; }

# Processes whose environment names this cluster's configuration: daemons, steps and jobs.
cluster_processes() {
  local p
  for p in /proc/[0-9]*; do
    if grep -qsF "SLURM_CONF=$conf" "$p/environ" 2> /dev/null; then echo "${p#/proc/}"; fi
  done
}

# Waits up to $2 seconds for process $1 to exit, then kills it; reaps it.
stop_process() {
  local pid="$1" deadline=$((SECONDS + $2))
  [[ -n "$pid" ]] || return 0
  while kill -0 "$pid" 2> /dev/null && ((SECONDS < deadline)); do sleep 0.2; done
  if kill -0 "$pid" 2> /dev/null; then
    kill -TERM "$pid" 2> /dev/null
    sleep 1
    kill -KILL "$pid" 2> /dev/null
  fi
  wait "$pid" 2> /dev/null || true
}

show_logs() {
  local f
  for f in "$tmp"/log/*.log "$tmp"/campaign/logs/*.out; do
    [[ -f "$f" ]] || continue
    echo "--- ${f#"$tmp"/} (last 15 lines)" >&2
    tail -n 15 "$f" >&2
  done
}

cleanup() {
  local rc=$?
  set +e
  trap - EXIT INT TERM
  ((rc == 0)) || show_logs
  if [[ -n "$ctld_pid" ]] && kill -0 "$ctld_pid" 2> /dev/null; then
    slurm scancel --quiet --user="$(id -un)"
    local deadline=$((SECONDS + 20))
    while [[ -n "$(slurm squeue -h -o %i 2> /dev/null)" ]] && ((SECONDS < deadline)); do
      sleep 0.5
    done
    slurm scontrol shutdown > /dev/null 2>&1
  fi
  stop_process "$slurmd_pid" 15
  stop_process "$ctld_pid" 15
  [[ -n "$munged_pid" ]] && kill -TERM "$munged_pid" 2> /dev/null
  stop_process "$munged_pid" 5
  local left
  left="$(cluster_processes | tr '\n' ' ')"
  if [[ -n "$left" ]]; then
    echo "slurm-test: FAIL: processes left behind, killing them:" >&2
    # shellcheck disable=SC2086
    ps -o pid,ppid,etime,args -p $left >&2
    # shellcheck disable=SC2086
    kill -KILL $left 2> /dev/null
    ((rc == 0)) && rc=1
  fi
  if [[ "${MRMP_SLURM_TEST_KEEP:-0}" == 1 ]]; then
    echo "slurm-test: kept $tmp"
  else
    rm -rf "$tmp"
  fi
  exit "$rc"
}
trap cleanup EXIT
trap 'exit 130' INT TERM

# A free loopback port below the kernel's ephemeral range; $1: a port not to return.
free_port() {
  local port
  for _ in $(seq 100); do
    port=$((20000 + RANDOM % 12000))
    [[ "$port" == "${1:-}" ]] && continue
    if ! (exec 3<> "/dev/tcp/127.0.0.1/$port") 2> /dev/null; then
      echo "$port"
      return
    fi
  done
  fail "no free loopback port found"
}

# --- the cluster -------------------------------------------------------------------------------
node="$(hostname -s)"
ctld_port="$(free_port)"
slurmd_port="$(free_port "$ctld_port")"
cat > "$conf" << EOF
ClusterName=mrmptest
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
CommunicationParameters=NoCtldInAddrAny,NoInAddrAny
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$socket
CredType=cred/munge
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/builtin
SlurmdParameters=config_overrides
MpiDefault=none
SwitchType=switch/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MailProg=/bin/true
ReturnToService=2
JobRequeue=1
KillWait=10
MinJobAge=600
InactiveLimit=0
NodeName=$node NodeAddr=127.0.0.1 NodeHostname=$node CPUs=2 RealMemory=1024 State=UNKNOWN
PartitionName=debug Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF

if command -v mungekey > /dev/null; then
  mungekey --create --keyfile="$tmp/munge-key/munge.key"
else
  dd if=/dev/urandom of="$tmp/munge-key/munge.key" bs=1024 count=1 status=none
fi
chmod 400 "$tmp/munge-key/munge.key"
SLURM_CONF="$conf" munged --foreground --socket="$socket" --key-file="$tmp/munge-key/munge.key" \
  --pid-file="$tmp/munge-run/munged.pid" --seed-file="$tmp/munge-key/munged.seed" \
  --log-file="$tmp/log/munged.log" > "$tmp/log/munged-stdout.log" 2>&1 &
munged_pid=$!
for _ in $(seq 50); do
  [[ -S "$socket" ]] && break
  kill -0 "$munged_pid" 2> /dev/null || fail "munged exited (log: $tmp/log/munged-stdout.log)"
  sleep 0.2
done
munge -n -S "$socket" | unmunge -S "$socket" > /dev/null || fail "munge round trip failed"

SLURM_CONF="$conf" slurmctld -D > "$tmp/log/slurmctld.log" 2>&1 &
ctld_pid=$!
SLURM_CONF="$conf" slurmd -D -N "$node" > "$tmp/log/slurmd.log" 2>&1 &
slurmd_pid=$!
deadline=$((SECONDS + 60))
until [[ "$(slurm sinfo -h -n "$node" -o %t 2> /dev/null)" == idle ]]; do
  kill -0 "$ctld_pid" 2> /dev/null || fail "slurmctld exited"
  kill -0 "$slurmd_pid" 2> /dev/null || fail "slurmd exited"
  ((SECONDS < deadline)) || fail "node $node not idle within 60 s"
  sleep 0.5
done
say "cluster up: node $node idle, slurmctld 127.0.0.1:$ctld_port, slurmd 127.0.0.1:$slurmd_port"

# --- the sweep ---------------------------------------------------------------------------------
data="$tmp/data"
mkdir -p "$data"
"$mrmp" generate map --kind empty --width 16 --height 16 --out "$data/empty-16-16.map" > /dev/null
"$mrmp" generate map --kind random --width 16 --height 16 --obstacles 10 --seed 1 \
  --out "$data/random-16-16-10.map" > /dev/null
for map in "$data"/*.map; do
  for id in 1 2 3; do
    "$mrmp" generate scen --map "$map" --agents 24 --seed "$id" \
      --out "${map%.map}-random-$id.scen" > /dev/null
  done
done
# 2 maps x 3 scenarios x 2 solvers x 6 seeds = 72 series of 10 counts (all solve: the largest
# takes under a second, the limit is 30 s, so every run gives the same rows).
sweep="$tmp/sweep.yaml"
cat > "$sweep" << EOF
name: slurm-test
maps: [data]
scenarios: {dir: data, ids: [1, 2, 3]}
resolutions: [1]
solvers: [cbs, cbswp]
agents: {start: 2, step: 2, max: 20}
time_limit: 30
memory_limit_mb: 1024
seeds: [1, 2, 3, 4, 5, 6]
EOF
expected_rows=720

campaign="$tmp/campaign"
job="$(slurm "$submit" --shards 3 "$sweep" "$campaign" -- --cpus-per-task=1 \
  2> "$tmp/log/submit.log")"
job="${job%%;*}"
[[ "$job" =~ ^[0-9]+$ ]] || fail "sbatch gave no job id: '$job'"
say "submitted array job $job (tasks ${job}_1..${job}_3, one shard each, --jobs 1)"

# State of one array task ("" while Slurm does not know it).
task_state() { slurm squeue -h -a -r -t all -j "$1" -o %T 2> /dev/null | head -n 1; }
# Data rows of a results.csv (0 when absent).
rows() {
  if [[ -s "$1" ]]; then echo $(($(wc -l < "$1") - 1)); else echo 0; fi
}

# Cancel task 1 while it runs: after its first rows are written, before its last.
shard1="$campaign/shard-1/results.csv"
log1="$campaign/logs/shard-1.out"
deadline=$((SECONDS + 90))
while true; do
  state="$(task_state "${job}_1")"
  [[ "$state" == RUNNING && "$(rows "$shard1")" -ge 1 ]] && break
  case "$state" in COMPLETED | FAILED | CANCELLED | TIMEOUT | NODE_FAIL | OUT_OF_MEMORY)
    fail "task ${job}_1 ended ($state) before it could be cancelled" ;;
  esac
  ((SECONDS < deadline)) || fail "task ${job}_1 not running with rows within 90 s (state '$state')"
  sleep 0.1
done
slurm scancel "${job}_1"
say "scancel ${job}_1 while RUNNING with $(rows "$shard1") rows in shard 1"
deadline=$((SECONDS + 60))
until [[ "$(task_state "${job}_1")" == CANCELLED ]] && grep -q '^interrupted:' "$log1" 2> /dev/null; do
  ((SECONDS < deadline)) || fail "task ${job}_1 not CANCELLED (mrmp interrupted) within 60 s"
  sleep 0.2
done
rows_at_cancel="$(rows "$shard1")"
say "task ${job}_1 CANCELLED, mrmp stopped: $(grep '^interrupted:' "$log1")"

resume_task="${job}_1"
: > "$tmp/log/requeue.log"
if [[ "${MRMP_SLURM_TEST_RESUME:-requeue}" == requeue ]] &&
  slurm scontrol requeue "${job}_1" 2> "$tmp/log/requeue.log"; then
  method="scontrol requeue ${job}_1"
  # A requeued job is held for a while (its BeginTime); let it start as soon as a CPU is free.
  slurm scontrol update JobId="${job}_1" StartTime=now
else
  refused="$(head -n 1 "$tmp/log/requeue.log")"
  method="resubmitted index 1 with submit.sh --only 1 (${refused:-MRMP_SLURM_TEST_RESUME})"
  job2="$(slurm "$submit" --shards 3 --only 1 "$sweep" "$campaign" -- --cpus-per-task=1 \
    2>> "$tmp/log/submit.log")"
  resume_task="${job2%%;*}_1"
fi
say "resumed shard 1: $method"

deadline=$((SECONDS + 240))
for task in "$resume_task" "${job}_2" "${job}_3"; do
  while true; do
    state="$(task_state "$task")"
    [[ "$state" == COMPLETED ]] && break
    case "$state" in FAILED | CANCELLED | TIMEOUT | NODE_FAIL | OUT_OF_MEMORY | PREEMPTED)
      fail "task $task ended $state" ;;
    esac
    ((SECONDS < deadline)) || fail "task $task not COMPLETED within 240 s (state '$state')"
    sleep 0.5
  done
done
say "all tasks COMPLETED"

# --- checks ------------------------------------------------------------------------------------
key_columns="map_name,resolution,scenario,algorithm,agents,seed,params"
outcome_columns="$key_columns,status,cost,soc_steps,makespan,valid"
# Prints the named columns of a results CSV, sorted; fails on a missing column or a quoted field.
project() {
  if grep -q '"' "$2"; then fail "$2 has quoted fields; this comparison splits on commas"; fi
  awk -F, -v want="$1" '
    NR == 1 { n = split(want, c, ","); for (i = 1; i <= NF; ++i) at[$i] = i
              for (j = 1; j <= n; ++j) if (!(c[j] in at)) { print "no column " c[j]; exit 3 }
              next }
    { line = $(at[c[1]]); for (j = 2; j <= n; ++j) line = line "," $(at[c[j]]); print line }
  ' "$2" | LC_ALL=C sort
}

rows_final="$(rows "$shard1")"
((rows_at_cancel >= 1 && rows_at_cancel < rows_final)) ||
  fail "shard 1 was not cancelled mid-run: $rows_at_cancel rows at cancel, $rows_final at the end"
resumed="$(grep '^done:' "$log1" | tail -n 1)"
[[ "$resumed" == *" $rows_at_cancel already in the results"* ]] ||
  fail "the resumed shard 1 did not skip the $rows_at_cancel rows of its first run: '$resumed'"
if [[ "$method" == scontrol* ]]; then
  slurm scontrol show job "${job}_1" | grep -q 'Restarts=1' || fail "${job}_1 was not restarted"
fi
say "shard 1: $rows_at_cancel rows before the cancel, $rows_final after resuming ($resumed)"

: > "$tmp/all-keys"
for i in 1 2 3; do
  f="$campaign/shard-$i/results.csv"
  [[ -f "$f" ]] || fail "shard $i wrote no results"
  dups="$(project "$key_columns" "$f" | uniq -d | head -n 3)"
  [[ -z "$dups" ]] || fail "shard $i has duplicate instances: $dups"
  project "$key_columns" "$f" >> "$tmp/all-keys"
done
dups="$(LC_ALL=C sort "$tmp/all-keys" | uniq -d | head -n 3)"
[[ -z "$dups" ]] || fail "instances in more than one shard: $dups"

merge_out="$("$mrmp" merge "$tmp/merged.csv" "$campaign"/shard-{1,2,3}/results.csv)"
[[ "$merge_out" == *", 0 duplicates dropped" ]] || fail "merge: $merge_out"
say "$merge_out"

say "single-machine run of the same sweep (--jobs 2)"
"$mrmp" experiment "$sweep" --jobs 2 --out "$tmp/single" > "$tmp/log/single.log" 2>&1 ||
  fail "single-machine run failed (log: $tmp/log/single.log)"
project "$outcome_columns" "$tmp/single/results.csv" > "$tmp/single.rows"
project "$outcome_columns" "$tmp/merged.csv" > "$tmp/merged.rows"
single_rows="$(wc -l < "$tmp/single.rows")"
((single_rows == expected_rows)) || fail "single-machine run: $single_rows rows, $expected_rows expected"
if ! diff "$tmp/single.rows" "$tmp/merged.rows" > "$tmp/rows.diff"; then
  fail "merged shards differ from the single-machine run ($(grep -c '^<' "$tmp/rows.diff") rows" \
    "only there, $(grep -c '^>' "$tmp/rows.diff") only in the shards): $(head -n 4 "$tmp/rows.diff")"
fi
say "merged shards equal the single-machine run: $single_rows rows ($outcome_columns)"
say "passed (shard 1 resumed by: $method)"
