#!/usr/bin/env bash
# Integration test of the hydrodynamics service: a real seaway-server on a loopback port with a
# temporary data directory, driven by the real seaway client. Influence tables are built once,
# served from memory, mapped from their file after a restart, rebuilt when the file is damaged;
# then the frequency-domain coefficients are written as CSV files.
# Usage: tables_service_test.sh SERVER_BIN CLIENT_BIN TEST_DATA_DIR
set -u
SERVER_BIN=$1
CLIENT_BIN=$2
WORK=$(mktemp -d)
trap 'kill -KILL ${SERVER_PID:-0} 2>/dev/null; rm -rf "$WORK"' EXIT
source "$(dirname "$0")/server_lifecycle.sh"

sw() { "$CLIENT_BIN" --timeout 60 "$@"; }
# Small and quick: a 40-panel hemisphere, K = 20 at dt = 0.1 s (a few seconds to build).
TABLES=(--speed-kn 2 --dt 0.1 --memory-steps 20)
table_files() { find "$WORK/data/tables" -name '*.smt' 2>/dev/null | wc -l; }

start_server "$WORK/data"
out=$(sw --json hull add hemi --builtin "hemisphere:radius=1,panels=40" --gyradius 0.4,0.4,0.4) \
  || fail "hull add: $out"
HULL=$(echo "$out" | json_string id)
[ ${#HULL} -eq 64 ] || fail "no hull id in: $out"
SHORT=${HULL:0:10}

# --- invalid requests: INVALID_ARGUMENT naming the field, NOT_FOUND, nothing written ---
expect_error INVALID_ARGUMENT "tables.time_step_s = 0" prepare "$SHORT" --speed-kn 2 --dt 0
expect_error INVALID_ARGUMENT "tables.memory_steps = 0: allowed 1..100000" \
  prepare "$SHORT" --speed-kn 2 --memory-steps 0
expect_error INVALID_ARGUMENT "tables.speed_m_s" prepare "$SHORT" --speed-kn 500
expect_error INVALID_ARGUMENT "hull id" prepare "../../../etc/passwd" --speed-kn 2
expect_error NOT_FOUND "not found" prepare 0123456789abcdef --speed-kn 2
expect_error INVALID_ARGUMENT "omega_range.min_rad_s" \
  coefficients "$SHORT" "${TABLES[@]}" --omega 0:2:5 --out "$WORK/bad"
expect_error INVALID_ARGUMENT "headings_deg\[0\] = 999" \
  coefficients "$SHORT" "${TABLES[@]}" --omega 0.5:2:5 --heading 999 --out "$WORK/bad"
[ "$(table_files)" -eq 0 ] || fail "an invalid request wrote tables"

# --- first prepare builds (plain progress lines: stdout is not a terminal), second reuses ---
first=$(sw prepare "$SHORT" "${TABLES[@]}") || fail "prepare: $first"
echo "$first" | grep -q "^tables newly built for hull $HULL" || fail "first prepare: $first"
echo "$first" | grep -q "^tables: memory" || fail "no progress lines: $first"
again=$(sw prepare "$HULL" "${TABLES[@]}") || fail "second prepare: $again"
echo "$again" | grep -q "^tables already built" || fail "second prepare rebuilt: $again"
json=$(sw --json prepare "$SHORT" "${TABLES[@]}" 2>/dev/null) || fail "prepare --json: $json"
[ "$(echo "$json" | json_string origin)" = "already_built" ] || fail "json origin: $json"
FILE=$(echo "$json" | json_string file)
case "$FILE" in tables/*.smt) ;; *) fail "file not under tables/: '$FILE'" ;; esac
[ -s "$WORK/data/$FILE" ] || fail "table file $FILE missing in the data dir"
[ "$(table_files)" -eq 1 ] || fail "expected one table file, found $(table_files)"

# --- two concurrent requests for new settings share one build ---
sw prepare "$SHORT" --speed-kn 2 --dt 0.1 --memory-steps 21 >"$WORK/c1" 2>&1 &
p1=$!
sw prepare "$SHORT" --speed-kn 2 --dt 0.1 --memory-steps 21 >"$WORK/c2" 2>&1 &
p2=$!
wait $p1 || fail "concurrent prepare 1: $(cat "$WORK/c1")"
wait $p2 || fail "concurrent prepare 2: $(cat "$WORK/c2")"
[ "$(table_files)" -eq 2 ] || fail "concurrent prepares: $(table_files) files, expected 2"
grep -q "^tables \(newly\|already\) built" "$WORK/c1" || fail "concurrent 1: $(cat "$WORK/c1")"
grep -q "^tables \(newly\|already\) built" "$WORK/c2" || fail "concurrent 2: $(cat "$WORK/c2")"

# --- restart: mapped from the recorded file, not rebuilt ---
stop_server
if command -v sqlite3 >/dev/null; then
  rows=$(sqlite3 "$WORK/data/seaway.sqlite" "SELECT count(*) FROM influence_tables WHERE hull_id = '$HULL'")
  [ "$rows" -eq 2 ] || fail "influence_tables has $rows rows for the hull, expected 2"
fi
start_server "$WORK/data"
loaded=$(sw prepare "$SHORT" "${TABLES[@]}") || fail "prepare after restart: $loaded"
echo "$loaded" | grep -q "^tables loaded from file" || fail "after restart: $loaded"

# --- a damaged file is rebuilt (with a log line) and then loads again ---
stop_server
printf 'XXXXXXXX' | dd of="$WORK/data/$FILE" bs=1 seek=400 conv=notrunc 2>/dev/null
start_server "$WORK/data"
rebuilt=$(sw prepare "$SHORT" "${TABLES[@]}") || fail "prepare of a damaged file: $rebuilt"
echo "$rebuilt" | grep -q "^tables newly built" || fail "damaged file not rebuilt: $rebuilt"
echo "$rebuilt" | grep -q "warning: .*could not be loaded" || fail "no warning: $rebuilt"
grep -q "cannot be loaded" "$WORK/server.log" || fail "no log line for the damaged file"
stop_server
start_server "$WORK/data"
reloaded=$(sw prepare "$SHORT" "${TABLES[@]}") || fail "prepare after rebuild: $reloaded"
echo "$reloaded" | grep -q "^tables loaded from file" || fail "rebuilt file not loaded: $reloaded"

# --- coefficients: three CSV files with their headers and one row per value ---
# header_of FILE: the first line that is not a '#' line; rows_of FILE: the lines after it.
header_of() { grep -v '^#' "$1" | head -n 1; }
rows_of() { grep -v '^#' "$1" | tail -n +2 | wc -l; }
coef=$(sw coefficients "$SHORT" "${TABLES[@]}" --omega 0.5:2:4 --heading 180 --heading 90 \
       --out "$WORK/hemi" 2>&1) || fail "coefficients: $coef"
echo "$coef" | grep -q "^tables already built" || fail "coefficients did not reuse the tables: $coef"
[ "$(header_of "$WORK/hemi_radiation.csv")" = "omega_e_rad_s,i,j,A,B" ] || fail "radiation header"
[ "$(header_of "$WORK/hemi_excitation.csv")" = "omega_rad_s,omega_e_rad_s,heading_deg,i,X_re,X_im" ] \
  || fail "excitation header"
[ "$(header_of "$WORK/hemi_rao.csv")" = \
  "omega_rad_s,omega_e_rad_s,heading_deg,i,rao_abs,rao_phase_deg" ] || fail "rao header"
[ "$(rows_of "$WORK/hemi_radiation.csv")" -eq $((4 * 36)) ] || fail "radiation rows"
[ "$(rows_of "$WORK/hemi_excitation.csv")" -eq $((2 * 4 * 6)) ] || fail "excitation rows"
[ "$(rows_of "$WORK/hemi_rao.csv")" -eq $((2 * 4 * 6)) ] || fail "rao rows"
for f in radiation excitation rao; do
  for text in "$HULL (hemi)" "m/s (2 kn)" "dt: 0.1 s" "memory steps K: 20" "# units:" \
              "# phase: complex amplitudes use exp(+i omega_e t)"; do
    grep -q -F -- "$text" "$WORK/hemi_$f.csv" || fail "hemi_$f.csv lacks '$text'"
  done
done
number='-?[0-9.]+(e[-+]?[0-9]+)?'
grep -v '^#' "$WORK/hemi_radiation.csv" | tail -n +2 \
  | grep -qv -E "^$number,[1-6],[1-6],$number,$number\$" && fail "radiation rows are not all numbers"
# A hull without radii of gyration gets no RAO file, and says why.
plain=$(sw --json hull add plain --builtin "hemisphere:radius=1,panels=40") || fail "add: $plain"
PLAIN=$(echo "$plain" | json_string id)
out=$(sw coefficients "${PLAIN:0:10}" "${TABLES[@]}" --omega 1:1:1 --out "$WORK/plain" 2>&1) \
  || fail "coefficients without radii: $out"
[ -e "$WORK/plain_rao.csv" ] && fail "RAO file written for a hull without radii of gyration"
echo "$out" | grep -q "no RAOs" || fail "no explanation for the missing RAOs: $out"
[ "$(rows_of "$WORK/plain_radiation.csv")" -eq 36 ] || fail "single-frequency radiation rows"
stop_server
[ "$(grep -c 'PrepareTables' "$WORK/server.log")" -ge 10 ] || fail "requests not logged"
echo "tables_service_test: all checks passed"
