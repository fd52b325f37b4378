#!/usr/bin/env bash
# Self-contained Linux wheels of the Python module, one per CPython found:
#   bash scripts/wheels.sh [OUTDIR]      (default dist/; the finished wheels only)
#   bash scripts/wheels.sh --pythons     (lists the interpreters it would use, "3.X PATH", and exits)
# Interpreters: CPython 3.11 (Debian's /usr/bin/python3.11 when it has its headers and venv,
# else pyenv's), 3.12 and 3.13 (pyenv's newest patch release of each, else python3.X on PATH);
# GIMBAL_PYTHONS="PATH ..." names them instead. One missing is skipped and said; none is an error.
# For each: a build venv (python/requirements-build.txt, made once under build/wheels/ and
# refreshed when the pins change), `python -m build --wheel --no-isolation` (the project's CMake
# through scikit-build-core, incremental in build/wheel-<tag>/, ccache when installed), then
# `auditwheel repair`, which copies the shared Highway and SLEEF that the module links (Debian
# ships no static archives of either) into the wheel's gimbal.libs/ under hashed names, points
# the module's RPATH at them and tags the wheel manylinux_2_X for the oldest glibc whose symbol
# versions it needs (2_35 when built on Debian 12). `auditwheel show` is then run on the result
# and must name a manylinux tag. docs/python.md, "Build, install".
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)

# Prints "3.X PATH" for each interpreter found, oldest first.
find_pythons() {
  if [ -n "${GIMBAL_PYTHONS:-}" ]; then
    local p
    for p in $GIMBAL_PYTHONS; do
      echo "$("$p" -c 'import sys; print("%d.%d" % sys.version_info[:2])') $p"
    done
    return
  fi
  local root="" minor cand
  if command -v pyenv >/dev/null; then root=$(pyenv root); elif [ -d "$HOME/.pyenv" ]; then root=$HOME/.pyenv; fi
  for minor in 3.11 3.12 3.13; do
    cand=""
    # Debian's 3.11 first: it is the one a fresh Debian 12 has (python3-dev, python3-venv).
    if [ "$minor" = 3.11 ] && usable /usr/bin/python3.11; then cand=/usr/bin/python3.11; fi
    if [ -z "$cand" ] && [ -n "$root" ] && [ -d "$root/versions" ]; then
      local v
      v=$(ls "$root/versions" | grep -E "^${minor//./\\.}\.[0-9]+$" | sort -t. -k3,3n | tail -1 || true)
      [ -n "$v" ] && usable "$root/versions/$v/bin/python$minor" && cand=$root/versions/$v/bin/python$minor
    fi
    if [ -z "$cand" ] && command -v "python$minor" >/dev/null && usable "$(command -v "python$minor")"; then
      cand=$(command -v "python$minor")
    fi
    if [ -n "$cand" ]; then echo "$minor $cand"; else echo "wheels: no usable CPython $minor found, skipped" >&2; fi
  done
}

# An interpreter a wheel can be built with: it runs, has venv and its C headers.
usable() {
  [ -x "$1" ] && "$1" - <<'PY' 2>/dev/null
import os, sysconfig, venv, ensurepip
assert os.path.exists(os.path.join(sysconfig.get_paths()["include"], "Python.h"))
PY
}

if [ "${1:-}" = --pythons ]; then
  find_pythons
  exit 0
fi

out=${1:-$here/dist}
mkdir -p "$out"
out=$(cd "$out" && pwd)
work=$here/build/wheels
req=$here/python/requirements-build.txt
mkdir -p "$work"
mapfile -t pythons < <(find_pythons)
((${#pythons[@]})) || { echo "wheels: no CPython 3.11/3.12/3.13 with headers and venv found" >&2; exit 1; }

launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
# One compiler for every interpreter (Debian's python3.11 would otherwise name
# x86_64-linux-gnu-g++, pyenv's g++): the batch engine's objects are then the same for all, and
# ccache compiles them once.
export CXX=${CXX:-$(command -v c++)}
total=$SECONDS
for line in "${pythons[@]}"; do
  minor=${line%% *}
  py=${line#* }
  start=$SECONDS
  tag=cp${minor//./}
  echo "== wheel: CPython $minor ($py)"

  venv=$work/venv-build-$minor
  if [ ! -x "$venv/bin/python" ] || ! cmp -s "$req" "$venv/.requirements" ||
    [ "$(readlink -f "$py")" != "$(cat "$venv/.interpreter" 2>/dev/null)" ]; then
    rm -rf "$venv"
    "$py" -m venv "$venv"
    "$venv/bin/pip" install -q -r "$req"
    cp "$req" "$venv/.requirements"
    readlink -f "$py" >"$venv/.interpreter"
  fi

  raw=$work/raw-$minor
  rm -rf "$raw"
  log=$work/build-$minor.log
  CMAKE_ARGS="${launcher[*]}" CMAKE_BUILD_PARALLEL_LEVEL=${CMAKE_BUILD_PARALLEL_LEVEL:-$(nproc)} \
    "$venv/bin/python" -m build --wheel --no-isolation -o "$raw" "$here" >"$log" 2>&1 ||
    { tail -40 "$log"; echo "wheels: the $minor build failed (log: $log)" >&2; exit 1; }
  built=$SECONDS

  # auditwheel runs patchelf from the venv's bin (PyPI's patchelf wheel).
  rm -f "$out"/gimbal-*-"$tag"-"$tag"-*.whl
  PATH=$venv/bin:$PATH "$venv/bin/auditwheel" repair -w "$out" "$raw"/gimbal-*-"$tag"-"$tag"-linux_*.whl >>"$log" 2>&1 ||
    { tail -20 "$log"; echo "wheels: auditwheel repair failed for $minor (log: $log)" >&2; exit 1; }
  wheel=$(ls "$out"/gimbal-*-"$tag"-"$tag"-manylinux*.whl)
  show=$("$venv/bin/auditwheel" show "$wheel")
  grep -q 'consistent with the following platform tag: "manylinux_' <<<"${show//$'\n'/ }" ||
    { echo "$show"; echo "wheels: auditwheel show names no manylinux tag for $wheel" >&2; exit 1; }
  # The bundled libraries are inside; nothing else beyond the policy's system libraries.
  files=$(unzip -l "$wheel")
  grep -q 'gimbal.libs/libhwy-' <<<"$files" && grep -q 'gimbal.libs/libsleef-' <<<"$files" ||
    { echo "wheels: $wheel does not bundle libhwy and libsleef" >&2; exit 1; }
  echo "   $(basename "$wheel"): build $((built - start)) s, repair $((SECONDS - built)) s"
done
echo "== wheels: ${#pythons[@]} in $out, $((SECONDS - total)) s"
