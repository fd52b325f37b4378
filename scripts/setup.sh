#!/usr/bin/env bash
# Installs, from Debian 12's packages, whatever gimbal's build, tests and benchmarks need and
# this machine lacks. Safe to run again: it calls apt-get only for missing packages.
set -euo pipefail

packages=(
  build-essential cmake pkg-config ccache
  libgtest-dev libgmock-dev libbenchmark-dev
  libeigen3-dev libhwy-dev libsleef-dev libcli11-dev libmpfr-dev
  pybind11-dev python3-pybind11 python3-numpy python3-scipy python3-pytest python3-transforms3d
  python3-hypothesis
  python3-venv
  python3-dev
  clang libclang-rt-14-dev clang-format-14 clang-tidy-14
  # the C++ API reference (scripts/docs.sh)
  doxygen
  # web page (scripts/web.sh, scripts/test_web.sh): clang's wasm32-wasi target, headless Chromium
  lld-14 wasi-libc libc++-14-dev-wasm32 libc++abi-14-dev-wasm32 libclang-rt-14-dev-wasm32 binaryen
  chromium fonts-dejavu-core
)
# Node.js and npm for the web page's tests, from Debian unless a node is already installed.
command -v node >/dev/null || packages+=(nodejs npm)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "setup: all packages present"
fi
