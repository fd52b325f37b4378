#!/usr/bin/env bash
# The whole test suite, from a fresh Debian 12 machine: install what is missing, build with
# warnings as errors, run every ctest test (C++, CLI, Python), the packages, the docs and the
# web page, then the clang 14 Debug build with the sanitizers, the lint checks and the short
# fuzz runs. Exit status is non-zero if anything fails; the last lines list each stage's time.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
cd "$here"
jobs=$(nproc)

# stage NAME COMMAND...: runs one stage and keeps its wall time for the summary at the end.
timings=()
stage() {
  local name=$1 t0=$SECONDS
  shift
  "$@"
  timings+=("$(printf '%5d s  %s' $((SECONDS - t0)) "$name")")
}
release() {
  echo "== build and test (Release)"
  bash scripts/configure.sh build -DGIMBAL_WERROR=ON >/dev/null
  cmake --build build -j"$jobs"
  ctest --test-dir build --output-on-failure -j"$jobs"
}
# The wheels, then two things side by side: the Python suites (scripts/test_python.sh, one
# process at a time) and the sdist, pip-installed with Debian's Highway/SLEEF/pybind11 hidden
# (scripts/test_sdist.sh, a C++ build; GIMBAL_SKIP_SDIST=1 skips it). Its output follows.
python_and_sdist() {
  bash scripts/wheels.sh "$here/build/py/dist"
  local log=$here/build/sdist-stage.log pid rc=0 sdist_rc=0
  bash scripts/test_sdist.sh >"$log" 2>&1 &
  pid=$!
  GIMBAL_PY_WORK=$here/build/py GIMBAL_PY_WHEELS_BUILT=1 bash scripts/test_python.sh || rc=$?
  wait "$pid" || sdist_rc=$?
  cat "$log"
  [ "$sdist_rc" = 0 ] || echo "== sdist stage FAILED (exit $sdist_rc)" >&2
  [ "$rc" = 0 ] && [ "$sdist_rc" = 0 ]
}
lint() {
  [ "${GIMBAL_SKIP_LINT:-0}" = 1 ] && { echo "== lint: skipped (GIMBAL_SKIP_LINT=1)"; return; }
  echo "== clang-format + clang-tidy"
  bash scripts/lint.sh build
}
fuzz() {
  [ "${GIMBAL_SKIP_FUZZ:-0}" = 1 ] && { echo "== fuzzing: skipped (GIMBAL_SKIP_FUZZ=1)"; return; }
  echo "== fuzzing"
  bash fuzz/run.sh
}

stage "packages (scripts/setup.sh)" bash scripts/setup.sh
stage "Release build and ctest" release
# The .deb (cpack), unpacked into a scratch root, used by a consumer; GIMBAL_SKIP_DEB=1 skips it.
stage ".deb" bash scripts/test_deb.sh
# Every example in README.md and docs/*.md; GIMBAL_SKIP_DOC_EXAMPLES=1 skips it.
stage "doc examples" bash scripts/test_docs_examples.sh
stage "Python wheels, suites and sdist" python_and_sdist
# The API reference (Doxygen, Sphinx), warnings as errors, link check.
stage "API reference" bash scripts/docs.sh
stage "web page" bash scripts/test_web.sh
# clang 14 Debug + ASan/UBSan; GIMBAL_SKIP_CLANG=1 skips it.
stage "clang 14 + sanitizers" bash scripts/test_clang.sh
stage "lint" lint
stage "fuzzing" fuzz
echo "== all tests passed; stage times:"
printf '%s\n' "${timings[@]}"
echo "$(printf '%5d s' "$SECONDS")  in all"
