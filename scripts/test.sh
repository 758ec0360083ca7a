#!/usr/bin/env bash
# Seaway's test suite: installs the dependencies, builds, runs every CTest label CI runs
# (unit, verification, integration), then each libFuzzer target for a bounded time
# (scripts/fuzz.sh; SEAWAY_FUZZ_SECONDS, default 30 per target, 0 skips it).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
(cd build && ctest --output-on-failure -j "$(nproc)" -L 'unit|verification|integration' --timeout 600)
fuzz_seconds="${SEAWAY_FUZZ_SECONDS:-30}"
if [ "$fuzz_seconds" != 0 ]; then bash scripts/fuzz.sh "$fuzz_seconds"; fi
