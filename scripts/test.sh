#!/usr/bin/env bash
# Installs what the tests need, then runs the whole test suite (physics, tools, soil, rendering on the
# CPU adapter), then the window's tests (cargo feature `window`) under Xvfb.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-/tmp}"
cargo test --locked "$@"
cargo test --locked --features window --test window_xvfb
