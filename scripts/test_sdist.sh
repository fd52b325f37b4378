#!/usr/bin/env bash
# test_sdist.sh: the sdist installed as a user without Highway, SLEEF or pybind11 would install
# it. `scripts/sdist.sh` makes it; then, in a private mount namespace whose /usr is an overlay
# that removes every file of Debian's libhwy-dev, libhwy1, libsleef-dev, libsleef3, pybind11-dev
# and python3-pybind11 (whiteouts over /usr: the headers, libraries, CMake and pkg-config files
# are not there at all), a fresh venv gets the sdist's build requirements (its pyproject.toml:
# scikit-build-core and pybind11) from PyPI and runs `pip install gimbal-<version>.tar.gz`, in
# which CMake builds the bundled Highway and SLEEF from the sdist's third_party/ (the log must
# say so), then the module. The installed
# package is checked there: imported from the venv, its `ldd` names no libhwy/libsleef (both
# linked statically) and it exports none of their symbols, and a handful of conversions against SciPy and closed formulas (every
# convention, large angles for SLEEF's sin/cos, quaternions, poses), with NumPy and SciPy from
# that interpreter's pins. Only the library and the module are built (pyproject.toml), Release,
# -j$(nproc), ccache when installed (its base_dir set to the work folder, so a second run hits).
#   bash scripts/test_sdist.sh
# Measured on the project machine (2 cores, load about 3): 84 s with ccache warm (the pip
# install 64 s, most of it the module's LTO link and the three CMake configures); 4 min 13 s
# with CCACHE_DISABLE=1 (pip install 217 s: Highway 11 s, SLEEF 24 s, the rest gimbal's batch
# engine and module), 4 min 8 s of CPU.
# Environment: GIMBAL_SKIP_SDIST=1 skips it; GIMBAL_SDIST_PYTHON (default 3.12, else the first
# interpreter scripts/wheels.sh finds) picks the CPython; GIMBAL_SDIST_NO_HIDE=1 runs without
# the namespace (needs root and overlayfs otherwise); GIMBAL_SDIST_WORK (default build/sdist-test).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
cd "$here"
if [ "${GIMBAL_SKIP_SDIST:-0}" = 1 ]; then echo "== sdist: skipped (GIMBAL_SKIP_SDIST=1)"; exit 0; fi
fail() { echo "test_sdist: FAILED: $*" >&2; exit 1; }
start=$SECONDS
work=${GIMBAL_SDIST_WORK:-$here/build/sdist-test}
rm -rf "$work"
mkdir -p "$work/tmp"

bash scripts/sdist.sh "$work/dist"
sdist=$(ls "$work"/dist/gimbal-*.tar.gz)
sdist_done=$SECONDS

want=${GIMBAL_SDIST_PYTHON:-3.12}
mapfile -t pythons < <(bash scripts/wheels.sh --pythons 2>/dev/null)
((${#pythons[@]})) || fail "no CPython with venv found"
line=${pythons[0]}
for l in "${pythons[@]}"; do [ "${l%% *}" = "$want" ] && line=$l; done
minor=${line%% *}
py=${line#* }
req=$here/python/requirements-py$minor.txt

# The whiteouts: a character device 0/0 in an overlay's upper layer hides that path below it.
hide=(libhwy-dev libhwy1 libsleef-dev libsleef3 pybind11-dev python3-pybind11)
wh=$work/whiteouts
nwh=0
if [ "${GIMBAL_SDIST_NO_HIDE:-0}" != 1 ]; then
  [ "$(id -u)" -eq 0 ] || fail "hiding the system's packages needs root (GIMBAL_SDIST_NO_HIDE=1 runs without)"
  mkdir -p "$wh"
  for pkg in "${hide[@]}"; do
    dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || continue
    while read -r f; do
      case $f in /usr/*) ;; *) continue ;; esac
      [ -f "$f" ] || [ -L "$f" ] || continue
      r=${f#/usr/}
      mkdir -p "$wh/$(dirname "$r")"
      [ -e "$wh/$r" ] || { mknod "$wh/$r" c 0 0; nwh=$((nwh + 1)); }
    done < <(dpkg -L "$pkg")
  done
fi
run_hidden() {
  if [ "${GIMBAL_SDIST_NO_HIDE:-0}" = 1 ]; then "$@"; return; fi
  unshare --mount --propagation private bash -c 'wh=$1; shift
    mount -t overlay overlay -o "lowerdir=$wh:/usr" /usr || exit 97
    exec "$@"' hide "$wh" "$@" ||
    { local rc=$?; [ "$rc" = 97 ] && echo "test_sdist: cannot mount the overlay (GIMBAL_SDIST_NO_HIDE=1 runs without)" >&2; return "$rc"; }
}

inside() {
  local py=$1 sdist=$2 req=$3 work=$4 hidden=$5 here=$6
  set -euo pipefail
  if [ "$hidden" = 1 ]; then
    for f in /usr/include/hwy/highway.h /usr/include/x86_64-linux-gnu/sleef.h /usr/include/pybind11/pybind11.h \
      /usr/lib/x86_64-linux-gnu/cmake/hwy/hwy-config.cmake /usr/lib/cmake/pybind11/pybind11Config.cmake; do
      [ ! -e "$f" ] || { echo "$f is still there" >&2; return 1; }
    done
    "$py" -c 'import ctypes
for lib in ("libhwy.so.1", "libsleef.so.3"):
    try:
        ctypes.CDLL(lib)
    except OSError as e:
        print(f"   {lib}: {e}")
    else:
        raise SystemExit(f"{lib} still loads")'
  fi
  local t0=$SECONDS
  "$py" -m venv "$work/venv"
  # The build requirements: the sdist's own pyproject.toml [build-system] requires, from PyPI
  # (at python/requirements-build.txt's versions), into the fresh venv, which is what pip's
  # isolated build would install into a temporary one; here its path stays the same from run
  # to run, so that ccache (base_dir: the work folder) hits the module's objects too.
  local requires
  requires=$(tar xzf "$sdist" -O --wildcards 'gimbal-*/pyproject.toml' | "$work/venv/bin/python" -c '
import sys, tomllib
print("\n".join(tomllib.loads(sys.stdin.read())["build-system"]["requires"]))')
  mapfile -t requires <<<"$requires"
  "$work/venv/bin/pip" install -q -c "$here/python/requirements-build.txt" "${requires[@]}"
  echo "   build requirements from PyPI: $("$work/venv/bin/pip" list --format=freeze 2>/dev/null |
    grep -iE '^(scikit.build.core|pybind11)==' | tr '\n' ' ')"
  # The build: CMake and the compilers from the system, Highway and SLEEF from the sdist.
  local launcher=""
  command -v ccache >/dev/null && launcher=-DCMAKE_CXX_COMPILER_LAUNCHER=ccache
  TMPDIR=$work/tmp CCACHE_BASEDIR=$work CMAKE_ARGS="$launcher" \
    CMAKE_BUILD_PARALLEL_LEVEL=${CMAKE_BUILD_PARALLEL_LEVEL:-$(nproc)} \
    "$work/venv/bin/pip" install -v --no-build-isolation --no-cache-dir "$sdist" >"$work/install.log" 2>&1 ||
    { tail -40 "$work/install.log"; echo "pip install of the sdist failed (log: $work/install.log)" >&2; return 1; }
  grep -q "gimbal: Highway bundled 1.0.3, SLEEF bundled 3.5.1" "$work/install.log" ||
    { grep "gimbal: " "$work/install.log" >&2; echo "the build did not use the bundled Highway and SLEEF" >&2; return 1; }
  grep "gimbal: .*built in\|gimbal: Highway" "$work/install.log" | sed 's/^.*-- /   /'
  echo "   pip install of the sdist: $((SECONDS - t0)) s"
  "$work/venv/bin/pip" install -q $(grep -E '^(numpy|scipy)==' "$req")
  "$work/venv/bin/python" - <<'PY'
import glob, os, subprocess, sys
import numpy as np
from scipy.spatial.transform import Rotation
import gimbal

assert gimbal.__file__.startswith(sys.prefix), gimbal.__file__
so = glob.glob(os.path.join(os.path.dirname(gimbal.__file__), "_gimbal*.so"))
assert len(so) == 1, so
ldd = subprocess.run(["ldd", so[0]], capture_output=True, text=True, check=True).stdout
assert "not found" not in ldd and "libhwy" not in ldd and "libsleef" not in ldd, ldd
# Linked in, and kept private (--exclude-libs): the module exports none of their symbols.
dyn = subprocess.run(["nm", "-D", "--defined-only", so[0]], capture_output=True, text=True, check=True).stdout
leaked = [l for l in dyn.splitlines() if "Sleef_" in l or "hwy" in l]
assert not leaked, leaked[:5]
rng = np.random.default_rng(20240611)
g = rng.standard_normal((20000, 4))
q = g / np.linalg.norm(g, axis=1, keepdims=True)
R = gimbal.quaternion_to_matrix(q)
worst = {"quaternion -> matrix": np.abs(R - Rotation.from_quat(q).as_matrix()).max()}
# Every convention, both ways, where the decomposition is unique (the suite's rule).
angle, rot = 0.0, 0.0
for seq in gimbal.conventions():
    a = gimbal.matrix_to_euler(R, seq)
    ref = Rotation.from_matrix(R).as_euler(seq)
    mid = ref[:, 1] if seq[0] != seq[2] else ref[:, 1] - np.pi / 2  # proper Euler: sin(middle)
    unique = np.abs(np.cos(mid)) > 1e-3
    d = np.abs((a - ref + np.pi) % (2 * np.pi) - np.pi)[unique]
    angle = max(angle, d.max())
    rot = max(rot, np.abs(gimbal.euler_to_matrix(a, seq) - R).max())
worst["matrix -> euler (24 conventions)"] = angle
worst["euler -> matrix round trip"] = rot
# Angles far outside [-pi, pi]: the batch engine's sin/cos hand these to SLEEF.
big = rng.uniform(-1e6, 1e6, (20000, 3))
worst["euler -> matrix, |angles| up to 1e6"] = np.abs(
    gimbal.euler_to_matrix(big, "ZYX") - Rotation.from_euler("ZYX", big).as_matrix()).max()
t = rng.uniform(-10, 10, (20000, 3))
p = rng.uniform(-1, 1, (20000, 3))
P = gimbal.pose_from_components(t, q)
worst["pose apply (R p + t)"] = np.abs(gimbal.pose_apply(P, p) - (np.einsum("nij,nj->ni", R, p) + t)).max()
bars = {"quaternion -> matrix": 1e-14, "matrix -> euler (24 conventions)": 1e-12,
        "euler -> matrix round trip": 1e-14, "euler -> matrix, |angles| up to 1e6": 1e-14,
        "pose apply (R p + t)": 1e-13}
for k, v in worst.items():
    print(f"   {k}: {v:.2g} (bar {bars[k]:g})")
    assert v <= bars[k], (k, v)
print(f"   gimbal {gimbal.__version__} ({gimbal.batch_target()}) from {gimbal.__file__}, "
      f"NumPy {np.__version__}; ldd: no libhwy, no libsleef; none of their symbols exported")
PY
}
export -f inside

hidden_flag=1
[ "${GIMBAL_SDIST_NO_HIDE:-0}" = 1 ] && hidden_flag=0
echo "== sdist on CPython $minor: $(basename "$sdist") into a fresh venv, Debian's Highway, SLEEF and pybind11 hidden ($nwh files)"
run_hidden bash -c 'inside "$@"' inside "$py" "$sdist" "$req" "$work" "$hidden_flag" "$here" || fail "see above"
echo "== sdist passed ($((SECONDS - start)) s: sdist $((sdist_done - start)) s, install and checks $((SECONDS - sdist_done)) s)"
