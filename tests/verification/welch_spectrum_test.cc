// Welch response spectra (welch_spectrum.h): the FFT-based estimate against a direct DFT of the
// same segments; Parseval (the spectrum integrates to the variance) for a sum of sines and for a
// shaped random process; the lines of a sum of sines at their frequencies with their powers; and
// the shape of a Pierson-Moskowitz-like spectrum recovered from a seeded random record.

#include "core/analysis/welch_spectrum.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <random>
#include <utility>
#include <vector>

#include "tests/support/cosine_sum_process.h"

namespace seaway::analysis {
namespace {

using test_support::kPi;

// The FFT and the direct sum differ by rounding only: 1e-12 of the largest bin.
constexpr double kDftRounding = 1e-12;

// S_k by the definition in welch_spectrum.h with a direct O(L^2) DFT.
Eigen::VectorXd DirectWelch(const Eigen::VectorXd& x, double dt, int len) {
  const double mean = x.mean();
  const int bins = len / 2 + 1;
  Eigen::VectorXd s = Eigen::VectorXd::Zero(bins);
  double u = 0.0;
  std::vector<double> w(len);
  for (int n = 0; n < len; ++n) {
    w[n] = 0.5 * (1.0 - std::cos(2.0 * kPi * n / len));
    u += w[n] * w[n];
  }
  int segments = 0;
  for (int start = 0; start + len <= x.size(); start += len / 2) {
    for (int k = 0; k < bins; ++k) {
      std::complex<double> sum = 0.0;
      for (int n = 0; n < len; ++n) {
        sum += w[n] * (x(start + n) - mean) * std::polar(1.0, -2.0 * kPi * k * n / len);
      }
      s(k) += std::norm(sum) * ((k == 0 || 2 * k == len) ? 1.0 : 2.0);
    }
    ++segments;
  }
  return s * dt / (2.0 * kPi * segments * u);
}

TEST(WelchSpectrumTest, MatchesADirectDftOfTheSameSegments) {
  std::mt19937_64 rng(7);
  for (const auto& [n, len] : {std::pair{64, 64}, {160, 64}, {101, 30}, {97, 17}}) {
    Eigen::VectorXd x(n);
    for (int i = 0; i < n; ++i) x(i) = test_support::UniformUnit(rng) - 0.3;
    WelchOptions o;
    o.segment_samples = len;
    absl::StatusOr<ResponseSpectrum> s = EstimateResponseSpectrum(0.1, x, o);
    ASSERT_TRUE(s.ok()) << s.status();
    const Eigen::VectorXd direct = DirectWelch(x, 0.1, len);
    ASSERT_EQ(s->density.size(), direct.size());
    EXPECT_EQ(s->segments, (n - len) / (len / 2) + 1);
    EXPECT_NEAR(s->d_omega_rad_s, 2.0 * kPi / (len * 0.1), 1e-12);
    EXPECT_NEAR(s->omega_rad_s(1), s->d_omega_rad_s, 1e-12);
    const double scale = direct.maxCoeff();
    EXPECT_LT((s->density - direct).cwiseAbs().maxCoeff(), kDftRounding * scale)
        << "n " << n << ", L " << len;
  }
}

TEST(WelchSpectrumTest, SumOfSinesIntegratesToTheVarianceWithLinesInPlace) {
  // Three lines, two between bins, one on a bin; 2^16 samples at 0.1 s, L = 2048 (d_omega =
  // 0.0307 rad/s, 63 segments).
  constexpr double kDt = 0.1;
  constexpr int kN = 1 << 16, kL = 2048;
  const double d_omega = 2.0 * kPi / (kL * kDt);
  const double amplitude[] = {1.0, 0.5, 0.25};
  const double omega[] = {0.6173, 1.3, 70.0 * d_omega};  // rad/s
  Eigen::VectorXd x(kN);
  for (int i = 0; i < kN; ++i) {
    x(i) = 2.0;
    for (int j = 0; j < 3; ++j) x(i) += amplitude[j] * std::cos(omega[j] * i * kDt + j);
  }
  WelchOptions o;
  o.segment_samples = kL;
  absl::StatusOr<ResponseSpectrum> s = EstimateResponseSpectrum(kDt, x, o);
  ASSERT_TRUE(s.ok()) << s.status();
  const double variance = 0.5 * (1.0 + 0.25 + 0.0625);
  // Parseval: the spectral sum is the Hann-weighted mean square of the segments; for lines many
  // bins apart that is the variance up to the lines' beating within a segment (measured 6e-8);
  // bound 1e-4.
  constexpr double kParsevalLines = 1e-4;
  std::printf("sines: %d segments, spectral variance %.8f, record variance %.8f, exact %.8f\n",
              s->segments, s->spectral_variance, s->variance, variance);
  EXPECT_NEAR(s->spectral_variance, variance, kParsevalLines * variance);
  // The record's own variance differs from sum a^2 / 2 by the partial periods at its end:
  // |sum cos(2 theta)| <= 1 / sin(omega dt) per line and the cross terms likewise, about 4e-4
  // relative here (measured 1.4e-4); bound 1e-3.
  constexpr double kRecordVariance = 1e-3;
  EXPECT_NEAR(s->variance, variance, kRecordVariance * variance);
  // Each line: the peak bin within half a bin of omega_j, and the power within +-3 bins equal to
  // a_j^2 / 2 (the Hann main lobe is +-2 bins; its sidelobes beyond 3 bins hold < 1e-4 of the
  // line's power; measured worst 5e-5 of a_j^2 / 2). Bound 0.1%.
  constexpr double kLinePower = 1e-3;
  for (int j = 0; j < 3; ++j) {
    const int k = static_cast<int>(std::lround(omega[j] / d_omega));
    Eigen::Index peak = 0;
    s->density.segment(k - 3, 7).maxCoeff(&peak);
    const double power = s->density.segment(k - 3, 7).sum() * d_omega;
    std::printf("line %d: omega %.4f rad/s, peak bin at %.4f rad/s, power %.8f (a^2/2 %.8f)\n", j,
                omega[j], s->omega_rad_s(k - 3 + peak), power, 0.5 * amplitude[j] * amplitude[j]);
    EXPECT_NEAR(s->omega_rad_s(k - 3 + peak), omega[j], 0.5 * d_omega + 1e-12);
    EXPECT_NEAR(power, 0.5 * amplitude[j] * amplitude[j],
                kLinePower * 0.5 * amplitude[j] * amplitude[j]);
  }
}

// A Pierson-Moskowitz-shaped spectrum, m0 = hs^2 / 16 over (0, inf):
//   S(omega) = (5/16) hs^2 wp^4 omega^-5 exp(-(5/4) (wp / omega)^4)   [m^2 s/rad].
double PiersonMoskowitz(double omega) {
  constexpr double kHs = 3.5, kWp = 0.8;  // m, rad/s
  const double r = kWp / omega;
  return 5.0 / 16.0 * kHs * kHs * std::pow(r, 4) / omega * std::exp(-1.25 * std::pow(r, 4));
}

TEST(WelchSpectrumTest, RecoversAShapedRandomSpectrumAndItsVariance) {
  // 4000 components over 0.3-3 rad/s (99.4% of m0: the omega^-5 tail above 3 rad/s is cut),
  // seeded phases; 2^16 samples at 0.25 s
  // (16384 s), L = 512 (d_omega = 0.049 rad/s, 255 segments).
  constexpr double kDt = 0.25;
  constexpr int kN = 1 << 16, kL = 512;
  const test_support::CosineComponents c =
      test_support::SampleSpectrum(PiersonMoskowitz, 0.3, 3.0, 4000, 1234);
  const Eigen::VectorXd x = test_support::Synthesize(c, kDt, kN);
  WelchOptions o;
  o.segment_samples = kL;
  absl::StatusOr<ResponseSpectrum> s = EstimateResponseSpectrum(kDt, x, o);
  ASSERT_TRUE(s.ok()) << s.status();
  std::printf(
      "random: %d segments, spectral variance %.5f, record variance %.5f, process "
      "variance %.5f m^2 (hs^2/16 = %.5f)\n",
      s->segments, s->spectral_variance, s->variance, c.Variance(), 3.5 * 3.5 / 16.0);
  // Parseval against the record: the spectral sum weights each sample by the Hann windows over
  // it, so the first and last half-segments and the tails of each window carry less weight than
  // the record's variance gives them. Measured 0.43%; bound 1%.
  constexpr double kParsevalRandom = 0.01;
  EXPECT_NEAR(s->spectral_variance, s->variance, kParsevalRandom * s->variance);
  // Shape: over the bins where S > 10% of its peak, the RMS of S_est / S - 1. Random error per
  // bin about 1.03 / sqrt(255) = 6.4% (welch_spectrum.h); the Hann window's smoothing over
  // +-2 bins adds a bias (computed by convolving S with the window's spectral kernel): -1.9% at
  // the peak, +7% on the steep low-frequency flank at 0.59 rad/s where S is 10% of the peak,
  // under 0.5% above 1 rad/s. Bound 10% on the RMS, 25% on the worst bin (bias plus 3 per-bin
  // standard deviations). Measured (seed 1234): RMS 4.4%, worst 9.4% over 21 bins.
  constexpr double kShapeRms = 0.10, kShapeWorst = 0.25;
  const double peak = PiersonMoskowitz(0.8);
  double sum2 = 0.0, worst = 0.0;
  int bins = 0;
  for (Eigen::Index k = 1; k < s->density.size(); ++k) {
    const double target = PiersonMoskowitz(s->omega_rad_s(k));
    if (target < 0.1 * peak) continue;
    const double e = s->density(k) / target - 1.0;
    sum2 += e * e;
    worst = std::max(worst, std::abs(e));
    ++bins;
  }
  const double rms = std::sqrt(sum2 / bins);
  std::printf("shape over %d bins (S > 10%% of peak): RMS relative error %.4f, worst %.4f\n", bins,
              rms, worst);
  EXPECT_GT(bins, 20);
  EXPECT_LT(rms, kShapeRms);
  EXPECT_LT(worst, kShapeWorst);
}

}  // namespace
}  // namespace seaway::analysis
