#!/usr/bin/env bash
# One shard of a coresim design study, as one task of a Slurm job array.
#
#   sbatch --array=1-N [--cpus-per-task=C] scripts/slurm/study.sbatch PLAN.ron OUT [N]
#
# Array task I runs `coresim study PLAN.ron --shard I/N --threads C --out OUT/shard_I`, so the N tasks
# together compute every design point once (interleaved shares), each into its own folder. Join them
# with `coresim merge OUT OUT/shard_1 ... OUT/shard_N` (scripts/slurm/merge.sbatch does that as a job;
# scripts/slurm/submit.sh submits both, the merge depending on the array).
#
#   PLAN  the study plan (.ron); an absolute path, or relative to the folder sbatch was run from.
#   OUT   the study's folder; must exist (sbatch needs it for the log) and be on a file system every
#         compute node sees (your home or project space, not a node's /tmp).
#   N     the number of shards. Default: the array's task count (SLURM_ARRAY_TASK_COUNT), right for
#         --array=1-N. Give it whenever the array is not the whole 1-N: to rerun only shard 3 of 8,
#         `sbatch --array=3 scripts/slurm/study.sbatch PLAN OUT 8`.
#
# Threads: the shard runs with as many worker threads as Slurm gave it CPUs: --cpus-per-task
# (SLURM_CPUS_PER_TASK), else the CPUs allocated on the node (SLURM_CPUS_ON_NODE), else 1.
#
# The binary: $CORESIM (submit.sh exports it as an absolute path; sbatch passes the environment on by
# default), else `coresim` on PATH, else target/release/coresim or target/debug/coresim under the folder
# sbatch was run from. It must be reachable from the compute nodes.
#
# Partition, account, time limit, QOS are site-specific. Pass them on the command line
# (`sbatch --partition=compute --account=myproj --time=02:00:00 ...`, or after submit.sh's three
# arguments), or set SBATCH_PARTITION / SBATCH_ACCOUNT / SBATCH_TIMELIMIT / SBATCH_QOS in the
# environment, or uncomment and edit the lines below (command-line options override #SBATCH lines).
#
#SBATCH --job-name=coresim-study
##SBATCH --partition=YOUR_PARTITION
##SBATCH --account=YOUR_ACCOUNT
##SBATCH --time=01:00:00
##SBATCH --cpus-per-task=4
set -euo pipefail

if [ $# -lt 2 ] || [ $# -gt 3 ]; then
  echo "usage: sbatch --array=1-N scripts/slurm/study.sbatch PLAN.ron OUT [N]" >&2
  exit 2
fi
plan=$1
out=$2
if [ -z "${SLURM_ARRAY_TASK_ID:-}" ]; then
  echo "study.sbatch: not an array task (SLURM_ARRAY_TASK_ID unset); submit with sbatch --array=1-N" >&2
  exit 2
fi
i=$SLURM_ARRAY_TASK_ID
n=${3:-${SLURM_ARRAY_TASK_COUNT:-}}
case "$n" in '' | *[!0-9]* | 0*) echo "study.sbatch: bad shard count '$n'" >&2; exit 2 ;; esac
if [ "$i" -lt 1 ] || [ "$i" -gt "$n" ]; then
  echo "study.sbatch: array task $i is outside 1..$n (the array must be a subset of 1-$n)" >&2
  exit 2
fi

coresim=${CORESIM:-}
if [ -z "$coresim" ]; then
  if command -v coresim >/dev/null 2>&1; then
    coresim=coresim
  elif [ -x "${SLURM_SUBMIT_DIR:-.}/target/release/coresim" ]; then
    coresim="${SLURM_SUBMIT_DIR:-.}/target/release/coresim"
  else
    coresim="${SLURM_SUBMIT_DIR:-.}/target/debug/coresim"
  fi
fi
threads=${SLURM_CPUS_PER_TASK:-${SLURM_CPUS_ON_NODE:-1}}

echo "coresim study shard $i/$n on $(hostname) with $threads threads, $(date -u +%FT%TZ)"
echo "  job ${SLURM_ARRAY_JOB_ID:-?}_$i, plan $plan, out $out/shard_$i, binary $coresim"
"$coresim" study "$plan" --shard "$i/$n" --threads "$threads" --out "$out/shard_$i"
echo "shard $i/$n done, $(date -u +%FT%TZ)"
