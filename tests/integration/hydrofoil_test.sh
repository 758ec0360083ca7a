#!/usr/bin/env bash
# Integration test of panelled hydrofoils (issue 8) on a real seaway-server. Part 1: a Wigley III
# (`wigley:panels=200`, no transom) registered with an appendage file holding one hydrofoil
# (chord 0.3 m, span 1.2 m, 0.8 m down, aft): hull show lists it (text and --json), it changes
# the hull's id, the VTK export draws its panels, bad foils are refused naming the file, line
# or field; in calm water at 5 kn the foil's lift is reported; its heave damping appears in
# the coefficients (at omega_e 1 rad/s the quasi-steady estimate 1/2 rho U S C_L_alpha is
# about 2 kN s/m for this AR 4 foil, against about 0.1 kN s/m of the bare hull); its deflection
# force per radian is written. Part 2: a fin pair on the same hull. Part 3: the PHF with its dry
# transom (transom model on) and a foil under the hull; a foil in the dry hollow behind the
# transom is refused (accepted with the transom model off).
# Usage: hydrofoil_test.sh SERVER_BIN CLIENT_BIN TEST_DATA_DIR
set -u
SERVER_BIN=$1
CLIENT_BIN=$2
WORK=$(mktemp -d)
trap 'kill -KILL ${SERVER_PID:-0} 2>/dev/null; rm -rf "$WORK"' EXIT
source "$(dirname "$0")/server_lifecycle.sh"

sw() { "$CLIENT_BIN" --timeout 300 "$@"; }
start_server "$WORK/data"
HULL=(--builtin wigley:panels=200 --gyradius 0.6,1.0,1.0)

cat >"$WORK/foil.txt" <<'TXT'
# a foil under the aft body, set 3 deg nose up
tfoil hydrofoil span_m=1.2 chord_m=0.3 x_m=-1.2 z_m=-0.8 setting_deg=3 chordwise_panels=6 spanwise_panels=4
TXT
out=$(sw --json hull add "Wigley foil" "${HULL[@]}" --appendage "$WORK/foil.txt") || fail "hull add: $out"
FOIL=$(echo "$out" | json_string id)
echo "$out" | grep -q '"appendages":\[{"name":"tfoil","kind":"hydrofoil","span_m":1.2' \
  || fail "no hydrofoil in the JSON: $out"
out=$(sw --json hull add "Wigley" "${HULL[@]}") || fail "hull add bare: $out"
BARE=$(echo "$out" | json_string id)
[ "$FOIL" != "$BARE" ] || fail "the hydrofoil did not change the hull's id"
show=$(sw hull show "$FOIL") || fail "hull show: $show"
echo "$show" | grep -q "hydrofoil tfoil .*one foil of span 1.2 m, chord 0.3 m, NACA 0012, quarter chord at x = -1.2000 m, z = -0.8000 m, set 3 deg" \
  || fail "hull show does not describe the foil: $show"

# The VTK picture draws the foil's panels (half mesh: 2 sides x 6 x 4 + 6 tip-cap panels).
sw hull export "$FOIL" --format vtk --out "$WORK/foil.vtk" >/dev/null || fail "export vtk"
sw hull export "$BARE" --format vtk --out "$WORK/bare.vtk" >/dev/null || fail "export bare vtk"
polys() { awk '$1 == "POLYGONS" { print $2 }' "$1"; }
[ "$(polys "$WORK/foil.vtk")" -eq $(( $(polys "$WORK/bare.vtk") + 54 )) ] \
  || fail "the VTK export does not carry the foil: $(polys "$WORK/foil.vtk") vs $(polys "$WORK/bare.vtk") polygons"

# Refusals naming the file and line, or the foil and field.
printf 'f hydrofoil span_m=1.2 chord_m=0.3 x_m=-1.2\n' >"$WORK/bad1.txt"
expect_error INVALID_ARGUMENT "bad1.txt:1: hydrofoil: z_m is missing" \
  hull add bad "${HULL[@]}" --appendage "$WORK/bad1.txt"
printf '\nf hydrofoil span_m=1.2 chord_m=0.3 x_m=-1.2 z_m=-0.8 flap=1\n' >"$WORK/bad2.txt"
expect_error INVALID_ARGUMENT "bad2.txt:2: hydrofoil: unknown key 'flap'" \
  hull add bad "${HULL[@]}" --appendage "$WORK/bad2.txt"
printf 'f hydrofoil span_m=1.2 chord_m=0.3 x_m=-1.2 z_m=-0.1\n' >"$WORK/bad3.txt"
expect_error INVALID_ARGUMENT "hydrofoil f: z_m = -0.1 is outside .* (submerged by at least half a chord)" \
  hull add bad "${HULL[@]}" --appendage "$WORK/bad3.txt"
printf 'f hydrofoil span_m=1.2 chord_m=0.3 x_m=-1.2 z_m=-0.8 y_m=0.4\n' >"$WORK/bad4.txt"
expect_error INVALID_ARGUMENT "hydrofoil f: y_m = 0.4 must be 0 (a centreline foil) or in (span_m / 2, 100" \
  hull add bad "${HULL[@]}" --appendage "$WORK/bad4.txt"

printf 'f hydrofoil span_m=0.2 chord_m=0.2 x_m=0 z_m=-0.1\n' >"$WORK/bad5.txt"
expect_error INVALID_ARGUMENT "hydrofoil f: the point .* of its surface lies inside the hull" \
  hull add bad "${HULL[@]}" --appendage "$WORK/bad5.txt"

# Calm water: the foil's lift and moment at the running attitude.
cw=$(sw calm-water "$FOIL" --speed-kn 5) || fail "calm water: $cw"
echo "$cw" | grep -q "^appendages at the running attitude" || fail "no appendage table: $cw"
lift=$(echo "$cw" | awk '$2 == "tfoil" { print $4 }')
echo "calm water 5 kn: foil lift $lift N"
awk -v l="$lift" 'BEGIN { exit !(l > 50 && l < 300) }' || fail "foil lift '$lift' N is not 50-300 N: $cw"
echo "$cw" | grep -q "note: hydrofoil drag is not modelled" || fail "no drag note: $cw"

# Coefficients: the foil damps heave.
sw coefficients "$FOIL" --speed-kn 5 --omega 1:2:2 --out "$WORK/f" >"$WORK/f.out" 2>&1 || fail "coefficients: $(cat "$WORK/f.out")"
sw coefficients "$BARE" --speed-kn 5 --omega 1:2:2 --out "$WORK/b" >"$WORK/b.out" 2>&1 || fail "coefficients bare: $(cat "$WORK/b.out")"
grep -q "warning: hydrofoils: the radiation and the diffraction" "$WORK/f.out" || fail "no hydrofoil note: $(cat "$WORK/f.out")"
b33() { awk -F, '!/^#/ && $1 == 1 && $2 == 3 && $3 == 3 { print $5 }' "$1"; }
BF=$(b33 "$WORK/f_radiation.csv"); BB=$(b33 "$WORK/b_radiation.csv")
echo "B33 at omega_e 1 rad/s: with the foil $BF kg/s, bare $BB kg/s"
awk -v f="$BF" -v b="$BB" 'BEGIN { exit !(f - b > 1000 && f - b < 3000) }' \
  || fail "the foil's heave damping $BF - $BB kg/s is not 1000-3000 kg/s"
# The control derivative: the heave force per radian of deflection, quasi-steady about
# 1/2 rho U^2 S C_L_alpha = 0.5 * 1025 * 2.572^2 * 0.36 * ~4 = 4.9 kN/rad (AR 4).
[ -s "$WORK/f_deflection.csv" ] || fail "no deflection file"
[ ! -e "$WORK/b_deflection.csv" ] || fail "a deflection file for the bare hull"
X3=$(awk -F, '!/^#/ && $1 == 1 && $2 == "tfoil" && $3 == 3 { print $4 }' "$WORK/f_deflection.csv")
echo "heave force per radian of deflection at omega_e 1 rad/s: $X3 N/rad"
awk -v x="$X3" 'BEGIN { exit !(x > 2000 && x < 8000) }' || fail "deflection force '$X3' N/rad is not 2-8 kN/rad"
# A fin pair (y_m > 0; the half hull stores the port fin): its deflection force is both fins'.
printf 'fins hydrofoil span_m=0.4 chord_m=0.2 x_m=0.5 y_m=0.5 z_m=-0.5 chordwise_panels=6 spanwise_panels=3\n' >"$WORK/fins.txt"
out=$(sw --json hull add "Wigley fins" "${HULL[@]}" --appendage "$WORK/fins.txt") || fail "hull add fins: $out"
FINS=$(echo "$out" | json_string id)
sw hull show "$FINS" | grep -q "hydrofoil fins .*two fins of span 0.4 m.*y = +-0.5000 m" || fail "hull show: fins"
sw coefficients "$FINS" --speed-kn 5 --omega 1:1:1 --out "$WORK/fins" >"$WORK/fins.out" 2>&1 \
  || fail "coefficients fins: $(cat "$WORK/fins.out")"
XF=$(awk -F, '!/^#/ && $2 == "fins" && $3 == 3 { print $4 }' "$WORK/fins_deflection.csv")
echo "fin pair: heave force per radian of deflection $XF N/rad"
# Two fins of AR 2 and S 0.08 m^2 each: 2 x 1/2 rho U^2 S 2 pi AR / (AR + 2) = 1.7 kN/rad.
awk -v x="$XF" 'BEGIN { exit !(x > 800 && x < 3000) }' || fail "fin pair deflection force '$XF' N/rad is not 0.8-3 kN/rad"

# With a dry transom (the PHF, transom model on): a foil under the hull adds heave damping; a
# foil in the dry hollow behind the transom is refused.
PHF=(--builtin phf:panels=120 --gyradius 3.4,13.75,13.75)
printf 'tfoil hydrofoil span_m=3 chord_m=0.6 x_m=-5 z_m=-6 chordwise_panels=6 spanwise_panels=3\n' >"$WORK/phf_foil.txt"
PF=$(sw --json hull add "PHF foil" "${PHF[@]}" --appendage "$WORK/phf_foil.txt" | json_string id) || fail "hull add PHF foil"
PB=$(sw --json hull add "PHF" "${PHF[@]}" | json_string id) || fail "hull add PHF"
sw coefficients "$PF" --speed-kn 25 --omega 1:1:1 --out "$WORK/pf" >"$WORK/pf.out" 2>&1 || fail "coefficients PHF foil: $(cat "$WORK/pf.out")"
sw coefficients "$PB" --speed-kn 25 --omega 1:1:1 --out "$WORK/pb" >"$WORK/pb.out" 2>&1 || fail "coefficients PHF: $(cat "$WORK/pb.out")"
BPF=$(b33 "$WORK/pf_radiation.csv"); BPB=$(b33 "$WORK/pb_radiation.csv")
echo "PHF 25 kn, transom flow, B33 at 1 rad/s: with the foil $BPF kg/s, bare $BPB kg/s"
# Quasi-steady 1/2 rho U S 2 pi AR / (AR + 2), AR 5, S 1.8 m^2: 1/2 1025 12.86 1.8 4.49 = 53 t/s
# for the foil alone. Under the PHF's 8.46 m wide bottom the hull's own heave flow moves the
# water at the foil with the hull and takes much of it: measured +26 t/s with the foil 3.3 m
# below the keel (+15 t/s at 0.8 m, +35 t/s at 6.3 m). Bounds 15-80 t/s.
awk -v f="$BPF" -v b="$BPB" 'BEGIN { exit !(f - b > 15000 && f - b < 80000) }' \
  || fail "the foil's heave damping on the PHF $BPF - $BPB kg/s is not 15-80 t/s"
# Its control derivative: quasi-steady 1/2 rho U^2 S 2 pi AR / (AR + 2) = 685 kN/rad alone;
# measured 450 kN/rad (the free surface 6 m up and the hull). Bounds 300-800 kN/rad.
XP=$(awk -F, '!/^#/ && $1 == 1 && $2 == "tfoil" && $3 == 3 { print $4 }' "$WORK/pf_deflection.csv")
echo "PHF foil: heave force per radian of deflection $XP N/rad"
awk -v x="$XP" 'BEGIN { exit !(x > 300000 && x < 800000) }' || fail "PHF deflection force '$XP' N/rad is not 300-800 kN/rad"
# The PHF's transom face is at x = -27.5 m, its edge 2.15 m down.
printf 'aft hydrofoil span_m=2 chord_m=0.5 x_m=-29 z_m=-1\n' >"$WORK/hollow.txt"
expect_error INVALID_ARGUMENT "hydrofoil aft: the point .* lies behind the transom and above its edge" \
  hull add bad "${PHF[@]}" --appendage "$WORK/hollow.txt"
sw --json hull add "PHF aft foil, wet transom" "${PHF[@]}" --transom-model off --appendage "$WORK/hollow.txt" \
  >/dev/null || fail "the aft foil is refused with the transom model off"
stop_server
echo "PASS"
