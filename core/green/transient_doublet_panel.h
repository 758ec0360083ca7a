#pragma once
// The memory part of a flat constant-strength DOUBLET panel (normal dipole sheet): the
// transient kernel G^F (transient_green_function.h) differentiated along the panel normal at
// the singularity point, integrated over the panel, with its field-point gradient and the time
// derivatives. Issue 6 (paper section 2.1, 2.4; docs/formulation.md section 3-5): the combined
// source-doublet hull panels and the shed wake panels (vortex rings) need it.
//
// Quantities, for a unit doublet density on panel S (unit normal n, corners counter-clockwise
// seen from the side n points to, as rankine_panel.h), a field point p, a lag t > 0 and a
// horizontal offset d (forward speed: d = (U t, 0); R, Z as transient_panel_integral.h):
//   potential     int_S dG^F/dn_q dS_q                    [1/s]
//   velocity      grad_p of potential                     [1/(m s)]
//   potential_t   int_S d/dt dG^F/dn_q dS_q               [1/s^2]
//   velocity_t    grad_p of potential_t                   [1/(m s^2)]
// No 1/(4 pi) and no sign (the callers' conventions: core/lifting/doublet_panel.h writes
// phi = (1/4 pi) int mu dG/dn_q dS, G = G0 delta + G^F; the memory term is then
// (1/4 pi) int_0^t dtau int mu(tau) dG^F/dn_q dS).
//
// How. G^F depends on q only through (x_q, y_q) - d and z_q + z_p, i.e. G^F(p, q) = H(p - q')
// with q' = M q = (x_q, y_q, -z_q) the image point and H harmonic wherever its third argument
// is negative. Then dG^F/dn_q = -(M n) . grad_p G^F, so
//   potential = -(M n) . int_S grad_p G^F dS       (the source panel's gradient integral,
//                                                   transient_panel_integral.h)
// and, S being a doublet sheet of normal M n on the image panel S' for the kernel H, the
// vortex-ring identity (Stokes' theorem with H harmonic on S') gives the velocity as a sum over
// the panel's edges e (direction t_e in the corner order, the image reversing the orientation):
//   velocity = - sum_e (M t_e) x int_e grad_p G^F dl     (transient_segment_integral.h)
// and the same with d/dt grad_p G^F for the _t kinds. Edges of neighbouring panels coincide, so
// a table builder can integrate each edge once (IntegrateTransientDoubletEdge below) and add it
// with opposite signs to the two panels.
//
// Accuracy: that of the two rules (panel: TransientPanelOptions, relative to the envelope
// scale of the gradient; edges: TransientSegmentOptions). Measured against finite differences
// of the source panel integral (moving the panel along its normal) and of the potential (moving
// the field point): tests/verification/transient_doublet_panel_test.cc.
// Limits: the panel must lie in z <= 0 and p below z = 0; t <= 0 gives zeros (as the kernel).

#include <Eigen/Core>

#include "core/green/transient_panel_integral.h"
#include "core/green/transient_segment_integral.h"

namespace seaway::green {

struct TransientDoubletIntegrals {
  double potential = 0.0;                                // 1/s
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();    // 1/(m s)
  double potential_t = 0.0;                              // 1/s^2
  Eigen::Vector3d velocity_t = Eigen::Vector3d::Zero();  // 1/(m s^2)
};

struct TransientDoubletOptions {
  TransientPanelOptions panel;      // the surface integral (potential kinds)
  TransientSegmentOptions segment;  // the edge integrals (velocity kinds)
};

// The velocity contribution of one straight edge from a to b (traversed in the panel's corner
// order): -(M t) x int grad_p G^F dl and the same for d/dt (t = (b - a) / |b - a|, M = diag(1,
// 1, -1)). The panel's velocity is the sum over its edges.
struct TransientDoubletEdge {
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();    // 1/(m s)
  Eigen::Vector3d velocity_t = Eigen::Vector3d::Zero();  // 1/(m s^2)
};
TransientDoubletEdge IntegrateTransientDoubletEdge(const Eigen::Vector3d& a,
                                                   const Eigen::Vector3d& b,
                                                   const Eigen::Vector3d& field_point,
                                                   const Eigen::Vector2d& offset, double t,
                                                   double g,
                                                   const TransientSegmentOptions& options = {},
                                                   TransientSegmentSummary* summary = nullptr);

// The potential kinds from a source panel's integrals of the same panel and point:
// potential = -(M n) . gradient, potential_t = -(M n) . gradient_t.
void DoubletPotentialFromSourceGradient(const Eigen::Vector3d& panel_normal,
                                        const TransientPanelIntegrals& source,
                                        TransientDoubletIntegrals* out);

// All four for one panel (MakeTransientPanel's corners and normal; a triangle's repeated
// corner gives a zero-length edge, which adds nothing).
TransientDoubletIntegrals IntegrateTransientDoubletPanel(const TransientPanel& panel,
                                                         const Eigen::Vector3d& field_point,
                                                         const Eigen::Vector2d& offset, double t,
                                                         double g,
                                                         const TransientDoubletOptions& options = {});

}  // namespace seaway::green
