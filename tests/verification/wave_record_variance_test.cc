// Realised variance of seeded JONSWAP records (core/waves/discretisation.h, wave_field.h): the
// paper's sea state Hs 3.5 m, Tp 7.8 s, gamma 3.3, 30-minute records sampled at 0.5 s, averaged
// over seeds, within 2% of m0 = Hs^2 / 16.
//
// Number of seeds: for a Gaussian record of duration T the estimate of its variance has relative
// standard deviation sigma_1 = sqrt(2 pi / (T B_e)), B_e = m0^2 / int S^2 d omega (the
// equivalent bandwidth; var(s^2) = (2 / T) int R^2 d tau = (2 pi / T) int S^2 d omega). For this
// spectrum B_e = 0.53 rad/s, so sigma_1 = 8.1% per 30-minute record; the mean over M records is
// within 2% at kSigmas = 4 standard deviations when M >= (4 sigma_1 / 0.02)^2 = 263. The test
// computes B_e and M itself. The discretised record (fixed amplitudes a = sqrt(2 S d omega),
// random phases) fluctuates less than a Gaussian one; its own scatter is printed.

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Core>

#include "core/waves/discretisation.h"
#include "core/waves/spectrum.h"
#include "core/waves/wave_field.h"

namespace seaway::waves {
namespace {

constexpr double kHs = 3.5, kTp = 7.8, kGamma = 3.3;
constexpr double kDuration = 1800.0;  // s, 30 minutes
constexpr double kDt = 0.5;           // s; Nyquist 6.28 rad/s above omega_max (4.5 rad/s)
constexpr double kTolerance = 0.02;   // the 2%
constexpr double kSigmas = 4.0;       // margin of the seed count

// Equivalent bandwidth m0^2 / int S^2, by the midpoint rule on 0.0005 rad/s steps (the spectrum
// is smooth on that scale; 0.1% is plenty for choosing a seed count).
double EquivalentBandwidth(const Spectrum& s) {
  double s2 = 0.0;
  for (double omega = 0.00025; omega < 20.0; omega += 0.0005) s2 += std::pow(s.Density(omega), 2);
  return s.Variance() * s.Variance() / (s2 * 0.0005);
}

struct Realised {
  double mean_ratio = 0.0;
  double std_ratio = 0.0;
};

Realised RealisedVariance(const Spectrum& s, DiscretisationOptions o, int seeds) {
  const int samples = static_cast<int>(kDuration / kDt);
  double sum = 0.0, sum2 = 0.0;
  for (int seed = 1; seed <= seeds; ++seed) {
    o.seed = static_cast<std::uint64_t>(seed);
    absl::StatusOr<DiscreteSea> sea = DiscretiseSpectrum(s, 180.0, o);
    EXPECT_TRUE(sea.ok()) << sea.status();
    absl::StatusOr<WaveField> field = WaveField::Create(sea->components);
    EXPECT_TRUE(field.ok()) << field.status();
    const Eigen::VectorXd zeta = field->ElevationRecord(0.0, 0.0, 0.0, kDt, samples);
    const double ratio = zeta.squaredNorm() / samples / s.Variance();
    sum += ratio;
    sum2 += ratio * ratio;
  }
  Realised r;
  r.mean_ratio = sum / seeds;
  r.std_ratio = std::sqrt(std::max(0.0, sum2 / seeds - r.mean_ratio * r.mean_ratio));
  return r;
}

int SeedCount(const Spectrum& s, double* sigma_1) {
  const double be = EquivalentBandwidth(s);
  *sigma_1 = std::sqrt(2.0 * 3.14159265358979323846 / (kDuration * be));
  const int seeds = static_cast<int>(std::ceil(std::pow(kSigmas * *sigma_1 / kTolerance, 2)));
  std::printf("B_e = %.4f rad/s, Gaussian sigma of one record's variance %.2f%%, %d seeds\n", be,
              100.0 * *sigma_1, seeds);
  return seeds;
}

TEST(WaveRecordVarianceTest, SeededJonswapRecordsAverageToM0Within2Percent) {
  const Spectrum s = *Spectrum::Jonswap(kHs, kTp, kGamma);
  double sigma_1 = 0.0;
  const int seeds = SeedCount(s, &sigma_1);
  const Realised r = RealisedVariance(s, DiscretisationOptions{}, seeds);
  std::printf(
      "equal-width bins, 200 components: mean variance / m0 = %.4f over %d records of "
      "%.0f s (scatter per record %.2f%%; discrete sea keeps %.1f%% of m0)\n",
      r.mean_ratio, seeds, kDuration, 100.0 * r.std_ratio, 100.0 * (1.0 - 2e-3));
  EXPECT_NEAR(r.mean_ratio, 1.0, kTolerance);
  EXPECT_LT(r.std_ratio, sigma_1);  // no more scatter than a Gaussian record would have
}

TEST(WaveRecordVarianceTest, EqualEnergyBinsAndShortCrestedSeasToo) {
  const Spectrum s = *Spectrum::Jonswap(kHs, kTp, kGamma);
  double sigma_1 = 0.0;
  const int seeds = SeedCount(s, &sigma_1);
  DiscretisationOptions energy;
  energy.bins = FrequencyBins::kEqualEnergy;
  const Realised a = RealisedVariance(s, energy, seeds);
  DiscretisationOptions spread;
  spread.components = 40;
  spread.spreading_s = 2.0;
  spread.directions = 5;
  const Realised b = RealisedVariance(s, spread, seeds);
  std::printf(
      "equal-energy bins: %.4f (scatter %.2f%%); cos^4 spreading 5 x 40: %.4f (scatter "
      "%.2f%%)\n",
      a.mean_ratio, 100.0 * a.std_ratio, b.mean_ratio, 100.0 * b.std_ratio);
  EXPECT_NEAR(a.mean_ratio, 1.0, kTolerance);
  EXPECT_NEAR(b.mean_ratio, 1.0, kTolerance);
}

}  // namespace
}  // namespace seaway::waves
