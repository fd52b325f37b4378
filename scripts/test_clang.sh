#!/usr/bin/env bash
# test_clang.sh: the C++ library, the CLI and their tests built a second time with clang 14
# (Debian's clang++-14, scripts/setup.sh installs it) beside the GCC 12 build, warnings as
# errors, and every ctest test run on it (the `slow` ones too: in a Release build they add
# about 20 s). The batch engine's dispatch targets (SSE4, AVX2, AVX3 as the CPU has them) are
# all exercised, each against the scalar reference and MPFR. The Python module is left out to
# keep the stage short (it builds and passes under clang too, but its bindings add little to
# what the C++ tests cover twice).
#   bash scripts/test_clang.sh [cmake args]   (called by scripts/test.sh; GIMBAL_SKIP_CLANG=1
#                                              skips; e.g. -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
# Environment: GIMBAL_CLANG_BUILD (default build-clang) is the build folder.
set -euo pipefail
if [ "${GIMBAL_SKIP_CLANG:-0}" = 1 ]; then
  echo "== clang 14 build: skipped (GIMBAL_SKIP_CLANG=1)"
  exit 0
fi
here=$(cd "$(dirname "$0")/.." && pwd)
cd "$here"
build=${GIMBAL_CLANG_BUILD:-build-clang}
jobs=$(nproc)
start=$SECONDS
echo "== clang 14 build and test (Release: C++ library, CLI, their tests)"

if ! command -v clang++-14 >/dev/null; then
  echo "test_clang: clang++-14 not found (scripts/setup.sh installs Debian's clang)" >&2
  exit 1
fi
bash scripts/configure.sh "$build" -DCMAKE_CXX_COMPILER=clang++-14 -DGIMBAL_WERROR=ON \
  -DGIMBAL_BUILD_PYTHON=OFF -DGIMBAL_BUILD_BENCH=OFF "$@" >/dev/null
cmake --build "$build" -j"$jobs"
ctest --test-dir "$build" --output-on-failure -j"$jobs"
echo "test_clang: passed in $((SECONDS - start)) s"
