#!/usr/bin/env bash
# The main job on a built-in example: install what is missing, build the gimbal tool, and run
# `gimbal demo`, the guided tour of the seed document's worked content. Extra arguments are
# passed to gimbal instead of "demo" (e.g. scripts/demo.sh convert --from euler:rpy --deg 10 20 30).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
cd "$here"
bash scripts/setup.sh >/dev/null
bash scripts/configure.sh build >/dev/null
cmake --build build -j"$(nproc)" --target gimbal_cli >/dev/null
if [ $# -eq 0 ]; then set -- demo; fi
exec build/apps/cli/gimbal "$@"
