#!/usr/bin/env bash
# lint.sh [BUILD_DIR]: the tool checks of gimbal's own sources (.clang-format, .clang-tidy).
#  - clang-format-14 --dry-run -Werror on every C++ source, header and .inc file of the project;
#  - clang-tidy-14 (bugprone-*, modernize-use-nodiscard, the naming rules) on every public
#    header, through the one-header translation units the test build generates
#    (tests/CMakeLists.txt, target gimbal_header_check), and on the files listed below.
# BUILD_DIR (default build) must be configured with tests (it provides compile_commands.json).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$here/build}
cd "$here"

# Every C++ file of the project's own (tracked, so build trees and node_modules stay out). The
# Highway translation units keep `#include "hwy/foreach_target.h"` first inside a
# `// clang-format off` / `// clang-format on` pair: include sorting must not move it.
mapfile -t format_checked < <(git ls-files -- \
  'include/*.hpp' 'src/*.cpp' 'src/*.hpp' 'apps/*.cpp' 'apps/*.hpp' 'tests/*.cpp' 'tests/*.hpp' \
  'bench/*.cpp' 'bench/*.hpp' 'fuzz/*.cpp' 'fuzz/*.hpp' 'python/src/*.cpp' 'python/src/*.hpp' \
  'python/src/*.inc' 'web/src/*.cpp' 'web/src/*.hpp')
echo "lint: clang-format on ${#format_checked[@]} files"
clang-format-14 --dry-run -Werror "${format_checked[@]}"

units=("$build"/tests/header_units/*.cpp)
if [ ! -e "${units[0]}" ]; then
  echo "lint: no header units in $build (configure it with GIMBAL_BUILD_TESTS=ON)" >&2
  exit 1
fi
tidy_sources=("${units[@]}" tests/core/test_assert.cpp tests/core/test_flat_arrays.cpp)
echo "lint: clang-tidy on ${#tidy_sources[@]} translation units"
# GCC 12 defaults to C++17, so the compile commands carry no -std flag; clang-tidy's does not.
# One process per core; a unit that fails is run again to print its findings.
status=0
printf '%s\0' "${tidy_sources[@]}" | xargs -0 -n 1 -P "$(nproc)" bash -c '
  tidy=(clang-tidy-14 -p "$1" --quiet --extra-arg=-std=c++17 --extra-arg=-Wno-gnu-zero-variadic-macro-arguments)
  "${tidy[@]}" "$2" 2>/dev/null || { "${tidy[@]}" "$2" 2>&1 | grep -E "error:|warning:"; exit 1; }' tidy "$build" ||
  status=1
# [[nodiscard]] on every value-returning function of the public headers (clang-query; the
# matcher and its self-test fixture are in scripts/lint/).
query_for() { sed "s#FILES#$1#" scripts/lint/nodiscard.query.in; }
fixture_hits=$(clang-query-14 -f <(query_for "scripts/lint/nodiscard_fixture.cpp") \
  scripts/lint/nodiscard_fixture.cpp -- -std=c++17 2>&1 | grep -c '"root" binds here' || true)
if [ "$fixture_hits" != 2 ]; then
  echo "lint: the [[nodiscard]] query found $fixture_hits of the fixture's 2 missing attributes" >&2
  status=1
fi
echo "lint: [[nodiscard]] query on ${#units[@]} public headers"
missing=""
for f in "${units[@]}"; do
  out=$(clang-query-14 -p "$build" -f <(query_for "include/gimbal/") --extra-arg=-std=c++17 \
    --extra-arg=-Wno-gnu-zero-variadic-macro-arguments "$f" 2>&1) || true
  if ! grep -qE '^[0-9]+ match(es)?\.$' <<<"$out"; then
    echo "lint: clang-query did not run the [[nodiscard]] query on $f:" >&2
    head -20 <<<"$out" >&2
    status=1
  fi
  missing+=$(sed -n 's/: note: "root" binds here$//p' <<<"$out")
done
missing=$(sort -u <<<"$missing" | sed '/^$/d')
if [ -n "$missing" ]; then
  echo "lint: value-returning functions without [[nodiscard]]:" >&2
  echo "$missing" >&2
  status=1
fi
[ "$status" -eq 0 ] && echo "lint: clean"
exit "$status"
