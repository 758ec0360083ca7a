#include "core/green/transient_asymptotic.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>

namespace seaway::green {
namespace {

using Complex = std::complex<double>;

// Coefficients C_km of the wave series, built at compile time (see the header).
struct WaveCoefficients {
  std::array<std::array<double, kMaxWaveOrders>, kMaxWaveOrders> c{};  // c[k][m]
};

constexpr WaveCoefficients MakeWaveCoefficients() {
  WaveCoefficients w{};
  double hankel = 1.0;  // c_k = ((2k-1)!!)^2 / (k! 8^k)
  for (int k = 0; k < kMaxWaveOrders; ++k) {
    if (k > 0) hankel *= (2.0 * k - 1.0) * (2.0 * k - 1.0) / (8.0 * k);
    double d = 1.0;  // D_k0
    for (int m = 0; k + m < kMaxWaveOrders; ++m) {
      if (m > 0) d *= (2.0 * k + 2.0 * m - 3.0) * (2.0 * k + 2.0 * m - 2.0) / (4.0 * m);
      w.c[k][m] = (k == 0 && m > 0) ? 0.0 : hankel * d;
    }
  }
  return w;
}

constexpr WaveCoefficients kWave = MakeWaveCoefficients();

// The algebraic sum stops below this fraction of its leading term 8/beta^3 <= 3.7e-3 (so below
// 4e-14 absolute, far inside the 1e-8 budget; the tail -8/(g t^3) is right to 11 digits), or at
// kMaxAlgebraicTerms.
constexpr double kAlgebraicTolerance = 1e-11;
constexpr int kMaxAlgebraicTerms = 64;

// beta-derivatives 0..3 of F at fixed mu (one part of the kernel).
struct BetaDerivatives {
  double d0 = 0.0, d1 = 0.0, d2 = 0.0, d3 = 0.0;
};

// Wave part and its first three beta-derivatives. Requires s > 0.
BetaDerivatives WavePart(double mu, double s, double beta, int orders) {
  const Complex e_itheta(mu, s);  // e^(i theta) = 1/q
  const Complex q(mu, -s);
  // w = a/b = i e^(i theta)/s; T_n = b^n sum_k C_(k, n-k) w^k.
  const Complex w(-1.0, mu / s);
  const Complex b = -4.0 * e_itheta;
  Complex w_pow[kMaxWaveOrders];  // w^k, k < orders
  w_pow[0] = 1.0;
  for (int k = 1; k < orders; ++k) w_pow[k] = w_pow[k - 1] * w;
  // e_n = T_n beta^(1 - 2n), summed into H = beta S and its derivatives H1..H3.
  const double inv_beta = 1.0 / beta;
  const double inv_beta2 = inv_beta * inv_beta;
  Complex b_scaled = beta;  // b^n beta^(1-2n)
  Complex h0, h1, h2, h3;
  for (int n = 0; n < orders; ++n) {
    Complex poly = n == 0 ? Complex(1.0) : Complex(0.0);
    for (int k = 1; k <= n; ++k) poly += kWave.c[k][n - k] * w_pow[k];
    const Complex e = b_scaled * poly;
    const double p = 1.0 - 2.0 * n;  // exponent of beta in e_n
    h0 += e;
    h1 += e * (p * inv_beta);
    h2 += e * (p * (p - 1.0) * inv_beta2);
    h3 += e * (p * (p - 1.0) * (p - 2.0) * inv_beta2 * inv_beta);
    b_scaled *= b * inv_beta2;
  }
  // W^(j) = K E L^j H with E = e^(-q beta^2/4), L = d/dbeta - q beta/2.
  const Complex c = q * (0.5 * beta);
  const Complex cp = q * 0.5;
  const Complex g1 = h1 - c * h0;
  const Complex g1p = h2 - cp * h0 - c * h1;
  const Complex g1pp = h3 - 2.0 * cp * h1 - c * h2;
  const Complex g2 = g1p - c * g1;
  const Complex g2p = g1pp - cp * g1 - c * g1p;
  const Complex g3 = g2p - c * g2;
  // K E = e^(-mu beta^2/4)/sqrt(2 s) e^(i (s beta^2/4 + 3 pi/4)) e^(-3 i theta/2), with
  // e^(-i theta/2) = (cos(theta/2), -sin(theta/2)), cos(theta/2) = sqrt((1 + mu)/2) and
  // sin(theta/2) = s/(2 cos(theta/2)) (no cancellation near mu = 1).
  const double half_cos = std::sqrt(0.5 * (1.0 + mu));
  const Complex e_mhalf(half_cos, -0.5 * s / half_cos);
  const Complex e_m3half = e_mhalf * e_mhalf * e_mhalf;
  const double beta2_4 = 0.25 * beta * beta;
  const double amplitude = std::exp(-mu * beta2_4) / std::sqrt(2.0 * s);
  const double phase = s * beta2_4;
  const Complex rotation(std::cos(phase), std::sin(phase));
  // e^(3 i pi/4) = (-1 + i)/sqrt(2).
  constexpr double kInvSqrt2 = 0.70710678118654752440;
  const Complex ke = amplitude * rotation * e_m3half * Complex(-kInvSqrt2, kInvSqrt2);
  return BetaDerivatives{2.0 * (ke * h0).imag(), 2.0 * (ke * g1).imag(), 2.0 * (ke * g2).imag(),
                         2.0 * (ke * g3).imag()};
}

// Algebraic part: F, its beta-derivatives 0..3, and F_mu, F_mu_beta.
struct AlgebraicPart {
  BetaDerivatives f;
  double f_mu = 0.0, f_mu_beta = 0.0;
};

// Ratios of the algebraic coefficients, (2n+3)(2n+4)/(n+1), and the Legendre recurrence factors
// (2n+1)/(n+1), n/(n+1), precomputed so the loop has no division.
struct AlgebraicFactors {
  std::array<double, kMaxAlgebraicTerms> ratio{}, p_a{}, p_b{};
};

constexpr AlgebraicFactors MakeAlgebraicFactors() {
  AlgebraicFactors f{};
  for (int n = 0; n < kMaxAlgebraicTerms; ++n) {
    f.ratio[n] = (2.0 * n + 3.0) * (2.0 * n + 4.0) / (n + 1.0);
    f.p_a[n] = (2.0 * n + 1.0) / (n + 1.0);
    f.p_b[n] = n / (n + 1.0);
  }
  return f;
}

constexpr AlgebraicFactors kAlgebraic = MakeAlgebraicFactors();

// Number of algebraic terms needed at beta >= b, for integer b < kTermCountBetas: the smallest n
// at which the bound of the next term (|P_n| <= 1, |P'_n| <= n(n+1)/2, times the growth of its
// second beta-derivative) falls below kAlgebraicTolerance x the leading term, evaluated at the
// lower end b (the terms fall with beta), and never past the smallest term (n <= b^2/4).
constexpr int kTermCountBetas = 64;

constexpr std::array<int, kTermCountBetas> MakeAlgebraicTermCounts() {
  std::array<int, kTermCountBetas> counts{};
  for (int b = 1; b < kTermCountBetas; ++b) {
    const double inv_beta2 = 1.0 / (b * b);
    double ratio = 1.0;  // |a_(n+1)| / |a_0|
    int n = 0;
    for (; n + 1 < kMaxAlgebraicTerms && n + 1 <= 0.25 * b * b; ++n) {
      const double next = ratio * kAlgebraic.ratio[n] * inv_beta2;
      if (next > ratio) break;
      ratio = next;
      const double e = 2.0 * n + 6.0;  // exponent of the next term plus its second derivative
      const double growth = 1.0 + e * e * inv_beta2;
      if (ratio * (n + 2.0) * (n + 2.0) * growth < kAlgebraicTolerance) break;
    }
    counts[b] = n + 1;
  }
  counts[0] = 1;
  return counts;
}

constexpr std::array<int, kTermCountBetas> kAlgebraicTermCounts = MakeAlgebraicTermCounts();

AlgebraicPart AlgebraicSeries(double mu, double beta) {
  AlgebraicPart out;
  const double inv_beta = 1.0 / beta;
  const double inv_beta2 = inv_beta * inv_beta;
  const int terms = kAlgebraicTermCounts[std::min(kTermCountBetas - 1, static_cast<int>(beta))];
  double a = -8.0 * inv_beta2 * inv_beta;  // -4 (2n+2)!/n! beta^-(2n+3), n = 0
  double p_prev = 0.0, p = 1.0;            // P_(n-1), P_n
  double dp_prev = 0.0, dp = 0.0;          // P'_(n-1), P'_n
  for (int n = 0; n < terms; ++n) {
    const double e = 2.0 * n + 3.0;  // beta^-e
    const double t = a * p;
    const double dt = a * dp;
    const double e1 = e * inv_beta, e2 = e1 * (e + 1.0) * inv_beta;
    out.f.d0 += t;
    out.f.d1 -= t * e1;
    out.f.d2 += t * e2;
    out.f_mu += dt;
    out.f_mu_beta -= dt * e1;
    // Next coefficient and Legendre order: a_(n+1) = a_n (2n+3)(2n+4)/((n+1) beta^2),
    // P_(n+1) = ((2n+1) mu P_n - n P_(n-1))/(n+1), P'_(n+1) = P'_(n-1) + (2n+1) P_n.
    a *= kAlgebraic.ratio[n] * inv_beta2;
    const double p_next = kAlgebraic.p_a[n] * mu * p - kAlgebraic.p_b[n] * p_prev;
    const double dp_next = dp_prev + (2.0 * n + 1.0) * p;
    p_prev = p;
    p = p_next;
    dp_prev = dp;
    dp = dp_next;
  }
  return out;
}

// The wave series is in powers of 4/(s beta^2) (through a/beta^2), so it is only used where
// s beta^2 >= kWaveMinSBeta2; at beta >= 13 that excludes only mu > 0.995, where the wave's
// factor e^(-mu beta^2/4) is below 5e-19.
constexpr double kWaveMinSBeta2 = 16.0;

bool KeepWave(double mu, double s, double beta) {
  const double beta2 = beta * beta;
  return s * beta2 >= kWaveMinSBeta2 && mu * 0.25 * beta2 <= kWaveDropExponent;
}

}  // namespace

TransientKernel EvaluateTransientAsymptotic(double mu, double s, double beta, int wave_orders) {
  wave_orders = std::clamp(wave_orders, 1, kMaxWaveOrders);
  const AlgebraicPart alg = AlgebraicSeries(mu, beta);
  const double half_beta = 0.5 * beta;
  TransientKernel k;
  // Algebraic part: the chain rule on F_alg(mu, beta).
  k.F = alg.f.d0;
  k.F_beta = alg.f.d1;
  k.F_betabeta = alg.f.d2;
  k.F_R = -s * (1.5 * alg.f.d0 + mu * alg.f_mu + half_beta * alg.f.d1);
  k.F_Z = 1.5 * mu * alg.f.d0 - s * s * alg.f_mu + half_beta * mu * alg.f.d1;
  k.F_R_beta = -s * (2.0 * alg.f.d1 + mu * alg.f_mu_beta + half_beta * alg.f.d2);
  k.F_Z_beta = 2.0 * mu * alg.f.d1 - s * s * alg.f_mu_beta + half_beta * mu * alg.f.d2;
  if (KeepWave(mu, s, beta)) {
    const BetaDerivatives wave = WavePart(mu, s, beta, wave_orders);
    const double inv_s = 1.0 / s;
    k.F += wave.d0;
    k.F_beta += wave.d1;
    k.F_betabeta += wave.d2;
    k.F_R -= (1.5 * wave.d0 + half_beta * wave.d1 + mu * wave.d2) * inv_s;
    k.F_Z -= wave.d2;
    k.F_R_beta -= (2.0 * wave.d1 + half_beta * wave.d2 + mu * wave.d3) * inv_s;
    k.F_Z_beta -= wave.d3;
  }
  return k;
}

}  // namespace seaway::green
