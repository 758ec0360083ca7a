#!/usr/bin/env bash
# Bounded load test on loopback (issue 7): a real seaway-server (temporary data directory,
# default limits), the small Wigley (100 panels, 2 kn, dt 0.05 s, K 40), DISTINCT runs computed
# once, then for SECONDS s CLIENTS concurrent streaming clients replaying them and QUERIES
# threads of cached queries (GetRun, ListRuns) through build/bin/seaway-load, which checks every
# result (no error, nothing lost, repeated or changed). Meanwhile the server's resident memory is
# sampled every 0.5 s from /proc. Prints the requests, errors, latencies (p50 / p99) and the
# memory at the start of the load, its peak, and at the end, and the server's own counters.
#
# Usage: bash bench/load_test.sh [BUILD_DIR]   (default build)
#   SECONDS_=30 CLIENTS=32 QUERIES=4 DISTINCT=8 DURATION=20 override the defaults.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir="${1:-build}"
SERVER_BIN="$build_dir/bin/seaway-server"
CLIENT_BIN="$build_dir/bin/seaway"
LOAD_BIN="$build_dir/bin/seaway-load"
for b in "$SERVER_BIN" "$CLIENT_BIN" "$LOAD_BIN"; do
  [ -x "$b" ] || { echo "build $b first (bash scripts/build.sh)" >&2; exit 1; }
done
seconds="${SECONDS_:-30}" clients="${CLIENTS:-32}" queries="${QUERIES:-4}"
distinct="${DISTINCT:-8}" duration="${DURATION:-20}"
WORK=$(mktemp -d)
cleanup() {
  [ -n "${SAMPLER_PID:-}" ] && kill "$SAMPLER_PID" 2>/dev/null
  [ -n "${SERVER_PID:-}" ] && kill -KILL "$SERVER_PID" 2>/dev/null
  rm -rf "$WORK"
}
trap cleanup EXIT
source tests/integration/server_lifecycle.sh
start_server "$WORK/data" --metrics-listen 127.0.0.1:0 --metrics-port-file "$WORK/mport"
HULL=$("$CLIENT_BIN" --json hull add bench --builtin "wigley:model=III,panels=100" --gyradius 0,0.75,0.75 \
  | grep -o '"id":"[0-9a-f]*"' | head -n 1 | cut -d'"' -f4)

rss_kb() { awk '/^VmRSS:/ { print $2 }' "/proc/$SERVER_PID/status"; }
(
  while kill -0 "$SERVER_PID" 2>/dev/null; do
    echo "$(date +%s.%N) $(rss_kb)" >>"$WORK/rss"
    sleep 0.5
  done
) &
SAMPLER_PID=$!
set +e
"$LOAD_BIN" --server "$SEAWAY_SERVER" --hull "$HULL" --clients "$clients" --query-threads "$queries" \
  --seconds "$seconds" --distinct "$distinct" --duration "$duration" | tee "$WORK/load.out"
load_rc=${PIPESTATUS[0]}
set -e
kill "$SAMPLER_PID" 2>/dev/null || true
SAMPLER_PID=""

# Memory over the load phase: from the first sample after phase 1 to the end.
awk -v secs="$seconds" '
  { t[NR] = $1; m[NR] = $2 }
  END {
    n = NR; start = n; while (start > 1 && t[n] - t[start - 1] <= secs) start--
    peak = 0; for (i = start; i <= n; i++) if (m[i] > peak) peak = m[i]
    mid = int((start + n) / 2); p1 = 0; p2 = 0
    for (i = start; i <= mid; i++) if (m[i] > p1) p1 = m[i]
    for (i = mid + 1; i <= n; i++) if (m[i] > p2) p2 = m[i]
    printf "server memory (RSS) during the load: start %.1f MB, peak %.1f MB, end %.1f MB (%d samples); " \
           "second-half peak minus first-half peak: %+.1f MB\n",
           m[start] / 1024, peak / 1024, m[n] / 1024, n - start + 1, (p2 - p1) / 1024
  }' "$WORK/rss"
metrics_page "$(cat "$WORK/mport")" | grep -E '^seaway_(runs_cached_total|runs_computed_total|jobs_rejected_total) ' \
  | sed 's/^/server counter: /'
[ "$load_rc" -eq 0 ] && echo "load test: PASS" || { echo "load test: FAILED (errors or mismatches above)"; exit 1; }
