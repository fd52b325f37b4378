#!/usr/bin/env bash
# The Python package as a user installs it, on every CPython that scripts/wheels.sh finds (3.11,
# 3.12, 3.13): the self-contained manylinux wheels built by `scripts/wheels.sh`, then for each
# one, in a mount namespace where the system's libhwy and libsleef are hidden (an empty file
# bind-mounted over each), a fresh venv with the wheel and that interpreter's PyPI pins
# (python/requirements-py3.X.txt: SciPy 1.18 on 3.12+, 1.17 on 3.11), a check that `ldd` of the
# installed module names no system libhwy/libsleef and that the hidden ones really cannot be
# loaded, and the pytest suite run there against the installed package (not the build tree).
# Then, in the CPython 3.12 venv (GIMBAL_DASK_PYTHON), inside the same namespace: the Dask pins
# (python/requirements-dask.txt) and python/tests/test_dask.py, 10^7 rotations on a LocalCluster
# whose workers have less memory than the data (docs/python.md, "Millions of poses on a
# cluster"); GIMBAL_SKIP_DASK=1 skips that step.
# The ctest `python_tests` covers Debian's python3 / NumPy 1.24 / SciPy 1.10 route.
#   bash scripts/test_python.sh          (called by scripts/test.sh)
# Environment: GIMBAL_PY_WORK (default build/py) holds the wheels and the venvs;
# GIMBAL_PY_QUICK="3.13" runs only an import check and a subset of the suite on the versions
# named (default "3.13": it has the same NumPy 2.5.5 / SciPy 1.18.1 pins as 3.12, whose whole
# suite runs; GIMBAL_PY_QUICK= runs the whole suite everywhere); GIMBAL_PY_NO_HIDE=1 skips the namespace (for
# machines without mount namespaces; the ldd check still runs).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
cd "$here"
work=${GIMBAL_PY_WORK:-$here/build/py}
start=$SECONDS
mkdir -p "$work"

# 1. The wheels (GIMBAL_PY_WHEELS_BUILT=1: scripts/test.sh has just made them in "$work/dist").
[ "${GIMBAL_PY_WHEELS_BUILT:-0}" = 1 ] || bash scripts/wheels.sh "$work/dist"
wheels_done=$SECONDS

# 2. The namespace runner: a private mount namespace (root: unshare -m; otherwise a user
#    namespace, unshare -rm) in which every file that ldconfig knows as libhwy*/libsleef* is
#    covered by an empty file, so that loading one fails ("file too short").
empty=$work/empty-lib
: >"$empty"
mapfile -t hidden < <({ command -v ldconfig >/dev/null && ldconfig -p || /sbin/ldconfig -p; } | awk '/lib(hwy|sleef)[^ ]*\.so/ {print $NF}' | xargs -r readlink -f | sort -u)
hide_and_run() {
  if [ "${GIMBAL_PY_NO_HIDE:-0}" = 1 ]; then
    "$@"
    return
  fi
  local ns=(unshare --mount --propagation private)
  [ "$(id -u)" -eq 0 ] || ns=(unshare --map-root-user --mount --propagation private)
  "${ns[@]}" bash -c 'empty=$1; shift; n=$1; shift
    for f in "${@:1:n}"; do mount --bind "$empty" "$f" || exit 97; done
    shift "$n"; exec "$@"' hide "$empty" "${#hidden[@]}" "${hidden[@]}" "$@" ||
    { local rc=$?; [ "$rc" = 97 ] && echo "python: cannot hide the system libraries (GIMBAL_PY_NO_HIDE=1 skips that)" >&2; return "$rc"; }
}

# 3. One wheel in a fresh venv (run inside the namespace): install, prove the system libraries
#    are hidden and not used, run the suite (all of it, or a subset when quick=1).
test_one() {
  local py=$1 fresh=$2 wheel=$3 req=$4 tests=$5 quick=$6 hidden=$7
  if [ "$hidden" = 1 ]; then
    # In a process of its own: once gimbal is imported, its bundled copies are loaded.
    "$py" -c '
import ctypes, sys
for lib in ("libhwy.so.1", "libsleef.so.3"):
    try:
        ctypes.CDLL(lib)
    except OSError as e:
        print(f"   {lib} hidden: {e}")
    else:
        sys.exit(f"{lib} still loads: the system libraries are not hidden")'
  fi
  "$py" -m venv "$fresh"
  "$fresh/bin/pip" install -q "$wheel" -r "$req"
  "$fresh/bin/pip" install -q --no-deps -r "$(dirname "$req")/requirements-nodeps.txt"
  "$fresh/bin/python" - <<'PY'
import glob, os, subprocess, sys
import gimbal, numpy, scipy
assert gimbal.__file__.startswith(sys.prefix), gimbal.__file__
so = glob.glob(os.path.join(os.path.dirname(gimbal.__file__), "_gimbal*.so"))
assert len(so) == 1, so
ldd = subprocess.run(["ldd", so[0]], capture_output=True, text=True, check=True).stdout
assert "not found" not in ldd, ldd
for name in ("libhwy", "libsleef"):
    lines = [l.strip() for l in ldd.splitlines() if name in l]
    assert lines, f"ldd lists no {name}:\n{ldd}"
    for l in lines:
        assert "/gimbal.libs/" in l, f"{name} from outside the wheel: {l}"
    print(f"   ldd: {lines[0]}")
print(f"   gimbal {gimbal.__version__} ({gimbal.batch_target()}) from {gimbal.__file__}; "
      f"NumPy {numpy.__version__}, SciPy {scipy.__version__}")
PY
  local sel=("$tests")
  [ "$quick" = 1 ] && sel=("$tests/test_interface.py" "$tests/test_vs_scipy.py")
  "$fresh/bin/python" -m pytest -q -p no:cacheprovider "${sel[@]}"
}
export -f test_one

# 4. Every wheel.
mapfile -t pythons < <(bash scripts/wheels.sh --pythons 2>/dev/null)
hidden_flag=1
[ "${GIMBAL_PY_NO_HIDE:-0}" = 1 ] && hidden_flag=0
for line in "${pythons[@]}"; do
  minor=${line%% *}
  py=${line#* }
  tag=cp${minor//./}
  t0=$SECONDS
  wheel=$(ls "$work"/dist/gimbal-*-"$tag"-"$tag"-manylinux*.whl)
  fresh=$work/venv-test-$minor
  quick=0
  [[ " ${GIMBAL_PY_QUICK-3.13} " == *" $minor "* ]] && quick=1
  what="the whole suite"
  [ "$quick" = 1 ] && what="import check and test_interface + test_vs_scipy (GIMBAL_PY_QUICK)"
  echo "== python $minor: $(basename "$wheel"), fresh venv, system libhwy/libsleef hidden (${#hidden[@]} files), $what"
  rm -rf "$fresh"
  (cd "$work" && PYTHONDONTWRITEBYTECODE=1 hide_and_run bash -c 'test_one "$@"' test_one \
    "$py" "$fresh" "$wheel" "$here/python/requirements-py$minor.txt" "$here/python/tests" "$quick" "$hidden_flag")
  echo "   python $minor: $((SECONDS - t0)) s"
done
# 5. Dask: gimbal's functions on Dask arrays past the workers' memory, in one venv of the above.
dask_py=${GIMBAL_DASK_PYTHON:-3.12}
dask_venv=$work/venv-test-$dask_py
if [ "${GIMBAL_SKIP_DASK:-0}" = 1 ]; then
  echo "== dask: skipped (GIMBAL_SKIP_DASK=1)"
elif [[ " ${pythons[*]%% *} " != *" $dask_py "* ]] || [ ! -x "$dask_venv/bin/python" ]; then
  echo "== dask: skipped (no CPython $dask_py venv tested above)"
else
  t0=$SECONDS
  echo "== dask on CPython $dask_py: python/requirements-dask.txt into $(basename "$dask_venv"), python/tests/test_dask.py"
  (cd "$work" && PYTHONDONTWRITEBYTECODE=1 hide_and_run bash -c '
    "$1/bin/pip" install -q -r "$2" && "$1/bin/python" -m pytest -q -s -p no:cacheprovider "$3"' dask \
    "$dask_venv" "$here/python/requirements-dask.txt" "$here/python/tests/test_dask.py")
  echo "   dask: $((SECONDS - t0)) s"
fi

# bench/python/run.sh runs in build/py/venv-test: the first one tested.
ln -sfn "venv-test-${pythons[0]%% *}" "$work/venv-test"
echo "== python stage: $((SECONDS - start)) s (wheels $((wheels_done - start)) s, venvs and suites $((SECONDS - wheels_done)) s)"
