#!/usr/bin/env bash
# Builds the native CLI (build/native/motionseg) and tests, the WASM module
# (web/generated/motionseg_core.{mjs,wasm}) and, unless --no-web, the web app (dist/).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc 2>/dev/null || echo 2)

cmake -S . -B build/native -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build/native -j"$jobs"

# Emscripten 3.1.6 on Debian: emcc needs Debian's node modules (acorn); see docs/building.md.
export NODE_PATH=/usr/share/nodejs
if [[ ! -f build/wasm/CMakeCache.txt ]]; then
  emcmake cmake -S . -B build/wasm -DCMAKE_BUILD_TYPE=Release \
    -DEigen3_DIR=/usr/share/eigen3/cmake \
    -Dnlohmann_json_DIR=/usr/share/cmake/nlohmann_json \
    -DCMAKE_CROSSCOMPILING_EMULATOR=node >/dev/null
fi
cmake --build build/wasm -j"$jobs"

if [[ "${1:-}" != "--no-web" ]]; then
  npx vite build --config web/vite.config.ts --logLevel warn
fi
