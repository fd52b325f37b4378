#!/usr/bin/env bash
# test_web.sh: the web page's tests. Installs what is missing (scripts/setup.sh, npm ci),
# builds the native CLI (build/, target gimbal_cli) and the page (scripts/web.sh --build-only,
# once), then runs the WebAssembly module against the CLI under Node's test runner, the page
# in headless Chromium (playwright-core, one browser session: the outputs against the CLI, the
# layout at 360 to 1920 px, an axe-core wcag2a/wcag2aa audit) and the pytest file that executes
# the SciPy and transforms3d "copy as" snippets. Screenshots go to build/web-test/.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
cd "$here"
start=$(date +%s)
echo "== web page (WebAssembly module, Chromium, copy-as snippets)"

bash scripts/setup.sh
if [ ! -f build/CMakeCache.txt ]; then
  bash scripts/configure.sh build -DGIMBAL_WERROR=ON >/dev/null
fi
cmake --build build -j"$(nproc)" --target gimbal_cli
bash scripts/web.sh --build-only

size=$(stat -c %s build/web/gimbal.wasm)
if ((size >= 300 * 1000)); then
  echo "test_web: build/web/gimbal.wasm is $size bytes, over the 300 KB limit" >&2
  exit 1
fi
echo "test_web: gimbal.wasm $size bytes (limit 300 KB)"

(cd web && node --test --test-concurrency=1 tests/wasm.test.mjs tests/browser.test.mjs)
# The gimbal Python snippets run where the module is built (scripts/test.sh builds it first).
python_path=""
if compgen -G "build/python/gimbal/_gimbal*.so" >/dev/null; then python_path="$here/build/python"; fi
GIMBAL_WEB_DIR="$here/build/web" PYTHONPATH="$python_path" /usr/bin/python3 -m pytest -q -rs python/tests/test_web_snippets.py
echo "test_web: passed in $(($(date +%s) - start)) s"
