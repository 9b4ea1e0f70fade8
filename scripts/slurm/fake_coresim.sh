#!/usr/bin/env bash
# A stand-in for `coresim study` and `coresim merge` that tests the Slurm plumbing alone (job array,
# shard folders, dependent merge, comparison) without building coresim:
#
#   CORESIM=scripts/slurm/fake_coresim.sh bash scripts/slurm/test.sh scripts/slurm/fake_plan.txt
#
# The "plan" is any text file: each non-empty line is a design point. `study PLAN [--shard I/N]
# [--threads T] --out DIR` writes the points of share I (lines I, I+N, ...) to DIR/points.jsonl and
# DIR/study.csv, DIR/study.json in plan order; `merge OUT DIR...` joins shards the same way, so the
# merged files equal an unsharded run's. Set FAKE_CORESIM_FAIL_SHARD=I to make shard I fail.
set -euo pipefail

emit() { # dir, then "index<TAB>point" lines on stdin, sorted by index
  local dir=$1
  mkdir -p "$dir"
  awk -F'\t' '{ printf "{\"index\":%d,\"point\":\"%s\"}\n", $1, $2 }' >"$dir/points.jsonl"
  { echo "index,point"; sed -e 's/^{"index":\([0-9]*\),"point":"\(.*\)"}$/\1,\2/' "$dir/points.jsonl"; } >"$dir/study.csv"
  { echo "["; sed -e '$!s/$/,/' "$dir/points.jsonl"; echo "]"; } >"$dir/study.json"
}

cmd=${1:-}
shift || true
case "$cmd" in
  study)
    plan=$1
    shift
    i=1 n=1 out=""
    while [ $# -gt 0 ]; do
      case "$1" in
        --shard) i=${2%/*}; n=${2#*/}; shift 2 ;;
        --threads) shift 2 ;;
        --out) out=$2; shift 2 ;;
        *) echo "fake coresim: unknown argument $1" >&2; exit 2 ;;
      esac
    done
    [ -n "$out" ] || { echo "fake coresim: --out DIR needed" >&2; exit 2; }
    if [ "${FAKE_CORESIM_FAIL_SHARD:-}" = "$i" ] && [ "$n" -gt 1 ]; then
      echo "fake coresim: shard $i/$n fails as asked (FAKE_CORESIM_FAIL_SHARD)" >&2
      exit 3
    fi
    grep -v '^$' "$plan" | awk -v i="$i" -v n="$n" '(NR - 1) % n == i - 1 { printf "%d\t%s\n", NR, $0 }' | emit "$out"
    echo "$(sha256sum <"$plan" | cut -d' ' -f1) $n" >"$out/.plan"
    ;;
  merge)
    out=$1
    shift
    [ $# -gt 0 ] || { echo "fake coresim: merge needs shard folders" >&2; exit 2; }
    plans=$(for d in "$@"; do cat "$d/.plan" || exit 1; done | sort -u)
    [ "$(wc -l <<<"$plans")" = 1 ] || { echo "fake coresim: shards of different plans" >&2; exit 1; }
    [ "$#" = "$(cut -d' ' -f2 <<<"$plans")" ] || { echo "fake coresim: $# shards given, plan was cut in $(cut -d' ' -f2 <<<"$plans")" >&2; exit 1; }
    cat "${@/%//points.jsonl}" | sed -e 's/^{"index":\([0-9]*\),"point":"\(.*\)"}$/\1\t\2/' | sort -n | emit "$out"
    ;;
  *) echo "fake coresim: study|merge" >&2; exit 2 ;;
esac
