#!/usr/bin/env bash
# Bad input and the server's configurable limits through the real client and server: NaN and
# negative values get INVALID_ARGUMENT naming the field; unknown ids NOT_FOUND; an empty or
# truncated mesh INVALID_ARGUMENT naming the file and line; and beyond --max-panels,
# --max-mesh-mib, --max-run-steps and --max-wave-components, RESOURCE_EXHAUSTED naming the limit.
# Nothing is stored by a refused request.
# Usage: request_limits_test.sh SERVER_BIN CLIENT_BIN TEST_DATA_DIR
set -u
SERVER_BIN=$1
CLIENT_BIN=$2
DATA=$3
WORK=$(mktemp -d)
trap 'kill -KILL ${SERVER_PID:-0} 2>/dev/null; rm -rf "$WORK"' EXIT
source "$(dirname "$0")/server_lifecycle.sh"
sw() { "$CLIENT_BIN" --timeout 60 "$@"; }

start_server "$WORK/data" --max-panels 150 --max-mesh-mib 1 --max-run-steps 100 --max-wave-components 50
out=$(sw --json hull add w3 --builtin "wigley:model=III,panels=100" --gyradius 0.3,0.75,0.75) || fail "hull add: $out"
HULL=$(echo "$out" | json_string id)
RUN=(--speed-kn 2 --dt 0.05 --memory-steps 40 --heading 180)

# --- limits: RESOURCE_EXHAUSTED naming the limit ---
expect_error RESOURCE_EXHAUSTED "more than max_panels = 150" hull add big --builtin "wigley:model=III,panels=800"
head -c 1200000 /dev/zero | tr '\0' '1' >"$WORK/big.gdf"
expect_error RESOURCE_EXHAUSTED "the server's limit is 1048576" hull add huge --mesh "$WORK/big.gdf"
expect_error RESOURCE_EXHAUSTED "201 steps, over this server's limit of 100 (--max-run-steps)" \
  run "$HULL" "${RUN[@]}" --jonswap hs=0.04,tp=1.5 --duration 10.05
expect_error RESOURCE_EXHAUSTED "sea.components = 51, over this server's limit of 50" \
  run "$HULL" "${RUN[@]}" --jonswap hs=0.04,tp=1.5 --components 51 --duration 4
# --- malformed values: INVALID_ARGUMENT naming the field and the range ---
# (NaN is refused by the client already; the server's own check is in run_request_test.)
expect_error INVALID_ARGUMENT "--speed-kn = 'nan': expected a finite number" run "$HULL" --speed-kn nan --heading 180 \
  --jonswap hs=0.04,tp=1.5 --duration 4
expect_error INVALID_ARGUMENT "tables.speed_m_s" run "$HULL" --speed-kn -3 --heading 180 \
  --jonswap hs=0.04,tp=1.5 --duration 4
expect_error INVALID_ARGUMENT "duration_s" run "$HULL" "${RUN[@]}" --jonswap hs=0.04,tp=1.5 --duration -1
expect_error INVALID_ARGUMENT "sea.jonswap.hs_m" run "$HULL" "${RUN[@]}" --jonswap hs=-1,tp=1.5 --duration 4
expect_error INVALID_ARGUMENT "sea.jonswap.tp_s" run "$HULL" "${RUN[@]}" --jonswap hs=0.04,tp=0 --duration 4
expect_error INVALID_ARGUMENT "tables.time_step_s" run "$HULL" --speed-kn 2 --dt -0.05 --heading 180 \
  --jonswap hs=0.04,tp=1.5 --duration 4
expect_error NOT_FOUND "not found" run 0123456789abcdef "${RUN[@]}" --jonswap hs=0.04,tp=1.5 --duration 4
# --- empty and truncated meshes: the file and line named ---
: >"$WORK/empty.gdf"
expect_error INVALID_ARGUMENT "empty" hull add e --mesh "$WORK/empty.gdf"
head -n 7 "$DATA/meshes/box_half.gdf" >"$WORK/cut.gdf"
expect_error INVALID_ARGUMENT "cut.gdf" hull add c --mesh "$WORK/cut.gdf"
# Within the limits the same run works, and nothing refused was stored.
sw run "$HULL" "${RUN[@]}" --jonswap hs=0.04,tp=1.5 --components 20 --duration 4 >/dev/null || fail "a run within the limits failed"
n=$(sw --json runs list | grep -o '"run_id"' | wc -l)
[ "$n" -eq 1 ] || fail "$n runs stored, expected the one valid run"
n=$(sw --json hull list | grep -o '"id"' | wc -l)
[ "$n" -eq 1 ] || fail "$n hulls stored, expected the one valid hull"
stop_server
echo "PASS"
