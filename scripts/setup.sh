#!/usr/bin/env bash
# Installs what coresim needs beyond a Rust toolchain: a CPU Vulkan/GL driver for headless rendering
# (Mesa's lavapipe and llvmpipe), and for the window's tests a virtual X display (Xvfb) with the X
# libraries winit loads, and python3 with venv for the Python package. Safe to run again; installs only what is missing.
set -euo pipefail

packages=(mesa-vulkan-drivers libegl1 libegl-mesa0 libgl1-mesa-dri
  xvfb xauth libx11-xcb1 libxcursor1 libxi6 libxrandr2 libxkbcommon-x11-0)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# The Python package's tests (scripts/test_python.sh) need python3 with venv (Debian's python3-venv).
if ! python3 -c 'import venv, ensurepip' >/dev/null 2>&1; then
  missing+=(python3 python3-venv)
fi
if [ ${#missing[@]} -gt 0 ]; then
  echo "coresim setup: installing ${missing[*]}" >&2
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
if ! command -v cargo >/dev/null 2>&1; then
  echo "coresim setup: cargo not found. Install Rust >= 1.95 with rustup (https://rustup.rs) and run again." >&2
  exit 1
fi
