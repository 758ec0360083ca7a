#!/usr/bin/env bash
# Integration test of the bounded job queue (server/job_gate.h): a server with one worker and a
# queue of one. While a table build holds the worker, a second build waits in the queue until
# its deadline passes (DEADLINE_EXCEEDED, and it leaves the queue), a third is refused at once
# with RESOURCE_EXHAUSTED and a retry hint, and queries are answered without waiting.
# Usage: job_limits_test.sh SERVER_BIN CLIENT_BIN TEST_DATA_DIR
set -u
SERVER_BIN=$1
CLIENT_BIN=$2
WORK=$(mktemp -d)
trap 'kill -KILL ${SERVER_PID:-0} ${BUILD_PID:-0} ${QUEUED_PID:-0} 2>/dev/null; rm -rf "$WORK"' EXIT
source "$(dirname "$0")/server_lifecycle.sh"

sw() { "$CLIENT_BIN" --timeout 120 "$@"; }

start_server "$WORK/data" --workers 1 --queue 1 --retry-after-s 7 \
  --metrics-listen 127.0.0.1:0 --metrics-port-file "$WORK/mport"
for _ in $(seq 1 50); do [ -s "$WORK/mport" ] && break; sleep 0.1; done
# gauge NAME: the job queue's value from the metrics page.
gauge() { metric_value "$(metrics_page "$(cat "$WORK/mport")")" "$1"; }
# wait_gauge NAME VALUE: until the metric shows VALUE (at most 20 s).
wait_gauge() {
  for _ in $(seq 1 200); do [ "$(gauge "$1")" = "$2" ] && return 0; sleep 0.1; done
  fail "$1 never reached $2 (now $(gauge "$1"))"
}
grep -q "workers 1, queue 1" "$WORK/server.log" || fail "start-up line does not give the limits"
out=$(sw --json hull add wigley --builtin "wigley:model=III,panels=800" --gyradius 0.3,0.75,0.75) \
  || fail "hull add: $out"
HULL=$(echo "$out" | json_string id)
[ ${#HULL} -eq 64 ] || fail "no hull id in: $out"
# About 400 stored panels, K = 100: a build of 10-30 s on two cores, long enough to hold the
# worker through the checks below (each asserts the build is still running).
TABLES=(--dt 0.05 --memory-steps 100)

# The clients run directly in the background (not through a shell function), so the trap's
# kill reaches them.
"$CLIENT_BIN" --timeout 120 prepare "$HULL" --speed-kn 4 "${TABLES[@]}" >"$WORK/build.out" 2>&1 &
BUILD_PID=$!
wait_gauge seaway_jobs_running 1
kill -0 "$BUILD_PID" 2>/dev/null || fail "the first build ended at once: $(cat "$WORK/build.out")"

# Queued behind it with a 3 s deadline: waits, then DEADLINE_EXCEEDED at the client.
"$CLIENT_BIN" --timeout 3 prepare "$HULL" --speed-kn 5 "${TABLES[@]}" >"$WORK/queued.out" 2>&1 &
QUEUED_PID=$!
wait_gauge seaway_jobs_waiting 1
kill -0 "$QUEUED_PID" 2>/dev/null || fail "the queued build did not wait: $(cat "$WORK/queued.out")"

# The queue is full: refused at once, naming the limits and the retry hint.
start=$(date +%s%N)
err=$(sw prepare "$HULL" --speed-kn 6 "${TABLES[@]}" 2>&1) && fail "a third build was accepted: $err"
ms=$(( ($(date +%s%N) - start) / 1000000 ))
echo "$err" | grep -q RESOURCE_EXHAUSTED || fail "third build: expected RESOURCE_EXHAUSTED: $err"
echo "$err" | grep -q "1 jobs running (workers 1) and 1 waiting (queue 1)" || fail "no counts: $err"
echo "$err" | grep -q "retry after 7 s" || fail "no retry hint: $err"
[ "$ms" -lt 5000 ] || fail "the refusal took $ms ms (it must not wait)"

# Queries pass while the worker is busy.
start=$(date +%s%N)
sw hull list >/dev/null || fail "hull list failed while a build ran"
ms=$(( ($(date +%s%N) - start) / 1000000 ))
[ "$ms" -lt 5000 ] || fail "hull list took $ms ms while a build ran (queries must not queue)"
kill -0 "$BUILD_PID" 2>/dev/null || fail "the first build ended before the checks were done"

wait "$QUEUED_PID"
[ $? -ne 0 ] || fail "the queued build succeeded within its 3 s deadline"
wait_gauge seaway_jobs_waiting 0  # it left the queue
[ "$(gauge seaway_jobs_abandoned_total)" = 1 ] || fail "abandoned jobs: $(gauge seaway_jobs_abandoned_total)"
grep -q DEADLINE_EXCEEDED "$WORK/queued.out" || fail "queued build: $(cat "$WORK/queued.out")"
wait "$BUILD_PID" || fail "the first build failed: $(cat "$WORK/build.out")"
grep -q "^tables newly built" "$WORK/build.out" || fail "first build: $(cat "$WORK/build.out")"

# The queue emptied (the abandoned job left it): the next request runs at once.
again=$(sw prepare "$HULL" --speed-kn 4 "${TABLES[@]}") || fail "prepare after the build: $again"
echo "$again" | grep -q "^tables already built" || fail "expected the built tables: $again"
# The job that left the queue at its deadline never built anything.
[ "$(find "$WORK/data/tables" -name '*.smt' | wc -l)" -eq 1 ] || fail "expected exactly one table file"
stop_server
echo "PASS"
