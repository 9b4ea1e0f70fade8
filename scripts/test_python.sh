#!/usr/bin/env bash
# The Python package's tests: a virtual environment under target/ (maturin, numpy, pytest, matplotlib
# from PyPI), `pip install ./python` built from source into it (timed), the pytest suite in
# python/tests/ and the slip-boundary example. Run by scripts/test.sh after the Rust tests (it uses
# their target/debug/coresim); needs python3 with venv (scripts/setup.sh installs it).
set -euo pipefail
cd "$(dirname "$0")/.."
venv="${CORESIM_VENV:-target/python-venv}"
[ -x "$venv/bin/python" ] || python3 -m venv "$venv"
# maturin's build backend runs `maturin` from PATH.
export PATH="$PWD/$venv/bin:$PATH"
"$venv/bin/python" -m pip install -q --disable-pip-version-check "maturin>=1.16,<2" numpy pytest matplotlib
start=$(date +%s)
# The build backend is already in the venv, so no isolated environment is downloaded for the build. The
# dev profile (dependencies at opt-level 2) reuses what `cargo test` built before; a plain
# `pip install ./python` builds the release profile (scripts/bench_python.sh times that build).
MATURIN_PEP517_ARGS="--profile dev" \
  "$venv/bin/python" -m pip install -q --disable-pip-version-check --no-build-isolation ./python
echo "pip install ./python (dev profile): $(($(date +%s) - start)) s" >&2
"$venv/bin/python" -m pytest -q python/tests
"$venv/bin/python" examples/python/slip_boundary.py --out out/python/slip_boundary.png
