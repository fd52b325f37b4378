#!/usr/bin/env bash
# A Python benchmark twice in one run: Debian's python3 with SciPy 1.10 / NumPy 1.24 and the
# module from the build tree (build/python), then the CPython 3.12 venv of
# scripts/test_python.sh (build/py/venv-test-3.12: the wheel installed there with the PyPI pins
# of python/requirements-py3.12.txt, SciPy 1.18 / NumPy 2.5).
#   bash bench/python/run.sh [SCRIPT] [ARGS...]
# SCRIPT: a file name in bench/python/ (default bench_vs_scipy.py; bench_floor.py is issue 24's
# table of every function against SciPy and the streaming floor). ARGS go to both runs (e.g.
# --repeats 20). GIMBAL_PY_WORK (default build/py) is where scripts/test_python.sh put its venvs;
# GIMBAL_BENCH_VENV names another venv with gimbal, NumPy and SciPy installed.
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
script=bench_vs_scipy.py
if [ $# -gt 0 ] && [[ "$1" == *.py ]]; then
  script=$1
  shift
fi
[ -f "$here/bench/python/$script" ] || { echo "no bench/python/$script"; exit 1; }
venv=${GIMBAL_BENCH_VENV:-${GIMBAL_PY_WORK:-$here/build/py}/venv-test-3.12}
[ -x "$venv/bin/python" ] || {
  echo "no $venv: run scripts/test_python.sh first (it makes build/py/venv-test-3.X), or set GIMBAL_BENCH_VENV"
  exit 1
}
[ -d "$here/build/python/gimbal" ] || { echo "no build/python: build the module first (README, 'Build and install by hand')"; exit 1; }
echo "=== Debian python3, build tree"
PYTHONPATH=$here/build/python /usr/bin/python3 "$here/bench/python/$script" "$@"
echo
echo "=== $(basename "$venv") with the PyPI pins, installed wheel"
(cd /tmp && "$venv/bin/python" "$here/bench/python/$script" "$@")
