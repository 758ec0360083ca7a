#pragma once
// Crossings of a level (the mean of the analysis window) by a sampled series.
//
// With d_i = x_i - level, a sample is "above" when d_i >= 0 and "below" when d_i < 0, so the
// two classes alternate and a sample exactly at the level counts as above:
//   up-crossing   between samples i and i + 1 when d_i < 0 <= d_{i+1},
//   down-crossing between samples i and i + 1 when d_{i+1} < 0 <= d_i.
// The crossing time is the zero of the chord through the two samples,
//   t = t_i + dt d_i / (d_i - d_{i+1}),
// which for a component A sin(omega t) is off by at most (omega dt)^2 dt / 6 (the cubic term of
// the sine over one interval divided by its slope).

#include <Eigen/Core>
#include <vector>

#include "core/analysis/series_window.h"

namespace seaway::analysis {

struct ZeroCrossing {
  Eigen::Index before = 0;  // the crossing lies between samples `before` and `before + 1`
  double time_s = 0.0;      // t of the crossing (chord zero), s from the first sample
};

struct ZeroCrossings {
  double level = 0.0;              // the level crossed, unit of x
  std::vector<ZeroCrossing> up;    // in time order
  std::vector<ZeroCrossing> down;  // in time order
};

// Contract: window comes from SelectAnalysisWindow for these values (finite samples).
ZeroCrossings FindZeroCrossings(const Eigen::Ref<const Eigen::VectorXd>& values,
                                const AnalysisWindow& window, double level);

// Mean zero up-crossing period, s: (t_last - t_first) / (count - 1) over the up-crossings;
// NaN when there are fewer than 2.
double MeanUpCrossingPeriod(const ZeroCrossings& crossings);

}  // namespace seaway::analysis
