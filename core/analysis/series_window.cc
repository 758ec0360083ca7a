#include "core/analysis/series_window.h"

#include <cmath>

#include "absl/status/status.h"
#include "absl/strings/str_format.h"

namespace seaway::analysis {

absl::StatusOr<AnalysisWindow> SelectAnalysisWindow(double dt_s,
                                                    const Eigen::Ref<const Eigen::VectorXd>& values,
                                                    double transient_s,
                                                    std::string_view options_name) {
  if (!(std::isfinite(dt_s) && dt_s > 0.0)) {
    return absl::InvalidArgumentError(
        absl::StrFormat("dt_s = %g s: the sample interval must be finite and > 0", dt_s));
  }
  const Eigen::Index n = values.size();
  if (n < 2) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "values: the series has %d sample%s, at least 2 are needed", n, n == 1 ? "" : "s"));
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!std::isfinite(values(i))) {
      return absl::InvalidArgumentError(
          absl::StrFormat("values[%d] = %g (t = %g s): every sample must be finite", i, values(i),
                          static_cast<double>(i) * dt_s));
    }
  }
  const double last_allowed_s = static_cast<double>(n - 2) * dt_s;
  if (!(std::isfinite(transient_s) && transient_s >= 0.0 &&
        transient_s <= last_allowed_s + 1e-9 * dt_s)) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "%s.transient_s = %g s: must be finite and in [0, %g] s, so that at least 2 of the %d "
        "samples (dt %g s, %g s long) remain",
        options_name, transient_s, last_allowed_s, n, dt_s, static_cast<double>(n - 1) * dt_s));
  }
  AnalysisWindow w;
  w.dt_s = dt_s;
  w.first = static_cast<Eigen::Index>(std::ceil(transient_s / dt_s - 1e-9));
  if (w.first < 0) w.first = 0;
  if (w.first > n - 2) w.first = n - 2;
  w.count = n - w.first;
  return w;
}

double WindowMean(const Eigen::Ref<const Eigen::VectorXd>& values, const AnalysisWindow& window) {
  const auto x = values.segment(window.first, window.count);
  const double first_pass = x.mean();
  // A second pass removes the rounding of the first when |mean| >> std (e.g. a heave record
  // around a sinkage).
  return first_pass + (x.array() - first_pass).mean();
}

}  // namespace seaway::analysis
