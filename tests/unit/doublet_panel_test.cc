// The doublet (vortex-ring) panel of core/lifting/doublet_panel.h: its velocity against an
// independent Biot-Savart sum over the edges, its potential jump, its gradient against finite
// differences of its potential, and the free-surface image conditions on z = 0.
#include "core/lifting/doublet_panel.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

namespace seaway::lifting {
namespace {

using bem::FreeSurfaceImage;
using Eigen::Vector3d;

// A flat, tilted, non-rectangular quad below z = 0, counter-clockwise seen from its normal side
// (flat, because the panel integrals project a warped quad onto its mean plane).
std::array<Vector3d, 4> Quad() {
  const Vector3d o(0.0, 0.0, -1.0);
  const Vector3d e1 = Vector3d(1.0, 0.1, -0.2).normalized();
  const Vector3d e2 = (Vector3d(-0.1, 1.0, 0.1) - Vector3d(-0.1, 1.0, 0.1).dot(e1) * e1).normalized();
  auto at = [&](double u, double v) -> Vector3d { return o + u * e1 + v * e2; };
  return {at(0.0, 0.0), at(1.0, 0.1), at(1.1, 0.9), at(-0.1, 1.0)};
}

// Biot-Savart velocity of a unit-circulation straight segment a -> b at p.
Vector3d Segment(const Vector3d& p, const Vector3d& a, const Vector3d& b) {
  const Vector3d r1 = p - a, r2 = p - b, r0 = b - a;
  const Vector3d c = r1.cross(r2);
  return c * (r0.dot(r1) / r1.norm() - r0.dot(r2) / r2.norm()) / (4.0 * M_PI * c.squaredNorm());
}

TEST(DoubletPanelTest, VelocityIsVortexRingAgainstCornerOrder) {
  const auto q = Quad();
  for (const Vector3d& p : {Vector3d(0.3, 0.4, -0.5), Vector3d(2.0, -1.0, -3.0),
                            Vector3d(0.5, 0.5, -1.05), Vector3d(8.0, 3.0, 1.0)}) {
    Vector3d ring = Vector3d::Zero();  // circulation +1 against the corner order
    for (int k = 0; k < 4; ++k) ring += Segment(p, q[(k + 1) % 4], q[k]);
    const DoubletPanelInfluence d = IntegrateDoubletPanel(q, 4, p, FreeSurfaceImage::kNone);
    EXPECT_LT((d.velocity - ring).norm(), 1e-9 * std::max(1.0, ring.norm())) << p.transpose();
  }
}

TEST(DoubletPanelTest, PotentialJumpsByOneAcrossThePanel) {
  const auto q = Quad();
  const Vector3d n = (q[2] - q[0]).cross(q[3] - q[1]).normalized();
  const Vector3d c = 0.25 * (q[0] + q[1] + q[2] + q[3]);
  const double above = IntegrateDoubletPanel(q, 4, c + 1e-7 * n, FreeSurfaceImage::kNone).potential;
  const double below = IntegrateDoubletPanel(q, 4, c - 1e-7 * n, FreeSurfaceImage::kNone).potential;
  const double on = IntegrateDoubletPanel(q, 4, c, FreeSurfaceImage::kNone).potential;
  EXPECT_NEAR(above - below, 1.0, 1e-6);
  EXPECT_NEAR(on, 0.5, 1e-12);  // the limit from the side n points to
}

TEST(DoubletPanelTest, VelocityIsGradientOfPotentialWithImages) {
  const auto q = Quad();
  for (auto image : {FreeSurfaceImage::kNone, FreeSurfaceImage::kRigidWall,
                     FreeSurfaceImage::kInfiniteFrequency}) {
    const Vector3d p(0.7, -0.4, -0.6);
    const DoubletPanelInfluence d = IntegrateDoubletPanel(q, 4, p, image);
    const SourcePanelInfluence s = IntegrateSourcePanel(q, 4, p, image);
    constexpr double h = 1e-5;
    for (int k = 0; k < 3; ++k) {
      const Vector3d e = Vector3d::Unit(k) * h;
      const double fd = (IntegrateDoubletPanel(q, 4, p + e, image).potential -
                         IntegrateDoubletPanel(q, 4, p - e, image).potential) / (2 * h);
      const double fs = (IntegrateSourcePanel(q, 4, p + e, image).potential -
                         IntegrateSourcePanel(q, 4, p - e, image).potential) / (2 * h);
      EXPECT_NEAR(d.velocity[k], fd, 1e-7);
      EXPECT_NEAR(s.velocity[k], fs, 1e-7);
    }
  }
}

TEST(DoubletPanelTest, ImageConditionsOnTheFreeSurface) {
  const auto q = Quad();
  for (const Vector3d& p : {Vector3d(0.2, 0.3, 0.0), Vector3d(3.0, -2.0, 0.0)}) {
    // Rigid wall (c = +1): no normal velocity through z = 0.
    EXPECT_NEAR(IntegrateDoubletPanel(q, 4, p, FreeSurfaceImage::kRigidWall).velocity.z(), 0.0, 1e-12);
    EXPECT_NEAR(IntegrateSourcePanel(q, 4, p, FreeSurfaceImage::kRigidWall).velocity.z(), 0.0, 1e-12);
    // phi = 0 on z = 0 (c = -1).
    EXPECT_NEAR(IntegrateDoubletPanel(q, 4, p, FreeSurfaceImage::kInfiniteFrequency).potential, 0.0,
                1e-12);
    EXPECT_NEAR(IntegrateSourcePanel(q, 4, p, FreeSurfaceImage::kInfiniteFrequency).potential, 0.0,
                1e-12);
  }
}

TEST(DoubletPanelTest, FarFieldIsPointDipoleAndSource) {
  const auto q = Quad();
  const Vector3d area_vector = 0.5 * (q[2] - q[0]).cross(q[3] - q[1]);
  const Vector3d c = 0.25 * (q[0] + q[1] + q[2] + q[3]);
  const Vector3d p = c + Vector3d(40.0, -30.0, 25.0);
  const Vector3d r = p - c;
  const double dipole = area_vector.dot(r) / (4.0 * M_PI * std::pow(r.norm(), 3));
  const double source = -area_vector.norm() / (4.0 * M_PI * r.norm());
  EXPECT_NEAR(IntegrateDoubletPanel(q, 4, p, FreeSurfaceImage::kNone).potential / dipole, 1.0, 1e-3);
  EXPECT_NEAR(IntegrateSourcePanel(q, 4, p, FreeSurfaceImage::kNone).potential / source, 1.0, 1e-3);
}

// The own-panel limit from behind. On a flat panel it is the fluid-side limit minus the unit
// jump (to round-off); on a WARPED quad the mesh centroid lies off the plane the integrals use
// and the plain call returns the limit from whichever side the centroid fell on, while the
// own-panel call gives the inside limit -1/2 on both sides (images unchanged).
TEST(DoubletPanelTest, OwnPanelLimitFromBehindAlsoOnWarpedPanels) {
  const auto q = Quad();
  const Vector3d c = 0.25 * (q[0] + q[1] + q[2] + q[3]);
  for (FreeSurfaceImage image : {FreeSurfaceImage::kNone, FreeSurfaceImage::kInfiniteFrequency}) {
    const SourceDoubletPanelInfluence own = IntegrateOwnSourceDoubletPanel(q, 4, c, image);
    const SourceDoubletPanelInfluence plain = IntegrateSourceDoubletPanel(q, 4, c, image);
    EXPECT_NEAR(own.doublet.potential, plain.doublet.potential - 1.0, 1e-13);
    EXPECT_EQ(own.source.potential, plain.source.potential);
  }
  // Warp: corners moved alternately +-h along the normal (h = 1 % of the size, as the hull
  // meshes' 0.8-0.9 %), the field point 1e-4 off the mean plane on either side.
  const Vector3d n = (q[2] - q[0]).cross(q[3] - q[1]).normalized();
  std::array<Vector3d, 4> w = q;
  for (int k = 0; k < 4; ++k) w[k] += (k % 2 == 0 ? 0.01 : -0.01) * n;
  const Vector3d cw = 0.25 * (w[0] + w[1] + w[2] + w[3]);
  const double image_part =
      IntegrateSourceDoubletPanel(w, 4, cw, FreeSurfaceImage::kInfiniteFrequency).doublet.potential -
      IntegrateSourceDoubletPanel(w, 4, cw, FreeSurfaceImage::kNone).doublet.potential;
  for (double side : {-1e-4, 1e-4}) {
    const Vector3d p = cw + side * n;
    const double plain = IntegrateSourceDoubletPanel(w, 4, p, FreeSurfaceImage::kNone).doublet.potential;
    EXPECT_NEAR(std::abs(plain), 0.5, 1e-3);  // +1/2 or -1/2 by the side
    EXPECT_NEAR(IntegrateOwnSourceDoubletPanel(w, 4, p, FreeSurfaceImage::kNone).doublet.potential, -0.5, 1e-12);
    EXPECT_NEAR(IntegrateOwnSourceDoubletPanel(w, 4, p, FreeSurfaceImage::kInfiniteFrequency).doublet.potential,
                -0.5 + image_part, 1e-5);  // the smooth image part moves by ~2e-6 over the 1e-4 offset
  }
}

}  // namespace
}  // namespace seaway::lifting
