#!/usr/bin/python3
"""Dense offline arbitrary-precision reference for the transient free-surface Green function.

    F(mu, beta) = 2 int_0^inf sqrt(x) sin(beta sqrt(x)) exp(-mu x) J0(s x) dx,  s = sqrt(1 - mu^2)

(docs: ../shared/docs/formulation.md section 3, ../shared/docs/green-function-notes.md sections
1-2; G^F = sqrt(g/r'^3) F(mu, beta)).  A denser companion of green_function_reference.py with more
derivative columns, for the accuracy tests of the C++ evaluator near its method switches.

Writes the CSV table
    mu,beta,F,F_beta,F_betabeta,F_betabetabeta,F_mu,F_mu_beta,F_R,F_Z,F_R_beta,F_Z_beta
(17 significant digits) to stdout and progress to stderr.  Shares no code with the C++ code.

Table values: the Legendre power series in beta (entire in beta)
    F = 2 sum_n (-1)^n (n+1)!/(2n+1)! beta^(2n+1) P_(n+1)(mu),
summed termwise for the beta-derivatives (orders 0..4) and, with P'_(n+1)(mu), for F_mu (total
derivative at r' = 1, s = sqrt(1 - mu^2) varies with mu) and F_mu_beta = d F_mu / d beta.
    F_R      = -s (1.5 F + mu F_mu + 0.5 beta F_beta)
    F_Z      = 1.5 mu F - s^2 F_mu + 0.5 beta mu F_beta
    F_R_beta = -s (2 F_beta + mu F_mu_beta + 0.5 beta F_betabeta)
    F_Z_beta = 2 mu F_beta - s^2 F_mu_beta + 0.5 beta mu F_betabeta
are formed from the unrounded sums at the working precision, s = sqrt(1 - mu^2) in mpmath.
The series alternates and its largest term is about e^(beta^2/4); the working precision is
log10(largest term bound of any summed column) + 60 digits, and the sum stops once the term
bound falls below 10^-(dps+5) of its largest value.  The table values come from an
exact-integer fixed-point coding of the series (series_fx: Python integers at scale 2^P,
P = dps log2(10) + 32 bits, from the exact decimal inputs mu and beta); a second coding in
mpmath mpf arithmetic (series_mpf) checks it.

Cross-checks (figures in the CSV header and the companion .md):
 1. identities on every row at full precision: F_Z = -F_betabeta, F_Z_beta = -F_betabetabeta
    (relative to max(1, |value|)); Clement's ODE with F'''' from the series (residual / largest
    term); F_R, F_Z, F_R_beta, F_Z_beta against their own series (P'_(n+2), P_(n+2)).
 2. direct Gauss-Legendre quadrature of the k-integral at a subset (mu >= 0.05, beta up to 60)
    for F, F_beta, F_betabeta, F_betabetabeta, F_mu, F_mu_beta and F_R via the J1 integral
    F_R = -2 int_0^inf x^(3/2) sin(beta sqrt x) e^(-mu x) J1(s x) dx  (30 digits; 45 digits
    for beta >= 40, where the integrand is ~1e3 and the values ~1e-7 to 1e-10).
 3. closed forms on mu = 1 (Dawson) and mu = 0 (Bessel product).
 4. stability: every point recomputed with 30 more digits; the mpf coding at the base
    precision on every row with beta <= 30 and on 9 of the 25 mu values above.
Also: the Laplace-transform identities behind the series (by quadosc), and agreement with the
existing green_function_reference.csv at the grid points the two tables share.

Usage:  /usr/bin/python3 scripts/reference/green_function_dense_reference.py \
            > tests/data/reference/green_function_dense.csv
Options: --quick (tiny grid, for testing the script), --jobs N (default 2).
Requires python3-mpmath (Debian package).
"""

import csv
import datetime
import math
import multiprocessing
import os
import sys
import time
from decimal import Decimal
from fractions import Fraction

import mpmath
from mpmath import mp, mpf

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
OLD_CSV = os.path.join(REPO, "tests", "data", "reference", "green_function_reference.csv")

MU_GRID = ["0", "0.001", "0.0015", "0.003", "0.007", "0.013", "0.025", "0.04", "0.05", "0.065",
           "0.09", "0.13", "0.19", "0.27", "0.36", "0.45", "0.55", "0.66", "0.77", "0.86", "0.93",
           "0.97", "0.99", "0.998", "1"]

# beta grid: irregular points (golden-ratio offsets inside cells of width ~h), 4 decimals,
# none on a multiple of 0.01 or of 1/8, plus a few exact values.  Dense (h ~ 0.1) where the
# C++ evaluator switches method, h ~ 0.3 elsewhere up to 30, h ~ 0.7 up to 60.
BETA_SEGMENTS = [(0, 3.5, 0.3), (3.5, 6.5, 0.1), (6.5, 11, 0.3), (11, 13, 0.1), (13, 15, 0.3),
                 (15, 17, 0.1), (17, 19, 0.3), (19, 25, 0.1), (25, 30, 0.3), (30, 60, 0.7)]
BETA_EXACT = ["4", "5", "12", "16", "20", "60"]


def _dec_str(d):
    s = "%s" % d
    if "." in s:
        s = s.rstrip("0").rstrip(".")
    return s


def make_beta_grid(segments=BETA_SEGMENTS, exact=BETA_EXACT):
    phi = (math.sqrt(5) - 1) / 2
    ex = [Decimal(e) for e in exact]

    def bad(d):
        return (d * 100) % 1 == 0 or (d * 8) % 1 == 0 or any(abs(d - e) < Decimal("0.02")
                                                             for e in ex)
    vals = set(ex)
    k = 0
    for a, b, h in segments:
        n = round((b - a) / h)
        hh = (b - a) / n
        for j in range(n):
            k += 1
            off = 0.5 + 0.7 * (((k * phi + math.sqrt(2)) % 1.0) - 0.5)   # in (0.15, 0.85)
            d = Decimal(repr(a + (j + off) * hh)).quantize(Decimal("0.0001"))
            while bad(d):
                d += Decimal("0.0037")
            vals.add(d)
    return ["0"] + [_dec_str(v) for v in sorted(vals)]


# quadrature subset (mu >= 0.05): 8 mu values x 5 beta values = 40 points; the beta values are
# grid values, chosen per mu to cover every range (and beta = 60 at mu = 0.05, the hardest case)
QUAD_POINTS_SPEC = [
    ("0.05", ["0.6819", "5.2819", "12.5521", "21.5209", "60"]),
    ("0.09", ["4", "11.9726", "16.3837", "24.269", "40.2995"]),
    ("0.19", ["1.9449", "6.078", "12", "19.7822", "60"]),
    ("0.36", ["3.6197", "12.0458", "15.9507", "23.0399", "52.9185"]),
    ("0.66", ["0.4682", "4.6323", "11.323", "20", "60"]),
    ("0.93", ["5", "12.7687", "16", "22.6768", "30.2134"]),
    ("0.998", ["2.7901", "6.3678", "12.0458", "19.2759", "60"]),
    ("1", ["4.0527", "11.0332", "16.8237", "24.9219", "45.8537"]),
]

SERIES_EXTRA_DPS = 60       # digits above log10(largest term)
VERIFY_EXTRA_DPS = 30       # second evaluation for the stability check
AGREE_TOL = mpf("1e-40")    # required relative agreement of the two evaluations
QUAD_DPS = 30
QUAD_DPS_HIGH = 45          # for beta >= 40: the integrand is up to ~1e3 while the values are
QUAD_HIGH_BETA = 40         # ~1e-7..1e-10, so 30 digits would leave only ~18 for the comparison
# the second (mpf) coding of the series runs on every row with beta <= 30 and, for beta > 30
# (where it costs most), on the rows with mu in this subset
CODING_MU_ABOVE_30 = ["0", "0.001", "0.013", "0.05", "0.19", "0.55", "0.93", "0.998", "1"]
CF_DPS = 50                 # closed forms
mp.dps = 50

COLS = ["F", "F_beta", "F_betabeta", "F_betabetabeta", "F_mu", "F_mu_beta",
        "F_R", "F_Z", "F_R_beta", "F_Z_beta"]


def log(msg):
    sys.stderr.write(msg + "\n")
    sys.stderr.flush()


def log10_max_term(beta):
    """log10 of the largest term bound over all summed columns:
    2 (n+1)!/(2n+1)! beta^(2n+1) (2n+5)^4 (n+3)^2 max(1, 1/beta)^4."""
    if beta == 0:
        return 0.0
    lb = math.log(beta)
    extra = 4 * max(0.0, -lb)
    best = -1e300
    n = 0
    while True:
        v = (math.log(2) + math.lgamma(n + 2) - math.lgamma(2 * n + 2) + (2 * n + 1) * lb
             + 4 * math.log(2 * n + 5) + 2 * math.log(n + 3) + extra)
        best = max(best, v)
        if n > beta * beta / 4 + 10 and v < best - 5:
            break
        n += 1
    return best / math.log(10)


def n_terms(beta, dps):
    """Number of series terms for the fixed-point coding: past the peak, until the term bound
    of log10_max_term falls below 10^-(dps+5) of its maximum (evaluated in floating point)."""
    lb = math.log(beta)
    extra = 4 * max(0.0, -lb)
    best = -1e300
    lim = (dps + 5) * math.log(10)
    npeak = int(beta * beta / 4) + 5
    n = 0
    while True:
        v = (math.log(2) + math.lgamma(n + 2) - math.lgamma(2 * n + 2) + (2 * n + 1) * lb
             + 4 * math.log(2 * n + 5) + 2 * math.log(n + 3) + extra)
        best = max(best, v)
        if n > npeak and v < best - lim:
            return n + 1
        n += 1


# The raw sums, in this order:
#   d0..d4 = d^k F/dbeta^k, Fmu, Fmub = dF_mu/dbeta,
#   FZs, FZbs = 2 sum (-1)^n (n+2)!/(2n+1)! beta^(2n+1) P_(n+2)  and its beta-derivative,
#   FRs, FRbs = -2 s sum (-1)^n (n+1)!/(2n+1)! beta^(2n+1) P'_(n+2) and its beta-derivative.
RAW = ["d0", "d1", "d2", "d3", "d4", "Fmu", "Fmub", "FZs", "FZbs", "FRs", "FRbs"]


def raw_beta0(mu, s):
    """Exact values at beta = 0: only beta^(2n+1) with 2n+1 = k survives in d^k/dbeta^k."""
    return dict(d0=mpf(0), d1=2 * mu, d2=mpf(0), d3=2 * (1 - 3 * mu * mu), d4=mpf(0),
                Fmu=mpf(0), Fmub=mpf(2),                  # 2 beta P'_1
                FZs=mpf(0), FZbs=2 * (3 * mu * mu - 1),   # 2 (n+2) P_(n+2), n = 0
                FRs=mpf(0), FRbs=-2 * s * 3 * mu)         # -2 s P'_2


def series_fx(mu_s, beta_s, dps):
    """Raw sums by exact-integer fixed-point arithmetic (the table values).

    mu = M/Dm and beta = B/Db are the exact decimal inputs.  Every real quantity X is held as
    the integer X 2^P, P = dps log2(10) + 32 bits; the recurrences need only multiplications
    and floor divisions by small integers (error <= 1 unit of 2^-P each), and the products
    2 (-1)^n (n+1)!/(2n+1)! beta^(2n+1) P_m are accumulated exactly at scale 2^(2P)."""
    fm, fb = Fraction(Decimal(mu_s)), Fraction(Decimal(beta_s))
    M, Dm, B, Db = fm.numerator, fm.denominator, fb.numerator, fb.denominator
    P = int(math.ceil(dps * math.log2(10))) + 32
    one = 1 << P
    N = n_terms(float(beta_s), dps)
    x0 = M * one // Dm                                   # P_(n+1), n = 0
    x1 = (3 * M * M * one // (Dm * Dm) - one) // 2       # P_(n+2)
    q0, q1 = one, 3 * M * one // Dm                      # P'_(n+1), P'_(n+2)
    A = 2 * B * one // Db                                # 2 (-1)^n (n+1)!/(2n+1)! beta^(2n+1)
    B2, D2 = B * B, Db * Db
    S = [0] * 11
    for n in range(N):
        e = 2 * n + 1
        pa = A * x0
        S[0] += pa
        t = pa * e
        S[1] += t
        t *= e - 1
        S[2] += t
        t *= e - 2
        S[3] += t
        t *= e - 3
        S[4] += t
        qa = A * q0
        S[5] += qa
        S[6] += qa * e
        z = A * x1 * (n + 2)
        S[7] += z
        S[8] += z * e
        r = A * q1
        S[9] += r
        S[10] += r * e
        m = n + 2
        x2 = ((2 * m + 1) * M * x1 // Dm - m * x0) // (m + 1)
        q2 = q0 + (2 * m + 1) * x1
        x0, x1 = x1, x2
        q0, q1 = q1, q2
        A = -(A * B2 * (n + 2)) // (D2 * (2 * n + 2) * (2 * n + 3))
    with mp.workdps(dps):
        ib = 1 / mpf(beta_s)
        s = mp.sqrt(1 - mpf(mu_s) ** 2)
        sc = mpf(2) ** (-2 * P)
        powers = [0, 1, 2, 3, 4, 0, 1, 0, 1, 0, 1]
        raw = {k: mpf(S[i]) * sc * ib ** powers[i] for i, k in enumerate(RAW)}
        raw["FRs"] *= -s
        raw["FRbs"] *= -s
    return raw, N


def series_mpf(mu_s, beta_s, dps):
    """Raw sums by mpmath floating-point arithmetic at dps digits: a second, independent coding
    (different arithmetic, different recurrences for the derivatives, own stopping rule)."""
    with mp.workdps(dps):
        mu = mpf(mu_s)
        beta = mpf(beta_s)
        s = mp.sqrt(1 - mu * mu)
        ib = 1 / beta
        b2 = beta * beta
        # Legendre P_m, P_(m+1), P'_m, P'_(m+1) with m = n+1
        p0, p1 = mu, (3 * mu * mu - 1) / 2          # P_1, P_2
        q0, q1 = mpf(1), 3 * mu                      # P'_1, P'_2
        c = mpf(2)                                   # 2 (-1)^n (n+1)!/(2n+1)!
        b = beta                                     # beta^(2n+1)
        acc = [mpf(0)] * 11
        maxterm = mpf(0)
        lim = mpf(10) ** (-(dps + 5))
        npeak = int(float(beta) ** 2 / 4) + 5
        n = 0
        while True:
            e = 2 * n + 1
            a = c * b
            t0 = a * p0
            t1 = t0 * e * ib
            t2 = t1 * (e - 1) * ib
            t3 = t2 * (e - 2) * ib
            t4 = t3 * (e - 3) * ib
            tm = a * q0
            tmb = tm * e * ib
            tz = a * (n + 2) * p1
            tzb = tz * e * ib
            tr = a * q1
            trb = tr * e * ib
            terms = (t0, t1, t2, t3, t4, tm, tmb, tz, tzb, tr, trb)
            for k in range(11):
                acc[k] += terms[k]
            bound = abs(a) * (e + 4) ** 4 * (n + 3) ** 2 * max(1, ib) ** 4
            if bound > maxterm:
                maxterm = bound
            if n > npeak and bound < lim * maxterm:
                break
            # advance n -> n+1 (m = n+1 -> n+2)
            m = n + 2
            p2 = ((2 * m + 1) * mu * p1 - m * p0) / (m + 1)   # P_(m+1)
            q2 = q0 + (2 * m + 1) * p1                        # P'_(m+1)
            p0, p1 = p1, p2
            q0, q1 = q1, q2
            c = -c * (n + 2) / ((2 * n + 2) * (2 * n + 3))
            b = b * b2
            n += 1
        raw = dict(zip(RAW, acc))
        raw["FRs"] *= -s
        raw["FRbs"] *= -s
    return raw, n + 1


def dense_series(mu_s, beta_s, dps, coding="fx"):
    """All table columns (plus the 4th beta-derivative F4 and the own series FRs, FRbs, FZs,
    FZbs of F_R, F_R_beta, F_Z, F_Z_beta) at dps digits."""
    with mp.workdps(dps):
        mu = mpf(mu_s)
        beta = mpf(beta_s)
        s = mp.sqrt(1 - mu * mu)
        if beta == 0:
            r, nterms = raw_beta0(mu, s), 1
        elif coding == "fx":
            r, nterms = series_fx(mu_s, beta_s, dps)
        else:
            r, nterms = series_mpf(mu_s, beta_s, dps)
        F, F1, F2, F3, F4 = (r[k] for k in ("d0", "d1", "d2", "d3", "d4"))
        Fmu, Fmub = r["Fmu"], r["Fmub"]
        s2 = 1 - mu * mu
        v = {
            "F": F, "F_beta": F1, "F_betabeta": F2, "F_betabetabeta": F3, "F4": F4,
            "F_mu": Fmu, "F_mu_beta": Fmub,
            "F_R": -s * (mpf(3) / 2 * F + mu * Fmu + beta / 2 * F1),
            "F_Z": mpf(3) / 2 * mu * F - s2 * Fmu + beta / 2 * mu * F1,
            "F_R_beta": -s * (2 * F1 + mu * Fmub + beta / 2 * F2),
            "F_Z_beta": 2 * mu * F1 - s2 * Fmub + beta / 2 * mu * F2,
            "FRs": r["FRs"], "FRbs": r["FRbs"], "FZs": r["FZs"], "FZbs": r["FZbs"],
        }
        return v, nterms


def reldiff(a, b):
    with mp.workdps(max(mp.dps, 600)):
        if a == b:
            return mpf(0)
        return abs(a - b) / max(abs(a), abs(b))


def scaled(a, b):
    """|a - b| / max(1, |b|)."""
    with mp.workdps(max(mp.dps, 600)):
        return abs(a - b) / max(1, abs(b))


def reference_point(mu_s, beta_s):
    t0 = time.time()
    dps = int(math.ceil(log10_max_term(float(beta_s)))) + SERIES_EXTRA_DPS
    v1, nt = dense_series(mu_s, beta_s, dps)
    v2, nt2 = dense_series(mu_s, beta_s, dps + VERIFY_EXTRA_DPS)
    keys = COLS + ["F4"]
    stab = max(reldiff(v1[k], v2[k]) for k in keys)
    stab_at = max(keys, key=lambda k: reldiff(v1[k], v2[k]))
    coding = None
    if float(beta_s) <= 30 or mu_s in CODING_MU_ABOVE_30:
        v3, _ = dense_series(mu_s, beta_s, dps, coding="mpf")
        coding = max(reldiff(v3[k], v2[k]) for k in keys + ["FRs", "FRbs", "FZs", "FZbs"])
    with mp.workdps(dps + VERIFY_EXTRA_DPS):
        mu = mpf(mu_s)
        b = mpf(beta_s)
        F, F1, F2, F3, F4 = (v2[k] for k in ("F", "F_beta", "F_betabeta", "F_betabetabeta", "F4"))
        ode_terms = [F4, mu * b * F3, 4 * mu * F2, b * b * F2 / 4, 7 * b * F1 / 4, 9 * F / 4]
        ode = abs(sum(ode_terms)) / max(max(abs(x) for x in ode_terms), mpf(10) ** -300)
        id_z = scaled(v2["F_Z"], -F2)
        id_zb = scaled(v2["F_Z_beta"], -F3)
        own = max(scaled(v2["F_R"], v2["FRs"]), scaled(v2["F_R_beta"], v2["FRbs"]),
                  scaled(v2["F_Z"], v2["FZs"]), scaled(v2["F_Z_beta"], v2["FZbs"]))
    out = {k: v2[k] for k in COLS}
    out.update(kind="series", mu=mu_s, beta=beta_s, dps=dps, nterms=nt2, stab=stab,
               stab_at=stab_at, coding=coding, ode=ode, id_z=id_z, id_zb=id_zb, own=own,
               time=time.time() - t0)
    # keep 60 digits for the comparisons (pickling 500-digit numbers is wasteful)
    return out


# ---------------------------------------------------------------- quadrature (check 2)

_GL = {}


def gl_nodes(dps):
    if dps not in _GL:
        with mp.workdps(dps):
            _GL[dps] = mpmath.calculus.quadrature.GaussLegendre(mp).calc_nodes(4, mp.prec)
    return _GL[dps]  # 24 nodes on [-1, 1]


QCOLS = ["F", "F_beta", "F_betabeta", "F_betabetabeta", "F_mu", "F_mu_beta", "F_R"]


def quad_point(mu_s, beta_s):
    """Direct quadrature of the k-integral after x = u^2, for the columns QCOLS."""
    t0 = time.time()
    qdps = QUAD_DPS_HIGH if float(beta_s) >= QUAD_HIGH_BETA else QUAD_DPS
    with mp.workdps(qdps):
        mu = mpf(mu_s)
        beta = mpf(beta_s)
        s = mp.sqrt(1 - mu * mu)
        nodes = gl_nodes(qdps)
        # truncation: u^6 e^{-mu u^2} < 1e-40
        U = mpf(1)
        for _ in range(60):
            U = mp.sqrt((40 * mp.log(10) + 3 * mp.log(U * U)) / mu)
        U = mp.ceil(U) + 1
        acc = [mpf(0)] * len(QCOLS)
        a = mpf(0)
        sf, bf = float(s), float(beta)
        npan = 0
        while a < U:
            omega = bf + 2 * sf * float(a) + 1.0   # local angular frequency (+1: smooth part)
            h = mpf(min(2 * math.pi / omega, 1.0))
            if a + h > U:
                h = U - a
            half = h / 2
            mid = a + half
            for x, w in nodes:
                u = mid + half * x
                u2 = u * u
                u3 = u2 * u
                ex = mp.exp(-mu * u2)
                sn, cs = mp.sin(beta * u), mp.cos(beta * u)
                if s == 0:
                    j0 = mpf(1)
                    j1 = mpf(0)
                    j1s = u2 / 2            # J1(s u^2)/s -> u^2/2
                else:
                    z = s * u2
                    j0 = mp.besselj(0, z)
                    j1 = mp.besselj(1, z)
                    j1s = j1 / s
                ww = w * half * 4 * ex * u2     # 4 u^2 e^{-mu u^2} du
                dmu = mu * j1s - j0             # d/dmu [e^{-mu x} J0(s x)] / (x e^{-mu x})
                acc[0] += ww * sn * j0
                acc[1] += ww * u * cs * j0
                acc[2] -= ww * u2 * sn * j0
                acc[3] -= ww * u3 * cs * j0
                acc[4] += ww * u2 * sn * dmu
                acc[5] += ww * u3 * cs * dmu
                acc[6] -= ww * u2 * sn * j1     # -4 u^4 sin(beta u) e^{-mu u^2} J1(s u^2) du
            a += h
            npan += 1
        return dict(kind="quad", mu=mu_s, beta=beta_s, Q=acc, npan=npan, dps=qdps,
                    time=time.time() - t0)


def check_laplace_identities():
    """int x^m e^{-mu x} J0(s x) dx = m! P_m(mu) and int x^(m+1) e^{-mu x} J1(s x) dx
    = m! s P'_(m+1)(mu), by mpmath.quadosc at 30 digits."""
    worst = mpf(0)
    with mp.workdps(30):
        for mu_s in ("0.3", "0.7"):
            mu = mpf(mu_s)
            s = mp.sqrt(1 - mu * mu)
            for m in (0, 1, 2, 5):
                q0 = mp.quadosc(lambda x: x ** m * mp.exp(-mu * x) * mp.besselj(0, s * x),
                                [0, mp.inf], omega=s)
                e0 = mp.factorial(m) * mp.legendre(m, mu)
                q1 = mp.quadosc(lambda x: x ** (m + 1) * mp.exp(-mu * x) * mp.besselj(1, s * x),
                                [0, mp.inf], omega=s)
                e1 = mp.factorial(m) * s * mp.diff(lambda t: mp.legendre(m + 1, t), mu)
                r0, r1 = reldiff(q0, e0), reldiff(q1, e1)
                worst = max(worst, r0, r1)
                log("  identity m=%d mu=%s: J0 rel %.1e, J1 rel %.1e" % (m, mu_s, r0, r1))
    return worst


def closed_form_point(mu_s, beta_s):
    """mu = 1: F = beta + (2 - beta^2) D(beta/2); mu = 0: F = -4 I''(beta),
    I = (pi sqrt2/8) beta J_{1/4}(beta^2/8) J_{-1/4}(beta^2/8).  Returns F..F''' by mp.diffs."""
    t0 = time.time()
    with mp.workdps(CF_DPS):
        b = mpf(beta_s)
        if mu_s == "1":
            def f(x):
                y = x / 2
                return x + (2 - x * x) * (mp.sqrt(mp.pi) / 2 * mp.exp(-y * y) * mp.erfi(y))
            d = list(mp.diffs(f, b, 3))
        else:
            def f(x):
                return (mp.pi * mp.sqrt(2) / 8 * x * mp.besselj(mpf(1) / 4, x * x / 8)
                        * mp.besselj(-mpf(1) / 4, x * x / 8))
            d = [-4 * y for y in list(mp.diffs(f, b, 5))[2:]]
    return dict(kind="cf", mu=mu_s, beta=beta_s, d=d, time=time.time() - t0)


def run_task(task):
    kind, mu_s, beta_s = task
    c0 = time.process_time()
    if kind == "series":
        r = reference_point(mu_s, beta_s)
        # trim to 80 digits for the return trip (output and checks need far fewer)
        for k in COLS:
            with mp.workdps(80):
                r[k] = +r[k]
    elif kind == "quad":
        r = quad_point(mu_s, beta_s)
    else:
        r = closed_form_point(mu_s, beta_s)
    r["cpu"] = time.process_time() - c0
    return r


def nstr17(x):
    if x == 0:
        return "0.0"
    return mp.nstr(x, 17)


def main():
    quick = "--quick" in sys.argv
    jobs = 2
    if "--jobs" in sys.argv:
        jobs = int(sys.argv[sys.argv.index("--jobs") + 1])
    mu_grid = MU_GRID
    beta_grid = make_beta_grid()
    quad_pts = [(m, b) for m, bl in QUAD_POINTS_SPEC for b in bl]
    if quick:
        mu_grid = ["0", "0.013", "0.05", "0.66", "0.998", "1"]
        beta_grid = ["0", "0.0503", "4", "5.2819", "12", "21.5209", "60"]
        quad_pts = [("0.05", "5.2819"), ("0.66", "12"), ("1", "4"), ("1", "60")]
    for m, b in quad_pts:
        assert m in mu_grid and b in beta_grid, (m, b)
    t_start = time.time()
    log("Laplace-transform identities (mpmath.quadosc):")
    ident = check_laplace_identities()

    pts = [(m, b) for m in mu_grid for b in beta_grid]
    tasks = ([("quad", m, b) for m, b in sorted(quad_pts, key=lambda p: -float(p[1]) /
                                                 float(p[0]) ** 0.5)]
             + [("series", m, b) for m, b in sorted(pts, key=lambda p: -float(p[1]))]
             + [("cf", m, b) for m in ("0", "1") if m in mu_grid for b in beta_grid
                if float(b) > 0])
    log("%d series points, %d quadrature points, %d closed-form points, %d processes"
        % (len(pts), len(quad_pts), len(tasks) - len(pts) - len(quad_pts), jobs))
    table, quad, cfs = {}, {}, {}
    t_kind = {"series": 0.0, "quad": 0.0, "cf": 0.0}
    with multiprocessing.Pool(jobs) as pool:
        for i, r in enumerate(pool.imap_unordered(run_task, tasks, chunksize=1)):
            key = (r["mu"], r["beta"])
            t_kind[r["kind"]] += r["cpu"]
            if r["kind"] == "series":
                table[key] = r
                if (i + 1) % 100 == 0 or float(r["beta"]) >= 59:
                    log("  [%4d/%d] series mu=%-6s beta=%-7s dps=%d terms=%d stab=%.1e "
                        "cod=%s ode=%.1e cpu %.2fs (elapsed %.0f s)"
                        % (i + 1, len(tasks), r["mu"], r["beta"], r["dps"], r["nterms"],
                           r["stab"], "-" if r["coding"] is None else "%.1e" % r["coding"],
                           r["ode"], r["cpu"], time.time() - t_start))
            elif r["kind"] == "quad":
                quad[key] = r
                log("  [%4d/%d] quad mu=%-5s beta=%-7s dps=%d panels=%d cpu %.1fs"
                    % (i + 1, len(tasks), r["mu"], r["beta"], r["dps"], r["npan"], r["cpu"]))
            else:
                cfs[key] = r
    t_pool = time.time() - t_start
    log("pool done after %.0f s wall (cpu: series %.0f s, quadrature %.0f s, closed forms %.0f s)"
        % (t_pool, t_kind["series"], t_kind["quad"], t_kind["cf"]))

    rows = [table[(m, b)] for m in mu_grid for b in beta_grid]
    flagged = [r for r in rows if r["stab"] > AGREE_TOL]
    fig = {}

    def worst(vals):
        w = max(vals, key=lambda t: t[0])
        return w

    # 1. identities
    fig["id_z"] = worst([(r["id_z"], r["mu"], r["beta"]) for r in rows])
    fig["id_zb"] = worst([(r["id_zb"], r["mu"], r["beta"]) for r in rows])
    fig["ode"] = worst([(r["ode"], r["mu"], r["beta"]) for r in rows])
    fig["own"] = worst([(r["own"], r["mu"], r["beta"]) for r in rows])
    # (at beta = 0 both codings take the same exact start values: left out)
    coded = [r for r in rows if r["beta"] != "0" and r["coding"] is not None]
    fig["coding"] = worst([(r["coding"], r["mu"], r["beta"]) for r in coded])
    fig["coding_n"] = len(coded)
    # 4. stability
    fig["stab"] = worst([(r["stab"], r["mu"], r["beta"], r["stab_at"]) for r in rows])
    dps_max = max(r["dps"] for r in rows)
    terms_max = max(r["nterms"] for r in rows)

    # 2. quadrature
    qrel = {c: (mpf(0), None) for c in QCOLS}
    qsc = (mpf(0), None)
    for key, q in quad.items():
        r = table[key]
        parts = []
        for k, c in enumerate(QCOLS):
            ref = r[c]
            with mp.workdps(60):
                d = abs(q["Q"][k] - ref)
                rel = d / abs(ref) if ref != 0 else d
                sc = d / max(1, abs(ref))
            parts.append("%s %.1e" % (c, rel))
            if rel > qrel[c][0]:
                qrel[c] = (rel, key)
            if sc > qsc[0]:
                qsc = (sc, key, c)
        log("  quad mu=%s beta=%s rel diff: %s" % (key[0], key[1], ", ".join(parts)))
    fig["quad"] = qrel
    fig["quad_scaled"] = qsc

    # 3. closed forms
    cfw = {"0": (mpf(0), None), "1": (mpf(0), None)}
    names = ["F", "F_beta", "F_betabeta", "F_betabetabeta"]
    for key, c in cfs.items():
        r = table[key]
        for k, nm in enumerate(names):
            with mp.workdps(60):
                d = scaled(c["d"][k], r[nm])
            if d > cfw[key[0]][0]:
                cfw[key[0]] = (d, key, nm)
    fig["cf"] = cfw

    # extra: existing table at the common points
    old = {}
    if os.path.exists(OLD_CSV):
        with open(OLD_CSV) as fh:
            lines = [ln for ln in fh if not ln.startswith("#")]
        for rec in csv.DictReader(lines):
            mu_key = _dec_str(Decimal(rec["mu"]))
            old[(mu_key, rec["beta"])] = rec
    common = [k for k in old if k in table]
    n_same, old_worst = 0, mpf(0)
    for k in common:
        same = True
        for nm in ("F", "F_beta", "F_betabeta", "F_mu"):
            if nstr17(table[k][nm]) != old[k][nm]:
                same = False
            old_worst = max(old_worst, scaled(mpf(old[k][nm]), table[k][nm]))
        n_same += same
    fig["old"] = (len(common), n_same, old_worst)
    runtime = time.time() - t_start

    def e(x):
        return mp.nstr(x, 2)

    w = sys.stdout.write
    w("# Seaway dense reference table: transient free-surface Green function, nondimensional\n")
    w("# F(mu,beta) = 2 int_0^inf sqrt(x) sin(beta sqrt(x)) exp(-mu x) J0(s x) dx, "
      "s = sqrt(1-mu^2); G^F(R,Z,t) = sqrt(g/r'^3) F, mu = -Z/r', beta = t sqrt(g/r')\n")
    w("# columns: F; F_beta, F_betabeta, F_betabetabeta = d^k F/dbeta^k; F_mu = dF/dmu at fixed "
      "beta along r' = 1 (s varies); F_mu_beta = dF_mu/dbeta;\n")
    w("#   F_R = -s(1.5F + mu F_mu + 0.5 beta F_beta), F_Z = 1.5 mu F - s^2 F_mu + 0.5 beta mu "
      "F_beta (dG^F/dR, dG^F/dZ over sqrt(g/r'^5));\n")
    w("#   F_R_beta = -s(2F_beta + mu F_mu_beta + 0.5 beta F_betabeta), F_Z_beta = 2 mu F_beta - "
      "s^2 F_mu_beta + 0.5 beta mu F_betabeta (their t-derivatives over g/r'^3)\n")
    w("# generator: scripts/reference/green_function_dense_reference.py (python3 + mpmath %s), "
      "independent of the C++ code\n" % mpmath.__version__)
    w("# generated: %s, runtime %.0f s wall on %d processes (worker cpu: series %.0f s, "
      "quadrature %.0f s, closed forms %.0f s)%s\n"
      % (datetime.date.today().isoformat(), runtime, jobs, t_kind["series"], t_kind["quad"],
         t_kind["cf"], " (QUICK GRID)" if quick else ""))
    w("# grid: %d mu x %d beta = %d rows; mu in {%s}; beta: 0, exact %s, and irregular 4-decimal "
      "values, spacing ~0.1 in [3.5,6.5], [11,13], [15,17], [19,25], ~0.3 elsewhere below 30, "
      "~0.7 in [30,60]\n" % (len(mu_grid), len(beta_grid), len(rows), ",".join(mu_grid),
                             ",".join(BETA_EXACT)))
    w("# method: Legendre power series F = 2 sum_n (-1)^n (n+1)!/(2n+1)! beta^(2n+1) P_(n+1)(mu), "
      "termwise beta-derivatives, F_mu with P'_(n+1); F_R, F_Z, F_R_beta, F_Z_beta formed at "
      "working precision; working precision log10(max term bound)+%d digits (max %d digits, "
      "max %d terms)\n" % (SERIES_EXTRA_DPS, dps_max, terms_max))
    w("# check 1 (all rows, full precision): |F_Z + F_betabeta|/max(1,|F_betabeta|) max %s; "
      "|F_Z_beta + F_betabetabeta|/max(1,|F_betabetabeta|) max %s\n"
      % (e(fig["id_z"][0]), e(fig["id_zb"][0])))
    w("# check 1 (all rows): Clement ODE F'''' + mu(beta F''' + 4F'') + (beta^2 F'' + 7 beta F' "
      "+ 9F)/4 = 0, F'''' from the series, residual / largest term: max %s\n" % e(fig["ode"][0]))
    w("# check 1 (all rows): F_R, F_R_beta, F_Z, F_Z_beta vs their own series (P'_(n+2), "
      "P_(n+2)), |diff|/max(1,|value|): max %s\n" % e(fig["own"][0]))
    qmax = max(fig["quad"][c][0] for c in QCOLS)
    w("# check 2: direct Gauss-Legendre quadrature of the k-integral (%d digits, %d for beta >= "
      "%d) at %d points (mu >= 0.05, beta up to 60), max relative difference: %s; overall %s; "
      "max |diff|/max(1,|value|) %s\n"
      % (QUAD_DPS, QUAD_DPS_HIGH, QUAD_HIGH_BETA, len(quad),
         ", ".join("%s %s" % (c, e(fig["quad"][c][0])) for c in QCOLS),
         e(qmax), e(fig["quad_scaled"][0])))
    w("# check 2: Laplace identities int x^m e^(-mu x) J0(s x) dx = m! P_m(mu), "
      "int x^(m+1) e^(-mu x) J1(s x) dx = m! s P'_(m+1)(mu) by quadosc (m=0,1,2,5; "
      "mu=0.3,0.7): max rel diff %s\n" % e(ident))
    if "1" in mu_grid:
        w("# check 3: closed form mu=1 F = beta + (2-beta^2) D(beta/2) (Dawson), F..F_betabetabeta "
          "(mp.diffs, %d digits), all beta>0: max |diff|/max(1,|value|) %s\n"
          % (CF_DPS, e(fig["cf"]["1"][0])))
    if "0" in mu_grid:
        w("# check 3: closed form mu=0 F = -4 I''(beta), I = (pi sqrt(2)/8) beta J_(1/4)(beta^2/8) "
          "J_(-1/4)(beta^2/8), F..F_betabetabeta (mp.diffs, %d digits), all beta>0: "
          "max |diff|/max(1,|value|) %s\n" % (CF_DPS, e(fig["cf"]["0"][0])))
    w("# check 4: every point recomputed with %d more digits: max relative change over all "
      "columns (and F'''') %s; points over %s: %d\n"
      % (VERIFY_EXTRA_DPS, e(fig["stab"][0]), e(AGREE_TOL), len(flagged)))
    w("# check 4: recomputed by a second coding of the series (mpmath mpf "
      "arithmetic, own stopping rule) at the base precision, on %d rows (all with 0 < beta <= 30, "
      "and mu in {%s} for beta > 30): max relative difference over all columns %s\n"
      % (fig["coding_n"], ",".join(CODING_MU_ABOVE_30), e(fig["coding"][0])))
    w("# extra: green_function_reference.csv at the %d common (mu,beta) points: %d identical "
      "in all 4 shared columns (F, F_beta, F_betabeta, F_mu); max |old - this|/max(1,|value|) "
      "%s (17-digit rounding)\n"
      % (fig["old"][0], fig["old"][1], e(fig["old"][2])))
    w("# values: 17 significant digits (mpmath.nstr), exact zero printed as 0.0\n")
    w(",".join(["mu", "beta"] + COLS) + "\n")
    for r in rows:
        if r in flagged:
            continue
        w(",".join([r["mu"], r["beta"]] + [nstr17(r[c]) for c in COLS]) + "\n")
    sys.stdout.flush()

    log("figures:")
    log("  id F_Z=-F_bb        %s at %s" % (e(fig["id_z"][0]), fig["id_z"][1:]))
    log("  id F_Z_b=-F_bbb     %s at %s" % (e(fig["id_zb"][0]), fig["id_zb"][1:]))
    log("  ODE                 %s at %s" % (e(fig["ode"][0]), fig["ode"][1:]))
    log("  own series F_R etc  %s at %s" % (e(fig["own"][0]), fig["own"][1:]))
    for c in QCOLS:
        log("  quad %-15s %s at %s" % (c, e(fig["quad"][c][0]), fig["quad"][c][1]))
    log("  quad scaled         %s at %s" % (e(fig["quad_scaled"][0]), fig["quad_scaled"][1:]))
    log("  Laplace identities  %s" % e(ident))
    for m in ("1", "0"):
        log("  closed form mu=%s    %s at %s" % (m, e(fig["cf"][m][0]), fig["cf"][m][1:]))
    log("  stability           %s at %s" % (e(fig["stab"][0]), fig["stab"][1:]))
    log("  second coding       %s at %s" % (e(fig["coding"][0]), fig["coding"][1:]))
    log("  old table           %d common, %d identical, max %s"
        % (fig["old"][0], fig["old"][1], e(fig["old"][2])))
    log("done: %d rows (%d dropped), total %.0f s" % (len(rows) - len(flagged), len(flagged),
                                                    runtime))


if __name__ == "__main__":
    main()
