#!/usr/bin/env bash
# test_docs_examples.sh [BUILD_DIR]: every code example in README.md and docs/*.md, run against
# the Release build tree (default build/, which scripts/test.sh has built): Python blocks with
# build/python and Debian's /usr/bin/python3, C++ blocks compiled against include/ and the
# batch library, shell blocks and `$ ` transcripts with build/apps/cli/gimbal first on PATH,
# printed output compared where the doc shows it. The convention (and the markers for blocks
# that cannot run as they stand) is in scripts/doc_examples.py and README.md, "Examples in the
# docs". GIMBAL_SKIP_DOC_EXAMPLES=1 skips it. About 15 s on 2 cores.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "${1:-$here/build}" && pwd)
if [ "${GIMBAL_SKIP_DOC_EXAMPLES:-0}" = 1 ]; then
  echo "== doc examples: skipped (GIMBAL_SKIP_DOC_EXAMPLES=1)"; exit 0
fi
echo "== doc examples (README.md, docs/*.md)"
start=$(date +%s)
cxx=$(sed -n 's/^CMAKE_CXX_COMPILER:[A-Z]*=//p' "$build/CMakeCache.txt")
/usr/bin/python3 "$here/scripts/doc_examples.py" --build "$build" --python /usr/bin/python3 \
  --cxx "${cxx:-g++}" -j "$(nproc)"
echo "== doc examples passed ($(( $(date +%s) - start )) s)"
