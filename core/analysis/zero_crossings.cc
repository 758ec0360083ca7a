#include "core/analysis/zero_crossings.h"

#include <limits>

namespace seaway::analysis {

ZeroCrossings FindZeroCrossings(const Eigen::Ref<const Eigen::VectorXd>& values,
                                const AnalysisWindow& window, double level) {
  ZeroCrossings c;
  c.level = level;
  const Eigen::Index end = window.first + window.count;
  for (Eigen::Index i = window.first; i + 1 < end; ++i) {
    const double d0 = values(i) - level;
    const double d1 = values(i + 1) - level;
    const bool above0 = d0 >= 0.0;
    const bool above1 = d1 >= 0.0;
    if (above0 == above1) continue;
    // d0 and d1 differ in sign class, so d0 - d1 != 0 and the fraction is in [0, 1].
    const double t = (static_cast<double>(i) + d0 / (d0 - d1)) * window.dt_s;
    (above1 ? c.up : c.down).push_back(ZeroCrossing{i, t});
  }
  return c;
}

double MeanUpCrossingPeriod(const ZeroCrossings& crossings) {
  const std::size_t n = crossings.up.size();
  if (n < 2) return std::numeric_limits<double>::quiet_NaN();
  return (crossings.up.back().time_s - crossings.up.front().time_s) / static_cast<double>(n - 1);
}

}  // namespace seaway::analysis
