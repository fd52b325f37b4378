#!/usr/bin/env bash
# test_clang.sh: the second compiler and the run-time checks in one build. The C++ library and
# its tests built again with clang 14 (Debian's clang++-14, scripts/setup.sh installs
# it) beside the GCC 12 Release build: warnings as errors, Debug (no NDEBUG: GIMBAL_ASSERT on;
# -O1 without debug information keeps it fast), AddressSanitizer (leak checks on) +
# UndefinedBehaviorSanitizer, and every ctest test but the `slow` ones run on it. The batch
# engine's dispatch targets (SSE4, AVX2, AVX3 as the CPU has them) are all exercised, each
# against the scalar reference and MPFR. The Python module is left out: a sanitized extension
# cannot be loaded by an uninstrumented python3, and the C++ tests cover what it calls. (GCC's
# ASan build of the same sources compiles about 2x slower than clang's, hence clang here.)
#   bash scripts/test_clang.sh [cmake args]   (called by scripts/test.sh; GIMBAL_SKIP_CLANG=1 or
#                                              GIMBAL_SKIP_SANITIZERS=1 skips it)
# Environment: GIMBAL_CLANG_BUILD (default build-clang) is the build folder; GIMBAL_CLANG_MODE=
# release builds a plain clang Release build instead and runs every test, the `slow` ones too.
set -euo pipefail
if [ "${GIMBAL_SKIP_CLANG:-0}" = 1 ] || [ "${GIMBAL_SKIP_SANITIZERS:-0}" = 1 ]; then
  echo "== clang 14 + sanitizers: skipped (GIMBAL_SKIP_CLANG / GIMBAL_SKIP_SANITIZERS)"
  exit 0
fi
here=$(cd "$(dirname "$0")/.." && pwd)
cd "$here"
build=${GIMBAL_CLANG_BUILD:-build-clang}
jobs=$(nproc)
start=$SECONDS

if ! command -v clang++-14 >/dev/null; then
  echo "test_clang: clang++-14 not found (scripts/setup.sh installs Debian's clang)" >&2
  exit 1
fi
common=(-DCMAKE_CXX_COMPILER=clang++-14 -DGIMBAL_WERROR=ON -DGIMBAL_BUILD_PYTHON=OFF
  -DGIMBAL_BUILD_BENCH=OFF)
if [ "${GIMBAL_CLANG_MODE:-sanitize}" = release ]; then
  echo "== clang 14 build and test (Release: C++ library, CLI, their tests)"
  bash scripts/configure.sh "$build" "${common[@]}" -DGIMBAL_SANITIZE= "$@" >/dev/null
  cmake --build "$build" -j"$jobs"
  ctest --test-dir "$build" --output-on-failure -j"$jobs"
else
  echo "== clang 14, Debug (GIMBAL_ASSERT on) + AddressSanitizer + UndefinedBehaviorSanitizer"
  # The CLI and its tests, and the one-header units, are left to the GCC build here (the
  # fuzzers run the CLI's row parser under both sanitizers), to keep the stage short.
  # On a CPU without AVX-512 the AVX-512 kernels cannot run, so they are not compiled here
  # (the GCC build compiles every target); where the CPU has it, they are built and tested.
  disabled=HWY_SSSE3
  grep -qw avx512f /proc/cpuinfo 2>/dev/null || disabled="HWY_SSSE3|HWY_AVX3|HWY_AVX3_DL"
  bash scripts/configure.sh "$build" "${common[@]}" -DCMAKE_BUILD_TYPE=Debug \
    "-DCMAKE_CXX_FLAGS_DEBUG=-O1" -DGIMBAL_SANITIZE=address,undefined \
    -DGIMBAL_BUILD_CLI=OFF -DGIMBAL_HEADER_CHECK=OFF \
    "-DGIMBAL_BATCH_DISABLED_TARGETS=$disabled" "$@" >/dev/null
  cmake --build "$build" -j"$jobs"
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
    ctest --test-dir "$build" --output-on-failure -j"$jobs" -LE slow
fi
echo "test_clang: passed in $((SECONDS - start)) s"
