#!/usr/bin/env bash
# A sharded sweep on a real (private, one-node) Slurm cluster, through the scripts that
# `dtg-synth sweep slurm` writes (issue 13). Called by .ci/run after the cargo tests; by
# hand: `bash tests/slurm/run.sh` as root from anywhere, after `cargo build --release`.
#
# 1. installs Debian's slurmctld, slurmd, slurm-client and munge (skipped, saying so, only
#    where they cannot be installed: not root, no apt-get, or the install fails);
# 2. starts munged, slurmctld and slurmd by hand (no systemd) with a private slurm.conf in
#    a temporary directory (SLURM_CONF points the clients at it);
# 3. writes the job scripts of tests/slurm/sweep.yaml (100 specs) in 4 shards (whole groups
#    of specs that share a loop search, of about equal estimated cost), submits
#    them with submit.sh, cancels task 1 in the middle of its run (scancel of one array
#    task: it must stop cleanly, exit 130, summaries written), waits for the array and for
#    the merge (afterany: it runs, finds shard 1 unfinished and fails saying so), asks
#    `dtg-synth sweep status` what to resubmit, resubmits that with submit.sh, waits for
#    the new merge;
# 4. compares the merge with a one-process run byte for byte (every file but timings.jsonl
#    and progress.json);
# 5. runs tests/slurm/sweep-1e5.yaml (10^5 specs, 100 loop searches) in 10 shards and a
#    2x10^4-spec version of it in 2 (10^4 specs per task both), each through submit.sh,
#    the array and the merge job; checks the 10^5 merge against a one-process run byte for
#    byte, and that the peak memory of a task (each shard's progress.json) and of the merge
#    (what `sweep merge` prints) do not grow from the small sweep to the large one;
# 6. stops the daemons by pid (also on failure).
set -euo pipefail
repo=$(cd "$(dirname "$0")/../.." && pwd)
BIN=${DTG_SYNTH:-$repo/target/release/dtg-synth}
SWEEP=$repo/tests/slurm/sweep.yaml
t0=$SECONDS
say() { echo "tests/slurm: $*"; }
fail() { echo "tests/slurm: FAILED: $*" >&2; exit 1; }
[ -x "$BIN" ] || fail "$BIN missing: run cargo build --release first"

# --- 1. packages --------------------------------------------------------------------------
if ! command -v slurmctld >/dev/null || ! command -v slurmd >/dev/null ||
  ! command -v sbatch >/dev/null || ! command -v munged >/dev/null; then
  if [ "$(id -u)" != 0 ] || ! command -v apt-get >/dev/null; then
    say "SKIPPED: slurmctld, slurmd, slurm-client and munge are not installed and cannot be (needs root and apt-get)"
    exit 0
  fi
  if ! { apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq \
    slurmctld slurmd slurm-client munge >/dev/null; }; then
    say "SKIPPED: apt-get could not install slurmctld slurmd slurm-client munge"
    exit 0
  fi
fi
[ "$(id -u)" = 0 ] || { say "SKIPPED: the daemons need root (installed, but this is uid $(id -u))"; exit 0; }
say "packages ready ($((SECONDS - t0)) s)"

# --- 2. the cluster -----------------------------------------------------------------------
tmp=$(mktemp -d /tmp/dtg-slurm.XXXXXX)
pids=()
cleanup() {
  set +e
  if [ -n "${SLURM_CONF:-}" ] && [ -f "$SLURM_CONF" ]; then
    scancel --quiet --user=root 2>/dev/null
    # let the cancelled tasks end (dtg-synth stops within a spec or two)
    for _ in $(seq 1 50); do [ -z "$(squeue -h 2>/dev/null)" ] && break; sleep 0.2; done
  fi
  for f in "$tmp/slurmd.pid" "$tmp/slurmctld.pid"; do
    [ -s "$f" ] && pids+=("$(cat "$f")")
  done
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null; done
  for p in "${pids[@]}"; do
    for _ in $(seq 1 50); do kill -0 "$p" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$p" 2>/dev/null
  done
  [ -n "${KEEP:-}" ] || rm -rf "$tmp"
}
trap cleanup EXIT

# munge: a key, its socket directory, the daemon (unless one answers already)
if ! munge -n 2>/dev/null | unmunge >/dev/null 2>&1; then
  if [ ! -s /etc/munge/munge.key ]; then
    if [ -x /usr/sbin/mungekey ]; then
      /usr/sbin/mungekey --create --keyfile=/etc/munge/munge.key
    else
      dd if=/dev/urandom of=/etc/munge/munge.key bs=1024 count=1 status=none
    fi
  fi
  chown munge:munge /etc/munge/munge.key && chmod 0400 /etc/munge/munge.key
  mkdir -p /run/munge /var/log/munge /var/lib/munge
  chown munge:munge /run/munge /var/log/munge /var/lib/munge
  runuser -u munge -- munged
  for _ in $(seq 1 50); do [ -s /run/munge/munged.pid ] && break; sleep 0.1; done
  pids+=("$(cat /run/munge/munged.pid)")
  munge -n | unmunge >/dev/null || fail "munged does not answer"
fi

host=$(hostname -s)
node=$(slurmd -C | head -n 1)
mkdir -p "$tmp/state" "$tmp/spool"
export SLURM_CONF=$tmp/slurm.conf
cat >"$SLURM_CONF" <<EOF
ClusterName=dtgtest
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
SlurmctldPort=16817
SlurmdPort=16818
AuthType=auth/munge
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
ReturnToService=2
MinJobAge=600
$node State=UNKNOWN
PartitionName=debug Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF
slurmctld -f "$SLURM_CONF"
slurmd -f "$SLURM_CONF"
for _ in $(seq 1 150); do
  [ "$(sinfo -h -o %T 2>/dev/null)" = idle ] && break
  sleep 0.2
done
[ "$(sinfo -h -o %T)" = idle ] || fail "the node is not idle: $(sinfo 2>&1); $(tail -5 "$tmp/slurmctld.log")"
say "cluster up: $node ($((SECONDS - t0)) s)"

# --- 3. the sweep through the generated scripts -----------------------------------------
state() { scontrol -o show job "$1" | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p' | sort -u | paste -sd, -; }
wait_ended() { # job id [seconds]; waits until no task of it is pending or running, prints its states
  local limit=${2:-180}
  for _ in $(seq 1 $((limit * 5))); do
    s=$(state "$1")
    case $s in *PENDING* | *RUNNING* | *CONFIGURING* | *COMPLETING* | "") sleep 0.2 ;; *) echo "$s"; return 0 ;; esac
  done
  fail "job $1 still $(state "$1") after $limit s"
}
# A jobs directory whose name holds shell metacharacters, quotes, a space and sbatch's
# %-pattern: the scripts quote it, so it names the folder and runs nothing.
jobs="$tmp/jobs dir;touch PWNED&(x)'q'%a"
"$BIN" sweep slurm "$SWEEP" --shards 4 --out "$jobs" --cpus-per-task 1 --time 00:10:00 >/dev/null
# shard 1's number of specs (the shards hold whole search groups: not 25 each)
size1=$("$BIN" sweep status "$jobs" | sed -n 's|^  shard 1/4 (task 1): 0/\([0-9]*\) specs.*|\1|p') || true
[ -n "$size1" ] || fail "sweep status gives no size for shard 1: $("$BIN" sweep status "$jobs")"
cd "$tmp" # submit from elsewhere than the jobs directory: the scripts use absolute paths
out=$("$jobs/submit.sh")
echo "$out"
array=$(echo "$out" | sed -n 's/^array job \([0-9]*\):.*/\1/p')
merge1=$(echo "$out" | sed -n 's/^merge job \([0-9]*\):.*/\1/p')
[ -n "$array" ] && [ -n "$merge1" ] || fail "submit.sh printed no job ids"

# cancel task 1 once it has written a few results (mid-run)
r1=$jobs/shard-1-of-4/results.jsonl
for _ in $(seq 1 600); do
  [ -f "$r1" ] && [ "$(wc -l <"$r1")" -ge 3 ] && break
  sleep 0.05
done
[ "$(state "${array}_1")" = RUNNING ] || fail "task 1 is not running ($(state "${array}_1")) when it should be cancelled"
scancel "${array}_1"
s1=$(wait_ended "${array}_1")
[ "$s1" = CANCELLED ] || fail "task 1 ended $s1, not CANCELLED"
log1=$(ls "$jobs"/logs/shard-1."$array".out)
grep -q "interrupted" "$log1" || fail "task 1 did not stop cleanly on SIGTERM (exec?): $(cat "$log1")"
[ -f "$jobs/shard-1-of-4/summary.md" ] || fail "task 1 wrote no summary when cancelled"
done1=$(wc -l <"$r1")
[ "$done1" -lt "$size1" ] || fail "task 1 finished all its specs before being cancelled"
say "task 1 cancelled after $done1 of $size1 specs: stopped cleanly (SIGTERM reached dtg-synth)"

# the rest of the array, and the first merge: it runs (afterany) and finds shard 1 missing
all=$(wait_ended "$array")
m1=$(wait_ended "$merge1")
[ "$m1" = FAILED ] || fail "the first merge ended $m1, not FAILED (shard 1 is unfinished)"
grep -q "resubmit: 1$" "$jobs"/logs/merge."$merge1".out || fail "the first merge did not say what to resubmit: $(cat "$jobs"/logs/merge."$merge1".out)"
[ ! -e "$jobs/merged" ] || fail "the failed merge left $jobs/merged"
say "array ended ($all); the first merge ran and refused: shard 1 unfinished"

# what to resubmit, from sweep status; resubmit it
st=$("$BIN" sweep status "$jobs") && fail "sweep status exits 0 with shard 1 unfinished"
echo "$st"
again=$(echo "$st" | sed -n 's/^resubmit: //p')
[ "$again" = 1 ] || fail "sweep status says resubmit '$again', not 1"
out=$("$jobs/submit.sh" "$again")
echo "$out"
array2=$(echo "$out" | sed -n 's/^array job \([0-9]*\):.*/\1/p')
merge2=$(echo "$out" | sed -n 's/^merge job \([0-9]*\):.*/\1/p')
s2=$(wait_ended "$array2")
[ "$s2" = COMPLETED ] || fail "the resubmitted task ended $s2: $(cat "$jobs"/logs/shard-1."$array2".out)"
m2=$(wait_ended "$merge2")
[ "$m2" = COMPLETED ] || fail "the merge ended $m2: $(cat "$jobs"/logs/merge."$merge2".out)"
"$BIN" sweep status "$jobs" | grep -q "^all shards done$" || fail "sweep status: not all done"
say "resubmitted task 1 resumed and completed; merge completed ($((SECONDS - t0)) s)"

# --- 4. the merge equals a one-process run ---------------------------------------------
"$BIN" sweep "$SWEEP" --out "$tmp/reference" >/dev/null 2>&1
diff -r -x timings.jsonl -x progress.json -x .sweep.lock "$tmp/reference" "$jobs/merged" ||
  fail "the merge differs from a one-process run"
n=$(wc -l <"$jobs/merged/results.jsonl")
[ "$n" = 100 ] || fail "merged results.jsonl has $n lines, not 100"
say "merged results ($n specs) and summaries byte-identical to a one-process run"
pwned=$(find "$tmp" / -maxdepth 1 -name PWNED 2>/dev/null; find "$tmp" -name PWNED)
[ -z "$pwned" ] || fail "a command in the jobs directory's name ran: $pwned"
say "the jobs directory's metacharacters ran nothing"

# --- 5. 10^5 specs through the array; memory per task flat in the sweep size ------------
BIG=$repo/tests/slurm/sweep-1e5.yaml
sed 's/steps: 1000,/steps: 200,/; s/^name: .*/name: slurm-2e4/' "$BIG" >"$tmp/sweep-2e4.yaml"
grep -q "steps: 200," "$tmp/sweep-2e4.yaml" || fail "could not derive the 2x10^4 sweep from $BIG"
peak_task() { # jobs directory, shards: the largest peak_rss_kb of the shards' progress.json
  local m=0 k
  for ((i = 1; i <= $2; i++)); do
    k=$(sed -n 's/.*"peak_rss_kb": \([0-9]*\).*/\1/p' "$1/shard-$i-of-$2/progress.json")
    [ -n "$k" ] || fail "no peak_rss_kb in $1/shard-$i-of-$2/progress.json"
    [ "$k" -gt "$m" ] && m=$k
  done
  echo "$m"
}
for run in "2e4 $tmp/sweep-2e4.yaml 2 20000" "1e5 $BIG 10 100000"; do
  read -r tag file shards specs <<<"$run"
  j=$tmp/jobs-$tag
  t1=$SECONDS
  "$BIN" sweep slurm "$file" --shards "$shards" --out "$j" --cpus-per-task 1 --time 00:30:00 >/dev/null
  out=$("$j/submit.sh")
  a=$(echo "$out" | sed -n 's/^array job \([0-9]*\):.*/\1/p')
  m=$(echo "$out" | sed -n 's/^merge job \([0-9]*\):.*/\1/p')
  s=$(wait_ended "$a" 1200)
  [ "$s" = COMPLETED ] || fail "the $tag array ended $s: $(tail -3 "$j"/logs/shard-*.out)"
  s=$(wait_ended "$m" 600)
  [ "$s" = COMPLETED ] || fail "the $tag merge ended $s: $(cat "$j"/logs/merge.*.out)"
  n=$(wc -l <"$j/merged/results.jsonl")
  [ "$n" = "$specs" ] || fail "the $tag merge has $n results, not $specs"
  [ -s "$j/merged/explorer.html" ] || fail "the $tag merge wrote no explorer.html"
  task_kb=$(peak_task "$j" "$shards")
  merge_mb=$(sed -n 's/^merged .* (peak memory \([0-9]*\) MB)$/\1/p' "$j"/logs/merge.*.out)
  [ -n "$merge_mb" ] || fail "the $tag merge printed no peak memory: $(cat "$j"/logs/merge.*.out)"
  eval "task_kb_$tag=$task_kb merge_mb_$tag=$merge_mb"
  say "$specs specs in $shards tasks of $((specs / shards)): array and merge COMPLETED in $((SECONDS - t1)) s; peak memory: task $((task_kb / 1024)) MB, merge $merge_mb MB"
done
# Flat: the larger sweep's tasks (as many specs each) and merge within 20 % (+ 4 MB) of
# the smaller's.
[ "$task_kb_1e5" -le $((task_kb_2e4 * 12 / 10 + 4096)) ] ||
  fail "a task's peak memory grows with the sweep: $task_kb_2e4 kB at 2x10^4 specs, $task_kb_1e5 kB at 10^5"
[ "$merge_mb_1e5" -le $((merge_mb_2e4 * 12 / 10 + 4)) ] ||
  fail "the merge's peak memory grows with the sweep: $merge_mb_2e4 MB at 2x10^4 specs, $merge_mb_1e5 MB at 10^5"
t1=$SECONDS
"$BIN" sweep "$BIG" --out "$tmp/reference-1e5" >/dev/null 2>&1
diff -r -x timings.jsonl -x progress.json -x .sweep.lock "$tmp/reference-1e5" "$tmp/jobs-1e5/merged" ||
  fail "the 10^5 merge differs from a one-process run"
say "10^5 merge byte-identical to a one-process run ($((SECONDS - t1)) s); memory flat in the sweep size"
rm -rf "$tmp/jobs-2e4" "$tmp/jobs-1e5" "$tmp/reference-1e5"
say "passed in $((SECONDS - t0)) s"
