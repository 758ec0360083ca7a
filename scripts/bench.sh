#!/usr/bin/env bash
# Builds Seaway's benchmarks (Release, into build/ like scripts/build.sh) and runs every
# build/bench/*_bench in turn, printing its output. Arguments are passed to each benchmark,
# e.g. --benchmark_filter=hull or --benchmark_format=json; SEAWAY_BUILD_DIR picks another
# build directory. Timings are only meaningful on an otherwise idle machine.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir="${SEAWAY_BUILD_DIR:-build}"
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DSEAWAY_BUILD_BENCHMARKS=ON >/dev/null
cmake --build "$build_dir" -j "$(nproc)" --target seaway_benchmarks
shopt -s nullglob
benchmarks=("$build_dir"/bench/*_bench)
if [ ${#benchmarks[@]} -eq 0 ]; then
  echo "bench: no benchmarks in $build_dir/bench" >&2
  exit 1
fi
status=0
for b in "${benchmarks[@]}"; do
  echo "== $b"
  "$b" "$@" || { echo "bench: $b failed (exit $?)" >&2; status=1; }
done
exit $status
