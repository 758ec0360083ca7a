#pragma once
// One row of a run's statistics table (one output channel: a motion, an acceleration at a point,
// the wave elevation), the form the server streams at the end of a run, and the paper's Fig. 5-6
// ratio of a response's standard deviation to that of the wave.

#include <Eigen/Core>
#include <string>

#include "absl/status/statusor.h"
#include "core/analysis/series_statistics.h"
#include "core/analysis/series_window.h"

namespace seaway::analysis {

struct ChannelStatistics {
  std::string name;                    // channel name, e.g. "heave", "accel_z_bow"
  std::string unit;                    // unit of the channel's values, e.g. "m", "rad", "m/s^2"
  double mean = 0.0;                   // unit
  double std_dev = 0.0;                // unit, about the mean (series_statistics.h)
  double significant_amplitude = 0.0;  // 2 std_dev, unit
  double min = 0.0;                    // unit
  double max = 0.0;                    // unit
  int crests = 0;                      // peaks.h definitions
  int troughs = 0;
};

// The table row of statistics already computed for a channel.
ChannelStatistics MakeChannelStatistics(std::string name, std::string unit,
                                        const SeriesStatistics& statistics);

// ComputeSeriesStatistics and MakeChannelStatistics in one; errors as ComputeSeriesStatistics,
// prefixed with "channel <name>: ".
absl::StatusOr<ChannelStatistics> ComputeChannelStatistics(
    std::string name, std::string unit, double dt_s,
    const Eigen::Ref<const Eigen::VectorXd>& values, const SeriesOptions& options);

// sigma_response / sigma_wave (the paper's Fig. 5-6; dimension unit of response / unit of wave,
// e.g. heave m/m, pitch rad/m, acceleration (m/s^2)/m). InvalidArgumentError when sigma_wave is
// not finite and > 0 or sigma_response is not finite and >= 0.
absl::StatusOr<double> StandardDeviationRatio(double sigma_response, double sigma_wave);

}  // namespace seaway::analysis
