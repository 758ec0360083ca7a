#include "core/analysis/series_statistics.h"

#include <cmath>

#include "core/analysis/peaks.h"
#include "core/analysis/zero_crossings.h"

namespace seaway::analysis {

absl::StatusOr<SeriesStatistics> ComputeSeriesStatistics(
    double dt_s, const Eigen::Ref<const Eigen::VectorXd>& values, const SeriesOptions& options) {
  absl::StatusOr<AnalysisWindow> window =
      SelectAnalysisWindow(dt_s, values, options.transient_s, "SeriesOptions");
  if (!window.ok()) return window.status();
  const auto x = values.segment(window->first, window->count);
  SeriesStatistics s;
  s.samples = window->count;
  s.start_time_s = window->start_time_s();
  s.duration_s = window->duration_s();
  s.mean = WindowMean(values, *window);
  s.std_dev = std::sqrt((x.array() - s.mean).square().mean());
  s.significant_amplitude = 2.0 * s.std_dev;
  s.min = x.minCoeff();
  s.max = x.maxCoeff();
  const ZeroCrossings crossings = FindZeroCrossings(values, *window, s.mean);
  s.zero_up_crossings = static_cast<int>(crossings.up.size());
  s.mean_zero_crossing_period_s = MeanUpCrossingPeriod(crossings);
  const PeakList peaks = FindPeaksInWindow(values, *window, crossings, options.refine_peaks);
  s.crests = static_cast<int>(peaks.crests.size());
  s.troughs = static_cast<int>(peaks.troughs.size());
  s.mean_highest_third_crest = MeanOfHighestThird(peaks.crests);
  s.mean_highest_third_trough = MeanOfHighestThird(peaks.troughs);
  return s;
}

}  // namespace seaway::analysis
