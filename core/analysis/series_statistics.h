#pragma once
// Statistics of one uniformly sampled channel over its analysis window (series_window.h): the
// quantities of the paper's section 3 (standard deviations, Fig. 5-6; peaks, Fig. 7-9).
//
// Definitions (x in the channel's unit, over the N analysed samples):
//   mean      m = (1/N) sum x_i
//   std_dev   sigma = sqrt((1/N) sum (x_i - m)^2)   (about the mean, divisor N: the same variance
//             the response spectrum integrates to, welch_spectrum.h)
//   significant_amplitude = 2 sigma: the significant amplitude of a narrow-band Gaussian
//             signal, H_1/3 / 2 with H_1/3 = 4 sqrt(m0) (m0 = sigma^2). This is the definition
//             Seaway reports; it needs no peak counting and is what "significant amplitude"
//             means in seakeeping tables.
//   mean_highest_third_crest / _trough: the counted alternative, the mean of the highest third
//             of the crest / trough amplitudes (peaks.h, MeanOfHighestThird); equal to
//             2.0022 sigma for Rayleigh peaks, lower for broad-band or nonlinear signals.
//   min, max  the extreme samples (not refined)
//   zero_up_crossings and mean_zero_crossing_period_s: up-crossings of the mean and their mean
//             period (zero_crossings.h; NaN with fewer than 2 up-crossings).

#include <Eigen/Core>

#include "absl/status/statusor.h"
#include "core/analysis/series_window.h"

namespace seaway::analysis {

struct SeriesStatistics {
  Eigen::Index samples = 0;                // N, analysed samples
  double start_time_s = 0.0;               // t of the first analysed sample, s
  double duration_s = 0.0;                 // (N - 1) dt, s
  double mean = 0.0;                       // unit of x
  double std_dev = 0.0;                    // unit of x
  double significant_amplitude = 0.0;      // 2 std_dev, unit of x
  double mean_highest_third_crest = 0.0;   // unit of x; NaN without crests
  double mean_highest_third_trough = 0.0;  // unit of x (a positive depth); NaN without troughs
  double min = 0.0;                        // unit of x
  double max = 0.0;                        // unit of x
  int zero_up_crossings = 0;
  double mean_zero_crossing_period_s = 0.0;  // s; NaN with fewer than 2 up-crossings
  int crests = 0;
  int troughs = 0;
};

// Statistics of x_i at t_i = i dt (dt_s > 0, s). Errors as SelectAnalysisWindow.
absl::StatusOr<SeriesStatistics> ComputeSeriesStatistics(
    double dt_s, const Eigen::Ref<const Eigen::VectorXd>& values, const SeriesOptions& options);

}  // namespace seaway::analysis
