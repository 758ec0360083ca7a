#!/usr/bin/env python3
"""seaway-green against the 17-digit reference table of the transient Green function.

Usage: seaway_green_reference_test.py SEAWAY_GREEN REFERENCE_CSV

Every row (mu, beta, F, F_beta, F_betabeta, F_mu) of tests/data/reference/
green_function_reference.csv becomes a dimensional point at each distance r' in R_PRIMES_M:
    R = s r',  Z = -mu r',  t = beta / sqrt(g / r'),  s = sqrt(1 - mu^2),
piped through the binary, whose G, dG_dR, dG_dZ, dG_dt are scaled back to nondimensional form
    G / sqrt(g / r'^3),  dG_dR / sqrt(g / r'^5),  dG_dZ / sqrt(g / r'^5),  dG_dt / (g / r'^2)
and compared with the exact
    F,  -s (1.5 F + mu F_mu + 0.5 beta F_beta),  1.5 mu F - s^2 F_mu + 0.5 beta mu F_beta,
    F_beta
(the chain rule through r' = sqrt(R^2 + Z^2), mu = -Z / r', beta = t sqrt(g / r'); F_mu is
dF/dmu at fixed beta, along r' = 1, as the table defines it).
"""
import math
import subprocess
import sys

GRAVITY = 9.81  # m/s^2, the tool's
# r' in metres: the unit sphere, a short and a ship-length distance (scaling by r' is exercised).
R_PRIMES_M = (1.0, 0.37, 55.0)
# The accuracy bound for the transient Green function, on nondimensional values:
# |computed - exact| <= TOLERANCE * max(1, |exact|).
TOLERANCE = 1e-6
COLUMNS = ("G", "dG_dR", "dG_dZ", "dG_dt")


def read_reference(path):
    rows = []
    header = None
    with open(path) as f:
        for line in f:
            line = line.strip()
            if not line or line.startswith("#"):
                continue
            if header is None:
                header = line.split(",")
                continue
            rows.append(dict(zip(header, map(float, line.split(",")))))
    expected = ["mu", "beta", "F", "F_beta", "F_betabeta", "F_mu"]
    if header != expected:
        sys.exit(f"unexpected reference columns {header}, expected {expected}")
    return rows


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    binary, reference_path = sys.argv[1], sys.argv[2]
    reference = read_reference(reference_path)

    points = []  # (r', mu, beta, R, Z, t, exact nondimensional values)
    for r in R_PRIMES_M:
        for row in reference:
            mu, beta = row["mu"], row["beta"]
            F, Fb, Fm = row["F"], row["F_beta"], row["F_mu"]
            s = math.sqrt((1.0 - mu) * (1.0 + mu))
            exact = (F,
                     -s * (1.5 * F + mu * Fm + 0.5 * beta * Fb),
                     1.5 * mu * F - s * s * Fm + 0.5 * beta * mu * Fb,
                     Fb)
            points.append((r, mu, beta, s * r, -mu * r, beta / math.sqrt(GRAVITY / r), exact))

    text = "R,Z,t\n" + "".join(f"{R!r},{Z!r},{t!r}\n" for (_, _, _, R, Z, t, _) in points)
    run = subprocess.run([binary], input=text, capture_output=True, text=True, timeout=60)
    if run.returncode != 0:
        sys.exit(f"seaway-green exited {run.returncode}: {run.stderr}")
    lines = run.stdout.splitlines()
    if lines[0] != "R,Z,t,G,dG_dR,dG_dZ,dG_dt":
        sys.exit(f"unexpected output header {lines[0]!r}")
    if len(lines) - 1 != len(points):
        sys.exit(f"{len(lines) - 1} output rows for {len(points)} input rows")

    failures = 0
    worst = {c: (0.0, None) for c in COLUMNS}
    for line, (r, mu, beta, R, Z, t, exact) in zip(lines[1:], points):
        values = [float(v) for v in line.split(",")]
        if len(values) != 7 or values[:3] != [R, Z, t]:
            sys.exit(f"row {line!r} does not echo the input {R!r},{Z!r},{t!r}")
        rp = math.hypot(R, Z)  # the r' the tool saw
        scales = (math.sqrt(GRAVITY / rp**3), math.sqrt(GRAVITY / rp**5),
                  math.sqrt(GRAVITY / rp**5), GRAVITY / rp**2)
        for column, value, scale, ex in zip(COLUMNS, values[3:], scales, exact):
            error = abs(value / scale - ex) / max(1.0, abs(ex))
            if not error <= TOLERANCE:  # also catches NaN
                failures += 1
                if failures <= 20:
                    print(f"FAIL r'={r} mu={mu} beta={beta} {column}: nondimensional "
                          f"{value / scale!r}, exact {ex!r}, error {error:.3g}")
            if not error <= worst[column][0]:
                worst[column] = (error, (r, mu, beta))
    for column, (error, where) in worst.items():
        print(f"{column}: worst |error| / max(1, |exact|) = {error:.3g} at (r', mu, beta) = {where}")
    print(f"{len(points)} points ({len(reference)} reference rows x r' in {R_PRIMES_M}), "
          f"tolerance {TOLERANCE:g}: {failures} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
