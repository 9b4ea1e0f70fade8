#!/usr/bin/env bash
# Issue 19 item 6: the paced run with frames at default priority beside the bare loop under the same
# rendering load. Runs `coresim run rocky8_flat.ron --realtime --frames` for SECONDS (default 30) and,
# at the same time, examples/pacing_probe's bare sleep-then-spin loop (also default priority), so
# both see the same renderer and the same other load; prints p50/p99/p99.9, deadlines skipped and
# frames dropped of each, and the physics thread's p99.9 over the bare loop's (target <= 2).
#
#   scripts/bench_frames_priority.sh [SECONDS] [CORESIM_BINARY] [CPUS]
#
# CPUS (a taskset list, e.g. 1) confines the run, its renderer and the bare loop to those CPUs, so the
# renderer competes with the physics for one core as it does on a quiet 2-core machine.
#
# Build first: cargo build && cargo build --example pacing_probe (the dev profile is optimised).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-30}"
bin="${2:-target/debug/coresim}"
probe=target/debug/examples/pacing_probe
on=()
if [ -n "${3:-}" ]; then on=(taskset -c "$3"); fi
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
"${on[@]}" "$bin" run assets/scenarios/rocky8_flat.ron --realtime --duration "$seconds" \
    --frames "$out/frames" --summary "$out/run.json" >"$out/run.txt" 2>&1 &
run=$!
sleep 1 # the bare loop starts once the renderer is up
"${on[@]}" "$probe" --seconds "$((seconds - 2))" --json "$out/bare.json" >/dev/null
wait "$run"
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
python3 - "$out/run.json" "$out/bare.json" <<'PY'
import json, sys
run = json.load(open(sys.argv[1]))
bare = json.load(open(sys.argv[2]))
bare = bare.get("bare", bare)
def row(name, p, extra=""):
    print(f"| {name} | {p['p50_s']*1e6:.1f} µs | {p['p99_s']*1e3:.3f} ms | {p['p999_s']*1e3:.3f} ms "
          f"| {p['max_s']*1e3:.1f} ms | {p['late_ticks']} | {p['skipped_deadlines']} |{extra}")
print("| loop | p50 | p99 | p99.9 | max | late ticks | skipped | frames dropped |")
print("|---|---|---|---|---|---|---|---|")
row("coresim run --realtime --frames (physics thread)", run["pacing"], f" {run['frames_dropped']} |")
row("bare loop beside it", bare, " – |")
print(f"p99.9 ratio physics / bare: {run['pacing']['p999_s'] / bare['p999_s']:.2f} (target <= 2)")
PY
