#!/usr/bin/env bash
# The whole test suite, from a fresh Debian 12 machine: install what is missing, build with
# warnings as errors, run every ctest test (C++, CLI, Python), then the sanitizer build and the
# short fuzz runs. Exit status is non-zero if anything fails.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
cd "$here"
jobs=$(nproc)

bash scripts/setup.sh

echo "== build and test (Release)"
bash scripts/configure.sh build -DGIMBAL_WERROR=ON >/dev/null
cmake --build build -j"$jobs"
ctest --test-dir build --output-on-failure -j"$jobs"
bash scripts/test_python.sh
bash scripts/test_web.sh

if [ "${GIMBAL_SKIP_SANITIZERS:-0}" != 1 ]; then
  echo "== AddressSanitizer + UndefinedBehaviorSanitizer"
  bash scripts/configure.sh build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DGIMBAL_SANITIZE=address,undefined -DGIMBAL_BUILD_PYTHON=OFF >/dev/null
  cmake --build build-asan -j"$jobs"
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
    ctest --test-dir build-asan --output-on-failure -j"$jobs" -LE slow
fi

if [ -f fuzz/run.sh ] && [ "${GIMBAL_SKIP_FUZZ:-0}" != 1 ]; then
  echo "== fuzzing"
  bash fuzz/run.sh
fi
echo "== all tests passed"
