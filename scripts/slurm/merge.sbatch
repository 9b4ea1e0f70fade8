#!/usr/bin/env bash
# Joins the N shard folders of a study run by study.sbatch:
#
#   sbatch --dependency=afterok:ARRAY_JOB_ID --kill-on-invalid-dep=yes scripts/slurm/merge.sbatch OUT N
#
# runs `coresim merge OUT OUT/shard_1 ... OUT/shard_N`, which writes OUT/study.csv and OUT/study.json
# (byte for byte what one unsharded `coresim study` writes) and the plots. The shards are named one by
# one, not globbed, so a missing shard is an error (non-zero exit), as are shards of different plans.
# submit.sh submits this for you. afterok: the merge starts only if every array task exited 0; with
# --kill-on-invalid-dep=yes Slurm cancels it (instead of leaving it pending forever) when one failed.
#
# The binary, partition and account: as in study.sbatch. The merge is single-threaded and short.
#
#SBATCH --job-name=coresim-merge
#SBATCH --cpus-per-task=1
##SBATCH --partition=YOUR_PARTITION
##SBATCH --account=YOUR_ACCOUNT
##SBATCH --time=00:30:00
set -euo pipefail

if [ $# -ne 2 ]; then
  echo "usage: sbatch scripts/slurm/merge.sbatch OUT N" >&2
  exit 2
fi
out=$1
n=$2
case "$n" in '' | *[!0-9]* | 0*) echo "merge.sbatch: bad shard count '$n'" >&2; exit 2 ;; esac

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

shards=()
for ((k = 1; k <= n; k++)); do shards+=("$out/shard_$k"); done
echo "coresim merge of $n shards into $out on $(hostname), $(date -u +%FT%TZ), binary $coresim"
"$coresim" merge "$out" "${shards[@]}"
echo "merged, $(date -u +%FT%TZ)"
