// Statistics and peaks of a sampled sine x(t) = m + a sin(omega t + phi) against the exact
// values: mean m, standard deviation a / sqrt(2), every crest and trough amplitude a, mean
// zero-crossing period 2 pi / omega. The sample interval is not commensurate with the period
// (omega dt / (2 pi) irrational), so crossings and peaks fall at every sampling phase.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/analysis/peaks.h"
#include "core/analysis/series_statistics.h"

namespace seaway::analysis {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kA = 1.7;      // amplitude, m
constexpr double kM = 0.4;      // mean level, m
constexpr double kOmega = 0.6;  // rad/s (period 10.472 s)
constexpr double kPhi = 0.3;    // rad
constexpr double kDt = 0.05;    // s
constexpr int kN = 20000;       // 1000 s, 95.5 periods

Eigen::VectorXd Sine() {
  Eigen::VectorXd x(kN);
  for (int i = 0; i < kN; ++i) x(i) = kM + kA * std::sin(kOmega * i * kDt + kPhi);
  return x;
}

// Over N samples of a sine not spanning whole periods the partial period leaves
// |sum sin(theta_i)| <= 1 / sin(omega dt / 2) and |sum cos(2 theta_i)| <= 1 / sin(omega dt), so
//   |mean - m| <= a / (N sin(omega dt / 2)),
//   |var - a^2 / 2| <= a^2 / (2 N sin(omega dt)) + (mean - m)^2.
const double kMeanBound = kA / (kN * std::sin(0.5 * kOmega * kDt));
const double kVarianceBound =
    kA * kA / (2.0 * kN * std::sin(kOmega * kDt)) + kMeanBound * kMeanBound;
// Each crossing time is the chord's zero, off by at most (omega dt)^2 dt / 6 (zero_crossings.h);
// the mean period is a difference of two crossing times over (count - 1) periods.
double PeriodBound(int up_crossings) {
  return 2.0 * kOmega * kOmega * kDt * kDt * kDt / 6.0 / (up_crossings - 1);
}
// Raw sample peaks are low by a (1 - cos(omega dt / 2)) <= a (omega dt)^2 / 8 at worst. The
// parabola through three samples of a cosine misses its vertex by O((omega dt)^4); bound
// a (omega dt)^4 / 16 = 5.1e-8 a (measured worst 1.9e-8 a here).
constexpr double kRawPeakBound = kA * (kOmega * kDt) * (kOmega * kDt) / 8.0;
constexpr double kRefinedPeakBound =
    kA * (kOmega * kDt) * (kOmega * kDt) * (kOmega * kDt) * (kOmega * kDt) / 16.0;

TEST(SineStatisticsTest, MeanAndStdOverWholePeriodsAreExact) {
  // 200 samples per period, 50 periods: sum sin(theta_i) = sum cos(2 theta_i) = 0 exactly, so
  // mean and std are exact up to rounding (1e-15 per sample, summed over 10^4: bound 1e-12).
  constexpr double kRounding = 1e-12;
  constexpr int kPerPeriod = 200, kPeriods = 50;
  Eigen::VectorXd x(kPerPeriod * kPeriods);
  for (int i = 0; i < x.size(); ++i) x(i) = kM + kA * std::sin(2.0 * kPi * i / kPerPeriod + kPhi);
  absl::StatusOr<SeriesStatistics> s = ComputeSeriesStatistics(kDt, x, SeriesOptions{});
  ASSERT_TRUE(s.ok()) << s.status();
  EXPECT_NEAR(s->mean, kM, kRounding);
  EXPECT_NEAR(s->std_dev, kA / std::sqrt(2.0), kRounding);
  EXPECT_NEAR(s->significant_amplitude, std::sqrt(2.0) * kA, 2.0 * kRounding);
  EXPECT_EQ(s->zero_up_crossings, kPeriods);
}

TEST(SineStatisticsTest, MeanStdAndCrossingPeriodWithinTheirSamplingBounds) {
  const Eigen::VectorXd x = Sine();
  absl::StatusOr<SeriesStatistics> s = ComputeSeriesStatistics(kDt, x, SeriesOptions{});
  ASSERT_TRUE(s.ok()) << s.status();
  const double period = 2.0 * kPi / kOmega;
  std::printf(
      "mean %.3e off (bound %.3e); std %.12f vs %.12f (var bound %.3e); T_z %.9f vs "
      "%.9f s (bound %.2e s); %d up-crossings, %d crests, %d troughs\n",
      s->mean - kM, kMeanBound, s->std_dev, kA / std::sqrt(2.0), kVarianceBound,
      s->mean_zero_crossing_period_s, period, PeriodBound(s->zero_up_crossings),
      s->zero_up_crossings, s->crests, s->troughs);
  EXPECT_EQ(s->samples, kN);
  EXPECT_NEAR(s->mean, kM, kMeanBound);
  EXPECT_NEAR(s->std_dev * s->std_dev, 0.5 * kA * kA, kVarianceBound);
  EXPECT_DOUBLE_EQ(s->significant_amplitude, 2.0 * s->std_dev);  // sqrt(2) a for a sine
  EXPECT_NEAR(s->mean_zero_crossing_period_s, period, PeriodBound(s->zero_up_crossings));
  // 1000 s / 10.472 s = 95.49 periods: 95 or 96 up-crossings; a crest needs an up-crossing with a
  // down-crossing after it.
  EXPECT_GE(s->zero_up_crossings, 95);
  EXPECT_LE(s->zero_up_crossings, 96);
  EXPECT_GE(s->crests, s->zero_up_crossings - 1);
  EXPECT_LE(s->crests, s->zero_up_crossings);
  EXPECT_NEAR(s->max, kM + kA, kRawPeakBound);
  EXPECT_NEAR(s->min, kM - kA, kRawPeakBound);
  // Amplitudes are measured from the record's mean (s->mean), not from m.
  EXPECT_NEAR(s->mean_highest_third_crest + (s->mean - kM), kA, kRefinedPeakBound);
  EXPECT_NEAR(s->mean_highest_third_trough - (s->mean - kM), kA, kRefinedPeakBound);
}

// The amplitudes are measured from the record's mean, which differs from m by up to kMeanBound.
void CheckPeaks(bool refine, double bound) {
  const Eigen::VectorXd x = Sine();
  SeriesOptions o;
  o.refine_peaks = refine;
  absl::StatusOr<PeakList> p = FindPeaks(kDt, x, o);
  ASSERT_TRUE(p.ok()) << p.status();
  ASSERT_GE(p->crests.size(), 94u);
  ASSERT_GE(p->troughs.size(), 94u);
  const double offset = p->mean - kM;
  double worst = 0.0;
  for (const Peak& c : p->crests) {
    worst = std::max(worst, std::abs(c.amplitude + offset - kA));
    // The crest of a sin(omega t + phi) is at omega t + phi = pi/2 + 2 pi k.
    const double phase = std::remainder(kOmega * c.time_s + kPhi - 0.5 * kPi, 2.0 * kPi);
    EXPECT_LT(std::abs(phase), refine ? 1e-3 : 0.5 * kOmega * kDt + 1e-12) << c.time_s;
  }
  for (const Peak& t : p->troughs) worst = std::max(worst, std::abs(t.amplitude - offset - kA));
  std::printf("refine %d: %zu crests, %zu troughs, worst |amplitude - a| %.3e m (bound %.3e)\n",
              refine, p->crests.size(), p->troughs.size(), worst, bound);
  EXPECT_LT(worst, bound);
}

TEST(SineStatisticsTest, RefinedPeaksAllEqualTheAmplitude) { CheckPeaks(true, kRefinedPeakBound); }

TEST(SineStatisticsTest, RawSamplePeaksAreWithinTheSamplingBias) {
  CheckPeaks(false, kRawPeakBound);
}

TEST(SineStatisticsTest, TransientIsSkipped) {
  // A step of 100 m before t = 200 s: skipped, the statistics are those of the sine alone.
  Eigen::VectorXd x = Sine();
  const int skip = 4000;  // 200 s
  x.head(skip).array() += 100.0;
  SeriesOptions o;
  o.transient_s = skip * kDt;
  absl::StatusOr<SeriesStatistics> s = ComputeSeriesStatistics(kDt, x, o);
  ASSERT_TRUE(s.ok()) << s.status();
  EXPECT_EQ(s->samples, kN - skip);
  EXPECT_DOUBLE_EQ(s->start_time_s, skip * kDt);
  EXPECT_NEAR(s->duration_s, (kN - skip - 1) * kDt, 1e-9);
  const double mean_bound = kA / ((kN - skip) * std::sin(0.5 * kOmega * kDt));
  EXPECT_NEAR(s->mean, kM, mean_bound);
  EXPECT_LT(s->max, kM + kA + 1e-12);
  EXPECT_NEAR(s->mean_zero_crossing_period_s, 2.0 * kPi / kOmega,
              PeriodBound(s->zero_up_crossings));
}

}  // namespace
}  // namespace seaway::analysis
