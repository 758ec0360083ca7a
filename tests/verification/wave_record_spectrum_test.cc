// The spectrum estimated from a long seeded record matches the target (core/waves): the paper's
// JONSWAP (Hs 3.5 m, Tp 7.8 s, gamma 3.3), 1000 components, 8 hours at 0.5 s, Welch estimate
// (Hann segments of 512 samples = 256 s, 50% overlap: 224 segments, resolution 0.0245 rad/s)
// by Eigen's FFT, written here independently of core/analysis. Compared in bands of 0.1 rad/s
// (4 FFT bins, ~21 components each) against the target's band energy int_band S d omega.
//
// Tolerance per band: the Welch estimate of one FFT bin has a relative random error of about
// 1 / sqrt(K) = 6.7% for K = 224 segments (chi-square with ~2K degrees of freedom for 50%-
// overlapped Hann segments: still ~1 / sqrt(K)); a band sums 4 bins (~3.4% if they were
// independent); the components at a band edge leak across it by the Hann main lobe (+-2 bins),
// in and out about equally. kBandTolerance = 10% is 3 such standard errors. The discrete sea
// (fixed amplitudes) scatters less than a Gaussian record: measured errors are printed, at most
// 3.4% (seed 2024). Bands holding at least 0.5% of m0 are checked (0.5 to 1.9 rad/s, 97% of m0).

#include <cmath>
#include <complex>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Core>
#include <unsupported/Eigen/FFT>

#include "core/waves/discretisation.h"
#include "core/waves/spectrum.h"
#include "core/waves/wave_field.h"

namespace seaway::waves {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDt = 0.5;               // s
constexpr double kDuration = 8 * 3600.0;  // s
constexpr int kSegment = 512;             // samples, 256 s
constexpr double kBandWidth = 0.1;        // rad/s
constexpr double kMinBandShare = 0.005;   // of m0, for a band to be checked
constexpr double kBandTolerance = 0.10;   // relative, see above
// The record's variance against the discrete sea's sum a^2 / 2 (8 h: the Gaussian bound of the
// estimate would be sqrt(2 pi / (T B_e)) = 2%, the discrete record scatters less).
constexpr double kVarianceTolerance = 0.02;

// One-sided Welch density, m^2 s/rad, at omega_k = k 2 pi / (L dt), k = 0..L/2.
std::vector<double> Welch(const Eigen::VectorXd& x, int* segments) {
  const int n = static_cast<int>(x.size());
  std::vector<double> window(kSegment);
  double u = 0.0;
  for (int i = 0; i < kSegment; ++i) {
    window[static_cast<std::size_t>(i)] = 0.5 * (1.0 - std::cos(2.0 * kPi * i / kSegment));
    u += window[static_cast<std::size_t>(i)] * window[static_cast<std::size_t>(i)];
  }
  Eigen::FFT<double> fft;
  std::vector<double> density(kSegment / 2 + 1, 0.0);
  std::vector<double> in(kSegment);
  std::vector<std::complex<double>> out;
  *segments = 0;
  for (int start = 0; start + kSegment <= n; start += kSegment / 2) {
    for (int i = 0; i < kSegment; ++i) {
      in[static_cast<std::size_t>(i)] = window[static_cast<std::size_t>(i)] * x(start + i);
    }
    fft.fwd(out, in);
    for (int k = 0; k <= kSegment / 2; ++k) {
      const double c = (k == 0 || k == kSegment / 2) ? 1.0 : 2.0;
      density[static_cast<std::size_t>(k)] +=
          c * kDt / (2.0 * kPi * u) * std::norm(out[static_cast<std::size_t>(k)]);
    }
    ++*segments;
  }
  for (double& d : density) d /= *segments;
  return density;
}

TEST(WaveRecordSpectrumTest, WelchEstimateOfALongRecordMatchesTheTargetJonswap) {
  const Spectrum s = *Spectrum::Jonswap(3.5, 7.8, 3.3);
  DiscretisationOptions o;
  o.components = 1000;
  o.seed = 2024;
  const DiscreteSea sea = *DiscretiseSpectrum(s, 180.0, o);
  const WaveField field = *WaveField::Create(sea.components);
  const int samples = static_cast<int>(kDuration / kDt);
  const Eigen::VectorXd zeta = field.ElevationRecord(0.0, 0.0, 0.0, kDt, samples);

  const double variance = zeta.squaredNorm() / samples;
  std::printf("record variance / sum a^2/2 = %.4f, sum a^2/2 / m0 = %.4f\n",
              variance / sea.discrete_variance_m2, sea.discrete_variance_m2 / s.Variance());
  EXPECT_NEAR(variance / sea.discrete_variance_m2, 1.0, kVarianceTolerance);

  int segments = 0;
  const std::vector<double> density = Welch(zeta, &segments);
  const double d_omega = 2.0 * kPi / (kSegment * kDt);
  std::printf("%d segments, d_omega %.4f rad/s\n", segments, d_omega);
  // Band [b, b + 0.1): the FFT bins whose frequency falls in it, each with its width d_omega.
  int checked = 0;
  double worst = 0.0;
  for (double band = 0.3; band < 3.0 - 1e-9; band += kBandWidth) {
    double estimate = 0.0;
    for (std::size_t k = 0; k < density.size(); ++k) {
      const double omega = k * d_omega;
      if (omega >= band && omega < band + kBandWidth) estimate += density[k] * d_omega;
    }
    // The target over the same bins' cells [omega_k - d/2, omega_k + d/2).
    const int k_lo = static_cast<int>(std::ceil(band / d_omega - 1e-12));
    const int k_hi = static_cast<int>(std::ceil((band + kBandWidth) / d_omega - 1e-12)) - 1;
    const double target = s.Integral((k_lo - 0.5) * d_omega, (k_hi + 0.5) * d_omega);
    const double share = target / s.Variance();
    const double err = estimate / target - 1.0;
    std::printf("  %.1f-%.1f rad/s: target %.4f m^2 (%4.1f%% of m0), estimate %.4f, %+.1f%%\n",
                band, band + kBandWidth, target, 100.0 * share, estimate, 100.0 * err);
    if (share >= kMinBandShare) {
      ++checked;
      worst = std::max(worst, std::abs(err));
      EXPECT_LT(std::abs(err), kBandTolerance) << "band " << band;
    }
  }
  std::printf("%d bands checked, worst %.1f%%\n", checked, 100.0 * worst);
  EXPECT_GE(checked, 12);
  // Peak of the estimate at omega_p, within one FFT bin.
  std::size_t peak = 0;
  for (std::size_t k = 1; k < density.size(); ++k) peak = density[k] > density[peak] ? k : peak;
  EXPECT_NEAR(peak * d_omega, s.PeakFrequency(), 1.01 * d_omega);
}

}  // namespace
}  // namespace seaway::waves
