#!/usr/bin/env bash
# Crash safety: the server is killed with SIGKILL at random moments while it builds tables and
# computes runs, many times. After every kill: the SQLite file passes PRAGMA integrity_check
# (checked with the sqlite3 tool while the server is down) and the server restarts; no
# temporary table file survives the restart; every run the store lists is complete (all its
# rows) and every run that finished before is still there; every speed prepared before a kill
# prepares again (its file loads, or a damaged or missing one is rebuilt: never a failure).
# Usage: crash_safety_test.sh SERVER_BIN CLIENT_BIN TEST_DATA_DIR
set -u
SERVER_BIN=$1
CLIENT_BIN=$2
WORK=$(mktemp -d)
trap 'kill -KILL ${SERVER_PID:-0} 2>/dev/null; jobs -p | xargs -r kill -KILL 2>/dev/null; rm -rf "$WORK"' EXIT
source "$(dirname "$0")/server_lifecycle.sh"
command -v sqlite3 >/dev/null || fail "the sqlite3 tool is needed (scripts/install-deps.sh installs it)"
sw() { "$CLIENT_BIN" --timeout 60 "$@"; }
KILLS=${SEAWAY_CRASH_KILLS:-12}
RANDOM=20261225  # a fixed sequence of kill moments

start_server "$WORK/data"
out=$(sw --json hull add w3 --builtin "wigley:model=III,panels=100" --gyradius 0.3,0.75,0.75) || fail "hull add: $out"
HULL=$(echo "$out" | json_string id)
finished=()   # run ids the store had after some restart
speeds=()     # speeds whose prepare was started
for k in $(seq 1 "$KILLS"); do
  speed=$(awk -v k="$k" 'BEGIN { printf "%.2f", 1 + 0.13 * k }')
  speeds+=("$speed")
  # A table build and a run (a new seed: never stored before) in flight.
  sw prepare "$HULL" --speed-kn "$speed" --dt 0.05 --memory-steps 40 >/dev/null 2>&1 &
  sw run "$HULL" --speed-kn 2 --dt 0.05 --memory-steps 40 --heading 180 \
    --jonswap hs=0.04,tp=1.5 --seed "$k" --duration 20 >/dev/null 2>&1 &
  sleep "$(awk -v r=$RANDOM 'BEGIN { printf "%.2f", 0.05 + 5 * r / 32767 }')"
  kill -KILL "$SERVER_PID"
  wait "$SERVER_PID" 2>/dev/null
  wait  # the clients end with an error (or finished before the kill)
  # On a copy: opening the file itself would recover and checkpoint its WAL, and the restart
  # below would no longer start from what the kill left.
  rm -rf "$WORK/check" && mkdir "$WORK/check" && cp "$WORK/data/seaway.sqlite"* "$WORK/check/"
  check=$(sqlite3 "$WORK/check/seaway.sqlite" "PRAGMA integrity_check;" 2>&1)
  [ "$check" = "ok" ] || fail "kill $k: integrity_check: $check"
  start_server "$WORK/data"
  left=$(find "$WORK/data/tables" -name '*.tmp-*' 2>/dev/null | wc -l)
  [ "$left" -eq 0 ] || fail "kill $k: $left temporary table files survived the restart"
  list=$(sw --json runs list) || fail "kill $k: runs list: $list"
  ids=$(echo "$list" | grep -o '"run_id":"[0-9a-f]*"' | cut -d'"' -f4 | sort -u)
  for id in "${finished[@]}"; do
    echo "$ids" | grep -qx "$id" || fail "kill $k: finished run $id is gone"
  done
  for id in $ids; do
    if ! printf '%s\n' "${finished[@]}" | grep -qx "$id"; then
      exp=$(sw --json runs export "$id" --out "$WORK/run.csv") || fail "kill $k: export $id: $exp"
      rows=$(echo "$exp" | grep -o '"rows":[0-9]*' | cut -d: -f2)
      [ "$rows" = 401 ] || fail "kill $k: stored run $id has $rows rows, expected 401 (20 s at 0.05 s)"
      finished+=("$id")
    fi
  done
done
# Every speed prepared before a kill prepares now (from its file or rebuilt).
for s in "${speeds[@]}"; do
  p=$(sw prepare "$HULL" --speed-kn "$s" --dt 0.05 --memory-steps 40) || fail "prepare $s kn after the kills: $p"
done
# A temporary table file as an interrupted write leaves it (NAME.smt.tmp-XXXXXX, never renamed):
# the next start removes it and says so, and it is never loaded (its speed still prepares).
kill -KILL "$SERVER_PID"; wait "$SERVER_PID" 2>/dev/null
some=$(find "$WORK/data/tables" -name '*.smt' | head -n 1)
head -c 1000 "$some" >"$some.tmp-Ab12Cd"
start_server "$WORK/data"
[ ! -e "$some.tmp-Ab12Cd" ] || fail "the temporary file of an interrupted write survived a start"
grep -q "removed [1-9][0-9]* temporary table file(s) of interrupted writes" "$WORK/server.log" \
  || fail "the start did not report removing the temporary file"
echo "$KILLS kills; ${#finished[@]} runs finished and kept; restarts that removed an interrupted" \
  "table write: $(grep -c 'temporary table file(s) of interrupted writes' "$WORK/server.log")"
[ "${#finished[@]}" -ge 1 ] || fail "no run ever finished (the kill moments are too early to test much)"
stop_server
echo "PASS"
