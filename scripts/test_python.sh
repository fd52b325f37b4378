#!/usr/bin/env bash
# The Python package as a user installs it: a venv from Debian's /usr/bin/python3 with the
# current PyPI releases pinned in python/requirements-pypi.txt, `python -m build --wheel` (the
# project's CMake driven by scikit-build-core), the wheel installed into a fresh venv, and the
# pytest suite run there against the installed package (not the build tree). The ctest
# `python_tests` covers Debian's python3 / NumPy 1.24 / SciPy 1.10 route.
#   bash scripts/test_python.sh          (called by scripts/test.sh)
# Environment: GIMBAL_PY_WORK (default build/py) holds the venvs and the wheel.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
cd "$here"
work=${GIMBAL_PY_WORK:-$here/build/py}
req=$here/python/requirements-pypi.txt
start=$SECONDS
mkdir -p "$work"

# 1. The tools venv (build, scikit-build-core, pybind11 and the test packages), made once and
#    refreshed when the pins change.
tools=$work/venv-tools
stamp=$tools/.requirements
if [ ! -x "$tools/bin/python" ] || ! cmp -s "$req" "$stamp"; then
  echo "== python: tools venv ($tools)"
  rm -rf "$tools"
  /usr/bin/python3 -m venv "$tools"
  "$tools/bin/pip" install -q -r "$req"
  cp "$req" "$stamp"
fi

# 2. The wheel, built without isolation from the pinned tools (incremental in build/wheel-*).
echo "== python: wheel"
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
rm -rf "$work/dist"
CMAKE_ARGS="${launcher[*]}" CMAKE_BUILD_PARALLEL_LEVEL=${CMAKE_BUILD_PARALLEL_LEVEL:-$(nproc)} \
  "$tools/bin/python" -m build --wheel --no-isolation -o "$work/dist" . >"$work/wheel.log" 2>&1 ||
  { tail -40 "$work/wheel.log"; exit 1; }
wheel=$(ls "$work"/dist/gimbal-*.whl)
echo "   $(basename "$wheel")"

# 3. A fresh venv with the wheel and the pinned test packages only.
echo "== python: fresh venv, wheel installed"
fresh=$work/venv-test
rm -rf "$fresh"
/usr/bin/python3 -m venv "$fresh"
grep -E '^(numpy|scipy|pytest|hypothesis|transforms3d)==' "$req" >"$work/test-requirements.txt"
"$fresh/bin/pip" install -q "$wheel" -r "$work/test-requirements.txt"

# 4. The suite against the installed package: run from outside the source tree, so `import
#    gimbal` can only find the venv's copy (checked).
echo "== python: pytest against the installed wheel"
cd "$work"
"$fresh/bin/python" - <<'PY'
import gimbal, numpy, scipy, sys
assert gimbal.__file__.startswith(sys.prefix), gimbal.__file__
print(f"   gimbal {gimbal.__version__} from {gimbal.__file__}; NumPy {numpy.__version__}, SciPy {scipy.__version__}")
PY
PYTHONDONTWRITEBYTECODE=1 "$fresh/bin/python" -m pytest -q -p no:cacheprovider "$here/python/tests"
echo "== python stage: $((SECONDS - start)) s"
