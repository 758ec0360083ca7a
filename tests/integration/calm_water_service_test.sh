#!/usr/bin/env bash
# Integration test of the CalmWater call: a real seaway-server on a loopback port with a
# temporary data directory, driven by the real seaway client, on the classic Wigley hull (1.8 m,
# 200 panels, registered without mass: the displacement at rest, G above B). One speed (Fn 0.3)
# is computed with progress per iteration and stored; the identical request is answered from the
# store ("cached", identical numbers), also after a restart; bad input names the field; an
# unknown hull is NOT_FOUND.
# Usage: calm_water_service_test.sh SERVER_BIN CLIENT_BIN TEST_DATA_DIR
set -u
SERVER_BIN=$1
CLIENT_BIN=$2
WORK=$(mktemp -d)
# Only PIDs this script started (never 0: that would signal the whole process group).
cleanup() {
  for pid in ${SERVER_PID:-}; do kill -KILL "$pid" 2>/dev/null; done
  rm -rf "$WORK"
}
trap cleanup EXIT
source "$(dirname "$0")/server_lifecycle.sh"

sw() { "$CLIENT_BIN" --timeout 240 "$@"; }
json_field() { grep -o "\"$1\":[^,}]*" | head -n 1 | cut -d: -f2; }
expect_error() {  # expect_error CODE TEXT ARGS...: the command fails with CODE and mentions TEXT
  local code=$1 text=$2
  shift 2
  local err
  err=$(sw "$@" 2>&1) && fail "accepted: $*"
  echo "$err" | grep -q "$code" || fail "$*: expected $code, got: $err"
  echo "$err" | grep -q -F -- "$text" || fail "$*: message does not mention '$text': $err"
}

# Fn 0.3 on L = 1.8 m: U = 0.3 sqrt(9.81 x 1.8) = 1.2608 m/s = 2.451 kn.
SPEED=(--speed-kn 2.451 --dt 0.05 --memory-steps 60)

start_server "$WORK/data"
out=$(sw --json hull add wigley --builtin "wigley:model=classic,length=1.8,panels=200") \
  || fail "hull add: $out"
HULL=$(echo "$out" | json_string id)
[ ${#HULL} -eq 64 ] || fail "no hull id in: $out"
SHORT=${HULL:0:10}

# --- bad input and unknown hull ---
expect_error INVALID_ARGUMENT "speeds_m_s[1] = -" calm-water "$SHORT" --speed-kn 2,-1
expect_error INVALID_ARGUMENT "time_step_s = 0 s is outside (0, 100] s" \
  calm-water "$SHORT" --speed-kn 2 --dt 0
expect_error INVALID_ARGUMENT "memory_steps = 0 is outside [1, 100000]" \
  calm-water "$SHORT" --speed-kn 2 --memory-steps 0
expect_error INVALID_ARGUMENT "--speed-kn" calm-water "$SHORT"
expect_error NOT_FOUND "not found" calm-water 0123456789abcdef --speed-kn 2

# --- one speed: progress per iteration, a table, stored ---
first=$(sw calm-water "$SHORT" "${SPEED[@]}") || fail "calm-water: $first"
echo "$first" | grep -q "^calm water 2.451 kn, iteration 1: heave" || fail "no progress: $first"
echo "$first" | grep -q "^calm water 2.451 kn: computed in" || fail "not computed: $first"
echo "$first" | grep -q "speed kn .*Fn .*trim deg bow dn .*rise m" || fail "no table: $first"
row=$(echo "$first" | grep "computed, stored$") || fail "not stored: $first"
read -r kn fn trim rise _ <<<"$row"
awk -v f="$fn" 'BEGIN { exit !(f > 0.2995 && f < 0.3005) }' || fail "Fn: $row"
# The classic Wigley at Fn 0.3 sinks (Insel 1990; core/motion verification): rise < 0.
awk -v r="$rise" 'BEGIN { exit !(r < 0) }' || fail "rise of G at Fn 0.3 should be negative: $row"

# --- the identical request is served from the store, identical numbers, also after restart ---
json1=$(sw --json calm-water "$HULL" "${SPEED[@]}" 2>/dev/null) || fail "json: $json1"
[ "$(echo "$json1" | json_field cached)" = "true" ] || fail "not cached: $json1"
[ "$(echo "$json1" | json_field converged)" = "true" ] || fail "not converged: $json1"
second=$(sw calm-water "$SHORT" "${SPEED[@]}") || fail "second: $second"
echo "$second" | grep -q "^calm water 2.451 kn: cached" || fail "second not cached: $second"
echo "$second" | grep -q "iteration" && fail "progress for a cached result: $second"
[ "$(echo "$second" | grep 'cached (stored earlier)$' | awk '{print $3, $4}')" = "$trim $rise" ] \
  || fail "cached numbers differ: $first / $second"
stop_server
start_server "$WORK/data"
json2=$(sw --json calm-water "$SHORT" "${SPEED[@]}" 2>/dev/null) || fail "after restart: $json2"
[ "$(echo "$json2" | json_field cached)" = "true" ] || fail "not cached after restart: $json2"
[ "$(echo "$json2" | json_field trim_deg)" = "$(echo "$json1" | json_field trim_deg)" ] \
  || fail "trim differs after restart: $json1 / $json2"
stop_server
echo "calm_water_service_test: OK (trim $trim deg, rise $rise m at Fn $fn)"
