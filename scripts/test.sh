#!/usr/bin/env bash
# The whole test suite, from a fresh Debian 12 machine: install what is missing, build with
# warnings as errors, run every ctest test (C++, CLI, Python), then the Debug sanitizer
# build, the lint checks and the short fuzz runs. Exit status is non-zero if anything fails.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
cd "$here"
jobs=$(nproc)

bash scripts/setup.sh

echo "== build and test (Release)"
bash scripts/configure.sh build -DGIMBAL_WERROR=ON >/dev/null
cmake --build build -j"$jobs"
ctest --test-dir build --output-on-failure -j"$jobs"
bash scripts/test_deb.sh    # the .deb (cpack), unpacked into a scratch root, used by a consumer; GIMBAL_SKIP_DEB=1 skips it
bash scripts/test_docs_examples.sh  # every example in README.md and docs/*.md; GIMBAL_SKIP_DOC_EXAMPLES=1 skips it
bash scripts/test_python.sh
bash scripts/docs.sh        # the API reference (Doxygen, Sphinx), warnings as errors, link check
bash scripts/test_web.sh
bash scripts/test_clang.sh  # GIMBAL_SKIP_CLANG=1 skips it

if [ "${GIMBAL_SKIP_SANITIZERS:-0}" != 1 ]; then
  # The Debug checks and the sanitizers in one build: no NDEBUG (GIMBAL_ASSERT on; -O1 keeps
  # it fast), AddressSanitizer + UndefinedBehaviorSanitizer.
  echo "== Debug (GIMBAL_ASSERT on) + AddressSanitizer + UndefinedBehaviorSanitizer"
  bash scripts/configure.sh build-debug-asan -DCMAKE_BUILD_TYPE=Debug "-DCMAKE_CXX_FLAGS_DEBUG=-O1 -g" \
    -DGIMBAL_WERROR=ON \
    -DGIMBAL_SANITIZE=address,undefined -DGIMBAL_BUILD_PYTHON=OFF >/dev/null
  cmake --build build-debug-asan -j"$jobs"
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
    ctest --test-dir build-debug-asan --output-on-failure -j"$jobs" -LE slow
fi

if [ "${GIMBAL_SKIP_LINT:-0}" != 1 ]; then
  echo "== clang-format + clang-tidy"
  bash scripts/lint.sh build
fi

if [ -f fuzz/run.sh ] && [ "${GIMBAL_SKIP_FUZZ:-0}" != 1 ]; then
  echo "== fuzzing"
  bash fuzz/run.sh
fi
echo "== all tests passed"
