// core/analysis refuses bad input with InvalidArgumentError naming the field, its value and the
// allowed range: empty or one-sample series, dt <= 0, non-finite samples (by index and time),
// a transient as long as the series, Welch segments longer than the analysed samples, and bad
// Rayleigh references.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/analysis/channel_statistics.h"
#include "core/analysis/exceedance.h"
#include "core/analysis/kolmogorov_smirnov.h"
#include "core/analysis/peaks.h"
#include "core/analysis/series_statistics.h"
#include "core/analysis/welch_spectrum.h"
#include "tests/support/status_matchers.h"

namespace seaway::analysis {
namespace {

using ::seaway::test_support::IsErrorWithMessage;
using ::testing::HasSubstr;

Eigen::VectorXd Ramp(int n) { return Eigen::VectorXd::LinSpaced(n, -1.0, 1.0); }

TEST(AnalysisInputTest, RejectsEmptyAndSingleSampleSeries) {
  EXPECT_THAT(ComputeSeriesStatistics(0.1, Eigen::VectorXd(), SeriesOptions{}),
              IsErrorWithMessage(HasSubstr("values: the series has 0 samples, at least 2")));
  EXPECT_THAT(FindPeaks(0.1, Eigen::VectorXd::Ones(1), SeriesOptions{}),
              IsErrorWithMessage(HasSubstr("the series has 1 sample, at least 2")));
  EXPECT_EQ(ComputeSeriesStatistics(0.1, Eigen::VectorXd(), SeriesOptions{}).status().code(),
            absl::StatusCode::kInvalidArgument);
}

TEST(AnalysisInputTest, RejectsNonPositiveOrNonFiniteDt) {
  for (double dt : {0.0, -0.05, std::numeric_limits<double>::quiet_NaN()}) {
    EXPECT_THAT(ComputeSeriesStatistics(dt, Ramp(10), SeriesOptions{}),
                IsErrorWithMessage(HasSubstr("dt_s = "), HasSubstr("must be finite and > 0")));
  }
  EXPECT_THAT(ComputeSeriesStatistics(-0.05, Ramp(10), SeriesOptions{}),
              IsErrorWithMessage(HasSubstr("dt_s = -0.05 s")));
}

TEST(AnalysisInputTest, NamesTheFirstNonFiniteSampleByIndexAndTime) {
  Eigen::VectorXd x = Ramp(100);
  x(37) = std::numeric_limits<double>::quiet_NaN();
  x(50) = std::numeric_limits<double>::infinity();
  EXPECT_THAT(ComputeSeriesStatistics(0.5, x, SeriesOptions{}),
              IsErrorWithMessage(HasSubstr("values[37] = nan (t = 18.5 s)"),
                                 HasSubstr("every sample must be finite")));
  WelchOptions w;
  w.segment_samples = 16;
  EXPECT_THAT(EstimateResponseSpectrum(0.5, x, w), IsErrorWithMessage(HasSubstr("values[37]")));
}

TEST(AnalysisInputTest, RejectsATransientThatLeavesFewerThanTwoSamples) {
  SeriesOptions o;
  o.transient_s = 10.0;  // 100 samples at 0.1 s last 9.9 s
  EXPECT_THAT(ComputeSeriesStatistics(0.1, Ramp(100), o),
              IsErrorWithMessage(HasSubstr("SeriesOptions.transient_s = 10 s"),
                                 HasSubstr("in [0, 9.8] s"), HasSubstr("of the 100 samples")));
  o.transient_s = -1.0;
  EXPECT_THAT(FindPeaks(0.1, Ramp(100), o),
              IsErrorWithMessage(HasSubstr("SeriesOptions.transient_s = -1 s")));
  o.transient_s = 9.8;  // the last 2 samples remain
  absl::StatusOr<SeriesStatistics> s = ComputeSeriesStatistics(0.1, Ramp(100), o);
  ASSERT_TRUE(s.ok()) << s.status();
  EXPECT_EQ(s->samples, 2);
}

TEST(AnalysisInputTest, RejectsWelchSegmentsLongerThanTheAnalysedSeries) {
  WelchOptions w;
  w.segment_samples = 128;
  w.transient_s = 5.0;  // 100 samples at 0.1 s, 50 left
  EXPECT_THAT(EstimateResponseSpectrum(0.1, Ramp(100), w),
              IsErrorWithMessage(HasSubstr("WelchOptions.segment_samples = 128"),
                                 HasSubstr("must be in [8, 50]")));
  w.segment_samples = 4;
  EXPECT_THAT(EstimateResponseSpectrum(0.1, Ramp(100), w),
              IsErrorWithMessage(HasSubstr("WelchOptions.segment_samples = 4: must be >= 8")));
  w.segment_samples = 16;
  w.transient_s = 20.0;
  EXPECT_THAT(EstimateResponseSpectrum(0.1, Ramp(100), w),
              IsErrorWithMessage(HasSubstr("WelchOptions.transient_s = 20 s")));
}

TEST(AnalysisInputTest, RejectsBadRayleighReferences) {
  EXPECT_THAT(MakeExceedanceDistribution({1.0, 2.0}, 0.0),
              IsErrorWithMessage(HasSubstr("sigma = 0"), HasSubstr("finite and > 0")));
  EXPECT_THAT(MakeExceedanceDistribution({1.0, -2.0}, 1.0),
              IsErrorWithMessage(HasSubstr("amplitudes[1] = -2"), HasSubstr(">= 0")));
  EXPECT_THAT(KolmogorovSmirnovRayleigh({}, 1.0),
              IsErrorWithMessage(HasSubstr("amplitudes: empty list")));
  EXPECT_THAT(KolmogorovSmirnovRayleigh({1.0}, -1.0), IsErrorWithMessage(HasSubstr("sigma = -1")));
  absl::StatusOr<ExceedanceDistribution> empty = MakeExceedanceDistribution({}, 1.0);
  ASSERT_TRUE(empty.ok());
  EXPECT_TRUE(empty->amplitude.empty());
}

TEST(AnalysisInputTest, RatioNeedsAWaveWithVariance) {
  EXPECT_THAT(StandardDeviationRatio(1.0, 0.0),
              IsErrorWithMessage(HasSubstr("sigma_wave = 0"), HasSubstr("finite and > 0")));
  EXPECT_THAT(StandardDeviationRatio(-1.0, 1.0),
              IsErrorWithMessage(HasSubstr("sigma_response = -1")));
  absl::StatusOr<double> r = StandardDeviationRatio(3.0, 1.5);
  ASSERT_TRUE(r.ok());
  EXPECT_DOUBLE_EQ(*r, 2.0);
}

TEST(AnalysisInputTest, ChannelErrorsNameTheChannel) {
  EXPECT_THAT(ComputeChannelStatistics("accel_z_bow", "m/s^2", 0.0, Ramp(10), SeriesOptions{}),
              IsErrorWithMessage(HasSubstr("channel accel_z_bow: dt_s = 0 s")));
}

TEST(AnalysisInputTest, ChannelRowCopiesTheStatistics) {
  Eigen::VectorXd x(8);
  x << 0.0, 1.0, 0.0, -1.0, 0.0, 1.0, 0.0, -1.0;
  absl::StatusOr<ChannelStatistics> c =
      ComputeChannelStatistics("heave", "m", 0.25, x, SeriesOptions{});
  ASSERT_TRUE(c.ok()) << c.status();
  EXPECT_EQ(c->name, "heave");
  EXPECT_EQ(c->unit, "m");
  EXPECT_DOUBLE_EQ(c->mean, 0.0);
  EXPECT_DOUBLE_EQ(c->std_dev, std::sqrt(0.5));
  EXPECT_DOUBLE_EQ(c->significant_amplitude, 2.0 * std::sqrt(0.5));
  EXPECT_DOUBLE_EQ(c->min, -1.0);
  EXPECT_DOUBLE_EQ(c->max, 1.0);
  // A sample at the mean counts as above it (zero_crossings.h): the up-crossing is 3-4 and the
  // down-crossings 2-3 and 6-7, so one crest (samples 4-6) and one trough (sample 3); the
  // half-cycles before sample 3 and after sample 6 are incomplete.
  EXPECT_EQ(c->crests, 1);
  EXPECT_EQ(c->troughs, 1);
}

}  // namespace
}  // namespace seaway::analysis
