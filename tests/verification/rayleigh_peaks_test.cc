// Peaks of a linear (Gaussian) narrow-band signal follow the Rayleigh law of its standard
// deviation (the paper's Fig. 7: "the peaks in the normal distributed wave elevation signal are
// indeed Rayleigh distributed, as theory suggests"). The signal: 2000 cosines with seeded random
// phases over the box spectrum 0.9-1.1 rad/s (bandwidth parameter eps = sqrt(1 - m2^2/(m0 m4))
// = 0.115), sigma = 1.5 m, 131072 samples at dt = 0.25 s (32768 s, about 5200 crests).
//
// Checks: Kolmogorov-Smirnov of crest and trough amplitudes against exp(-a^2 / (2 sigma^2))
// with sigma the record's std, at significance 5% (p > 0.05); the mean of the highest third of
// the crests and troughs against 2.0022 sigma; the empirical exceedance against the Rayleigh
// exceedance at the 10% and 1% levels.
//
// Independence: neighbouring peaks share the envelope, correlated over about 2 pi / 0.2 rad/s =
// 31 s = 5 crests, and the KS significance assumes independent samples. Measured over 40 seeds
// (1000..1039) of this record: the full crest list is rejected at 5% in 5 of 40 (12%, the
// correlation widens D), every third crest (19 s apart) in 2 of 40 (5%, the nominal rate). So the
// test at the stated 5% level uses every third peak; the full list is also required to pass for
// this seed (a regression check, not a significance statement).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

#include "core/analysis/exceedance.h"
#include "core/analysis/kolmogorov_smirnov.h"
#include "core/analysis/peaks.h"
#include "core/analysis/series_statistics.h"
#include "tests/support/cosine_sum_process.h"

namespace seaway::analysis {
namespace {

using test_support::CosineComponents;

constexpr double kSigma = 1.5;          // m
constexpr double kLo = 0.9, kHi = 1.1;  // rad/s
constexpr int kComponents = 2000;
constexpr double kDt = 0.25;  // s, 25 samples per period
constexpr int kSamples = 1 << 17;
constexpr std::uint64_t kSeed = 20090427;

// Significance of the Kolmogorov-Smirnov test: reject the Rayleigh law when p < 5%.
constexpr double kSignificance = 0.05;
// Every third peak for the KS test (see the header comment).
constexpr std::size_t kThinning = 3;
// Mean of the highest third of Rayleigh amplitudes: a0 + 3 sigma sqrt(2 pi) Q(a0 / sigma),
// a0 = sigma sqrt(2 ln 3) (the top third's threshold), Q the normal tail: 2.00215 sigma.
double RayleighHighestThird() {
  const double x0 = std::sqrt(2.0 * std::log(3.0));
  return x0 + 3.0 * std::sqrt(2.0 * test_support::kPi) * 0.5 * std::erfc(x0 / std::sqrt(2.0));
}
// Finite bandwidth: a crest between two crossings can fall short of the envelope's maximum, so
// broad-band crests lie below Rayleigh; at eps = 0.115 that bias is not measurable: over the 40
// seeds the highest third of the crests is 2.0022 sigma on average (standard error 0.0012,
// record-to-record std 0.0078 sigma; 2.0024 for 0.7-1.3 rad/s). This seed: see the output.
// Bound 1.5% (about 4 record-to-record standard deviations).
constexpr double kHighestThirdBound = 0.015;
// Empirical against Rayleigh exceedance at P = 10% and 1%: ratio of the amplitudes at that rank.
// At 1% of 5200 peaks (52 peaks) the rank's amplitude has a relative spread of about
// 1 / (a^2/sigma^2 sqrt(52)) = 1.5%; bound 4%.
constexpr double kQuantileBound = 0.04;

class RayleighPeaksTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const CosineComponents c = test_support::SampleSpectrum(
        [](double) { return kSigma * kSigma / (kHi - kLo); }, kLo, kHi, kComponents, kSeed);
    record_ = new Eigen::VectorXd(test_support::Synthesize(c, kDt, kSamples));
  }
  static void TearDownTestSuite() {
    delete record_;
    record_ = nullptr;
  }
  static Eigen::VectorXd* record_;
};
Eigen::VectorXd* RayleighPeaksTest::record_ = nullptr;

TEST_F(RayleighPeaksTest, CrestsAndTroughsPassKolmogorovSmirnovAgainstRayleigh) {
  absl::StatusOr<SeriesStatistics> s = ComputeSeriesStatistics(kDt, *record_, SeriesOptions{});
  ASSERT_TRUE(s.ok()) << s.status();
  absl::StatusOr<PeakList> p = FindPeaks(kDt, *record_, SeriesOptions{});
  ASSERT_TRUE(p.ok()) << p.status();
  std::printf("record: mean %.4f m, std %.4f m (target %.4f), %d crests, %d troughs, T_z %.3f s\n",
              s->mean, s->std_dev, kSigma, s->crests, s->troughs, s->mean_zero_crossing_period_s);
  for (const auto& [name, peaks] : {std::pair{"crests", &p->crests}, {"troughs", &p->troughs}}) {
    const std::vector<double> all = Amplitudes(*peaks);
    std::vector<double> thinned;
    for (std::size_t i = 0; i < all.size(); i += kThinning) thinned.push_back(all[i]);
    for (const auto& [which, amplitudes] : {std::pair{"all", &all}, {"every third", &thinned}}) {
      absl::StatusOr<KolmogorovSmirnovResult> ks =
          KolmogorovSmirnovRayleigh(*amplitudes, s->std_dev);
      ASSERT_TRUE(ks.ok()) << ks.status();
      std::printf("%s, %s: n %d, KS D = %.4f (5%% critical ~ %.4f), p = %.3f\n", name, which, ks->n,
                  ks->statistic, 1.358 / std::sqrt(ks->n), ks->p_value);
      EXPECT_GT(ks->p_value, kSignificance) << name << ", " << which;
    }
  }
}

TEST_F(RayleighPeaksTest, MeanOfTheHighestThirdIsTwoSigma) {
  absl::StatusOr<SeriesStatistics> s = ComputeSeriesStatistics(kDt, *record_, SeriesOptions{});
  ASSERT_TRUE(s.ok()) << s.status();
  const double theory = RayleighHighestThird();
  std::printf(
      "highest third / sigma: crests %.4f, troughs %.4f (Rayleigh %.5f); "
      "significant amplitude 2 sigma = %.4f m\n",
      s->mean_highest_third_crest / s->std_dev, s->mean_highest_third_trough / s->std_dev, theory,
      s->significant_amplitude);
  EXPECT_NEAR(s->mean_highest_third_crest / s->std_dev, theory, kHighestThirdBound * theory);
  EXPECT_NEAR(s->mean_highest_third_trough / s->std_dev, theory, kHighestThirdBound * theory);
}

TEST_F(RayleighPeaksTest, ExceedanceFollowsTheRayleighLine) {
  absl::StatusOr<SeriesStatistics> s = ComputeSeriesStatistics(kDt, *record_, SeriesOptions{});
  ASSERT_TRUE(s.ok()) << s.status();
  absl::StatusOr<PeakList> p = FindPeaks(kDt, *record_, SeriesOptions{});
  ASSERT_TRUE(p.ok()) << p.status();
  absl::StatusOr<ExceedanceDistribution> d =
      MakeExceedanceDistribution(Amplitudes(p->crests), s->std_dev);
  ASSERT_TRUE(d.ok()) << d.status();
  const std::size_t n = d->amplitude.size();
  ASSERT_GT(n, 4000u);
  for (std::size_t i = 1; i < n; ++i) {
    ASSERT_GE(d->amplitude[i - 1], d->amplitude[i]);
    ASSERT_LT(d->empirical[i - 1], d->empirical[i]);
  }
  EXPECT_DOUBLE_EQ(d->empirical.front(), 1.0 / (n + 1));
  EXPECT_DOUBLE_EQ(d->rayleigh.front(), RayleighExceedance(d->amplitude.front(), s->std_dev));
  for (double level : {0.1, 0.01}) {
    // The rank i with P_i = i / (n + 1) closest to the level.
    const std::size_t i = static_cast<std::size_t>(std::lround(level * (n + 1))) - 1;
    const double ratio = d->amplitude[i] / d->rayleigh_amplitude[i];
    std::printf(
        "P = %.3f: crest amplitude %.4f m, Rayleigh %.4f m (ratio %.4f); Rayleigh P at "
        "that amplitude %.4f\n",
        d->empirical[i], d->amplitude[i], d->rayleigh_amplitude[i], ratio, d->rayleigh[i]);
    EXPECT_NEAR(ratio, 1.0, kQuantileBound) << level;
  }
}

}  // namespace
}  // namespace seaway::analysis
