// Rankine panel integrals: plane limits, closed forms, gradients against finite differences,
// triangle / degenerate-quad consistency, continuity of the far-field switch, and the image
// panel's reflection identity and signs.
#include "core/green/rankine_panel.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "core/green/rankine_far_field.h"
#include "core/green/rankine_image_panel.h"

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
  // The exact edge sums: the far field (used for {2, 1, -1}) maps the triangle and the
  // collapsed quads differently onto its Gauss rule; the verification test checks collapsed
  // quads against quadrature there.
  double worst = 0.0;
  for (const Corners& quad : quads) {
    for (const Vector3d& p : points) {
      const auto a = IntegrateRankinePanelExact(tri, 3, p);
      const auto b = IntegrateRankinePanelExact(quad, 4, p);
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

// Relative difference of two results, each quantity relative to max(|a|, natural scale
// A / rho^k) (k = 1, 2, 2, 3), as in the verification tests: D and gradient components vanish
// at some points.
double RelativeDifference(const RankinePanelIntegrals& a, const RankinePanelIntegrals& b,
                          double area, double rho) {
  return std::max({std::abs(a.source - b.source) / std::max(std::abs(a.source), area / rho),
                   (a.source_gradient - b.source_gradient).norm() /
                       std::max(a.source_gradient.norm(), area / (rho * rho)),
                   std::abs(a.dipole - b.dipole) / std::max(std::abs(a.dipole), area / (rho * rho)),
                   (a.dipole_gradient - b.dipole_gradient).norm() /
                       std::max(a.dipole_gradient.norm(), area / (rho * rho * rho))});
}

TEST(RankinePanelTest, FarFieldOrderFollowsTheTiers) {
  EXPECT_EQ(RankineFarFieldOrder(0.0), 0);
  EXPECT_EQ(RankineFarFieldOrder(kRankineFarFieldRatio * (1 - 1e-15)), 0);
  EXPECT_GT(RankineFarFieldOrder(kRankineFarFieldRatio), 0);
  EXPECT_EQ(RankineFarFieldOrder(1e300), kRankineFarFieldTiers.front().gauss_order);
  // Tiers run from far to near with rising order; the nearest bound is the switch ratio.
  for (std::size_t i = 1; i < kRankineFarFieldTiers.size(); ++i) {
    EXPECT_LT(kRankineFarFieldTiers[i].min_distance_ratio,
              kRankineFarFieldTiers[i - 1].min_distance_ratio);
    EXPECT_GT(kRankineFarFieldTiers[i].gauss_order, kRankineFarFieldTiers[i - 1].gauss_order);
  }
  EXPECT_EQ(kRankineFarFieldTiers.back().min_distance_ratio, kRankineFarFieldRatio);
}

TEST(RankinePanelTest, FarFieldSwitchIsContinuous) {
  // Just inside and just outside every switch distance (exact sums -> 6 x 6 Gauss, and each
  // Gauss order to the next), in 200 directions, for quads, a triangle, a thin quad and a
  // triangle stored as a collapsed quad. The two sides are each within 4e-11 of the truth
  // (rankine_far_field.h), so 1e-10 flags a misplaced tier; the issue asks 1e-8.
  constexpr double kSwitchContinuity = 1e-10;
  // Relative step across the switch: the integrals change by ~1e-13 x 3 over it, and the
  // computed ratio |p - centre| / D has round-off ~1e-16, so the step straddles the switch.
  constexpr double kStraddle = 1e-13;
  const Corners tri = Triangle();
  const std::vector<std::pair<Corners, int>> panels = {
      {UnitSquare(), 4},
      {TiltedQuad(), 4},
      {tri, 3},
      {{Vector3d(0, 0, 0), Vector3d(10, 0, 0), Vector3d(10, 1, 0), Vector3d(0, 1, 0)}, 4},
      {{tri[0], tri[1], tri[2], tri[2]}, 4}};
  double worst = 0.0;
  for (const auto& [c, nc] : panels) {
    Vector3d centre = Vector3d::Zero();
    for (int k = 0; k < nc; ++k) centre += c[k];
    centre /= nc;
    double size = 0.0;
    for (int i = 0; i < nc; ++i)
      for (int j = 0; j < nc; ++j) size = std::max(size, (c[i] - c[j]).norm());
    const Vector3d normal =
        nc == 3 ? (c[1] - c[0]).cross(c[2] - c[0]) : (c[2] - c[0]).cross(c[3] - c[1]);
    const double area = normal.norm() / 2;
    for (const RankineFarFieldTier& tier : kRankineFarFieldTiers) {
      const double ratio = tier.min_distance_ratio;
      for (int k = 0; k < 200; ++k) {
        const double zeta = std::cos(kPi * (k + 0.5) / 200), phi = 2.399963229728653 * k;
        const double s = std::sqrt(1 - zeta * zeta);
        const Vector3d dir(s * std::cos(phi), s * std::sin(phi), zeta);
        const Vector3d inner = centre + ratio * (1 - kStraddle) * size * dir;
        const Vector3d outer = centre + ratio * (1 + kStraddle) * size * dir;
        ASSERT_NE(RankineFarFieldOrder((inner - centre).norm() / size),
                  RankineFarFieldOrder((outer - centre).norm() / size));
        const double e =
            RelativeDifference(IntegrateRankinePanel(c, nc, inner),
                               IntegrateRankinePanel(c, nc, outer), area, ratio * size);
        EXPECT_LT(e, kSwitchContinuity) << ratio << " " << dir.transpose();
        worst = std::max(worst, e);
      }
    }
  }
  std::printf("worst relative jump across the far-field switches: %.2e\n", worst);
}

TEST(RankinePanelTest, ImagePanelEqualsDirectPanelAtReflectedPoint) {
  // S'(p) = S(M p), D'(p) = D(M p), grad S'(p) = M grad S(M p), grad D'(p) = M grad D(M p),
  // M = diag(1, 1, -1). Quads: the same node set or edges in reverse order, so round-off only.
  // Triangles: the image collapses a different corner in the Gauss rule, so the two sides
  // differ by the far-field error (each within 4e-11 of the truth).
  constexpr double kImageIdentity = 1e-10;
  const Eigen::Vector3d m(1, 1, -1);
  const Corners tri = Triangle();
  const Corners quad = TiltedQuad();
  const Vector3d shift(0, 0, -1.2);  // below the free surface
  const std::vector<std::pair<Corners, int>> panels = {
      {{quad[0] + shift, quad[1] + shift, quad[2] + shift, quad[3] + shift}, 4},
      {{tri[0] + shift, tri[1] + shift, tri[2] + shift, tri[3]}, 3},
      // Vertical side panel touching z = 0, normal -y.
      {{Vector3d(0, 0, -1), Vector3d(1, 0, -1), Vector3d(1, 0, 0), Vector3d(0, 0, 0)}, 4}};
  const std::vector<Vector3d> points = {{0.5, -0.05, -0.01}, {0.4, 0.3, -0.6}, {1.5, -1.0, -2.0},
                                        {-2.0, 3.0, -0.5},   {5.0, 4.0, -3.0}, {-30, 20, -10},
                                        {0.5, 0.5, -0.02}};
  double worst = 0.0;
  for (const auto& [c, nc] : panels) {
    const double area =
        (nc == 3 ? (c[1] - c[0]).cross(c[2] - c[0]) : (c[2] - c[0]).cross(c[3] - c[1])).norm() / 2;
    for (const Vector3d& p : points) {
      const RankinePanelIntegrals image = IntegrateRankineImagePanel(c, nc, p);
      RankinePanelIntegrals mirrored = IntegrateRankinePanel(c, nc, p.cwiseProduct(m));
      mirrored.source_gradient = mirrored.source_gradient.cwiseProduct(m);
      mirrored.dipole_gradient = mirrored.dipole_gradient.cwiseProduct(m);
      const double e = RelativeDifference(image, mirrored, area, std::max(1.0, p.norm()));
      EXPECT_LT(e, kImageIdentity) << nc << " " << p.transpose();
      worst = std::max(worst, e);
    }
  }
  std::printf("worst image vs reflected-point relative difference: %.2e\n", worst);
}

TEST(RankinePanelTest, ImagePanelSignsFollowTheReflectedNormal) {
  // A bottom panel at z = -1 (normal -z, into the fluid below); its image lies at z = +1 with
  // normal n' = +z. Seen from far below, p = (0.5, 0.5, -50): D = +A/49^2 (p on the side n
  // points to), D' = -A/51^2 (p behind the image), S' = A/51; monopole terms to O(1/r^2).
  constexpr double kMonopole = 1e-3;  // (L / r)^2 ~ 4e-4 relative
  const Corners bottom = {Vector3d(0, 0, -1), Vector3d(0, 1, -1), Vector3d(1, 1, -1),
                          Vector3d(1, 0, -1)};
  const Vector3d p(0.5, 0.5, -50);
  const RankinePanelIntegrals direct = IntegrateRankinePanel(bottom, 4, p);
  const RankinePanelIntegrals image = IntegrateRankineImagePanel(bottom, 4, p);
  EXPECT_NEAR(direct.dipole * 49 * 49, 1.0, kMonopole);
  EXPECT_NEAR(image.dipole * 51 * 51, -1.0, kMonopole);
  EXPECT_NEAR(image.source * 51, 1.0, kMonopole);
  // grad_p of 1/|p - q'| points from p towards the image: +z here.
  EXPECT_GT(image.source_gradient.z(), 0.0);
  // For p on z = 0 the kernel 1/r - 1/r' vanishes for every source point q, and so does its
  // derivative along n at q: S = S' and D = D' there (both D < 0: p is behind the panel).
  const Vector3d on_surface(0.3, 0.7, 0.0);
  const RankinePanelIntegrals real_s = IntegrateRankinePanel(bottom, 4, on_surface);
  const RankinePanelIntegrals image_s = IntegrateRankineImagePanel(bottom, 4, on_surface);
  EXPECT_NEAR(real_s.source, image_s.source, kRoundOff);
  EXPECT_NEAR(real_s.dipole, image_s.dipole, kRoundOff);
  EXPECT_LT(real_s.dipole, 0.0);
}

TEST(RankinePanelTest, ImageMeshOverloadUsesStoredCorners) {
  const Corners sq = UnitSquare();
  mesh::PanelMesh m({sq[0], sq[1], sq[2], sq[3]}, {mesh::Panel{{0, 1, 2, 3}}}, {});
  const Vector3d p(0.2, 0.7, -0.4);
  EXPECT_EQ(IntegrateRankineImagePanel(m, 0, p).source,
            IntegrateRankineImagePanel(sq, 4, p).source);
}

TEST(RankinePanelTest, MeshOverloadUsesStoredCorners) {
  const Corners sq = UnitSquare();
  mesh::PanelMesh m({sq[0], sq[1], sq[2], sq[3]}, {mesh::Panel{{0, 1, 2, 3}}}, {});
  const Vector3d p(0.2, 0.7, 0.4);
  EXPECT_EQ(IntegrateRankinePanel(m, 0, p).source, IntegrateRankinePanel(sq, 4, p).source);
}

}  // namespace
}  // namespace seaway::green
