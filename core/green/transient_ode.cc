#include "core/green/transient_ode.h"

#include <array>
#include <cmath>

namespace seaway::green {
namespace {

using Real = long double;

// Taylor step width and number of terms: at beta = 13 the oscillatory solutions have local
// frequency s beta / 2 <= 6.5, so one step spans under 1.7 rad and 40 terms reach 1e-25.
constexpr double kOdeStep = 0.25;
constexpr int kOdeTerms = 40;

struct OdeState {
  Real f[4];  // F, F', F'', F''' at beta0
};

// (F, F', F'', F''') at beta from the Legendre series
//   F = 2 sum_n (-1)^n (n+1)!/(2n+1)! beta^(2n+1) P_(n+1)(mu), differentiated termwise.
OdeState SeriesState(Real mu, Real beta) {
  OdeState s{};
  Real c = 2.0L;  // 2 (-1)^n (n+1)!/(2n+1)!
  Real p_prev = 1.0L, p = mu;  // P_n, P_(n+1)
  const Real beta2 = beta * beta;
  for (int n = 0; n < 200; ++n) {
    const Real e = 2.0L * n + 1.0L;  // exponent of beta
    // beta^(e-3) ... beta^e, valid for every n (beta > 0).
    const Real b3 = std::pow(beta, e - 3.0L);
    const Real t0 = c * b3 * beta2 * beta;
    const Real t1 = c * e * b3 * beta2;
    const Real t2 = c * e * (e - 1.0L) * b3 * beta;
    const Real t3 = c * e * (e - 1.0L) * (e - 2.0L) * b3;
    s.f[0] += t0 * p;
    s.f[1] += t1 * p;
    s.f[2] += t2 * p;
    s.f[3] += t3 * p;
    if (n > beta2 && std::fabs(t3) + std::fabs(t0) < 1e-24L) break;
    // Next: c_(n+1) = -c_n (n+2)/((2n+2)(2n+3)); P_(n+2) = ((2n+3) mu P_(n+1) - (n+1) P_n)/(n+2).
    c = -c * (n + 2.0L) / ((2.0L * n + 2.0L) * (2.0L * n + 3.0L));
    const Real p_next = ((2.0L * n + 3.0L) * mu * p - (n + 1.0L) * p_prev) / (n + 2.0L);
    p_prev = p;
    p = p_next;
  }
  return s;
}

// Taylor coefficients a_j of F(beta0 + x) = sum_j a_j x^j from the state at beta0, by the
// recurrence that the ODE gives for A_r(j) = (j+r)!/j! a_(j+r):
//   A_4(j) = -[mu (beta0 A_3(j) + A_3(j-1)) + 4 mu A_2(j)
//              + (beta0^2 A_2(j) + 2 beta0 A_2(j-1) + A_2(j-2)) / 4
//              + 7 (beta0 A_1(j) + A_1(j-1)) / 4 + 9 A_0(j) / 4].
std::array<Real, kOdeTerms> TaylorCoefficients(Real mu, Real beta0, const OdeState& s) {
  std::array<Real, kOdeTerms> a{};
  a[0] = s.f[0];
  a[1] = s.f[1];
  a[2] = s.f[2] / 2.0L;
  a[3] = s.f[3] / 6.0L;
  auto A = [&a](int r, int j) -> Real {
    if (j < 0) return 0.0L;
    Real falling = 1.0L;
    for (int i = 1; i <= r; ++i) falling *= static_cast<Real>(j + i);
    return falling * a[j + r];
  };
  for (int j = 0; j + 4 < kOdeTerms; ++j) {
    const Real a4 = -(mu * (beta0 * A(3, j) + A(3, j - 1)) + 4.0L * mu * A(2, j) +
                      0.25L * (beta0 * beta0 * A(2, j) + 2.0L * beta0 * A(2, j - 1) + A(2, j - 2)) +
                      1.75L * (beta0 * A(1, j) + A(1, j - 1)) + 2.25L * A(0, j));
    a[j + 4] = a4 / ((j + 1.0L) * (j + 2.0L) * (j + 3.0L) * (j + 4.0L));
  }
  return a;
}

// State (F, F', F'', F''') at beta0 + x from the Taylor coefficients (Horner per derivative:
// F^(r)(x) = sum_(j >= r) j!/(j-r)! a_j x^(j-r)).
OdeState EvaluateTaylor(const std::array<Real, kOdeTerms>& a, Real x) {
  OdeState s{};
  for (int r = 0; r < 4; ++r) {
    Real sum = 0.0L;
    for (int j = kOdeTerms - 1; j >= r; --j) {
      Real falling = 1.0L;
      for (int i = 0; i < r; ++i) falling *= static_cast<Real>(j - i);
      sum = sum * x + falling * a[j];
    }
    s.f[r] = sum;
  }
  return s;
}

}  // namespace

void MarchTransientOde(double mu, const double* betas, int count, double* values) {
  const Real m = mu;
  Real beta0 = kOdeStartBeta;
  OdeState state = SeriesState(m, beta0);
  auto coefficients = TaylorCoefficients(m, beta0, state);
  for (int i = 0; i < count; ++i) {
    const Real target = betas[i];
    while (target - beta0 > kOdeStep) {
      state = EvaluateTaylor(coefficients, kOdeStep);
      beta0 += kOdeStep;
      coefficients = TaylorCoefficients(m, beta0, state);
    }
    values[i] = static_cast<double>(EvaluateTaylor(coefficients, target - beta0).f[0]);
  }
}

}  // namespace seaway::green
