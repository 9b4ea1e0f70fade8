#!/usr/bin/env bash
# The main job on the bundled default scenario: Rocky 8 on flat Mars ground, arm extended, pushed
# backward at the tool tip with a force ramped past the slip limit. Prints the ground reaction forces
# and the slip time, records every tick, and renders the run to PNG frames (replacing the frames of the
# previous demo run).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-/tmp}"
cargo run --release --quiet -- run assets/scenarios/rocky8_flat.ron \
  --push=-130,0,0 --push-start 0.5 --ramp 5 --duration 6 \
  --record out/demo/run.csv --summary out/demo/summary.json --frames out/demo/frames --fps 25 \
  --overwrite "$@"
