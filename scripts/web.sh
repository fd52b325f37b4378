#!/usr/bin/env bash
# web.sh [--port N] [--build-only] [--out DIR]: builds gimbal's web page (the C++ core compiled
# to WebAssembly with clang's wasm32-wasi target, the page, three.js from npm) into build/web/
# and serves it on http://127.0.0.1:8000/ (a static folder: any static server works).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
cd "$here"
port=8000
build_only=0
out="$here/build/web"
while (($#)); do
  case "$1" in
    --port) port=${2:?--port needs a number}; shift 2 ;;
    --port=*) port=${1#--port=}; shift ;;
    --build-only) build_only=1; shift ;;
    --out) out=${2:?--out needs a folder}; shift 2 ;;
    -h|--help) sed -n 2,4p "$0"; exit 0 ;;
    *) echo "web.sh: unknown argument: $1 (use --port N, --build-only, --out DIR)" >&2; exit 2 ;;
  esac
done

if ! command -v clang++-14 >/dev/null || [ ! -f /usr/lib/wasm32-wasi/libc++.a ] || ! command -v wasm-ld-14 >/dev/null ||
  ! command -v wasm-opt >/dev/null; then
  bash scripts/setup.sh
fi
if [ ! -d web/node_modules/three ] || [ web/package-lock.json -nt web/node_modules/.package-lock.json ]; then
  (cd web && npm ci --no-audit --no-fund --loglevel=error)
fi

mkdir -p "$out/vendor"
# Every number on the page comes from this module: the core headers and the CLI's REP code.
# NDEBUG: a release build (GIMBAL_ASSERT off), so the module needs no WASI imports.
clang++-14 --target=wasm32-wasi -std=c++17 -Oz -DNDEBUG -flto -fno-exceptions -fno-rtti -mexec-model=reactor \
  -Wall -Wextra -Wshadow -Wconversion -Wno-sign-conversion -Werror \
  -Iinclude -Iapps/cli -Iweb/src \
  web/src/page.cpp web/src/paste.cpp web/src/snippets.cpp web/src/identify_panel.cpp web/src/pose_frames.cpp web/src/exports.cpp \
  apps/cli/rep.cpp apps/cli/pose_rep.cpp \
  -Wl,--strip-all -Wl,--gc-sections -o "$out/gimbal.wasm"
# Binaryen's size optimiser (IEEE semantics kept: it does no fast-math) takes off about 13 %.
wasm-opt -Oz --enable-bulk-memory --enable-sign-ext --enable-mutable-globals --enable-nontrapping-float-to-int \
  "$out/gimbal.wasm" -o "$out/gimbal.wasm"
cp web/page/index.html web/page/style.css web/page/main.js web/page/view.js web/src/gimbal_wasm.mjs "$out/"
cp web/node_modules/three/build/three.module.js web/node_modules/three/build/three.core.js "$out/vendor/"
cp web/node_modules/three/LICENSE "$out/vendor/three.LICENSE"
size=$(stat -c %s "$out/gimbal.wasm")
echo "web: built $out (gimbal.wasm $((size / 1024)) KiB)"
((build_only)) && exit 0

echo "web: serving on http://127.0.0.1:$port/ (Ctrl-C stops)"
exec python3 -m http.server --bind 127.0.0.1 --directory "$out" "$port"
