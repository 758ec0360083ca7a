#include "core/waves/quadrature.h"

namespace seaway::waves::internal {
namespace {

GaussLegendre16 MakeRule() {
  constexpr double kPi = 3.14159265358979323846;
  constexpr int n = GaussLegendre16::kPoints;
  GaussLegendre16 rule{};
  for (int i = 0; i < n; ++i) {
    double t = std::cos(kPi * (i + 0.75) / (n + 0.5));
    double dp = 1.0;
    for (int iteration = 0; iteration < 100; ++iteration) {
      double p0 = 1.0;
      double p1 = t;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2 * k - 1) * t * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (t * p1 - p0) / (t * t - 1.0);
      const double step = p1 / dp;
      t -= step;
      if (std::abs(step) < 1e-16) break;
    }
    rule.x[i] = t;
    rule.w[i] = 2.0 / ((1.0 - t * t) * dp * dp);
  }
  return rule;
}

}  // namespace

const GaussLegendre16& GaussLegendreRule() {
  static const GaussLegendre16 rule = MakeRule();
  return rule;
}

}  // namespace seaway::waves::internal
