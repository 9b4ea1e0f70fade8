#!/usr/bin/env bash
# Study throughput, points per minute (wall clock) and CPU seconds per point, of a coresim binary on
#   - a 100-point slip-test plan: Rocky 8 on flat ground, static μ 0.3–0.8 × the arm mount's lateral
#     offset ±0.14 m, each point the slip force backward at the tool tip (10 bisections of ramped and
#     held pushes, tool and rock removed);
#   - the bundled assets/studies/tool_choice.ron (12 points of min-mass and max-preload bisections).
#   scripts/study_throughput.sh [BINARY] [THREADS]     (defaults: target/release/coresim, 2)
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-target/release/coresim}; threads=${2:-2}
dir=$(mktemp -d); trap 'rm -rf "$dir"' EXIT
cat >"$dir/slip100.ron" <<EOF
Study(
    name: "slip test, 100 points",
    scenario: "$PWD/assets/scenarios/rocky8_flat.ron",
    set: ["friction.dynamic_mu=0.3"],
    factors: [
        (path: "friction.static_mu", levels: Range(from: 0.3, to: 0.8, count: 10)),
        (path: "arm.mount_m[1]", levels: Range(from: -0.14, to: 0.14, count: 10)),
    ],
    design: Grid,
    responses: [SlipForce(direction: (-1.0, 0.0, 0.0), with_tool: false)],
)
EOF
for plan in "$dir/slip100.ron" assets/studies/tool_choice.ron; do
  /usr/bin/time -f "%e %U %S" -o "$dir/time" "$bin" study "$plan" --threads "$threads" \
    --out "$dir/out.$(basename "$plan" .ron)" >/dev/null 2>&1
  points=$(($(wc -l <"$dir/out.$(basename "$plan" .ron)/study.csv") - 1))
  read -r wall user sys <"$dir/time"
  awk -v p="$points" -v w="$wall" -v u="$user" -v s="$sys" -v n="$(basename "$plan")" -v t="$threads" \
    'BEGIN { printf "%s: %d points in %.1f s on %d threads: %.0f points/min; %.3f CPU s per point\n",
             n, p, w, t, 60 * p / w, (u + s) / p }'
done
