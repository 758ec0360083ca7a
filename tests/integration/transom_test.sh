#!/usr/bin/env bash
# Integration test of the transom options of hull registration: a real seaway-server on a
# loopback port with a temporary data directory, driven by the real seaway client.
#   built-in PHF: its own transom, shown by hull show (text and --json), exported to VTK as a
#   tag array, 1-based panel numbers and the edge as lines; its GDF export re-imported: the
#   detection recovers the same panels, segments and edge; Wigley re-imported: none; the box
#   barge: detected, none, the same panels given by number (same hull); bad lists refused
#   naming the index and range; --transom-model off: another hull; coefficients of a coarse
#   PHF: the model on puts the transom flow in the radiation (a note, larger B33 at low
#   frequency), off does not; all kept across a restart.
# Usage: transom_test.sh SERVER_BIN CLIENT_BIN TEST_DATA_DIR
set -u
SERVER_BIN=$1
CLIENT_BIN=$2
DATA=$3
WORK=$(mktemp -d)
trap 'kill -KILL ${SERVER_PID:-0} 2>/dev/null; rm -rf "$WORK"' EXIT
source "$(dirname "$0")/server_lifecycle.sh"

sw() { "$CLIENT_BIN" --timeout 60 "$@"; }
transom_json() { grep -o '"transom":{[^}]*}'; }  # the transom object of a hull's JSON
json_number() { grep -o "\"$1\":[^,}]*" | head -n 1 | cut -d: -f2; }
# within A B ABS: |A - B| <= ABS
within() { awk -v a="$1" -v b="$2" -v e="$3" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d <= e) }'; }
# vtk_array NAME FILE: the values of the legacy VTK cell array NAME, one per line.
vtk_array() {
  awk -v name="$1" '$1 == "SCALARS" || $1 == "NORMALS" { on = ($2 == name); skip = ($1 == "SCALARS"); next }
                    skip { skip = 0; next } on && NF == 1 { print $1 }' "$2"
}

start_server "$WORK/data"

# --- built-in PHF: its own transom ---
phf=$(sw --json hull add PHF --builtin phf) || fail "hull add phf: $phf"
PHF_ID=$(echo "$phf" | json_string id)
t=$(echo "$phf" | transom_json)
[ "$(echo "$t" | json_string source)" = "builtin" ] || fail "PHF transom source: $t"
PANELS=$(echo "$t" | json_number panels)
SEGMENTS=$(echo "$t" | json_number edge_segments)
LENGTH=$(echo "$t" | json_number edge_length_m)
[ "$PANELS" -gt 0 ] && [ "$SEGMENTS" -gt 0 ] || fail "PHF has no transom: $t"
echo "$t" | grep -q '"model_on":true' || fail "PHF transom model not on by default: $t"
within "$(echo "$t" | json_number face_x_m)" -27.5 1e-9 || fail "PHF transom not at x = -L/2: $t"
human=$(sw hull show "$PHF_ID") || fail "hull show"
echo "$human" | grep -q "transom .*builtin: $PANELS panels" || fail "show lacks the transom: $human"
echo "$human" | grep -q "transom edge .*$SEGMENTS segments" || fail "show lacks the edge: $human"
echo "$human" | grep -q "transom model .*on" || fail "show lacks the model switch: $human"

# --- VTK: tag array, panel numbers, the edge as lines ---
sw hull export "$PHF_ID" --format vtk --out "$WORK/phf.vtk" >/dev/null || fail "export vtk"
grep -q "^LINES $SEGMENTS $((3 * SEGMENTS))$" "$WORK/phf.vtk" || fail "vtk: no $SEGMENTS edge lines"
grep -q "^SCALARS tag int 1$" "$WORK/phf.vtk" || fail "vtk: no tag array"
grep -q "^SCALARS panel int 1$" "$WORK/phf.vtk" || fail "vtk: no panel array"
tagged=$(vtk_array tag "$WORK/phf.vtk" | grep -c '^1$')
[ "$tagged" -eq $((SEGMENTS + PANELS)) ] || fail "vtk: $tagged cells tagged 1, expected $SEGMENTS + $PANELS"

# --- the PHF's GDF export re-imported: detection recovers the transom ---
sw hull export "$PHF_ID" --format gdf --out "$WORK/phf.gdf" >/dev/null || fail "export gdf"
re=$(sw --json hull add "PHF imported" --mesh "$WORK/phf.gdf") || fail "re-import: $re"
r=$(echo "$re" | transom_json)
[ "$(echo "$r" | json_string source)" = "detected" ] || fail "re-import not detected: $r"
[ "$(echo "$r" | json_number panels)" -eq "$PANELS" ] || fail "re-import panels: $r"
[ "$(echo "$r" | json_number edge_segments)" -eq "$SEGMENTS" ] || fail "re-import segments: $r"
within "$(echo "$r" | json_number edge_length_m)" "$LENGTH" 1e-9 || fail "re-import edge length: $r"
echo "$r" | grep -q '"report":"flat face of' || fail "re-import report: $r"

# --- Wigley: no transom, and why ---
w=$(sw --json hull add wigley --builtin "wigley:panels=400") || fail "wigley: $w"
sw hull export "$(echo "$w" | json_string id)" --format gdf --out "$WORK/wigley.gdf" >/dev/null
wi=$(sw --json hull add "wigley imported" --mesh "$WORK/wigley.gdf") || fail "wigley import: $wi"
[ "$(echo "$wi" | transom_json | json_string source)" = "none" ] || fail "wigley has a transom: $wi"
echo "$wi" | transom_json | grep -q '"report":"no transom' || fail "wigley: no reason given: $wi"
sw hull show "$(echo "$wi" | json_string id)" | grep -q "transom  *none" || fail "wigley show"

# --- box barge upload: detected; none; the same panels by number is the same hull ---
BOX="$DATA/integration/box_barge_half.gdf"
box=$(sw --json hull add box --mesh "$BOX") || fail "box: $box"
BOX_ID=$(echo "$box" | json_string id)
[ "$(echo "$box" | transom_json | json_string source)" = "detected" ] || fail "box stern: $box"
none=$(sw --json hull add "box plain" --mesh "$BOX" --transom none) || fail "box none: $none"
[ "$(echo "$none" | transom_json | json_string source)" = "none" ] || fail "--transom none: $none"
[ "$(echo "$none" | json_string id)" != "$BOX_ID" ] || fail "--transom none kept the id"
sw hull export "$BOX_ID" --format vtk --out "$WORK/box.vtk" >/dev/null || fail "export box vtk"
LIST=$(paste -d' ' <(vtk_array tag "$WORK/box.vtk") <(vtk_array panel "$WORK/box.vtk") \
       | awk '$1 == 1 && $2 > 0 { printf "%s%s", sep, $2; sep = "," }')
[ -n "$LIST" ] || fail "no transom panels in the box's VTK"
given=$(sw --json hull add "box given" --mesh "$BOX" --transom "$LIST") || fail "--transom $LIST: $given"
[ "$(echo "$given" | json_string id)" = "$BOX_ID" ] || fail "the same panels by number: another hull"
N=$(echo "$box" | json_number panels)

# --- bad lists: refused, naming the index and range; nothing stored ---
count_before=$(sw --json hull list | grep -o '"id":' | wc -l)
err=$(sw hull add bad --mesh "$BOX" --transom "1,$((N + 1))" 2>&1) && fail "out of range accepted"
echo "$err" | grep -q "INVALID_ARGUMENT.*transom.panels\[1\] = $((N + 1)): out of range, allowed 1..$N" \
  || fail "out of range: $err"
err=$(sw hull add bad --mesh "$BOX" --transom "2,1-3" 2>&1) && fail "duplicate accepted"
echo "$err" | grep -q "transom.panels\[2\] = 2: duplicate" || fail "duplicate: $err"
err=$(sw hull add bad --mesh "$BOX" --transom "" 2>&1) && fail "empty list accepted"
echo "$err" | grep -q -- "--transom: empty" || fail "empty list: $err"
err=$(sw hull add bad --mesh "$BOX" --transom "0" 2>&1) && fail "panel 0 accepted"
echo "$err" | grep -q "not a panel number (1-based" || fail "panel 0: $err"
err=$(sw hull add bad --builtin phf --transom 1-3 2>&1) && fail "panels on a built-in accepted"
echo "$err" | grep -q "only for uploaded meshes" || fail "built-in panels: $err"
err=$(sw hull add bad --builtin phf --transom-model maybe 2>&1) && fail "bad model accepted"
echo "$err" | grep -q "allowed on, off" || fail "bad model: $err"
[ "$(sw --json hull list | grep -o '"id":' | wc -l)" -eq "$count_before" ] \
  || fail "a rejected request changed the store"

# --- the transom model switch: off is another hull (on a hull with a transom) ---
off=$(sw --json hull add "PHF no transom model" --builtin phf --transom-model off) || fail "off: $off"
OFF_ID=$(echo "$off" | json_string id)
[ "$OFF_ID" != "$PHF_ID" ] || fail "--transom-model off kept the id"
echo "$off" | transom_json | grep -q '"model_on":false' || fail "model not off: $off"
on=$(sw --json hull add "PHF on" --builtin phf --transom-model on) || fail "on: $on"
[ "$(echo "$on" | json_string id)" = "$PHF_ID" ] || fail "--transom-model on is not the default"
woff=$(sw --json hull add "wigley off" --builtin "wigley:panels=400" --transom-model off) || fail "$woff"
[ "$(echo "$woff" | json_string id)" = "$(echo "$w" | json_string id)" ] \
  || fail "the switch changed the id of a hull without a transom"

# --- coefficients: with the model on the radiation carries the transom flow ---
# A coarse PHF (tables in seconds). The transom's lift raises the low-frequency heave damping
# (tests/verification/transom_radiation_test.cc measures it on the full mesh).
son=$(sw --json hull add "PHF coarse" --builtin "phf:panels=120") || fail "coarse on: $son"
soff=$(sw --json hull add "PHF coarse off" --builtin "phf:panels=120" --transom-model off) || fail "$soff"
for m in on off; do
  id=$(if [ $m = on ]; then echo "$son"; else echo "$soff"; fi | json_string id)
  sw coefficients "$id" --speed-kn 25 --omega 0.5:1.0:2 --memory-steps 60 --out "$WORK/c_$m" \
    >"$WORK/c_$m.txt" 2>&1 || fail "coefficients ($m): $(cat "$WORK/c_$m.txt")"
done
grep -q "transom model on: the radiation" "$WORK/c_on.txt" || fail "no transom note: $(cat "$WORK/c_on.txt")"
grep -q "transom model on" "$WORK/c_off.txt" && fail "transom note with the model off"
b33() { awk -F, '!/^#/ && $2 == 3 && $3 == 3 { print $5; exit }' "$1"; }
B_ON=$(b33 "$WORK/c_on_radiation.csv")
B_OFF=$(b33 "$WORK/c_off_radiation.csv")
awk -v a="$B_ON" -v b="$B_OFF" 'BEGIN { exit !(a > b && b > 0) }' \
  || fail "B33 at 0.5 rad/s: model on $B_ON, off $B_OFF (on must be larger)"

# --- restart: the summaries and the switch are stored ---
stop_server
start_server "$WORK/data"
sw hull show "$OFF_ID" | grep -q "transom model .*off" || fail "switch lost across restart"
[ "$(sw --json hull show "$BOX_ID" | transom_json | json_string source)" = "detected" ] \
  || fail "box transom lost across restart"
stop_server
echo "transom_test: all checks passed"
