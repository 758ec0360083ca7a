#pragma once
// Response spectrum of a sampled series by Welch's method: the analysis window (after the
// transient) cut into segments of L samples with 50% overlap, each with its mean removed (the
// mean of the whole window, so the spectrum integrates to the variance about that mean),
// multiplied by the periodic Hann window w_n = (1 - cos(2 pi n / L)) / 2, n = 0..L-1,
// transformed, and the periodograms averaged. Segments start at s = 0, L/2, 2 (L/2), ...
// (L/2 = floor(L / 2)) while s + L <= N; samples after the last whole segment are not used.
//
// One-sided spectral density in rad/s, S(omega_k) at omega_k = k d_omega, k = 0..floor(L/2),
// d_omega = 2 pi / (L dt):
//   S_k = c_k dt / (2 pi K U) sum_segments |X_k|^2,
//   X_k = sum_n w_n (x_{s+n} - m) exp(-2 pi i k n / L),
//   U = sum_n w_n^2, K = number of segments, c_k = 1 at k = 0 and at k = L/2 (L even), else 2.
// Unit: (unit of x)^2 s / rad. By Parseval the rectangle sum
//   sum_k S_k d_omega = (1 / K) sum_segments (sum_n w_n^2 (x_{s+n} - m)^2) / U
// is exactly the window-weighted mean square of the segments, which for a stationary series
// estimates the variance (spectral_variance against variance in the summary; they differ by the
// record's non-stationarity and the samples that fall under the window's tails).
// Resolution d_omega; the Hann main lobe is 2 d_omega half-wide, so lines closer than about
// 4 d_omega merge. The relative random error of each S_k is about 1.03 / sqrt(K) for a Gaussian
// series (50%-overlapped Hann segments correlate by 0.17 in power: variance (1 + 2 0.17^2) / K,
// Welch 1967).

#include <Eigen/Core>

#include "absl/status/status.h"
#include "absl/status/statusor.h"

namespace seaway::analysis {

struct WelchOptions {
  // L, samples per segment, in [8, N] (N = analysed samples; checked against the series).
  // Any length; powers of two transform fastest.
  int segment_samples = 1024;
  // Start-up transient to skip, s, as SeriesOptions::transient_s.
  double transient_s = 0.0;
  // Checks what does not need the series: segment_samples >= 8.
  absl::Status Validate() const;
};

struct ResponseSpectrum {
  Eigen::VectorXd omega_rad_s;     // floor(L/2) + 1 frequencies k d_omega, rad/s
  Eigen::VectorXd density;         // S(omega), same size, (unit of x)^2 s / rad, one-sided
  double d_omega_rad_s = 0.0;      // 2 pi / (L dt), rad/s
  int segments = 0;                // K
  double variance = 0.0;           // of the analysed samples about their mean, (unit of x)^2
  double spectral_variance = 0.0;  // sum_k S_k d_omega, (unit of x)^2
};

// Welch estimate of x_i at t_i = i dt (dt_s > 0, s). InvalidArgumentError as
// SelectAnalysisWindow, or when segment_samples is not in [8, N].
absl::StatusOr<ResponseSpectrum> EstimateResponseSpectrum(
    double dt_s, const Eigen::Ref<const Eigen::VectorXd>& values, const WelchOptions& options);

}  // namespace seaway::analysis
