#!/usr/bin/env bash
# fuzz/run.sh: builds the libFuzzer targets with clang (ASan + UBSan) in a separate build
# directory and runs each one for a bounded time on a temporary copy of its seed corpus
# (fuzz/corpus/<target>/; the repository is not modified). Exits non-zero when a target finds
# an input that crashes or violates a property; the input is kept under $build/fuzz-artifacts/
# and printed in hex, to be added to the corpus with the fix.
#
# Environment: GIMBAL_FUZZ_SECONDS (per target, default 20), GIMBAL_FUZZ_BUILD (build dir,
# default build-fuzz), GIMBAL_FUZZ_TARGETS (space-separated subset), CXX (default clang++).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
cd "$here"
build=${GIMBAL_FUZZ_BUILD:-build-fuzz}
seconds=${GIMBAL_FUZZ_SECONDS:-20}
cxx=${CXX:-clang++}
case "$cxx" in *clang*) ;; *) cxx=clang++ ;; esac

echo "fuzz: configuring $build with $cxx"
bash scripts/configure.sh "$build" -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DGIMBAL_BUILD_FUZZ=ON -DGIMBAL_BUILD_TESTS=OFF -DGIMBAL_BUILD_PYTHON=OFF -DGIMBAL_BUILD_CLI=OFF \
  -DGIMBAL_BUILD_BENCH=OFF >/dev/null
rm -f "$build"/fuzz/fuzz_*  # a binary left from an earlier configuration must not run
cmake --build "$build" -j"$(nproc)" --target gimbal_fuzz

targets=${GIMBAL_FUZZ_TARGETS:-}
if [ -z "$targets" ]; then
  for t in fuzz_convention fuzz_matrix fuzz_row_parser; do
    if [ -x "$build/fuzz/$t" ]; then targets="$targets $t"; else echo "fuzz: $t not built, skipped"; fi
  done
fi

work=$(mktemp -d "${TMPDIR:-/tmp}/gimbal-fuzz.XXXXXX")
trap 'rm -rf "$work"' EXIT
artifacts="$here/$build/fuzz-artifacts"
mkdir -p "$artifacts"
# One target: its seeds copied to a scratch corpus, then libFuzzer for $seconds; the log in
# $work/$t.log, the exit status its verdict.
run_one() {
  local t=$1
  mkdir -p "$work/$t"
  [ -d "fuzz/corpus/$t" ] && cp -R "fuzz/corpus/$t/." "$work/$t/"
  local dict=()
  [ -f "fuzz/$t.dict" ] && dict=(-dict="fuzz/$t.dict")
  echo "== fuzz: $t for ${seconds}s ($(ls "$work/$t" | wc -l) seeds)"
  # -timeout: any single input running 5 s is a hang; -rss_limit_mb: a leak or blow-up.
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:allocator_may_return_null=0 \
    UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    "$build/fuzz/$t" -max_total_time="$seconds" -timeout=5 -rss_limit_mb=2048 -max_len=512 \
    -print_final_stats=1 -artifact_prefix="$artifacts/$t-" "${dict[@]}" "$work/$t" >"$work/$t.log" 2>&1
}
# The targets run side by side (each is one process; their time is bounded, not their work),
# then each verdict is read in order.
declare -A pid
for t in $targets; do
  run_one "$t" &
  pid[$t]=$!
done
status=0
for t in $targets; do
  log="$work/$t.log"
  if wait "${pid[$t]}"; then
    echo "== fuzz: $t"
    grep -E "^(#[0-9]+.*DONE|stat::number_of_executed_units|stat::new_units_added)" "$log" || true
  else
    status=1
    tail -n 60 "$log"
    echo "fuzz: $t FAILED; inputs kept in $artifacts:"
    for f in "$artifacts/$t-"*; do
      [ -f "$f" ] || continue
      echo "  $f"
      od -A d -t x1 "$f" | head -n 8
    done
  fi
done
[ "$status" -eq 0 ] && echo "fuzz: all targets clean"
exit "$status"
