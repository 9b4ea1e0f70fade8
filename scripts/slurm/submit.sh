#!/usr/bin/env bash
# Submits a coresim design study to Slurm: N shards as one job array, then the merge as a job that
# starts when every shard has succeeded.
#
#   bash scripts/slurm/submit.sh PLAN.ron N OUT [SBATCH_OPTION...]
#
# e.g. bash scripts/slurm/submit.sh studies/slope.ron 16 /scratch/me/slope --partition=compute \
#        --account=myproj --time=01:00:00 --cpus-per-task=8
#
# Writes (OUT must be on a file system every compute node sees):
#   OUT/shard_I/          shard I's points (study.sbatch, array task I)
#   OUT/study.csv, OUT/study.json, plots   the merged study (merge.sbatch), equal to an unsharded run's
#   OUT/logs/shard_I.out, OUT/logs/merge.out   the jobs' stdout and stderr
# Prints on stdout `array_job=ID` and `merge_job=ID` (for scripts), and on stderr how to follow them.
#
# Options after the three arguments go to both sbatch calls: partition, account, time limit, QOS and
# --cpus-per-task are site- and study-specific (each shard runs with --threads = its CPUs per task).
# SBATCH_PARTITION, SBATCH_ACCOUNT, SBATCH_TIMELIMIT, SBATCH_QOS in the environment work too.
# Do not pass --array (it would reach the merge too): to run at most K shards at a time, set
# CORESIM_SLURM_MAX_RUNNING=K (the array becomes 1-N%K).
#
# The binary: $CORESIM, else `coresim` on PATH, else target/release/coresim or target/debug/coresim in
# this repository (build it first: cargo build --release). It is passed to the jobs as an absolute path,
# so it must be reachable from the compute nodes too.
set -euo pipefail

here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"

if [ $# -lt 3 ]; then
  echo "usage: $0 PLAN.ron N OUT [SBATCH_OPTION...]" >&2
  exit 2
fi
plan=$1
n=$2
out=$3
shift 3

abspath() { case "$1" in /*) echo "$1" ;; *) echo "$PWD/$1" ;; esac; }

case "$n" in '' | *[!0-9]* | 0*) echo "submit.sh: N must be a positive integer, not '$n'" >&2; exit 2 ;; esac
[ -f "$plan" ] || { echo "submit.sh: no plan file '$plan'" >&2; exit 2; }
plan=$(abspath "$plan")

coresim=${CORESIM:-}
if [ -z "$coresim" ]; then
  if command -v coresim >/dev/null 2>&1; then
    coresim=$(command -v coresim)
  elif [ -x "$root/target/release/coresim" ]; then
    coresim="$root/target/release/coresim"
  else
    coresim="$root/target/debug/coresim"
  fi
elif [[ "$coresim" == */* ]]; then
  coresim=$(abspath "$coresim")
else
  coresim=$(command -v "$coresim") || { echo "submit.sh: CORESIM=$CORESIM is not on PATH" >&2; exit 2; }
fi
[ -x "$coresim" ] || { echo "submit.sh: no coresim binary at $coresim (cargo build --release, or set CORESIM)" >&2; exit 2; }
export CORESIM="$coresim"

out=$(abspath "$out")
if compgen -G "$out/shard_*" >/dev/null || [ -e "$out/study.csv" ]; then
  echo "submit.sh: $out already holds a study (shard_* or study.csv); choose a new folder or remove it" >&2
  exit 2
fi
# sbatch does not create the folder of --output; a job whose log folder is missing fails at once.
mkdir -p "$out/logs"

command -v sbatch >/dev/null 2>&1 || { echo "submit.sh: sbatch not found (not on a Slurm login node?)" >&2; exit 2; }

range="1-$n"
if [ -n "${CORESIM_SLURM_MAX_RUNNING:-}" ]; then range="$range%$CORESIM_SLURM_MAX_RUNNING"; fi
# --parsable prints "ID" or "ID;CLUSTER".
array=$(sbatch --parsable --array="$range" --output="$out/logs/shard_%a.out" "$@" \
  "$here/study.sbatch" "$plan" "$out" "$n")
array=${array%%;*}
if ! merge=$(sbatch --parsable --dependency="afterok:$array" --kill-on-invalid-dep=yes \
  --output="$out/logs/merge.out" "$@" "$here/merge.sbatch" "$out" "$n"); then
  echo "submit.sh: submitting the merge failed; cancelling the array job $array" >&2
  scancel "$array" || true
  exit 1
fi
merge=${merge%%;*}

echo "array_job=$array"
echo "merge_job=$merge"
cat >&2 <<EOF
submitted: $n shards as array job $array, merge job $merge (after all of them succeed)
  follow:  squeue -j $array,$merge
  logs:    $out/logs/shard_I.out, $out/logs/merge.out
  result:  $out/study.csv, $out/study.json
  a failed shard I:  sbatch --array=I $here/study.sbatch $plan $out $n
                     then sbatch $here/merge.sbatch $out $n
EOF
