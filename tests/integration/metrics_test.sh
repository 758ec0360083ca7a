#!/usr/bin/env bash
# Integration test of the metrics page (server/metrics.h, metrics_http.h): a real server with
# --metrics-listen on loopback; after a few calls the Prometheus page counts them by method and
# status code, with a latency histogram, and shows the job queue, the table registry, the run
# cache and the resident memory. Fetched with bash's /dev/tcp (no curl needed).
# Usage: metrics_test.sh SERVER_BIN CLIENT_BIN TEST_DATA_DIR
set -u
SERVER_BIN=$1
CLIENT_BIN=$2
WORK=$(mktemp -d)
trap 'kill -KILL ${SERVER_PID:-0} 2>/dev/null; rm -rf "$WORK"' EXIT
source "$(dirname "$0")/server_lifecycle.sh"

sw() { "$CLIENT_BIN" --timeout 60 "$@"; }

start_server "$WORK/data" --metrics-listen 127.0.0.1:0 --metrics-port-file "$WORK/metrics_port"
for _ in $(seq 1 50); do [ -s "$WORK/metrics_port" ] && break; sleep 0.1; done
[ -s "$WORK/metrics_port" ] || fail "no metrics port file"
MPORT=$(cat "$WORK/metrics_port")
grep -q "metrics on http://127.0.0.1:$MPORT/metrics" "$WORK/server.log" || fail "no start-up line for the metrics page"

out=$(sw --json hull add hemi --builtin "hemisphere:radius=1,panels=40" --gyradius 0.4,0.4,0.4) \
  || fail "hull add: $out"
HULL=$(echo "$out" | json_string id)
sw hull list >/dev/null || fail "hull list"
sw hull list >/dev/null || fail "hull list"
sw hull show 0123456789abcdef >/dev/null 2>&1 && fail "an unknown hull was found"
sw prepare "$HULL" --speed-kn 2 --dt 0.1 --memory-steps 20 >/dev/null || fail "prepare"
sw prepare "$HULL" --speed-kn 2 --dt 0.1 --memory-steps 20 >/dev/null || fail "prepare again"

reply=$(http_get "$MPORT" /metrics)
echo "$reply" | head -n 1 | grep -q "^HTTP/1.0 200 OK" || fail "metrics reply: $(echo "$reply" | head -n 3)"
echo "$reply" | grep -q "^Content-Type: text/plain; version=0.0.4" || fail "content type: $reply"
page=$(echo "$reply" | tr -d '\r')
svc=/seaway.v1.HullService
[ "$(metric_value "$page" "seaway_requests_total{method=\"$svc/RegisterHull\",code=\"OK\"}")" = 1 ] \
  || fail "RegisterHull OK count: $(echo "$page" | grep requests_total)"
[ "$(metric_value "$page" "seaway_requests_total{method=\"$svc/ListHulls\",code=\"OK\"}")" = 2 ] \
  || fail "ListHulls OK count: $(echo "$page" | grep requests_total)"
echo "$page" | grep -q "seaway_requests_total{method=\"$svc/[A-Za-z]*\",code=\"NOT_FOUND\"} 1" \
  || fail "no NOT_FOUND count: $(echo "$page" | grep requests_total)"
[ "$(metric_value "$page" "seaway_request_duration_seconds_count{method=\"$svc/ListHulls\"}")" = 2 ] \
  || fail "ListHulls histogram count"
[ "$(metric_value "$page" "seaway_request_duration_seconds_bucket{method=\"$svc/ListHulls\",le=\"+Inf\"}")" = 2 ] \
  || fail "ListHulls +Inf bucket"
[ "$(metric_value "$page" seaway_tables_built_total)" = 1 ] || fail "tables built: $(echo "$page" | grep tables)"
[ "$(metric_value "$page" seaway_tables_served_from_memory_total)" = 1 ] || fail "tables from memory"
[ "$(metric_value "$page" seaway_tables_in_memory)" = 1 ] || fail "tables in memory"
bytes=$(metric_value "$page" seaway_table_memory_bytes)
[ -n "$bytes" ] && [ "$bytes" -gt 0 ] || fail "table memory bytes '$bytes'"
[ "$(metric_value "$page" seaway_jobs_admitted_total)" = 2 ] || fail "jobs admitted: $(echo "$page" | grep jobs)"
[ "$(metric_value "$page" seaway_jobs_running)" = 0 ] || fail "jobs running"
[ "$(metric_value "$page" seaway_jobs_rejected_total)" = 0 ] || fail "jobs rejected"
[ "$(metric_value "$page" seaway_runs_cached_total)" = 0 ] || fail "runs cached"
rss=$(metric_value "$page" process_resident_memory_bytes)
awk -v r="$rss" 'BEGIN { exit !(r > 1e6) }' || fail "resident memory '$rss'"

http_get "$MPORT" /nothing | head -n 1 | grep -q "404" || fail "unknown path not 404"
http_get "$MPORT" /healthz | tail -n 1 | grep -q "^ok" || fail "healthz"
stop_server
echo "PASS"
