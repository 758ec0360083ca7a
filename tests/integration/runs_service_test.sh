#!/usr/bin/env bash
# Integration test of the run service: a real seaway-server on a loopback port with a temporary
# data directory, driven by the real seaway client, on a small Wigley hull (100 panels, tables at
# 2 kn, dt 0.05 s, K = 40: a few seconds to build). A short run is computed, stored, answered from
# the store for an identical request (same values), listed, shown, exported and analysed (peaks
# and spectra, CSV and JSON); a cancelled run
# is not stored; bad input is refused with the field named; runs survive a restart.
# Usage: runs_service_test.sh SERVER_BIN CLIENT_BIN TEST_DATA_DIR
set -u
SERVER_BIN=$1
CLIENT_BIN=$2
WORK=$(mktemp -d)
# Only PIDs this script started (never 0: that would signal the whole process group).
cleanup() {
  for pid in ${SERVER_PID:-} ${LONG_PID:-}; do kill -KILL "$pid" 2>/dev/null; done
  rm -rf "$WORK"
}
trap cleanup EXIT
source "$(dirname "$0")/server_lifecycle.sh"

sw() { "$CLIENT_BIN" --timeout 120 "$@"; }
json_bool() { grep -o "\"$1\":[a-z]*" | head -n 1 | cut -d: -f2; }
expect_error() {  # expect_error CODE TEXT ARGS...: the command fails with CODE and mentions TEXT
  local code=$1 text=$2
  shift 2
  local err
  err=$(sw "$@" 2>&1) && fail "accepted: $*"
  echo "$err" | grep -q "$code" || fail "$*: expected $code, got: $err"
  echo "$err" | grep -q -F -- "$text" || fail "$*: message does not mention '$text': $err"
}
stored_runs() { sw --json runs list | grep -o '"run_id"' | wc -l; }

TABLES=(--speed-kn 2 --dt 0.05 --memory-steps 40)
REGULAR=(--heading 180 --regular a=0.02,T=1.5 --duration 5 --point bow=1.4,0,0.05)

start_server "$WORK/data"
out=$(sw --json hull add w3 --builtin "wigley:model=III,panels=100" --gyradius 0.3,0.75,0.75) \
  || fail "hull add: $out"
HULL=$(echo "$out" | json_string id)
[ ${#HULL} -eq 64 ] || fail "no hull id in: $out"
SHORT=${HULL:0:10}

# --- bad input: INVALID_ARGUMENT naming field, value and range; NOT_FOUND; nothing stored ---
expect_error INVALID_ARGUMENT "heading_deg = 999: allowed finite in [-360, 360]" \
  run "$SHORT" "${TABLES[@]}" --heading 999 --regular a=0.02,T=1.5 --duration 5
expect_error INVALID_ARGUMENT "sea.jonswap.hs_m = 0: allowed finite in (0, 50] m" \
  run "$SHORT" "${TABLES[@]}" --heading 180 --jonswap hs=0,tp=1.5 --duration 5
expect_error INVALID_ARGUMENT "sea.regular.period_s = -1" \
  run "$SHORT" "${TABLES[@]}" --heading 180 --regular a=0.02,T=-1 --duration 5
expect_error INVALID_ARGUMENT "gives 0 steps: allowed 2..1000000" \
  run "$SHORT" "${TABLES[@]}" --heading 180 --regular a=0.02,T=1.5 --duration 0.01
expect_error INVALID_ARGUMENT "sea.components = 0: allowed 1..10000" \
  run "$SHORT" "${TABLES[@]}" --heading 180 --jonswap hs=0.1,tp=1.5 --components 0 --duration 5
expect_error INVALID_ARGUMENT "points[0].name = 'b-w'" \
  run "$SHORT" "${TABLES[@]}" --heading 180 --regular a=0.02,T=1.5 --duration 5 --point b-w=1,0,0
expect_error INVALID_ARGUMENT "tables.memory_steps = 0" \
  run "$SHORT" --speed-kn 2 --memory-steps 0 --heading 180 --regular a=0.02,T=1.5 --duration 5
expect_error NOT_FOUND "not found" run 0123456789abcdef "${TABLES[@]}" "${REGULAR[@]}"
expect_error NOT_FOUND "not found" runs show 0123456789abcdef
expect_error INVALID_ARGUMENT "speed_min_m_s" runs list --speed-kn 5:1
expect_error INVALID_ARGUMENT "--since" runs list --since yesterday
[ "$(stored_runs)" -eq 0 ] || fail "invalid requests stored runs"

# --- a short regular-wave run: tables progress, run progress, statistics, stored, CSV ---
first=$(sw run "$SHORT" "${TABLES[@]}" "${REGULAR[@]}" --out "$WORK/r1.csv") || fail "run: $first"
echo "$first" | grep -q "^tables: memory" || fail "no tables progress: $first"
echo "$first" | grep -q "^run [0-9a-f]\{64\} computed: hull ${HULL:0:12} (w3), 2 kn" \
  || fail "no run line: $first"
echo "$first" | grep -q "^run: computing" || fail "no run progress: $first"
echo "$first" | grep -q "^channel .*std/wave" || fail "no statistics table: $first"
for ch in wave heave pitch accel_z_cog z_bow accel_z_bow rel_wave_bow force_heave; do
  echo "$first" | grep -q "^$ch " || fail "statistics lack $ch: $first"
done
RUN=$(echo "$first" | sed -n 's/^run \([0-9a-f]\{64\}\) computed.*/\1/p')
echo "$first" | grep -q "stored as run $RUN" || fail "not stored: $first"
header=$(grep -v '^#' "$WORK/r1.csv" | head -n 1)
case "$header" in time_s,wave,heave,heave_velocity,*,z_bow,accel_z_bow,rel_wave_bow,*) ;;
  *) fail "CSV header: $header" ;; esac
[ "$(grep -v '^#' "$WORK/r1.csv" | tail -n +2 | wc -l)" -eq 101 ] || fail "CSV rows (100 steps + 1)"
for text in "# Seaway seakeeping run $RUN" "# hull: $HULL (w3)" "(2 kn); heading: 180 deg" \
            "# sea: regular wave a 0.02 m, T 1.5 s" "# dt: 0.05 s; steps: 100" "# units: time_s s"; do
  grep -q -F -- "$text" "$WORK/r1.csv" || fail "r1.csv lacks '$text'"
done

# --- the identical request is answered from the store: cached, the same values ---
again=$(sw run "$HULL" "${TABLES[@]}" "${REGULAR[@]}" --out "$WORK/r2.csv") || fail "rerun: $again"
echo "$again" | grep -q "^run $RUN cached" || fail "rerun not cached: $again"
echo "$again" | grep -q "^tables:" && fail "a cached run prepared tables: $again"
cmp -s "$WORK/r1.csv" "$WORK/r2.csv" || fail "cached run's CSV differs from the computed one"
json=$(sw --json run "$SHORT" "${TABLES[@]}" "${REGULAR[@]}" 2>/dev/null) || fail "run --json: $json"
[ "$(echo "$json" | json_string run_id)" = "$RUN" ] || fail "json run_id: $json"
[ "$(echo "$json" | json_bool cached)" = "true" ] || fail "json cached: $json"
[ "$(echo "$json" | json_bool stored)" = "true" ] || fail "json stored: $json"
echo "$json" | grep -q '"name":"accel_z_bow","unit":"m/s^2"' || fail "json statistics: $json"
grep -q "method=Run .*code=OK .*run=${RUN:0:12} cached=1" "$WORK/server.log" || fail "no cached log line"

# --- list (with filters), show, export ---
[ "$(stored_runs)" -eq 1 ] || fail "expected one stored run"
list=$(sw runs list) || fail "runs list: $list"
echo "$list" | grep -q "^${RUN:0:16} .* regular " || fail "list: $list"
count() { sw --json runs list "$@" | grep -o '"run_id"' | wc -l; }
[ "$(count --speed-kn 1:3)" -eq 1 ] || fail "filter speed 1:3"
[ "$(count --speed-kn 2)" -eq 1 ] || fail "filter speed 2"
[ "$(count --speed-kn 10:)" -eq 0 ] || fail "filter speed 10:"
[ "$(count --heading 180 --hs 0.04 --tp 1:2)" -eq 1 ] || fail "filter heading/H/T"
[ "$(count --heading 90)" -eq 0 ] || fail "filter heading 90"
[ "$(count --hull "$SHORT" --since 2000-01-01)" -eq 1 ] || fail "filter hull/since"
[ "$(count --until 2000-01-01)" -eq 0 ] || fail "filter until"
show=$(sw runs show "${RUN:0:10}") || fail "runs show: $show"
echo "$show" | grep -q "^run $RUN" || fail "show: $show"
echo "$show" | grep -q "point     bow at (1.4, 0, 0.05) m" || fail "show point: $show"
echo "$show" | grep -q "^heave " || fail "show statistics: $show"
sw --json runs show "${RUN:0:10}" | grep -q '"statistics":\[{"name":"wave"' || fail "show --json"
sw runs export "${RUN:0:10}" --out "$WORK/r3.csv" >/dev/null || fail "export"
cmp -s "$WORK/r1.csv" "$WORK/r3.csv" || fail "exported CSV differs from the streamed one"

# --- the stored run analysed (AnalyseRun): peaks vs Rayleigh and response spectra ---
peaks=$(sw runs peaks "${RUN:0:10}") || fail "runs peaks: $peaks"
echo "$peaks" | grep -q "^run $RUN: peaks over t >= 0 s (101 samples, 5 s at dt 0.05 s)" \
  || fail "peaks summary line: $peaks"
echo "$peaks" | grep -q "^channel .*crests .*troughs" || fail "peaks table header: $peaks"
for ch in wave heave accel_z_bow; do
  echo "$peaks" | grep -q "^$ch " || fail "peaks summary lacks $ch: $peaks"
done
echo "$peaks" | grep -q "Rayleigh peaks of the same sigma: 1/3 highest 2.00 sigma, 1/10 highest 2.55" \
  || fail "peaks summary lacks the Rayleigh references: $peaks"
sw runs peaks "${RUN:0:10}" --channel wave --channel heave --out "$WORK/p.csv" >/dev/null \
  || fail "runs peaks --out"
for text in "# Seaway run analysis: crest and trough peaks of run $RUN" \
            "# window: t >= 0 s (transient_s): 101 samples" "# channel wave: unit m; mean " \
            "# channel heave: unit m; mean "; do
  grep -q -F -- "$text" "$WORK/p.csv" || fail "p.csv lacks '$text'"
done
[ "$(grep -v '^#' "$WORK/p.csv" | head -n 1)" = \
  "channel,kind,rank,time_s,amplitude,p_empirical,p_rayleigh,rayleigh_amplitude" ] \
  || fail "peaks CSV header: $(grep -v '^#' "$WORK/p.csv" | head -n 1)"
# Every row: 8 fields, channel wave|heave, kind crest|trough, 0 < p < 1; as many rows as the
# '#' lines count crests and troughs.
expected=$(sed -n 's/^# channel .*; crests \([0-9]*\); troughs \([0-9]*\)$/\1 \2/p' "$WORK/p.csv" \
  | awk '{n += $1 + $2} END {print n}')
rows=$(grep -v '^#' "$WORK/p.csv" | tail -n +2 | awk -F, \
  'NF == 8 && ($1 == "wave" || $1 == "heave") && ($2 == "crest" || $2 == "trough") &&
   $6 > 0 && $6 < 1 && $7 > 0 && $7 <= 1 && $5 >= 0 {n++} END {print n + 0}')
[ "$expected" -gt 0 ] && [ "$rows" -eq "$expected" ] \
  || fail "peaks CSV: $rows valid rows, the header counts $expected"
grep -q '^wave,crest,1,' "$WORK/p.csv" && grep -q '^heave,trough,1,' "$WORK/p.csv" \
  || fail "peaks CSV lacks rank 1 rows"
sw --json runs peaks "${RUN:0:10}" --channel heave | python3 -c '
import json, sys
d = json.load(sys.stdin)
assert {"run_id", "transient_s", "window_samples", "rayleigh", "channels"} <= set(d), d.keys()
assert abs(d["rayleigh"]["highest_third_over_sigma"] - 2.0022) < 1e-4
(c,) = d["channels"]
assert c["name"] == "heave" and c["unit"] == "m" and c["std_dev"] > 0
for kind in ("crests", "troughs"):
    k = c[kind]
    assert k["count"] == len(k["peaks"]) == len(k["exceedance"]) > 0, kind
    e = k["exceedance"]
    assert set(e[0]) == {"rank", "time_s", "amplitude", "p_empirical", "p_rayleigh",
                         "rayleigh_amplitude"}, e[0]
    assert all(a["amplitude"] >= b["amplitude"] for a, b in zip(e, e[1:])), kind
' || fail "runs peaks --json"

spectrum=$(sw runs spectrum "${RUN:0:10}" --channel heave,accel_z_bow --segment 32) \
  || fail "runs spectrum: $spectrum"
echo "$spectrum" | grep -q "Welch 5 segments of 32 samples" || fail "spectrum summary: $spectrum"
echo "$spectrum" | grep -q "^heave  *m^2 s/rad " || fail "spectrum summary lacks heave: $spectrum"
echo "$spectrum" | grep -q "^accel_z_bow  *(m/s^2)^2 s/rad " || fail "spectrum summary: $spectrum"
sw runs spectrum "${RUN:0:10}" --channel heave --channel accel_z_bow --segment 32 \
  --out "$WORK/s.csv" >/dev/null || fail "runs spectrum --out"
[ "$(grep -v '^#' "$WORK/s.csv" | head -n 1)" = "omega_rad_s,S_heave_m2_s_rad,S_accel_z_bow_m_s2_2_s_rad" ] \
  || fail "spectrum CSV header: $(grep -v '^#' "$WORK/s.csv" | head -n 1)"
[ "$(grep -v '^#' "$WORK/s.csv" | tail -n +2 | awk -F, 'NF == 3 && $2 >= 0 && $3 >= 0' | wc -l)" -eq 17 ] \
  || fail "spectrum CSV: expected 17 rows (32 / 2 + 1) of 3 fields"
grep -q -F "# Welch: 5 segments of 32 samples (1.6 s)" "$WORK/s.csv" || fail "s.csv Welch line"
sw --json runs spectrum "${RUN:0:10}" --channel heave | python3 -c '
import json, sys
d = json.load(sys.stdin)
assert {"run_id", "segment_samples", "segments", "d_omega_rad_s", "omega_rad_s", "channels"} <= set(d)
assert d["segment_samples"] == 8 and d["segments"] == 24, d  # default: 101 samples -> 8
(c,) = d["channels"]
assert len(c["density"]) == len(d["omega_rad_s"]) == 5
assert c["density_unit"] == "m^2 s/rad" and c["column"] == "S_heave_m2_s_rad"
assert c["spectral_variance"] > 0 and c["variance"] > 0
' || fail "runs spectrum --json"
expect_error INVALID_ARGUMENT "channels[0] = 'nosuch': not a channel of this run (its channels: wave, heave," \
  runs peaks "${RUN:0:10}" --channel nosuch
expect_error INVALID_ARGUMENT "segment_samples = 4: allowed [8, 101]" \
  runs spectrum "${RUN:0:10}" --segment 4
expect_error INVALID_ARGUMENT "transient_s = 99: allowed finite in [0, 4.95] s" \
  runs peaks "${RUN:0:10}" --transient 99
expect_error NOT_FOUND "not found" runs spectrum 0123456789abcdef
grep -q "method=AnalyseRun .*code=OK .*run=${RUN:0:12} channels=1 samples=101" "$WORK/server.log" \
  || fail "no AnalyseRun log line"
[ "$(stored_runs)" -eq 1 ] || fail "the analysis stored a run"

# --- a JONSWAP run (few components, seeded) ---
jon=$(sw --json run "$SHORT" "${TABLES[@]}" --heading 180 --jonswap hs=0.05,tp=2.5 \
      --components 8 --seed 3 --duration 3 --linear-fk --out "$WORK/j.csv" 2>/dev/null) \
  || fail "jonswap run: $jon"
[ "$(echo "$jon" | json_bool cached)" = "false" ] || fail "jonswap cached: $jon"
[ "$(grep -v '^#' "$WORK/j.csv" | tail -n +2 | wc -l)" -eq 61 ] || fail "jonswap CSV rows"
grep -q -F "# seed: 3" "$WORK/j.csv" || fail "jonswap CSV lacks its seed"
[ "$(stored_runs)" -eq 2 ] || fail "expected two stored runs"

# --- the direct route (the solver's own time step): computed, stored under its own id ---
direct=$(sw --json run "$SHORT" "${TABLES[@]}" --heading 180 --regular a=0.02,T=1.4 --duration 2 \
         --route direct --linear-fk 2>/dev/null) || fail "direct run: $direct"
[ "$(echo "$direct" | json_bool cached)" = "false" ] || fail "direct cached: $direct"
echo "$direct" | grep -q '"route":"direct"' || fail "direct run does not report its route: $direct"
echo "$direct" | grep -q '"name":"heave","unit":"m"' || fail "direct statistics: $direct"
[ "$(stored_runs)" -eq 3 ] || fail "expected three stored runs"

# --- a cancelled run stops promptly on the server and is not stored ---
# The client itself in the background (not a subshell), stopped with SIGTERM (a background job
# of a non-interactive shell ignores SIGINT); its connection closes and the server sees the call
# cancelled.
"$CLIENT_BIN" run "$SHORT" "${TABLES[@]}" --heading 180 --regular a=0.02,T=1.5 --duration 900 \
  >"$WORK/long.out" 2>&1 &
LONG_PID=$!
for _ in $(seq 1 300); do
  grep -q "computing" "$WORK/long.out" && break
  sleep 0.1
done
grep -q "computing" "$WORK/long.out" || fail "the long run did not start: $(cat "$WORK/long.out")"
kill -TERM "$LONG_PID"
wait "$LONG_PID" 2>/dev/null
LONG_PID=
for _ in $(seq 1 100); do
  grep -q "method=Run .*code=CANCELLED" "$WORK/server.log" && break
  sleep 0.1
done
grep -q "method=Run .*code=CANCELLED" "$WORK/server.log" || fail "the server did not stop the cancelled run"
[ "$(stored_runs)" -eq 3 ] || fail "the cancelled run was stored"
[ "$(count --tp 1.5 --heading 180)" -eq 1 ] || fail "the cancelled run is listed"

# --- a rotation without a radius of gyration is refused by the core's check ---
plain=$(sw --json hull add plain --builtin "wigley:model=III,panels=100") || fail "add plain"
PLAIN=$(echo "$plain" | json_string id)
expect_error INVALID_ARGUMENT "radius of gyration" \
  run "${PLAIN:0:10}" "${TABLES[@]}" "${REGULAR[@]}" --modes heave,roll
[ "$(stored_runs)" -eq 3 ] || fail "a refused run was stored"

# --- runs survive a restart (answered from SQLite), and only finished rows exist ---
stop_server
if command -v sqlite3 >/dev/null; then
  rows=$(sqlite3 "$WORK/data/seaway.sqlite" "SELECT count(*) FROM runs WHERE status = 'finished'")
  [ "$rows" -eq 3 ] || fail "runs table has $rows finished rows, expected 3"
fi
start_server "$WORK/data"
after=$(sw run "$SHORT" "${TABLES[@]}" "${REGULAR[@]}" --out "$WORK/r4.csv") || fail "after restart"
echo "$after" | grep -q "^run $RUN cached" || fail "not cached after restart: $after"
cmp -s "$WORK/r1.csv" "$WORK/r4.csv" || fail "values changed across a restart"
stop_server
echo "runs_service_test: all checks passed"
