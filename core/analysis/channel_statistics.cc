#include "core/analysis/channel_statistics.h"

#include <cmath>
#include <utility>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"

namespace seaway::analysis {

ChannelStatistics MakeChannelStatistics(std::string name, std::string unit,
                                        const SeriesStatistics& statistics) {
  ChannelStatistics c;
  c.name = std::move(name);
  c.unit = std::move(unit);
  c.mean = statistics.mean;
  c.std_dev = statistics.std_dev;
  c.significant_amplitude = statistics.significant_amplitude;
  c.min = statistics.min;
  c.max = statistics.max;
  c.crests = statistics.crests;
  c.troughs = statistics.troughs;
  return c;
}

absl::StatusOr<ChannelStatistics> ComputeChannelStatistics(
    std::string name, std::string unit, double dt_s,
    const Eigen::Ref<const Eigen::VectorXd>& values, const SeriesOptions& options) {
  absl::StatusOr<SeriesStatistics> s = ComputeSeriesStatistics(dt_s, values, options);
  if (!s.ok()) {
    return absl::Status(s.status().code(),
                        absl::StrCat("channel ", name, ": ", s.status().message()));
  }
  return MakeChannelStatistics(std::move(name), std::move(unit), *s);
}

absl::StatusOr<double> StandardDeviationRatio(double sigma_response, double sigma_wave) {
  if (!(std::isfinite(sigma_wave) && sigma_wave > 0.0)) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "sigma_wave = %g: the wave's standard deviation must be finite and > 0", sigma_wave));
  }
  if (!(std::isfinite(sigma_response) && sigma_response >= 0.0)) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "sigma_response = %g: the response's standard deviation must be finite and >= 0",
        sigma_response));
  }
  return sigma_response / sigma_wave;
}

}  // namespace seaway::analysis
