#!/usr/bin/env bash
# End-to-end test of the Slurm scripts on a private one-node cluster on this machine:
#
#   bash scripts/slurm/test.sh [PLAN.ron]      (default tests/studies/tiny.ron)
#
# 1. starts the cluster (local_cluster.sh start: installs slurm-wlm + munge if missing; needs root or
#    passwordless sudo, and ports 6817/6818 free),
# 2. submits PLAN as 2 shards + the dependent merge with submit.sh, waits for both jobs (at most
#    CORESIM_SLURM_TIMEOUT seconds, default 600), printing their states,
# 3. runs the same plan unsharded here (`coresim study PLAN --out LOCAL`),
# 4. compares the merged study.csv and study.json with the local ones byte for byte (cmp).
# Exit 0 when they are equal. Where the cluster cannot start on this machine (no root or sudo, packages
# not installable, a port taken, a daemon refused to start) it prints "SKIPPED" with the reason and exits
# 0; CORESIM_SLURM_REQUIRED=1 makes that a failure instead. Anything else is a failure (exit 1) with the
# job logs printed. The cluster is stopped at the end (unless it was already running before).
#
# The binary: $CORESIM, else `coresim` on PATH, else target/debug/coresim in this repository.
set -euo pipefail

here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
timeout_s="${CORESIM_SLURM_TIMEOUT:-600}"
shards=2

say() { echo "slurm test: $*" >&2; }
fail() { say "FAILED: $*"; exit 1; }
abspath() { case "$1" in /*) echo "$1" ;; *) echo "$PWD/$1" ;; esac; }

plan="${1:-$root/tests/studies/tiny.ron}"
[ -f "$plan" ] || fail "no plan file '$plan'"
plan=$(abspath "$plan")

coresim="${CORESIM:-}"
if [ -z "$coresim" ]; then
  coresim=$(command -v coresim 2>/dev/null || echo "$root/target/debug/coresim")
elif [[ "$coresim" == */* ]]; then
  coresim=$(abspath "$coresim")
else
  coresim=$(command -v "$coresim") || fail "CORESIM=$CORESIM is not on PATH"
fi
[ -x "$coresim" ] || fail "no coresim binary at $coresim (cargo build --locked, or set CORESIM)"
export CORESIM="$coresim"

export CORESIM_SLURM_DIR="${CORESIM_SLURM_DIR:-/tmp/coresim-slurm}"
export SLURM_CONF="$CORESIM_SLURM_DIR/slurm.conf"
cluster="$here/local_cluster.sh"

work=$(mktemp -d "${TMPDIR:-/tmp}/coresim-slurm-test.XXXXXX")
started=0
keep=1
cleanup() {
  local rc=$?
  if [ "$started" = 1 ]; then bash "$cluster" stop || true; fi
  if [ "$keep" = 0 ]; then rm -rf "$work"; else say "outputs kept in $work"; fi
  exit "$rc"
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

t0=$SECONDS
if bash "$cluster" status >/dev/null 2>&1; then
  say "using the local cluster that is already running (left running afterwards)"
else
  set +e
  bash "$cluster" start 2>"$work/cluster.err"
  rc=$?
  set -e
  cat "$work/cluster.err" >&2
  if [ "$rc" = 77 ]; then
    keep=0
    why=$(sed -n 's/^local_cluster: cannot start here: //p' "$work/cluster.err" | tail -n 1)
    if [ "${CORESIM_SLURM_REQUIRED:-0}" = 1 ]; then
      fail "the local Slurm cluster cannot start on this machine: ${why:-see above} (and CORESIM_SLURM_REQUIRED=1)"
    fi
    say "SKIPPED: the local Slurm cluster cannot start on this machine: ${why:-see above}. The Slurm scripts were not tested."
    exit 0
  fi
  started=1
  [ "$rc" = 0 ] || fail "local_cluster.sh start exited $rc"
fi
t_cluster=$((SECONDS - t0))

out="$work/slurm"
local_out="$work/local"
ids=$(bash "$here/submit.sh" "$plan" "$shards" "$out") || fail "submit.sh failed"
array=$(sed -n 's/^array_job=//p' <<<"$ids")
merge=$(sed -n 's/^merge_job=//p' <<<"$ids")
if [ -z "$array" ] || [ -z "$merge" ]; then fail "submit.sh printed no job ids: $ids"; fi

show_logs() {
  local f
  for f in "$out"/logs/*; do
    [ -f "$f" ] || continue
    echo "---- $f" >&2
    tail -n 30 "$f" >&2
  done
  echo "---- $CORESIM_SLURM_DIR/jobcomp.log" >&2
  tail -n 10 "$CORESIM_SLURM_DIR/jobcomp.log" >&2 2>/dev/null || true
}

# Wait until neither job is in the queue (pending or running), printing the queue when it changes.
t1=$SECONDS
last=""
while :; do
  q=$(squeue -h -j "$array,$merge" -o '%i %T %r' 2>/dev/null || true)
  [ -z "$q" ] && break
  if [ "$q" != "$last" ]; then
    say "t=$((SECONDS - t1)) s: $(echo "$q" | tr '\n' ';')"
    last=$q
  fi
  if [ $((SECONDS - t1)) -ge "$timeout_s" ]; then
    scancel "$array" "$merge" 2>/dev/null || true
    show_logs
    fail "the jobs did not finish within $timeout_s s (CORESIM_SLURM_TIMEOUT); cancelled"
  fi
  sleep 1
done
t_jobs=$((SECONDS - t1))

# How each job ended (finished jobs stay visible to scontrol for MinJobAge; there is no sacct here).
states=$(for j in "$array" "$merge"; do scontrol -o show job "$j" 2>/dev/null || true; done \
  | sed -n 's/^JobId=\([0-9]*\) .*JobState=\([A-Z_]*\).*ExitCode=\([0-9:]*\).*/\1 \2 exit=\3/p')
say "jobs ended: $(echo "$states" | tr '\n' ';')"
if [ -z "$states" ] || grep -qv ' COMPLETED ' <<<"$states"; then
  show_logs
  fail "a job did not complete (states above; a failed shard cancels the merge)"
fi
for f in study.csv study.json; do
  [ -f "$out/$f" ] || { show_logs; fail "the merge job completed but wrote no $out/$f"; }
done

t2=$SECONDS
"$coresim" study "$plan" --out "$local_out" >"$work/local.log" 2>&1 \
  || { tail -n 30 "$work/local.log" >&2; fail "the unsharded run 'coresim study $plan --out $local_out' failed"; }
t_local=$((SECONDS - t2))

for f in study.csv study.json; do
  cmp "$out/$f" "$local_out/$f" \
    || fail "merged $f ($out/$f) differs from the unsharded run's ($local_out/$f)"
done
keep=0
say "PASSED: $shards shards on Slurm, merged, equal to the unsharded run (study.csv, study.json); cluster start ${t_cluster} s, jobs ${t_jobs} s, local run ${t_local} s"
