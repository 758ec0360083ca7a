#include "core/green/rankine_panel.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "core/green/rankine_far_field.h"

namespace seaway::green {
namespace {

// A field point within this fraction of the panel diameter from the plane is on the plane.
// Below it the z-terms (z D, |z| in N_k) are under 1e-13 relative; snapping makes the limits
// above exact instead of depending on the sign of a round-off z.
constexpr double kOnPlaneFraction = 1e-13;
// An edge of length below this fraction of the diameter is a collapsed corner (degenerate quad).
constexpr double kCollapsedEdgeFraction = 1e-14;

// The exact edge sums over the prepared panel.
RankinePanelIntegrals ExactEdgeSums(const RankinePanelFrame& frame,
                                    const Eigen::Vector3d& field_point) {
  RankinePanelIntegrals out;
  const int nc = frame.corner_count;
  const Eigen::Vector3d& normal = frame.normal;
  const double diameter = frame.diameter;
  const std::array<Eigen::Vector3d, 4>& plane = frame.plane;  // relative to the centre, m

  // Corners relative to p, projected onto the mean plane; z = height of p above that plane.
  Eigen::Vector3d pc = field_point - frame.centre;  // metres, p relative to the centre
  double z = normal.dot(pc);
  if (std::abs(z) <= kOnPlaneFraction * diameter) {
    pc -= z * normal;
    z = 0.0;
  }
  const double abs_z = std::abs(z);
  const double sigma = z < 0.0 ? -1.0 : 1.0;  // z = 0: the limit from the side n points to
  std::array<Eigen::Vector3d, 4> rel;         // q_k - p, metres
  std::array<double, 4> dist;                 // |q_k - p|, metres
  for (int k = 0; k < nc; ++k) {
    rel[k] = plane[k] - pc;
    dist[k] = rel[k].norm();
  }

  double edge_sum_hq = 0.0;                               // sum_k h_k Q_k, metres
  Eigen::Vector3d edge_sum_mq = Eigen::Vector3d::Zero();  // sum_k m_k Q_k
  double dipole = 0.0;
  Eigen::Vector3d ring = Eigen::Vector3d::Zero();  // sum_k int_edge dl x (p - q)/r^3, 1/m
  for (int k = 0; k < nc; ++k) {
    const Eigen::Vector3d& a = rel[k];  // q_a - p
    const Eigen::Vector3d& b = rel[(k + 1) % nc];
    const double ra = dist[k], rb = dist[(k + 1) % nc];
    // From the corners, not b - a: far away a and b are long and nearly parallel.
    const Eigen::Vector3d edge = plane[(k + 1) % nc] - plane[k];
    const double d = edge.norm();
    if (d <= kCollapsedEdgeFraction * diameter) continue;
    const Eigen::Vector3d t = edge / d;         // unit tangent
    const Eigen::Vector3d m = t.cross(normal);  // unit in-plane normal, out of the panel
    const double h = a.dot(m);                  // > 0 when p's projection is on the inner side
    const Eigen::Vector3d axb = a.cross(edge);  // = a x b, without the far-field cancellation
    const double cross2 = axb.squaredNorm();
    const double dot = a.dot(b);
    // p on the segment itself (only possible with z = 0): the singular edge is omitted.
    const bool on_segment = cross2 <= 1e-28 * ra * ra * rb * rb && dot <= 0.0;
    if (on_segment) continue;

    // Q_k = int_edge 1/r dl = log((ra + rb + d)/(ra + rb - d)); ra + rb - d without cancellation
    // from the along-edge coordinates ua = (p - q_a).t, ub = ua - d and w^2 = distance^2 to line.
    const double ua = -a.dot(t), ub = -b.dot(t);
    const double w2 = std::max(0.0, (a + ua * t).squaredNorm());
    const double ra_minus_ua = ua > 0.0 ? w2 / (ra + ua) : ra - ua;
    const double rb_plus_ub = ub < 0.0 ? w2 / (rb - ub) : rb + ub;
    const double gap = ra_minus_ua + rb_plus_ub;  // ra + rb - d >= 0
    const double q = std::log1p(2.0 * d / gap);
    edge_sum_hq += h * q;
    edge_sum_mq += q * m;

    // ra rb + a.b without cancellation when the edge subtends an obtuse angle at p.
    const double rr = ra * rb;
    const double rr_plus_dot = dot >= 0.0 ? rr + dot : cross2 / (rr - dot);
    // Solid angle of the triangle (projection of p, q_a, q_b) seen from p (Van Oosterom &
    // Strackee with the common factor |z| removed); each term lies in (-pi, pi).
    const double ck = normal.dot(axb);
    dipole += 2.0 * std::atan2(sigma * ck, rr_plus_dot + abs_z * (ra + rb));
    // Biot-Savart of the straight segment: (r1 x r2)(|r1| + |r2|)/(|r1||r2|(|r1||r2| + r1.r2))
    // with r1 = -a, r2 = -b, so r1 x r2 = a x b.
    if (rr_plus_dot > 0.0 && rr > 0.0) ring += axb * ((ra + rb) / (rr * rr_plus_dot));
  }
  out.dipole = dipole;
  out.source = edge_sum_hq - z * dipole;
  out.source_gradient = -edge_sum_mq - dipole * normal;
  out.dipole_gradient = -ring;
  return out;
}

}  // namespace

RankinePanelIntegrals IntegrateRankinePanel(const RankinePanelFrame& frame,
                                            const Eigen::Vector3d& field_point) {
  const double ratio = (field_point - frame.centre).norm() / frame.diameter;
  const int order = RankineFarFieldOrder(ratio);
  return order > 0 ? IntegrateRankinePanelGauss(frame, field_point, order)
                   : ExactEdgeSums(frame, field_point);
}

RankinePanelIntegrals IntegrateRankinePanel(const std::array<Eigen::Vector3d, 4>& corners,
                                            int corner_count, const Eigen::Vector3d& field_point) {
  RankinePanelFrame frame;
  if (!MakeRankinePanelFrame(corners, corner_count, &frame)) return RankinePanelIntegrals();
  return IntegrateRankinePanel(frame, field_point);
}

RankinePanelIntegrals IntegrateRankinePanelExact(const std::array<Eigen::Vector3d, 4>& corners,
                                                 int corner_count,
                                                 const Eigen::Vector3d& field_point) {
  RankinePanelFrame frame;
  if (!MakeRankinePanelFrame(corners, corner_count, &frame)) return RankinePanelIntegrals();
  return ExactEdgeSums(frame, field_point);
}

RankinePanelIntegrals IntegrateRankinePanel(const mesh::PanelMesh& mesh, int panel,
                                            const Eigen::Vector3d& field_point) {
  const int nc = mesh.panels()[static_cast<std::size_t>(panel)].corner_count();
  std::array<Eigen::Vector3d, 4> corners;
  for (int k = 0; k < nc; ++k) corners[k] = mesh.Corner(panel, k);
  if (nc == 3) corners[3] = corners[2];
  return IntegrateRankinePanel(corners, nc, field_point);
}

}  // namespace seaway::green
