#!/usr/bin/env bash
# Integration test of the hull service: a real seaway-server on a loopback port with a
# temporary data directory, driven by the real seaway client; restarted to check persistence.
# Usage: hull_service_test.sh SERVER_BIN CLIENT_BIN TEST_DATA_DIR
set -u
SERVER_BIN=$1
CLIENT_BIN=$2
DATA=$3
WORK=$(mktemp -d)
trap 'kill -KILL ${SERVER_PID:-0} 2>/dev/null; rm -rf "$WORK"' EXIT
source "$(dirname "$0")/server_lifecycle.sh"

sw() { "$CLIENT_BIN" --timeout 60 "$@"; }
json_number() {  # json_number KEY < json : the first numeric value of KEY
  grep -o "\"$1\":[^,}]*" | head -n 1 | cut -d: -f2
}
json_string() {
  grep -o "\"$1\":\"[^\"]*\"" | head -n 1 | cut -d'"' -f4
}
# within A B REL: |A - B| <= REL * |B|
within() { awk -v a="$1" -v b="$2" -v r="$3" 'BEGIN { d = a - b; if (d < 0) d = -d;
  m = b < 0 ? -b : b; exit !(d <= r * m) }'; }

start_server "$WORK/data"

# A second server on the same port must fail, not share the port (gRPC's SO_REUSEPORT).
second=$("$SERVER_BIN" --listen "$SEAWAY_SERVER" --data-dir "$WORK/other" 2>&1) \
  && fail "a second server started on the busy port $SEAWAY_SERVER"
echo "$second" | grep -q "cannot listen" || fail "busy port: unclear message: $second"

# --- built-in hull: register, the same again, show ---
out=$(sw --json hull add "PHF" --builtin phf) || fail "hull add phf: $out"
echo "$out" | grep -q '"created":true' || fail "first registration not created: $out"
PHF_ID=$(echo "$out" | json_string id)
[ ${#PHF_ID} -eq 64 ] || fail "id is not 64 hex characters: '$PHF_ID'"
again=$(sw --json hull add "PHF again" --builtin "PHF:panels=800") || fail "second add: $again"
echo "$again" | grep -q '"created":false' || fail "identical hull registered twice: $again"
[ "$(echo "$again" | json_string id)" = "$PHF_ID" ] || fail "same hull, different id"

show=$(sw --json hull show "${PHF_ID:0:10}") || fail "hull show by prefix: $show"
for key in id name panels volume_m3 wetted_area_m2 lcb_m vcb_m waterplane_area_m2 gm_t_m \
           gm_l_m restoring; do
  echo "$show" | grep -q "\"$key\":" || fail "hull show --json lacks key '$key'"
done
# The PHF's particulars, de Jong & van Walree (2009) Table 1; 2% is the issue's tolerance.
within "$(echo "$show" | json_number volume_m3)" 516.0 0.02 || fail "PHF volume off Table 1"
within "$(echo "$show" | json_number gm_t_m)" 1.52 1e-9 || fail "PHF GM_T is not the 1.52 m that fixes KG"
echo "$show" | grep -q '"restoring":\[\[' || fail "restoring is not a 6 x 6 array"
human=$(sw hull show "$PHF_ID") || fail "human-readable show"
echo "$human" | grep -q "GM_T" || fail "human-readable show lacks GM_T"

# --- hemisphere: closed form V = 2/3 pi R^3 within the 600-panel chord error (1%) ---
hemi=$(sw --json hull add hemi --builtin "hemisphere:radius=2,panels=600") || fail "hemisphere: $hemi"
within "$(echo "$hemi" | json_number volume_m3)" 16.755160819 0.01 || fail "hemisphere volume"

# --- uploaded meshes: a good one, then bad ones that must not change anything ---
box=$(sw --json hull add box --mesh "$DATA/integration/box_barge_half.gdf") || fail "gdf upload: $box"
# Flat faces: the box volume 4 x 2 x 1 = 8 m^3 is exact to round-off.
within "$(echo "$box" | json_number volume_m3)" 8 1e-12 || fail "box volume is not 8 m^3"
count_before=$(sw --json hull list | grep -o '"id":' | wc -l)
err=$(sw hull add broken --mesh "$DATA/integration/truncated.gdf" 2>&1) && fail "truncated mesh accepted"
echo "$err" | grep -q "INVALID_ARGUMENT" || fail "truncated mesh: no INVALID_ARGUMENT: $err"
echo "$err" | grep -q "truncated.gdf:" || fail "truncated mesh: no file:line in '$err'"
err=$(sw hull add bad --builtin "submarine:panels=3" 2>&1) && fail "unknown builtin accepted"
echo "$err" | grep -q "INVALID_ARGUMENT" || fail "unknown builtin: $err"
err=$(sw hull add bad --builtin phf --mass -5 2>&1) && fail "negative mass accepted"
echo "$err" | grep -q "mass_kg" || fail "negative mass: message does not name the field: $err"
err=$(sw hull show 0123456789abcdef 2>&1) && fail "unknown id found"
echo "$err" | grep -q "NOT_FOUND" || fail "unknown id: $err"
count_after=$(sw --json hull list | grep -o '"id":' | wc -l)
[ "$count_before" -eq "$count_after" ] || fail "a rejected request changed the store"

# --- export, and re-import of the exported wetted mesh gives the same hydrostatics ---
sw hull export "$PHF_ID" --format gdf --out "$WORK/phf.gdf" >/dev/null || fail "export gdf"
sw hull export "$PHF_ID" --format vtk --out "$WORK/phf.vtk" >/dev/null || fail "export vtk"
grep -q "POLYDATA" "$WORK/phf.vtk" || fail "vtk export is not POLYDATA"
re=$(sw --json hull add "PHF reimported" --mesh "$WORK/phf.gdf" --kg \
     "$(echo "$show" | json_number kg_m)") || fail "re-import: $re"
# GDF is written with 17 significant digits: the round trip is exact to round-off.
within "$(echo "$re" | json_number volume_m3)" "$(echo "$show" | json_number volume_m3)" 1e-9 \
  || fail "re-imported volume differs"
within "$(echo "$re" | json_number gm_t_m)" 1.52 1e-6 || fail "re-imported GM differs"

# --- restart: everything is still there ---
count_stored=$(sw --json hull list | grep -o '"id":' | wc -l)
stop_server
grep -q "stopped" "$WORK/server.log" || fail "no clean shutdown line"
if command -v sqlite3 >/dev/null; then
  [ "$(sqlite3 "$WORK/data/seaway.sqlite" 'PRAGMA integrity_check')" = "ok" ] || fail "integrity"
fi
start_server "$WORK/data"
again=$(sw --json hull show "$PHF_ID") || fail "PHF lost across restart"
[ "$(echo "$again" | json_number volume_m3)" = "$(echo "$show" | json_number volume_m3)" ] \
  || fail "PHF changed across restart"
[ "$(sw --json hull list | grep -o '"id":' | wc -l)" -eq "$count_stored" ] || fail "count changed"
sw hull delete "$PHF_ID" >/dev/null || fail "delete"
sw hull show "$PHF_ID" >/dev/null 2>&1 && fail "deleted hull still shown"
stop_server

# One request log line per request: this script sent 8 RegisterHull requests.
[ "$(grep -c 'RegisterHull' "$WORK/server.log")" -ge 8 ] || fail "requests not logged"
echo "hull_service_test: all checks passed"
