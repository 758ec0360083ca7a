#pragma once
// The analysed part of a uniformly sampled time series, and the checks every analysis function
// applies to its input.
//
// A series is values x_i at t_i = i dt, i = 0..n-1 (t in seconds from the first sample; x in the
// channel's unit, e.g. m, rad, m/s^2). The analysis window drops the start-up transient: it is
// the samples with t_i >= transient_s (to a relative 1e-9 of dt, so transient_s = k dt keeps
// sample k).

#include <Eigen/Core>
#include <string_view>

#include "absl/status/statusor.h"

namespace seaway::analysis {

// Options shared by the statistics and peak functions (series_statistics.h, peaks.h).
struct SeriesOptions {
  // Start-up transient to skip, s: samples with t_i < transient_s are not analysed. Finite, in
  // [0, (n - 2) dt] (checked against the series by SelectAnalysisWindow).
  double transient_s = 0.0;
  // Refine each crest and trough by the parabola through the extreme sample and its two
  // neighbours (peaks.h). Without it a peak is the extreme sample, biased low by up to
  // (omega dt)^2 / 8 of its amplitude for a component of frequency omega (1.2% at the paper's
  // dt = 0.05 s for a 1 s period); with it the bias is O((omega dt)^4).
  bool refine_peaks = true;
};

struct AnalysisWindow {
  Eigen::Index first = 0;  // index of the first analysed sample
  Eigen::Index count = 0;  // analysed samples, >= 2
  double dt_s = 0.0;       // sample interval, s
  double start_time_s() const { return static_cast<double>(first) * dt_s; }
  // (count - 1) dt, s: the time from the first to the last analysed sample.
  double duration_s() const { return static_cast<double>(count - 1) * dt_s; }
};

// The mean of the analysed samples (two-pass accurate sum), in the unit of x.
double WindowMean(const Eigen::Ref<const Eigen::VectorXd>& values, const AnalysisWindow& window);

// Checks the series and selects the analysis window. InvalidArgumentError when:
//   dt_s is not finite and > 0;
//   values has fewer than 2 samples;
//   a value is not finite (the message names the first such index and its time);
//   transient_s is not finite and in [0, (n - 2) dt] (at least 2 samples must remain).
// options_name names the options struct holding transient_s in messages ("SeriesOptions").
absl::StatusOr<AnalysisWindow> SelectAnalysisWindow(double dt_s,
                                                    const Eigen::Ref<const Eigen::VectorXd>& values,
                                                    double transient_s,
                                                    std::string_view options_name);

}  // namespace seaway::analysis
