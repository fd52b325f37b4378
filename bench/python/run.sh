#!/usr/bin/env bash
# bench_vs_scipy.py twice in one run: Debian's python3 with SciPy 1.10 / NumPy 1.24 and the
# module from the build tree (build/python), then the venv of scripts/test_python.sh with the
# PyPI pins (python/requirements-pypi.txt) and the module from the wheel installed there.
# Extra arguments go to both runs (e.g. --repeats 20 --clock cpu).
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
venv=${GIMBAL_PY_WORK:-$here/build/py}/venv-test
[ -x "$venv/bin/python" ] || { echo "run scripts/test_python.sh first (it makes $venv)"; exit 1; }
echo "=== Debian python3, build tree"
PYTHONPATH=$here/build/python /usr/bin/python3 "$here/bench/python/bench_vs_scipy.py" "$@"
echo
echo "=== venv with the PyPI pins, installed wheel"
(cd /tmp && "$venv/bin/python" "$here/bench/python/bench_vs_scipy.py" "$@")
