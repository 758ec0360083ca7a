#!/usr/bin/python3
"""Offline arbitrary-precision reference for the transient free-surface Green function.

    F(mu, beta) = 2 int_0^inf sqrt(x) sin(beta sqrt(x)) exp(-mu x) J0(s x) dx,  s = sqrt(1 - mu^2)

(docs: ../shared/docs/formulation.md section 3; G^F = sqrt(g/r'^3) F(mu, beta)).

Writes a CSV table  mu,beta,F,F_beta,F_betabeta,F_mu  (17 significant digits) to stdout and
progress / cross-check figures to stderr.  Independent of the production C++ code.

Method 1 (the table values): power series in beta.  Expanding sin(beta sqrt x) and using
    int_0^inf x^m e^{-mu x} J0(s x) dx = m! P_m(mu)            (mu^2 + s^2 = 1)
(Laplace transform of J0 differentiated m times; checked by quadrature below) gives
    F = 2 sum_n (-1)^n (n+1)!/(2n+1)! beta^{2n+1} P_{n+1}(mu)
The beta-derivatives are the termwise derivatives of beta^{2n+1}; F_mu (total derivative at
r' = 1, i.e. s = sqrt(1 - mu^2) varies with mu) uses P'_{n+1}(mu).  The series alternates and
its largest term is about e^{beta^2/4}, so the working precision is set per point to
log10(largest term) + 60 digits and every point is recomputed with 30 more digits; the two
evaluations must agree to 1e-40 relative (else the point is flagged / dropped).

Method 2 (cross-check): direct composite Gauss-Legendre quadrature of the k-integral after
x = u^2 (integrand 4 u^2 sin(beta u) e^{-mu u^2} J0(s u^2)), one 24-point panel per local
oscillation period, truncated where u^4 e^{-mu u^2} < 1e-40, at 30 digits; mu >= 0.05.

Further checks: closed forms on mu = 1 (Dawson) and mu = 0 (Bessel product), the ODE of
Clement  F'''' + mu (beta F''' + 4 F'') + (beta^2 F'' + 7 beta F' + 9 F)/4 = 0,  and the
free-surface identity  F_mu s^2 = F_betabeta + (3/2) mu F + (beta/2) mu F_beta.

Usage:  /usr/bin/python3 scripts/reference/green_function_reference.py \
            > tests/data/reference/green_function_reference.csv
Options: --quick (small grid, for testing the script), --jobs N (default 2).
Requires python3-mpmath (Debian package).
"""

import datetime
import math
import multiprocessing
import sys
import time

import mpmath
from mpmath import mp, mpf

MU_GRID = ["0.001", "0.002", "0.005", "0.01", "0.02", "0.05", "0.1", "0.2", "0.3", "0.5",
           "0.7", "0.9", "1.0"]
BETA_GRID = ["0", "0.1", "0.5", "1", "2", "3", "4", "5", "6", "7", "8", "9", "10", "11", "12",
             "13", "15", "20", "25", "30", "40", "50", "60"]

# quadrature cross-check subset (mu >= 0.05): 8 x 7 = 56 points
QUAD_MU = ["0.05", "0.1", "0.2", "0.3", "0.5", "0.7", "0.9", "1.0"]
QUAD_BETA = ["0.5", "2", "5", "8", "12", "25", "60"]
# a few extra quadrature points below mu = 0.05 (slow: long, oscillatory integrand)
QUAD_EXTRA = [("0.01", "1"), ("0.01", "5"), ("0.01", "12"), ("0.02", "2"), ("0.02", "8"),
              ("0.02", "25")]

SERIES_EXTRA_DPS = 60       # digits above log10(largest term)
VERIFY_EXTRA_DPS = 30       # second evaluation for the stability check
AGREE_TOL = mpf("1e-40")    # required relative agreement of the two evaluations
TERM_TOL_EXP = -60          # stop when terms < 10^TERM_TOL_EXP x (running scale)
QUAD_DPS = 30
mp.dps = 50                 # default context (comparisons); series points raise it locally


def log(msg):
    sys.stderr.write(msg + "\n")
    sys.stderr.flush()


def log10_max_term(beta):
    """log10 of the largest |(n+1)!/(2n+1)! beta^(2n+1) (2n+1)^4| (|P| <= 1, 4 derivatives)."""
    if beta == 0:
        return 0.0
    lb = math.log(beta)
    best = -1e300
    n = 0
    while True:
        v = (math.lgamma(n + 2) - math.lgamma(2 * n + 2) + (2 * n + 1) * lb
             + 4 * math.log(2 * n + 1))
        best = max(best, v)
        if n > beta * beta / 4 + 10 and v < best - 5:
            break
        n += 1
    return best / math.log(10)


def series(mu_s, beta_s, dps):
    """Derivatives d^k F / d beta^k, k = 0..4, and F_mu from the Legendre power series.

    Returns (list [F, F', F'', F''', F''''], F_mu, number of terms)."""
    with mp.workdps(dps):
        mu = mpf(mu_s)
        beta = mpf(beta_s)
        tol = mpf(10) ** TERM_TOL_EXP
        # Legendre P_m(mu) and P'_m(mu) by recurrence, m = n+1
        p_prev, p_cur = mpf(1), mu          # P_0, P_1
        dp_prev, dp_cur = mpf(0), mpf(1)    # P'_0, P'_1
        c = mpf(2)                          # 2 (-1)^n (n+1)!/(2n+1)!  at n = 0
        if beta == 0:
            # only k = 2n+1 survives: F^(k)(0) = c_n (2n+1)! P_{n+1}
            d = [mpf(0)] * 5
            d[1] = 2 * mu                   # n = 0
            d[3] = -4 * (3 * mu * mu - 1) / 2   # n = 1: 2 (-1) 2!/3! * 3! * P_2(mu)
            return d, mpf(0), 2
        b = beta
        sums = [mpf(0)] * 5
        smu = mpf(0)
        n = 0
        npeak = int(float(beta) ** 2 / 4) + 5
        while True:
            e = 2 * n + 1                   # exponent of beta
            a = c * b                       # c_n beta^{2n+1}
            t0 = a * p_cur
            t1 = t0 * e / beta
            t2 = t1 * (e - 1) / beta
            t3 = t2 * (e - 2) / beta
            t4 = t3 * (e - 3) / beta
            tm = a * dp_cur
            terms = (t0, t1, t2, t3, t4)
            for k in range(5):
                sums[k] += terms[k]
            smu += tm
            # stop past the peak when every term (and the bound |c_n beta^(2n+1)| (2n+1)^4,
            # which covers the next terms too: they decrease geometrically there) is below
            # 1e-60 of the smallest current sum (floor 1e-30 absolute)
            if n > npeak:
                scale = max(min(abs(x) for x in sums[:4] + [smu] if x != 0), mpf(10) ** -30)
                if abs(a) * (e + 4) ** 4 < tol * scale:
                    break
            # advance to n+1
            m = n + 1                       # current Legendre index
            p_next = ((2 * m + 1) * mu * p_cur - m * p_prev) / (m + 1)
            dp_next = dp_prev + (2 * m + 1) * p_cur
            p_prev, p_cur = p_cur, p_next
            dp_prev, dp_cur = dp_cur, dp_next
            c = -c * (n + 2) / ((2 * n + 2) * (2 * n + 3))
            b = b * beta * beta
            n += 1
        return sums, smu, n + 1


def reldiff(a, b):
    with mp.workdps(600):
        if a == b:
            return mpf(0)
        return abs(a - b) / max(abs(a), abs(b))


def reference_point(args):
    mu_s, beta_s = args
    t0 = time.time()
    beta = float(beta_s)
    dps = int(math.ceil(log10_max_term(beta))) + SERIES_EXTRA_DPS
    d1, fmu1, nt = series(mu_s, beta_s, dps)
    d2, fmu2, _ = series(mu_s, beta_s, dps + VERIFY_EXTRA_DPS)
    worst = max([reldiff(x, y) for x, y in zip(d1, d2)] + [reldiff(fmu1, fmu2)])
    with mp.workdps(dps + VERIFY_EXTRA_DPS):
        mu = mpf(mu_s)
        b = mpf(beta_s)
        F, F1, F2, F3, F4 = d2
        ode_terms = [F4, mu * b * F3, 4 * mu * F2, b * b * F2 / 4, 7 * b * F1 / 4, 9 * F / 4]
        ode_res = abs(sum(ode_terms)) / max(max(abs(x) for x in ode_terms), mpf(10) ** -300)
        s2 = 1 - mu * mu
        fs_terms = [fmu2 * s2, F2, mpf(3) / 2 * mu * F, b / 2 * mu * F1]
        fs_res = abs(fs_terms[0] - sum(fs_terms[1:])) / max(
            max(abs(x) for x in fs_terms), mpf(10) ** -300)
    out = dict(mu=mu_s, beta=beta_s, F=d2[0], F_beta=d2[1], F_betabeta=d2[2], F_mu=fmu2,
               F3=d2[3], F4=d2[4], dps=dps, nterms=nt, stab=worst, ode=ode_res, fs=fs_res,
               time=time.time() - t0)
    return out


# ---------------------------------------------------------------- quadrature (method 2)

_GL = {}


def gl_nodes(dps):
    if dps not in _GL:
        with mp.workdps(dps):
            _GL[dps] = mpmath.calculus.quadrature.GaussLegendre(mp).calc_nodes(4, mp.prec)
    return _GL[dps]  # 24 nodes on [-1, 1]


def quad_point(args):
    """Return (F, F_beta, F_betabeta, F_mu) by direct quadrature of the k-integral."""
    mu_s, beta_s = args
    t0 = time.time()
    with mp.workdps(QUAD_DPS):
        mu = mpf(mu_s)
        beta = mpf(beta_s)
        s = mp.sqrt(1 - mu * mu)
        nodes = gl_nodes(QUAD_DPS)
        # truncation: u^4 e^{-mu u^2} < 1e-40
        U = mpf(1)
        for _ in range(50):
            U = mp.sqrt((40 * mp.log(10) + 2 * mp.log(U * U)) / mu)
        U = mp.ceil(U) + 1
        acc = [mpf(0)] * 4
        a = mpf(0)                          # panel ends kept in mpf: contiguous panels
        sf, bf = float(s), float(beta)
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
                ex = mp.exp(-mu * u2)
                sn, cs = mp.sin(beta * u), mp.cos(beta * u)
                if s == 0:
                    j0 = mpf(1)
                    j1s = u2 / 2            # J1(s u^2)/s -> u^2/2
                else:
                    z = s * u2
                    j0 = mp.besselj(0, z)
                    j1s = mp.besselj(1, z) / s
                ww = w * half * 4 * ex * u2
                acc[0] += ww * sn * j0
                acc[1] += ww * u * cs * j0
                acc[2] -= ww * u2 * sn * j0
                acc[3] += ww * u2 * sn * (mu * j1s - j0)   # dJ0(s x)/dmu = (mu/s) x J1
            a += h
        return dict(mu=mu_s, beta=beta_s, Q=acc, time=time.time() - t0)


def check_laplace_identity():
    """int_0^inf x^m e^{-mu x} J0(s x) dx = m! P_m(mu) at a few (m, mu), by mpmath.quadosc."""
    worst = mpf(0)
    with mp.workdps(30):
        for mu_s in ("0.3", "0.7"):
            mu = mpf(mu_s)
            s = mp.sqrt(1 - mu * mu)
            for m in (0, 1, 2, 5):
                q = mp.quadosc(lambda x: x ** m * mp.exp(-mu * x) * mp.besselj(0, s * x),
                               [0, mp.inf], omega=s)
                ex = mp.factorial(m) * mp.legendre(m, mu)
                r = reldiff(q, ex)
                worst = max(worst, r)
                log("  identity m=%d mu=%s: quad %s  m!P_m %s  rel %.1e"
                    % (m, mu_s, mp.nstr(q, 20), mp.nstr(ex, 20), float(r)))
    return worst


def closed_form_checks(table):
    """mu = 1: F = beta + (2 - beta^2) D(beta/2); mu = 0: F = -4 I''(beta),
    I = (pi sqrt2/8) beta J_{1/4}(beta^2/8) J_{-1/4}(beta^2/8).  Derivatives by mp.diff."""
    res = {"1.0": mpf(0), "0": mpf(0)}
    with mp.workdps(40):
        def dawson(x):
            return mp.sqrt(mp.pi) / 2 * mp.exp(-x * x) * mp.erfi(x)

        def f_mu1(b):
            return b + (2 - b * b) * dawson(b / 2)

        def i_mu0(b):
            return (mp.pi * mp.sqrt(2) / 8 * b * mp.besselj(mpf(1) / 4, b * b / 8)
                    * mp.besselj(-mpf(1) / 4, b * b / 8))

        for beta_s in BETA_GRID:
            b = mpf(beta_s)
            r1 = table.get(("1.0", beta_s))
            if r1 is not None:
                cf = [mp.diff(f_mu1, b, k) for k in range(3)]
                ref = [r1["F"], r1["F_beta"], r1["F_betabeta"]]
                for x, y in zip(cf, ref):
                    res["1.0"] = max(res["1.0"], abs(x - y) / max(abs(y), 1))
            if b > 0:
                # mu = 0 is not in the table; compare to the series directly
                dps = int(math.ceil(log10_max_term(float(b)))) + SERIES_EXTRA_DPS
                d, _, _ = series("0", beta_s, dps)
                cf = [-4 * mp.diff(i_mu0, b, k + 2) for k in range(3)]
                for x, y in zip(cf, d[:3]):
                    res["0"] = max(res["0"], abs(x - y) / max(abs(y), 1))
    return res


def main():
    quick = "--quick" in sys.argv
    jobs = 2
    if "--jobs" in sys.argv:
        jobs = int(sys.argv[sys.argv.index("--jobs") + 1])
    mu_grid, beta_grid = MU_GRID, BETA_GRID
    qmu, qbeta = QUAD_MU, QUAD_BETA
    if quick:
        mu_grid, beta_grid = ["0.001", "0.1", "0.5", "1.0"], ["0", "1", "5", "12", "25"]
        qmu, qbeta = ["0.1", "0.5", "1.0"], ["1", "12"]
    t_start = time.time()
    log("Laplace-transform identity check (mpmath.quadosc):")
    ident = check_laplace_identity()

    pts = [(m, b) for m in mu_grid for b in beta_grid]
    log("series: %d points, %d processes" % (len(pts), jobs))
    # largest beta first for load balance
    pts_sorted = sorted(pts, key=lambda p: -float(p[1]))
    table = {}
    with multiprocessing.Pool(jobs) as pool:
        for i, r in enumerate(pool.imap_unordered(reference_point, pts_sorted)):
            table[(r["mu"], r["beta"])] = r
            log("  [%3d/%d] mu=%-5s beta=%-4s dps=%d terms=%d stab=%.1e ode=%.1e fs=%.1e %.1fs"
                % (i + 1, len(pts), r["mu"], r["beta"], r["dps"], r["nterms"], float(r["stab"]),
                   float(r["ode"]), float(r["fs"]), r["time"]))
    t_series = time.time() - t_start

    log("closed forms on mu = 1 and mu = 0:")
    cf = closed_form_checks(table)
    log("  mu=1: max |diff|/max(1,|F|) over F, F_b, F_bb = %.1e" % float(cf["1.0"]))
    log("  mu=0: max |diff|/max(1,|F|) over F, F_b, F_bb = %.1e" % float(cf["0"]))

    qpts = [(m, b) for m in qmu for b in qbeta] + ([] if quick else QUAD_EXTRA)
    qpts = sorted(qpts, key=lambda p: float(p[1]) / float(p[0]) ** 0.5, reverse=True)
    log("quadrature: %d points" % len(qpts))
    qworst = [mpf(0)] * 4
    qworst_at = [None] * 4
    qworst_abs = mpf(0)
    qextra_worst = mpf(0)
    names = ["F", "F_beta", "F_betabeta", "F_mu"]
    with multiprocessing.Pool(jobs) as pool:
        for i, q in enumerate(pool.imap_unordered(quad_point, qpts)):
            r = table[(q["mu"], q["beta"])]
            diffs = []
            for k, nm in enumerate(names):
                ref = r[nm]
                d = abs(q["Q"][k] - ref)
                rel = d / abs(ref) if ref != 0 else d
                diffs.append(rel)
                if (q["mu"], q["beta"]) in QUAD_EXTRA:
                    qextra_worst = max(qextra_worst, rel)
                    continue
                qworst_abs = max(qworst_abs, d / max(abs(ref), 1))
                if rel > qworst[k]:
                    qworst[k], qworst_at[k] = rel, (q["mu"], q["beta"])
            log("  [%2d/%d] mu=%-4s beta=%-3s rel diff F %.1e Fb %.1e Fbb %.1e Fmu %.1e  %.1fs"
                % (i + 1, len(qpts), q["mu"], q["beta"], *[float(x) for x in diffs], q["time"]))

    # table-wide figures
    rows = [table[(m, b)] for m in mu_grid for b in beta_grid]
    stab_worst = max(r["stab"] for r in rows)
    ode_worst = max(r["ode"] for r in rows)
    fs_worst = max(r["fs"] for r in rows if r["mu"] != "1.0")
    flagged = [r for r in rows if r["stab"] > AGREE_TOL]
    dps_max = max(r["dps"] for r in rows)
    terms_max = max(r["nterms"] for r in rows)
    runtime = time.time() - t_start

    w = sys.stdout.write
    w("# Seaway reference table: transient free-surface Green function, nondimensional\n")
    w("# F(mu,beta) = 2 int_0^inf sqrt(x) sin(beta sqrt(x)) exp(-mu x) J0(s x) dx, s = sqrt(1-mu^2)\n")
    w("# G^F(R,Z,t) = sqrt(g/r'^3) F(mu,beta), mu = -Z/r', beta = t sqrt(g/r') "
      "(docs/formulation.md section 3)\n")
    w("# columns: F, F_beta = dF/dbeta, F_betabeta = d2F/dbeta2, F_mu = dF/dmu at fixed beta "
      "along r' = 1 (s = sqrt(1-mu^2) varies with mu)\n")
    w("# generator: scripts/reference/green_function_reference.py (python3 + mpmath %s), "
      "independent of the C++ code\n" % mpmath.__version__)
    w("# generated: %s, runtime %.0f s%s\n" % (datetime.date.today().isoformat(), runtime,
                                                 " (QUICK GRID)" if quick else ""))
    w("# method: Legendre power series F = 2 sum_n (-1)^n (n+1)!/(2n+1)! beta^(2n+1) P_(n+1)(mu), "
      "termwise derivatives; working precision log10(max term)+%d digits (max %d digits, max %d terms), "
      "terms summed to < 1e%d relative\n" % (SERIES_EXTRA_DPS, dps_max, terms_max, TERM_TOL_EXP))
    w("# stability: every point recomputed with %d more digits; max relative change over all "
      "columns %s (points over %s: %d)\n" % (VERIFY_EXTRA_DPS, mp.nstr(stab_worst, 3),
                                            mp.nstr(AGREE_TOL, 3), len(flagged)))
    w("# check: int_0^inf x^m e^(-mu x) J0(s x) dx = m! P_m(mu) by quadosc, m=0,1,2,5, mu=0.3,0.7: "
      "max rel diff %s\n" % mp.nstr(ident, 3))
    w("# check: direct Gauss-Legendre quadrature of the k-integral (%d digits) at %d points "
      "mu in {%s} x beta in {%s} (subset mu >= 0.05): max relative difference F %s, F_beta %s, F_betabeta %s, F_mu %s; "
      "max |diff|/max(1,|value|) %s\n"
      % (QUAD_DPS, len(qmu) * len(qbeta), ",".join(qmu), ",".join(qbeta),
         *[mp.nstr(x, 3) for x in qworst], mp.nstr(qworst_abs, 3)))
    if not quick:
        w("# check: same quadrature at %d extra points below mu = 0.05 (%s): max relative "
          "difference over the 4 columns %s\n"
          % (len(QUAD_EXTRA), " ".join("(%s,%s)" % p for p in QUAD_EXTRA),
             mp.nstr(qextra_worst, 3)))
    w("# check: closed form mu=1 F = beta + (2-beta^2) D(beta/2) (D = Dawson), F, F_beta, "
      "F_betabeta: max |diff|/max(1,|F|) %s\n" % mp.nstr(cf["1.0"], 3))
    w("# check: closed form mu=0 F = -4 I''(beta), I = (pi sqrt(2)/8) beta J_(1/4)(beta^2/8) "
      "J_(-1/4)(beta^2/8), vs series at mu=0 (not tabulated), grid beta>0: max |diff|/max(1,|F|) %s\n"
      % mp.nstr(cf["0"], 3))
    w("# check: Clement ODE F'''' + mu(beta F''' + 4F'') + (beta^2 F'' + 7 beta F' + 9F)/4 = 0, "
      "residual / largest term, all rows: max %s\n" % mp.nstr(ode_worst, 3))
    w("# check: free-surface identity s^2 F_mu = F_betabeta + 1.5 mu F + 0.5 beta mu F_beta "
      "(mu<1), residual / largest term: max %s\n" % mp.nstr(fs_worst, 3))
    w("# values: 17 significant digits (mpmath.nstr); all digits printed are exact to the last "
      "place up to rounding\n")
    w("mu,beta,F,F_beta,F_betabeta,F_mu\n")
    for r in rows:
        if r in flagged:
            continue
        w("%s,%s,%s,%s,%s,%s\n" % (r["mu"], r["beta"], *[mp.nstr(r[k], 17) for k in names]))
    log("done: %d rows (%d dropped), series %.0f s, total %.0f s" % (len(rows) - len(flagged),
                                                                    len(flagged), t_series, runtime))


if __name__ == "__main__":
    main()
