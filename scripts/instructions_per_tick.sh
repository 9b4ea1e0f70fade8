#!/usr/bin/env bash
# Instructions per physics tick of a coresim binary on a scenario, by callgrind: the difference of a
# 7 s and a 2 s run divided by the ticks between them, so start-up (loading, compiling, settling)
# cancels. Repeatable for the same binary and inputs whatever else the machine is doing.
#   scripts/instructions_per_tick.sh target/release/coresim assets/scenarios/rocky8_flat.ron [ARGS...]
set -euo pipefail
bin=$1; scenario=$2; shift 2
command -v valgrind >/dev/null || { echo "needs valgrind (apt-get install valgrind)" >&2; exit 1; }
dir=$(mktemp -d); trap 'rm -rf "$dir"' EXIT
total() {
  local s=$1; shift
  valgrind --tool=callgrind --callgrind-out-file="$dir/cg.$s" "$bin" run "$scenario" --duration "$s" "$@" \
    >/dev/null 2>"$dir/log.$s"
  grep -m1 -oE 'Collected : [0-9]+' "$dir/log.$s" | grep -oE '[0-9]+'
}
long=$(total 7 "$@"); short=$(total 2 "$@")
rate=$(grep -oE 'tick_rate_hz: *[0-9]+' "$scenario" | grep -oE '[0-9]+' || echo 1000)
echo $(( (long - short) / (5 * rate) ))
