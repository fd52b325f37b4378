#!/usr/bin/env bash
# configure.sh BUILD_DIR [extra cmake args...]: configures gimbal with Debian's own python3
# (not whichever python3 comes first on PATH), so the module matches python3-numpy.
set -euo pipefail
build=${1:?usage: configure.sh BUILD_DIR [cmake args]}
shift
here=$(cd "$(dirname "$0")/.." && pwd)
cmake --no-warn-unused-cli -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release \
  -DPython3_EXECUTABLE=/usr/bin/python3 -DPYTHON_EXECUTABLE=/usr/bin/python3 "$@"
