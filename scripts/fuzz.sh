#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/: every mesh reader; the server's request validation) with
# clang, AddressSanitizer and UndefinedBehaviorSanitizer in build-fuzz/, and runs each for
# SECONDS (default 60; scripts/test.sh runs them for 30 s each). Seeds: the reader tests' mesh
# samples and fuzz/seeds/requests (text protos, encoded with protoc), plus every earlier
# crash in fuzz/regressions/. A crash stops with the input saved under build-fuzz/artifacts/:
# copy it into fuzz/regressions/<target>/ (tests/unit/server/fuzz_regression_test.cc then
# replays it in every test run) and fix the code.
#
# Usage: bash scripts/fuzz.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
for tool in clang clang++ protoc; do
  command -v "$tool" >/dev/null || { echo "fuzz: $tool not found (bash scripts/install-deps.sh)" >&2; exit 1; }
done
out=build-fuzz
CC=clang CXX=clang++ cmake -S . -B "$out" -DCMAKE_BUILD_TYPE=Release -DSEAWAY_FUZZ=ON \
  -DSEAWAY_BUILD_TESTS=OFF -DSEAWAY_BUILD_BENCHMARKS=OFF -DSEAWAY_NATIVE=OFF >/dev/null
if ! cmake --build "$out" -j"$(nproc)" --target mesh_reader_fuzzer request_fuzzer >"$out/build.log" 2>&1; then
  echo "fuzz: build failed ($out/build.log):" >&2
  grep -E "error" "$out/build.log" | head -n 10 >&2
  exit 1
fi

# Seed corpora (rebuilt each time; libFuzzer adds what it finds to the first directory).
rm -rf "$out/corpus" && mkdir -p "$out/corpus/mesh_reader" "$out/corpus/request" "$out/artifacts"
for f in tests/data/meshes/*; do
  case "$f" in
    *.gdf) b='\x00' ;; *.dat) b='\x01' ;; *.stl) b='\x02' ;; *.vtk) b='\x03' ;; *.vtp) b='\x04' ;; *) continue ;;
  esac
  { printf "$b"; cat "$f"; } >"$out/corpus/mesh_reader/$(basename "$f")"
done
for f in fuzz/seeds/requests/*.txtpb; do
  m=$(head -n 1 "$f" | sed 's/^# message: //')
  case "$m" in
    seaway.v1.RunRequest) b='\x00' ;; seaway.v1.TableSettings) b='\x01' ;;
    seaway.v1.CalmWaterRequest) b='\x02' ;; seaway.v1.ComputeCoefficientsRequest) b='\x03' ;;
    *) echo "fuzz: $f: unknown message $m" >&2; exit 1 ;;
  esac
  { printf "$b"; grep -v '^#' "$f" | protoc --encode="$m" -I proto proto/seaway/v1/*.proto; } \
    >"$out/corpus/request/$(basename "$f" .txtpb)"
done

status=0
for target in mesh_reader request; do
  echo "fuzz: ${target}_fuzzer for ${seconds} s"
  mkdir -p "$out/artifacts/$target"
  if ! "$out/fuzz/${target}_fuzzer" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
       -print_final_stats=1 -artifact_prefix="$out/artifacts/$target/" \
       "$out/corpus/$target" "fuzz/regressions/$target" >"$out/$target.log" 2>&1; then
    echo "fuzz: ${target}_fuzzer FAILED; the input is in $out/artifacts/$target/ (log $out/$target.log):" >&2
    grep -E "ERROR|SUMMARY|Test unit written" "$out/$target.log" | head -n 5 >&2
    status=1
  fi
  grep -E "^stat::number_of_executed_units|^stat::new_units_added" "$out/$target.log" | sed "s/^/  /"
done
exit $status
