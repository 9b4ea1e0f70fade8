#!/usr/bin/env bash
# Python `step()` overhead per tick against the Rust tick, in the package `pip install ./python`
# built (release): scripts/bench_python.py; prints the medians. Uses scripts/test_python.sh's venv.
set -euo pipefail
cd "$(dirname "$0")/.."
venv="${CORESIM_VENV:-target/python-venv}"
[ -x "$venv/bin/python" ] || { echo "no $venv: run bash scripts/test_python.sh first" >&2; exit 1; }
"$venv/bin/python" scripts/bench_python.py "$@"
