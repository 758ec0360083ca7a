#include "core/analysis/kolmogorov_smirnov.h"

#include <algorithm>
#include <cmath>

#include "absl/status/status.h"
#include "core/analysis/exceedance.h"

namespace seaway::analysis {
namespace {
constexpr double kPi = 3.14159265358979323846;
}  // namespace

double KolmogorovSmirnovPValue(double d, int n) {
  const double sn = std::sqrt(static_cast<double>(n));
  const double lambda = (sn + 0.12 + 0.11 / sn) * d;
  if (lambda <= 0.0) return 1.0;
  if (lambda < 1.18) {
    // 1 - Q_KS by the Jacobi theta form, which converges fast for small lambda:
    // 1 - Q = sqrt(2 pi) / lambda sum_{k>=1} exp(-(2k - 1)^2 pi^2 / (8 lambda^2)).
    const double y = std::exp(-kPi * kPi / (8.0 * lambda * lambda));
    const double cdf = std::sqrt(2.0 * kPi) / lambda * (y + std::pow(y, 9) + std::pow(y, 25));
    return std::clamp(1.0 - cdf, 0.0, 1.0);
  }
  const double x = std::exp(-2.0 * lambda * lambda);
  const double q = 2.0 * (x - std::pow(x, 4) + std::pow(x, 9));
  return std::clamp(q, 0.0, 1.0);
}

absl::StatusOr<KolmogorovSmirnovResult> KolmogorovSmirnovRayleigh(
    const std::vector<double>& amplitudes, double sigma) {
  if (amplitudes.empty()) {
    return absl::InvalidArgumentError("amplitudes: empty list, at least 1 peak is needed");
  }
  if (absl::Status s = CheckRayleighInputs(amplitudes, sigma); !s.ok()) return s;
  std::vector<double> a = amplitudes;
  std::sort(a.begin(), a.end());
  const double n = static_cast<double>(a.size());
  double d = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double z = a[i] / sigma;
    const double f = -std::expm1(-0.5 * z * z);  // 1 - RayleighExceedance, accurate near a = 0
    d = std::max({d, f - static_cast<double>(i) / n, static_cast<double>(i + 1) / n - f});
  }
  KolmogorovSmirnovResult r;
  r.n = static_cast<int>(a.size());
  r.statistic = d;
  r.p_value = KolmogorovSmirnovPValue(d, r.n);
  return r;
}

}  // namespace seaway::analysis
