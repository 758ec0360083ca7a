#include "core/green/transient_series.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace seaway::green {
namespace {

// Stop once every remaining term is below this fraction of max(1, |partial sum|), about half an
// ulp of 1: the truncation error is then below the round-off of one addition, and far below the
// cancellation round-off of the alternating sum (>= 1e-15 for beta >= 2, see the header).
constexpr double kSeriesTermTolerance = 1e-16;
// Hard cap on the number of terms: at beta = kSeriesBetaMax the rule stops after 46 terms; the cap
// is reached only for beta above about 11.3, where the cancellation has already destroyed the
// result (largest term about 10^13).
constexpr int kMaxSeriesTerms = 128;

// Per-term rational factors, precomputed at compile time so the loop has no division.
struct TermFactors {
  double inv_2n1;   // 1/(2n+1)
  double a_ratio;   // (n+2)/((2n+1)(2n+2)): |a_(n+1)/a_n| = beta^2 a_ratio
  double b_ratio;   // (n+1)/(2n-1) for n >= 1, 0 for n = 0: |b_n/a_(n-1)| = beta b_ratio
  double next_b;    // (n+2)/(2n+1): |b_(n+1)/a_n| = beta next_b
  double inv_2n3;   // 1/(2n+3)
  double p_a, p_b;  // P_(m+1) = p_a mu P_m - p_b P_(m-1), m = n+1: (2m+1)/(m+1), m/(m+1)
  double two_m1;    // 2m+1
  double dp_bound;  // bound of |P'_(m+1)| on [0, 1]: (m+1)(m+2)/2
};

constexpr std::array<TermFactors, kMaxSeriesTerms> MakeTermFactors() {
  std::array<TermFactors, kMaxSeriesTerms> t{};
  for (int n = 0; n < kMaxSeriesTerms; ++n) {
    const double m = n + 1.0;
    t[n].inv_2n1 = 1.0 / (2.0 * n + 1.0);
    t[n].a_ratio = (n + 2.0) / ((2.0 * n + 1.0) * (2.0 * n + 2.0));
    t[n].b_ratio = n == 0 ? 0.0 : m / (2.0 * n - 1.0);
    t[n].next_b = (n + 2.0) / (2.0 * n + 1.0);
    t[n].inv_2n3 = 1.0 / (2.0 * n + 3.0);
    t[n].p_a = (2.0 * m + 1.0) / (m + 1.0);
    t[n].p_b = m / (m + 1.0);
    t[n].two_m1 = 2.0 * m + 1.0;
    t[n].dp_bound = 0.5 * (m + 1.0) * (m + 2.0);
  }
  return t;
}

constexpr std::array<TermFactors, kMaxSeriesTerms> kTermFactors = MakeTermFactors();

}  // namespace

TransientSeriesValues EvaluateTransientSeries(double mu, double beta) {
  const double beta2 = beta * beta;
  // Coefficient of P_(n+1) in F_beta: a_n = 2 (-1)^n (n+1)!/(2n)! beta^(2n). The other columns
  // follow: F (and F_mu) coefficient c_n = a_n beta/(2n+1), F_betabeta coefficient
  // b_n = 2 (-1)^n (n+1)!/(2n-1)! beta^(2n-1) = -a_(n-1) beta (n+1)/(2n-1), b_0 = 0.
  double a = 2.0;       // a_n
  double a_prev = 0.0;  // a_(n-1)
  // Legendre P_m(mu), P'_m(mu) for m = n + 1, and the previous order m - 1.
  double p_prev = 1.0, p = mu;     // P_0, P_1
  double dp_prev = 0.0, dp = 1.0;  // P'_0, P'_1
  double f = 0.0, f_beta = 0.0, f_betabeta = 0.0, f_mu = 0.0;
  const double n_peak = 0.25 * beta2;  // the largest terms are near n = beta^2/4
  for (int n = 0; n < kMaxSeriesTerms; ++n) {
    const TermFactors& k = kTermFactors[n];
    const double c = a * beta * k.inv_2n1;
    const double b = -a_prev * beta * k.b_ratio;
    f += c * p;
    f_mu += c * dp;
    f_beta += a * p;
    f_betabeta += b * p;
    const double a_next_abs = std::abs(a) * beta2 * k.a_ratio;
    if (n > n_peak) {
      // Bounds of the next term in each column (|P_m| <= 1, |P'_m| <= m(m+1)/2 on [0, 1]).
      const double c_next = a_next_abs * beta * k.inv_2n3;
      const double b_next = std::abs(a) * beta * k.next_b;
      constexpr double tol = kSeriesTermTolerance;
      if (c_next <= tol * std::max(1.0, std::abs(f)) &&
          a_next_abs <= tol * std::max(1.0, std::abs(f_beta)) &&
          b_next <= tol * std::max(1.0, std::abs(f_betabeta)) &&
          c_next * k.dp_bound <= tol * std::max(1.0, std::abs(f_mu))) {
        break;
      }
    }
    // Advance to n + 1: a_(n+1) = -a_n beta^2 (n+2)/((2n+1)(2n+2)), and order m -> m + 1 with
    // (m+1) P_(m+1) = (2m+1) mu P_m - m P_(m-1), P'_(m+1) = P'_(m-1) + (2m+1) P_m.
    a_prev = a;
    a = -a * beta2 * k.a_ratio;
    const double p_next = k.p_a * mu * p - k.p_b * p_prev;
    const double dp_next = dp_prev + k.two_m1 * p;
    p_prev = p;
    p = p_next;
    dp_prev = dp;
    dp = dp_next;
  }
  return TransientSeriesValues{f, f_beta, f_betabeta, f_mu};
}

}  // namespace seaway::green
