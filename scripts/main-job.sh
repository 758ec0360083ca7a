#!/usr/bin/env bash
# Seaway's main job on the embedded defaults, end to end: the paper's case (de Jong & van Walree,
# FAST 2009). Installs the dependencies, builds, starts a local seaway-server with its SQLite
# file under ./seaway-data, registers the built-in fast monohull (PHF) through the client, prints
# its hydrostatics, writes its 25 kn radiation coefficients, head-sea excitation and RAOs to
# ./seaway-data/phf_25kn_*.csv, computes the calm-water trim and rise at 25, 35 and 50 kn, runs
# it in head seas at each speed in JONSWAP Hs 3.5 m, Tp 7.8 s, gamma 3.3 with a bow point, prints
# one table per speed (trim, rise and the standard-deviation ratios of heave, pitch and the
# vertical accelerations at G and at the bow to the wave: the paper's Fig. 5-6), stops the server.
# Everything is stored: a second invocation answers from ./seaway-data in seconds.
#
# Environment: SEAWAY_DATA_DIR (default seaway-data), SEAWAY_RUN_DURATION (s, default 1800),
# SEAWAY_FROUDE_KRYLOV (linear | nonlinear, default linear: see the README),
# SEAWAY_CALM_WATER_ITERATIONS (per speed, default 20: each rebuilds the tables), SEAWAY_BIN_DIR
# (default build/bin) with SEAWAY_SKIP_BUILD=1 to use binaries built elsewhere.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ "${SEAWAY_SKIP_BUILD:-0}" != 1 ]; then
  bash scripts/install-deps.sh
  bash scripts/build.sh
fi
bin="${SEAWAY_BIN_DIR:-build/bin}"
data_dir="${SEAWAY_DATA_DIR:-seaway-data}"
duration="${SEAWAY_RUN_DURATION:-1800}"
fk="${SEAWAY_FROUDE_KRYLOV:-linear}"
case "$fk" in
  linear) fk_flag=(--linear-fk) ;;
  nonlinear) fk_flag=() ;;
  *) echo "SEAWAY_FROUDE_KRYLOV must be linear or nonlinear, not '$fk'" >&2; exit 2 ;;
esac
calm_iterations="${SEAWAY_CALM_WATER_ITERATIONS:-20}"
speeds_kn=(25 35 50)
started=$(date +%s)

mkdir -p "$data_dir"
port_file=$(mktemp)
log_file="$data_dir/server.log"
results=$(mktemp -d)
server_pid=""
# Stops only the server this script started, waits for its clean exit, removes temporaries.
stop_server() {
  if [ -n "$server_pid" ] && kill -0 "$server_pid" 2>/dev/null; then
    kill -TERM "$server_pid"
    wait "$server_pid" || echo "seaway-server exited with status $?; see $log_file" >&2
  fi
  server_pid=""
}
trap 'stop_server; rm -rf "$port_file" "$results"' EXIT
"$bin/seaway-server" --listen 127.0.0.1:0 --data-dir "$data_dir" --port-file "$port_file" \
  >>"$log_file" 2>&1 &
server_pid=$!
for _ in $(seq 1 100); do [ -s "$port_file" ] && break; sleep 0.1; done
[ -s "$port_file" ] || { echo "seaway-server did not start; see $log_file" >&2; exit 1; }
export SEAWAY_SERVER="127.0.0.1:$(cat "$port_file")"
echo "seaway-server listening on $SEAWAY_SERVER, data in $data_dir/seaway.sqlite"
sw() { "$bin/seaway" "$@"; }

# Radii of gyration 0.4 B, 0.25 L, 0.25 L (the hull's own KG from its published GM_T).
sw hull add "PHF (Enlarged Ship Concept)" --builtin phf --gyradius 3.4,13.75,13.75
hull_id=$(sw --json hull add "PHF (Enlarged Ship Concept)" --builtin phf \
  --gyradius 3.4,13.75,13.75 |
  python3 -c 'import json, sys; print(json.load(sys.stdin)["hull"]["id"])')

echo; echo "== 25 kn coefficients (tables dt 0.05 s, K 100) =="
sw coefficients "$hull_id" --speed-kn 25 --omega 0.3:2.5:23 --heading 180 \
  --out "$data_dir/phf_25kn"
head -n 12 "$data_dir/phf_25kn_rao.csv"

# Speed by speed, so that one speed whose iteration does not converge (FAILED_PRECONDITION)
# leaves the others and the runs; the table then says "n/a" for it.
for kn in "${speeds_kn[@]}"; do
  echo; echo "== calm-water trim and rise at $kn kn (each iteration rebuilds the tables) =="
  if sw calm-water "$hull_id" --speed-kn "$kn" --max-iterations "$calm_iterations"; then
    sw --json calm-water "$hull_id" --speed-kn "$kn" --max-iterations "$calm_iterations" \
      >"$results/calm_$kn.json" 2>/dev/null
  else
    echo "calm water at $kn kn failed (above); the table shows n/a for it" >&2
  fi
done

# The bow point: the forward perpendicular on the waterline (origin at midships, L_wl 55 m).
for kn in "${speeds_kn[@]}"; do
  echo; echo "== head seas at $kn kn: JONSWAP Hs 3.5 m, Tp 7.8 s, gamma 3.3, ${duration} s, $fk Froude-Krylov =="
  run_args=("$hull_id" --speed-kn "$kn" --heading 180 --jonswap hs=3.5,tp=7.8,gamma=3.3
            --duration "$duration" --point bow=27.5,0,0 "${fk_flag[@]}")
  if sw run "${run_args[@]}"; then
    sw --json run "${run_args[@]}" >"$results/run_$kn.json" 2>/dev/null  # stored: replayed
  else
    echo "the run at $kn kn failed (above); the table shows it as failed" >&2
  fi
done
stop_server

echo
echo "== PHF in head seas, JONSWAP Hs 3.5 m, Tp 7.8 s, gamma 3.3; ${duration} s per speed, $fk" \
  "Froude-Krylov, at the mesh attitude (the paper's Fig. 4-6) =="
python3 - "$results" "${speeds_kn[@]}" <<'PY'
import json, math, sys
results, speeds = sys.argv[1], sys.argv[2:]
kn_fn = lambda kn: kn * 1852 / 3600 / math.sqrt(9.81 * 55.0)  # L_wl 55 m

def calm_water(kn):
    try:
        return json.load(open(f"{results}/calm_{kn}.json"))[0]
    except OSError:
        return None

print(f"{'kn':>4} {'Fn':>6} {'trim deg':>9} {'rise m':>8} {'heave/wave':>11} {'pitch/wave':>11}"
      f" {'a_cog/wave':>11} {'a_bow/wave':>11} {'wave std':>9} {'m0 kept':>8}")
print(f"{'':>4} {'':>6} {'bow dn':>9} {'G up':>8} {'m/m':>11} {'deg/m':>11}"
      f" {'m/s2/m':>11} {'m/s2/m':>11} {'m':>9} {'':>8}")
notes = set()
for kn in speeds:
    c = calm_water(kn)
    if c is None:
        notes.add("n/a: the calm-water iteration failed at that speed (its error is above)")
    try:
        run = json.load(open(f"{results}/run_{kn}.json"))
    except OSError:
        print(f"{kn:>4}  run failed (its error is above)")
        continue
    ratio = {c["name"]: c["std_ratio_to_wave"] for c in run["statistics"]}
    std = {c["name"]: c["std_dev"] for c in run["statistics"]}
    sea = run.get("sea_discretisation", {})
    kept = sea.get("discrete_variance_m2", 0) / sea.get("target_variance_m2", 1) if sea else float("nan")
    shown = [ratio[n] for n in ("heave", "pitch", "accel_z_cog", "accel_z_bow")]
    if not all(math.isfinite(r) and abs(r) < 1e3 for r in shown):
        notes.add("diverged: the run's motions grew without bound (not physical)")
        print(f"{kn:>4}  run diverged: heave/wave = {ratio['heave']:.3g}")
        continue
    fn = kn_fn(float(kn)) if c is None else c["froude_number"]
    trim = "n/a" if c is None else f"{c['trim_deg']:.3f}"
    rise = "n/a" if c is None else f"{c['rise_of_cog_m']:.3f}"
    print(f"{kn:>4} {fn:6.3f} {trim:>9} {rise:>8}"
          f" {ratio['heave']:11.3f} {math.degrees(ratio['pitch']):11.3f}"
          f" {ratio['accel_z_cog']:11.3f} {ratio['accel_z_bow']:11.3f} {std['wave']:9.3f}"
          f" {kept:8.2%}")
for note in sorted(notes):
    print(note)
PY
echo "wall time $(( $(date +%s) - started )) s; seaway-server stopped; log in $log_file"
