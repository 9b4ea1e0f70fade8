#!/usr/bin/env bash
# Python `step()` overhead per tick against the Rust tick, in the package `pip install ./python`
# builds (release, timed): scripts/bench_python.py; prints the medians. Uses scripts/test_python.sh's venv.
set -euo pipefail
cd "$(dirname "$0")/.."
venv="${CORESIM_VENV:-target/python-venv}"
[ -x "$venv/bin/python" ] || { echo "no $venv: run bash scripts/test_python.sh first" >&2; exit 1; }
export PATH="$PWD/$venv/bin:$PATH"
start=$(date +%s)
"$venv/bin/python" -m pip install -q --disable-pip-version-check --no-build-isolation ./python
echo "pip install ./python (release): $(($(date +%s) - start)) s" >&2
"$venv/bin/python" scripts/bench_python.py "$@"
