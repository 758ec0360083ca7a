// Exact Rankine panel integrals: plane limits, closed forms, gradients against finite
// differences, and triangle / degenerate-quad consistency.
#include "core/green/rankine_panel.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <vector>

namespace seaway::green {
namespace {

using Eigen::Vector3d;
using Corners = std::array<Vector3d, 4>;

constexpr double kPi = 3.14159265358979323846;
// Closed-form and plane-limit values are reached up to round-off of O(10) operations.
constexpr double kRoundOff = 1e-13;
// Central differences with step h = 1e-5 m on a unit panel at distance >= 0.1 m: truncation
// h^2/6 |f'''| / |f'| ~ 1e-10 / 0.1^2 ~ 1e-8 and round-off eps |f| / h ~ 1e-11 relative, so
// 1e-6 bounds both with margin (measured worst is printed).
constexpr double kFdStep = 1e-5;
constexpr double kFdTolerance = 1e-6;
// Triangle vs quad with a collapsed corner: identical edges, only summation order differs.
constexpr double kDegenerateTolerance = 1e-13;

// Unit square [0,1]^2 in z = 0, normal +z.
Corners UnitSquare() {
  return {Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(1, 1, 0), Vector3d(0, 1, 0)};
}
// A general tilted, non-rectangular convex quad (flat) and a triangle.
Corners TiltedQuad() {
  const Vector3d o(0.3, -0.2, 0.5), e1(0.8, 0.3, 0.1), e2(-0.2, 0.7, 0.4);
  return {o, o + 1.1 * e1, o + 0.9 * e1 + 1.2 * e2, o - 0.1 * e1 + 0.8 * e2};
}
Corners Triangle() {
  return {Vector3d(0.1, 0.0, 0.2), Vector3d(1.0, 0.3, -0.1), Vector3d(0.4, 0.9, 0.3),
          Vector3d::Zero()};
}

bool AllFinite(const RankinePanelIntegrals& r) {
  return std::isfinite(r.source) && std::isfinite(r.dipole) && r.source_gradient.allFinite() &&
         r.dipole_gradient.allFinite();
}

TEST(RankinePanelTest, SquareCentreSourceMatchesClosedForm) {
  // int over a square of side 2a of 1/rho at its centre = 8 a log(1 + sqrt 2).
  const auto r = IntegrateRankinePanel(UnitSquare(), 4, Vector3d(0.5, 0.5, 0.0));
  EXPECT_NEAR(r.source, 4.0 * std::log(1.0 + std::sqrt(2.0)), kRoundOff);
  EXPECT_NEAR(r.dipole, 2 * kPi, kRoundOff);
  EXPECT_NEAR(r.source_gradient.norm(), 2 * kPi, kRoundOff);  // -D n, in-plane part 0
  EXPECT_NEAR(r.source_gradient.z(), -2 * kPi, kRoundOff);
}

TEST(RankinePanelTest, DipoleLimitsOnThePlane) {
  const Corners sq = UnitSquare();
  EXPECT_NEAR(IntegrateRankinePanel(sq, 4, Vector3d(0.3, 0.6, 0)).dipole, 2 * kPi, kRoundOff);
  // At height z above the interior D = 2 pi - O(z x perimeter / distance to the edges^...):
  // about 1.3e-11 at z = 1e-12 here, so 1e-10 separates the limit from a sign error.
  EXPECT_NEAR(IntegrateRankinePanel(sq, 4, Vector3d(0.3, 0.6, 1e-12)).dipole, 2 * kPi, 1e-10);
  EXPECT_NEAR(IntegrateRankinePanel(sq, 4, Vector3d(0.3, 0.6, -1e-12)).dipole, -2 * kPi, 1e-10);
  EXPECT_NEAR(IntegrateRankinePanel(sq, 4, Vector3d(1.7, 0.6, 0)).dipole, 0.0, kRoundOff);
  EXPECT_NEAR(IntegrateRankinePanel(sq, 4, Vector3d(0.4, 0.0, 0)).dipole, kPi, kRoundOff);
  EXPECT_NEAR(IntegrateRankinePanel(sq, 4, Vector3d(1.0, 0.25, 0)).dipole, kPi, kRoundOff);
  EXPECT_NEAR(IntegrateRankinePanel(sq, 4, Vector3d(1.0, 1.0, 0)).dipole, kPi / 2, kRoundOff);
  // Approaching an edge point along +n gives the same pi.
  EXPECT_NEAR(IntegrateRankinePanel(sq, 4, Vector3d(0.4, 0.0, 1e-12)).dipole, kPi, 1e-10);
  // Triangle corner: the interior angle.
  const Corners tri = {Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(0, 1, 0), Vector3d::Zero()};
  EXPECT_NEAR(IntegrateRankinePanel(tri, 3, Vector3d(1, 0, 0)).dipole, kPi / 4, kRoundOff);
}

TEST(RankinePanelTest, JumpsAcrossTheInteriorAreOnlyInDAndTheNormalSourceGradient) {
  // Source potential and dipole gradient are continuous through the sheet; D jumps by 4 pi and
  // the normal source gradient -D by -4 pi (from +2 pi below to -2 pi above).
  const Corners quad = TiltedQuad();
  const Vector3d n = (quad[2] - quad[0]).cross(quad[3] - quad[1]).normalized();
  const Vector3d c = (quad[0] + quad[1] + quad[2] + quad[3]) / 4;
  const auto above = IntegrateRankinePanel(quad, 4, c + 1e-12 * n);
  const auto on = IntegrateRankinePanel(quad, 4, c);
  const auto below = IntegrateRankinePanel(quad, 4, c - 1e-12 * n);
  // O(z) = 1e-12 differences from the displacement plus round-off.
  constexpr double kJumpTolerance = 1e-10;
  EXPECT_NEAR(above.source, below.source, kJumpTolerance);
  EXPECT_NEAR(above.source, on.source, kJumpTolerance);
  EXPECT_LT((above.dipole_gradient - below.dipole_gradient).norm(), kJumpTolerance);
  EXPECT_NEAR(above.dipole - below.dipole, 4 * kPi, kJumpTolerance);
  EXPECT_NEAR(on.dipole, 2 * kPi, kRoundOff);
  EXPECT_NEAR((above.source_gradient - below.source_gradient).dot(n), -4 * kPi, kJumpTolerance);
}

TEST(RankinePanelTest, NeverNanOnEdgesCornersAndExtensions) {
  const Corners sq = UnitSquare();
  const std::vector<Vector3d> points = {{0, 0, 0},    {1, 0, 0}, {0.5, 0, 0},   {0.5, 1, 0},
                                        {-0.5, 0, 0}, {2, 0, 0}, {0, 0, 0.3},   {-1, 0, 0.0},
                                        {0.5, 0, -0}, {0, 1, 0}, {1, 1e-300, 0}};
  for (const Vector3d& p : points) {
    const auto r = IntegrateRankinePanel(sq, 4, p);
    EXPECT_TRUE(AllFinite(r)) << p.transpose();
    EXPECT_GT(r.source, 0.0) << p.transpose();
  }
  // On a corner the source is the exact finite value (continuity): compare with a point 1e-12
  // away inside the panel.
  const double at_corner = IntegrateRankinePanel(sq, 4, Vector3d(0, 0, 0)).source;
  const double near_corner = IntegrateRankinePanel(sq, 4, Vector3d(1e-12, 1e-12, 0)).source;
  EXPECT_NEAR(at_corner, near_corner, 1e-10);
  // Same on an edge (point 1e-12 above it).
  const double on_edge = IntegrateRankinePanel(sq, 4, Vector3d(0.3, 0, 0)).source;
  const double above_edge = IntegrateRankinePanel(sq, 4, Vector3d(0.3, 0, 1e-12)).source;
  EXPECT_NEAR(on_edge, above_edge, 1e-10);
}

TEST(RankinePanelTest, ZeroAreaPanelGivesZeros) {
  const Corners line = {Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(2, 0, 0), Vector3d(3, 0, 0)};
  const auto r = IntegrateRankinePanel(line, 4, Vector3d(0.5, 0.5, 0.5));
  EXPECT_EQ(r.source, 0.0);
  EXPECT_EQ(r.dipole, 0.0);
}

// Relative error of a central-difference gradient of `f` at p, against `grad`.
template <typename F>
double FdError(F f, const Vector3d& p, const Vector3d& grad) {
  Vector3d fd;
  for (int i = 0; i < 3; ++i) {
    Vector3d e = Vector3d::Zero();
    e[i] = kFdStep;
    fd[i] = (f(p + e) - f(p - e)) / (2 * kFdStep);
  }
  return (fd - grad).norm() / grad.norm();
}

TEST(RankinePanelTest, GradientsMatchFiniteDifferences) {
  const std::vector<std::pair<Corners, int>> panels = {
      {UnitSquare(), 4}, {TiltedQuad(), 4}, {Triangle(), 3}};
  // Points near (>= 0.1 m from the plane or the edges), far, behind, and in the plane outside.
  const std::vector<Vector3d> points = {{0.4, 0.3, 0.2},  {0.5, 0.5, -0.1}, {1.3, 0.2, 0.1},
                                        {-0.3, 1.4, 0.5}, {3.0, -2.0, 4.0}, {1.5, 0.5, 0.0},
                                        {0.9, 0.9, 0.4},  {0.2, -0.4, -0.3}};
  double worst_s = 0.0, worst_d = 0.0;
  for (const auto& [corners, nc] : panels) {
    for (const Vector3d& p : points) {
      const auto r = IntegrateRankinePanel(corners, nc, p);
      const double es =
          FdError([&](const Vector3d& x) { return IntegrateRankinePanel(corners, nc, x).source; },
                  p, r.source_gradient);
      const double ed =
          FdError([&](const Vector3d& x) { return IntegrateRankinePanel(corners, nc, x).dipole; },
                  p, r.dipole_gradient);
      EXPECT_LT(es, kFdTolerance) << p.transpose();
      EXPECT_LT(ed, kFdTolerance) << p.transpose();
      worst_s = std::max(worst_s, es);
      worst_d = std::max(worst_d, ed);
    }
  }
  std::printf("worst relative FD error: grad S %.2e, grad D %.2e\n", worst_s, worst_d);
}

TEST(RankinePanelTest, TriangleEqualsQuadWithCollapsedCorner) {
  const Corners tri = Triangle();
  const std::vector<Corners> quads = {{tri[0], tri[1], tri[2], tri[2]},
                                      {tri[0], tri[0], tri[1], tri[2]},
                                      {tri[0], tri[1], tri[1], tri[2]}};
  const std::vector<Vector3d> points = {
      {0.4, 0.3, 0.1}, {2.0, 1.0, -1.0}, {0.5, 0.4, 0.1}, {-1.0, 0.2, 0.3}, {0.45, 0.4, 0.1667}};
  double worst = 0.0;
  for (const Corners& quad : quads) {
    for (const Vector3d& p : points) {
      const auto a = IntegrateRankinePanel(tri, 3, p);
      const auto b = IntegrateRankinePanel(quad, 4, p);
      const double e =
          std::max({std::abs(a.source - b.source) / std::abs(a.source),
                    std::abs(a.dipole - b.dipole) / std::max(1.0, std::abs(a.dipole)),
                    (a.source_gradient - b.source_gradient).norm() / a.source_gradient.norm(),
                    (a.dipole_gradient - b.dipole_gradient).norm() / a.dipole_gradient.norm()});
      EXPECT_LT(e, kDegenerateTolerance) << p.transpose();
      worst = std::max(worst, e);
    }
  }
  std::printf("worst triangle vs degenerate quad relative difference: %.2e\n", worst);
}

TEST(RankinePanelTest, MeshOverloadUsesStoredCorners) {
  const Corners sq = UnitSquare();
  mesh::PanelMesh m({sq[0], sq[1], sq[2], sq[3]}, {mesh::Panel{{0, 1, 2, 3}}}, {});
  const Vector3d p(0.2, 0.7, 0.4);
  EXPECT_EQ(IntegrateRankinePanel(m, 0, p).source, IntegrateRankinePanel(sq, 4, p).source);
}

}  // namespace
}  // namespace seaway::green
