#!/usr/bin/env bash
# Configures and builds Seaway (Release by default) into build/; binaries land in build/bin/.
set -euo pipefail
cd "$(dirname "$0")/.."
build_type="${SEAWAY_BUILD_TYPE:-Release}"
cmake -S . -B build -DCMAKE_BUILD_TYPE="$build_type" >/dev/null
cmake --build build -j "$(nproc)"
