#!/usr/bin/env bash
# Installs what the tests need, then runs the whole test suite (physics, tools, soil, rendering on the
# CPU adapter), then the window's tests (cargo feature `window`) under Xvfb, then the Slurm scripts on a
# one-node cluster on this machine (scripts/slurm/test.sh: a design study as 2 shards + merge, compared
# with an unsharded run; it installs slurm-wlm and munge itself, and says SKIPPED where it cannot run),
# then the Python package: built with `pip install ./python` into a venv, its pytest suite and example
# (scripts/test_python.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-/tmp}"
cargo test --locked "$@"
cargo test --locked --features window --test window_xvfb
bin="${CARGO_TARGET_DIR:-target}/debug/coresim"
[ -x "$bin" ] || cargo build --locked
CORESIM="$bin" bash scripts/slurm/test.sh
CORESIM="$bin" bash scripts/test_python.sh
