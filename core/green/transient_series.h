#pragma once
// Small-beta evaluation of the nondimensional transient free-surface Green function
//
//   F(mu, beta) = 2 int_0^inf sqrt(x) sin(beta sqrt(x)) exp(-mu x) J0(s x) dx,  s = sqrt(1 - mu^2),
//   G^F(R, Z, t) = sqrt(g / r'^3) F(mu, beta),  mu = -Z / r',  beta = t sqrt(g / r')
//
// (docs/formulation.md section 3; ../shared/docs/green-function-notes.md sections 1-2) by its
// Legendre power series, summed termwise for all four returned quantities:
//
//   F          = 2 sum_n (-1)^n (n+1)!/(2n+1)! beta^(2n+1) P_(n+1)(mu)
//   F_beta     = 2 sum_n (-1)^n (n+1)!/(2n)!   beta^(2n)   P_(n+1)(mu)
//   F_betabeta = 2 sum_n (-1)^n (n+1)!/(2n-1)! beta^(2n-1) P_(n+1)(mu)   (n >= 1)
//   F_mu       = 2 sum_n (-1)^n (n+1)!/(2n+1)! beta^(2n+1) P'_(n+1)(mu)
//
// F_mu is dF/dmu at fixed beta on the unit sphere r' = 1, so s = sqrt(1 - mu^2) varies with mu
// (the convention of tests/data/reference/green_function_reference.csv). This is what the
// termwise mu-derivative of the series gives, because the moment identity
// int x^m e^(-mu x) J0(s x) dx = m! P_m(mu) holds on mu^2 + s^2 = 1.
//
// Region: mu in [0, 1], beta in [0, kSeriesBetaMax = 5]. The series is entire in beta, but it
// alternates and its largest term grows like e^(beta^2/4) (about 10^3.3 at beta = 5, and the F_mu
// terms carry P'_m(mu) <= m(m+1)/2 on top), so in double precision the round-off grows fast with
// beta. Outside the region the result stays finite but loses digits; callers must switch method.
//
// Truncation: the loop runs past the largest term (n > beta^2/4) and stops at the first n where
// the next term of every column is below 1e-16 x max(1, |partial sum|), using the bounds
// |P_m(mu)| <= 1 and |P'_m(mu)| <= m(m+1)/2 on [0, 1] (so a term that is small only because
// P_m(mu) happens to vanish does not stop the sum early). Past the peak the terms fall faster than
// geometrically (ratio about beta^2/(4n)), so the tail is below the next term. This takes 15 terms
// at beta = 1, 29 at beta = 3 and 46 at beta = 5, with a hard cap of 128 terms. Per-term rational
// factors come from a compile-time table, so the loop has no division; about 175 ns per call for
// beta uniform in [0, 5] (scalar, one core, -O2).
//
// Measured error, |error| / max(1, |exact|):
//  * against the 17-digit reference table (13 mu values in [0.001, 1], beta in {0, 0.1, 0.5, 1,
//    ..., 5}): F 1.5e-13, F_beta 3.1e-13, F_betabeta 4.6e-12, F_mu 5.7e-12 (all at beta = 5);
//  * on a dense 501 x 501 grid of mu in [0, 1], beta in [0, 5] against the same series in
//    quad precision (__float128, measurement only): F 8.9e-13, F_beta 1.2e-12, F_betabeta 5.7e-12,
//    F_mu 3.8e-11 (worst near mu = 0.97 to 1, beta = 5).
// With the same measurement F_mu reaches 8e-11 at beta = 5.25 and 9e-10 at beta = 6 (F_betabeta
// 1.1e-10), so beta = 6 would break a 1e-10 budget near mu = 1; the region stops at 5.
//
// Thread-safe (pure function), no allocation, no run-time tables (the per-term factors are a
// 9 KiB compile-time constant array).

namespace seaway::green {

// Upper end of the series region in nondimensional time beta = t sqrt(g / r').
inline constexpr double kSeriesBetaMax = 5.0;

// Nondimensional kernel values at one (mu, beta); see the file comment for definitions.
struct TransientSeriesValues {
  double F;           // F(mu, beta)
  double F_beta;      // dF/dbeta at fixed mu
  double F_betabeta;  // d2F/dbeta2 at fixed mu
  double F_mu;        // dF/dmu at fixed beta, along r' = 1
};

// Evaluates the Legendre series at mu in [0, 1], beta in [0, kSeriesBetaMax]. Arguments outside
// that region are not checked here (hot path): mu outside [0, 1] is meaningless, and beta above
// kSeriesBetaMax loses accuracy as described above (beyond about 11.3 the term cap truncates too).
TransientSeriesValues EvaluateTransientSeries(double mu, double beta);

}  // namespace seaway::green
