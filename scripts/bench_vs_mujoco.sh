#!/usr/bin/env bash
# coresim's tick against MuJoCo's mj_step on the same rover, in one run, pinned to one core.
#   scripts/bench_vs_mujoco.sh [CPU]        (CPU: the core to pin to, default 1)
# Exports the bundled Rocky 8 (assets/scenarios/rocky8_flat.ron) with `coresim export mjcf`, times
# MuJoCo on it (scripts/bench_mujoco.py: median of repeats of many steps), then coresim's criterion
# `tick` bench, then MuJoCo again (the two MuJoCo runs' repeats pooled, so a change of load during the
# run shows in both), and prints both medians and the ratio coresim / MuJoCo per case. The export is a
# plane with the arm welded, so rough terrain and OSC on the rock are timed for coresim only.
# Skips (exit 0) with a message when Python's `mujoco` package is missing.
set -euo pipefail
cd "$(dirname "$0")/.."
cpu=${1:-1}
if ! python3 -c "import mujoco" 2>/dev/null; then
  echo "bench_vs_mujoco: skipped: the mujoco Python package is not installed (pip install mujoco)"
  exit 0
fi
pin=(taskset -c "$cpu")
command -v taskset >/dev/null || { echo "bench_vs_mujoco: taskset missing, not pinned" >&2; pin=(); }
dir=$(mktemp -d); trap 'rm -rf "$dir"' EXIT

cargo build --release --quiet
target/release/coresim export mjcf assets/scenarios/rocky8_flat.ron -o "$dir/rocky8.xml" >&2
echo "MuJoCo $(python3 -c 'import mujoco; print(mujoco.__version__)'), pinned to CPU $cpu" >&2
"${pin[@]}" python3 scripts/bench_mujoco.py "$dir/rocky8.xml" >"$dir/mujoco.1"
"${pin[@]}" cargo bench --quiet --bench tick -- --noplot --warm-up-time 1 --measurement-time 4 \
  '^tick/(rest|sliding|rough|osc_rock)$' | tee "$dir/criterion" >&2
"${pin[@]}" python3 scripts/bench_mujoco.py "$dir/rocky8.xml" >"$dir/mujoco.2"

python3 - "$dir" <<'EOF'
import re, sys
d = sys.argv[1]
unit = {"ns": 1e-3, "µs": 1.0, "us": 1.0, "ms": 1e3}
coresim = {}
name = None
for line in open(f"{d}/criterion"):
    m = re.match(r"^(tick/\S+)", line)
    if m:
        name = m.group(1)
    t = re.search(r"time:\s+\[\S+ \S+ (\S+) (\S+) \S+ \S+\]", line)
    if t and name:
        coresim[name.split("/")[1]] = float(t.group(1)) * unit[t.group(2)]
        name = None
mujoco = {}
for f in ("mujoco.1", "mujoco.2"):
    for line in open(f"{d}/{f}"):
        case, median, lo, hi = line.split()
        mujoco.setdefault(case, []).append(float(median))
print(f"{'case':<10} {'coresim µs':>11} {'MuJoCo µs':>10} {'ratio':>6}")
for case in ("rest", "sliding", "rough", "osc_rock"):
    c = coresim.get(case)
    runs = sorted(mujoco.get(case, []))
    m = sum(runs) / len(runs) if runs else None
    cs = f"{c:11.2f}" if c is not None else f"{'—':>11}"
    ms = f"{m:10.2f}" if m is not None else f"{'n/a':>10}"
    ratio = f"{c / m:6.2f}" if c is not None and m else f"{'—':>6}"
    each = " / ".join(f"{x:.2f}" for x in mujoco.get(case, []))
    print(f"{case:<10} {cs} {ms} {ratio}" + (f"   (MuJoCo runs: {each})" if each else ""))
print("(MuJoCo: the mean of the two runs' medians; rough and OSC on the rock are not exported: plane only, arm welded)")
EOF
