#pragma once
// Line integrals of the transient (memory) kernel G^F (transient_green_function.h) along one
// straight segment q(s) = a + s (b - a), s in [0, 1], for a field point p, a lag t and a
// horizontal offset d = (dx, dy) added by the caller (forward speed: d = (U t, 0)):
//   R = |(x_p - x_q + dx, y_p - y_q + dy)|,  Z = z_p + z_q,  r' = sqrt(R^2 + Z^2)
//   potential    int G^F dl_q                                   [1/s]
//   gradient     int grad_p G^F dl_q                            [1/(m s)]
//   potential_t  int dG^F/dt dl_q                               [1/s^2]
//   gradient_t   int d/dt grad_p G^F dl_q (at fixed offset)     [1/(m s^2)]
// Users: the forward-speed waterline term (core/bem/waterline_table.h, segments on z = 0) and
// the edges of doublet panels (core/green/transient_doublet_panel.h, the vortex-ring form of a
// memory doublet), which lie anywhere below the free surface.
//
// Frame: ship axes, metres, z up, fluid z < 0. The segment must lie in z <= 0 (ends up to
// 1e-9 of its length above are taken as on z = 0) and the field point below z = 0 (so Z < 0 on
// the whole segment); otherwise, and for t < 0, a zero-length segment or g <= 0, all zeros. t = 0 gives the lag-0 limits: potential and gradient 0 (G^F
// vanishes at zero lag), the _t kinds the closed form dG^F/dt(t = 0) = 2 g |Z| / r'^3 and its
// gradient, as evaluated by the kernel.
//
// Quadrature: adaptive Gauss-Kronrod (the 7-point Gauss-Legendre rule embedded in the 15-point
// Kronrod rule) on sub-intervals. An a-priori split from the kernel's phase and distance bounds
// (transient_panel_integral.h: the phase g t^2 R / (4 r'^2) changes at most at kappa =
// g t^2 / (4 r'^2) per metre, the prefactors on the length r'; r' is measured from the shifted
// field point to the IMAGE of the segment), then bisection of the worst sub-interval until
// every output's summed |K15 - G7| is below tolerance x its envelope scale (the segment
// integral of the envelope of the output's oscillation in t, transient_panel_integral.h), or
// max_intervals is reached (summary.capped). Measured error: docs/theory.md section 4.5 (the
// waterline case) and tests/verification/transient_doublet_panel_test.cc (segments at depth).
// Allocation: one heap vector of intervals per call. Thread-safe.

#include <Eigen/Core>

#include "absl/status/status.h"

namespace seaway::green {

struct TransientSegmentIntegrals {
  double potential = 0.0;                                // int G^F dl,               1/s
  Eigen::Vector3d gradient = Eigen::Vector3d::Zero();    // int grad_p G^F dl,        1/(m s)
  double potential_t = 0.0;                              // int dG^F/dt dl,           1/s^2
  Eigen::Vector3d gradient_t = Eigen::Vector3d::Zero();  // int d/dt grad_p G^F dl,   1/(m s^2)
};

struct TransientSegmentSummary {
  int kernel_evaluations = 0;
  int intervals = 0;    // sub-intervals at the end
  bool capped = false;  // max_intervals reached before the tolerance
};

struct TransientSegmentOptions {
  // Target error of each output relative to its envelope scale, in [1e-12, 0.1].
  double tolerance = 1e-7;
  // Cap on the sub-intervals of one integral, in [1, 4096].
  int max_intervals = 512;
  absl::Status Validate() const;
};

// The adaptive rule (header comment). start, end, field_point: metres; offset: metres; t: s;
// g: m/s^2.
TransientSegmentIntegrals IntegrateTransientSegment(const Eigen::Vector3d& start,
                                                    const Eigen::Vector3d& end,
                                                    const Eigen::Vector3d& field_point,
                                                    const Eigen::Vector2d& offset, double t,
                                                    double g,
                                                    const TransientSegmentOptions& options = {},
                                                    TransientSegmentSummary* summary = nullptr);

}  // namespace seaway::green
