#include "core/green/transient_doublet_panel.h"

#include <Eigen/Geometry>

namespace seaway::green {
namespace {

// M v: the reflection in z = 0.
Eigen::Vector3d Reflect(const Eigen::Vector3d& v) { return Eigen::Vector3d(v.x(), v.y(), -v.z()); }

}  // namespace

TransientDoubletEdge IntegrateTransientDoubletEdge(const Eigen::Vector3d& a,
                                                   const Eigen::Vector3d& b,
                                                   const Eigen::Vector3d& field_point,
                                                   const Eigen::Vector2d& offset, double t,
                                                   double g,
                                                   const TransientSegmentOptions& options,
                                                   TransientSegmentSummary* summary) {
  TransientDoubletEdge edge;
  if (summary != nullptr) *summary = TransientSegmentSummary{};
  const double length = (b - a).norm();
  if (!(length > 0.0)) return edge;
  const TransientSegmentIntegrals line =
      IntegrateTransientSegment(a, b, field_point, offset, t, g, options, summary);
  const Eigen::Vector3d image_direction = Reflect((b - a) / length);
  edge.velocity = -image_direction.cross(line.gradient);
  edge.velocity_t = -image_direction.cross(line.gradient_t);
  return edge;
}

void DoubletPotentialFromSourceGradient(const Eigen::Vector3d& panel_normal,
                                        const TransientPanelIntegrals& source,
                                        TransientDoubletIntegrals* out) {
  const Eigen::Vector3d image_normal = Reflect(panel_normal);
  out->potential = -image_normal.dot(source.gradient);
  out->potential_t = -image_normal.dot(source.gradient_t);
}

TransientDoubletIntegrals IntegrateTransientDoubletPanel(const TransientPanel& panel,
                                                         const Eigen::Vector3d& field_point,
                                                         const Eigen::Vector2d& offset, double t,
                                                         double g,
                                                         const TransientDoubletOptions& options) {
  TransientDoubletIntegrals out;
  if (panel.corner_count == 0 || !(t > 0.0)) return out;
  const TransientPanelResult surface =
      IntegrateTransientPanel(panel, field_point, offset, t, g, options.panel);
  DoubletPotentialFromSourceGradient(panel.normal, surface.integrals, &out);
  for (int c = 0; c < 4; ++c) {
    const Eigen::Vector3d& a = panel.corners[static_cast<std::size_t>(c)];
    const Eigen::Vector3d& b = panel.corners[static_cast<std::size_t>((c + 1) % 4)];
    const TransientDoubletEdge e =
        IntegrateTransientDoubletEdge(a, b, field_point, offset, t, g, options.segment);
    out.velocity += e.velocity;
    out.velocity_t += e.velocity_t;
  }
  return out;
}

}  // namespace seaway::green
