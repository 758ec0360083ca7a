#!/usr/bin/env bash
# Seaway's test suite: installs the dependencies, builds, runs every CTest label CI runs
# (unit, verification, integration).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
cd build
ctest --output-on-failure -j "$(nproc)" -L 'unit|verification|integration' --timeout 600
