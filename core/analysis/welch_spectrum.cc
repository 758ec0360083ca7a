#include "core/analysis/welch_spectrum.h"

#include <cmath>
#include <complex>
#include <unsupported/Eigen/FFT>
#include <vector>

#include "absl/strings/str_format.h"
#include "core/analysis/series_window.h"

namespace seaway::analysis {
namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr int kMinSegmentSamples = 8;
}  // namespace

absl::Status WelchOptions::Validate() const {
  if (segment_samples < kMinSegmentSamples) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "WelchOptions.segment_samples = %d: must be >= %d", segment_samples, kMinSegmentSamples));
  }
  return absl::OkStatus();
}

absl::StatusOr<ResponseSpectrum> EstimateResponseSpectrum(
    double dt_s, const Eigen::Ref<const Eigen::VectorXd>& values, const WelchOptions& options) {
  if (absl::Status s = options.Validate(); !s.ok()) return s;
  absl::StatusOr<AnalysisWindow> window =
      SelectAnalysisWindow(dt_s, values, options.transient_s, "WelchOptions");
  if (!window.ok()) return window.status();
  const Eigen::Index n = window->count;
  const Eigen::Index len = options.segment_samples;
  if (len > n) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "WelchOptions.segment_samples = %d: must be in [%d, %d], the samples analysed after the "
        "%g s transient",
        len, kMinSegmentSamples, n, options.transient_s));
  }
  const double mean = WindowMean(values, *window);
  const auto x = values.segment(window->first, n);

  const std::size_t size = static_cast<std::size_t>(len);
  std::vector<double> w(size);
  double u = 0.0;
  for (std::size_t k = 0; k < size; ++k) {
    w[k] = 0.5 * (1.0 - std::cos(2.0 * kPi * static_cast<double>(k) / static_cast<double>(len)));
    u += w[k] * w[k];
  }

  const Eigen::Index bins = len / 2 + 1;
  const Eigen::Index hop = len / 2;
  Eigen::VectorXd power = Eigen::VectorXd::Zero(bins);
  Eigen::FFT<double> fft;
  std::vector<double> segment(size);
  std::vector<std::complex<double>> spectrum;  // X_0 .. X_{L-1} (the full spectrum)
  int segments = 0;
  for (Eigen::Index start = 0; start + len <= n; start += hop) {
    for (std::size_t k = 0; k < size; ++k) {
      segment[k] = w[k] * (x(start + static_cast<Eigen::Index>(k)) - mean);
    }
    fft.fwd(spectrum, segment);
    for (Eigen::Index k = 0; k < bins; ++k) power(k) += std::norm(spectrum[k]);
    ++segments;
  }

  ResponseSpectrum r;
  r.segments = segments;
  r.d_omega_rad_s = 2.0 * kPi / (static_cast<double>(len) * dt_s);
  r.omega_rad_s =
      Eigen::VectorXd::LinSpaced(bins, 0.0, static_cast<double>(bins - 1) * r.d_omega_rad_s);
  r.density.resize(bins);
  const double scale = dt_s / (2.0 * kPi * segments * u);
  for (Eigen::Index k = 0; k < bins; ++k) {
    const bool single = k == 0 || 2 * k == len;
    r.density(k) = (single ? 1.0 : 2.0) * scale * power(k);
  }
  r.spectral_variance = r.density.sum() * r.d_omega_rad_s;
  r.variance = (x.array() - mean).square().mean();
  return r;
}

}  // namespace seaway::analysis
