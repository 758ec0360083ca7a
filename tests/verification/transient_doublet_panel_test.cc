// The memory part of a doublet panel (core/green/transient_doublet_panel.h) against independent
// finite differences:
//   potential   against the source panel integral of G^F with the panel moved by +/- e along
//               its normal (a doublet is the limit of a source pair): d/dn_q int G^F dS;
//   velocity    (the vortex-ring edge sums) against central differences of the potential
//               (surface integrals) in the field point, three directions;
//   the _t kinds against central differences in the lag t.
// Configurations: random flat quads and triangles, 0.2-2 m, any orientation, top edge 0 to 3 m
// below the free surface; field points 0.7 to 15 panel sizes from the centroid, below z = 0;
// lags 0.1-8 s; half of them with a forward-speed offset (U t, 0), U up to 8 m/s.
//
// Error measure: |doublet - difference| divided by a scale that does not vanish at the
// oscillation's zero crossings: for the potential kinds the panel's envelope scale of the
// gradient integral (transient_panel_integral.h) and for the velocity kinds that scale divided
// by r'_min, the distance from p to the image panel (one more derivative in p costs about
// 1/r'). Tolerance kFiniteDifferenceBound, justified below.
#include "core/green/transient_doublet_panel.h"

#include <gtest/gtest.h>

#include "tests/support/split_mix_random.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>

namespace seaway::green {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

constexpr double kGravity = 9.81;

// Central differences with step e = kStepFraction x the shorter of r'_min and the local wave
// length scale 1 / kappa (kappa = g t^2 / (4 r'^2), transient_panel_integral.h): truncation
// error about (kStepFraction)^2 / 6 = 1.5e-8 of the scale; the integrals at tolerance 1e-11
// of their scale add 1e-11 / kStepFraction = 3e-8. Bound 2e-5 leaves a factor 400 above the
// expected 5e-8 for the higher derivatives' constants (measured worst printed by the test).
constexpr double kStepFraction = 3e-4;
constexpr double kFiniteDifferenceBound = 2e-5;
constexpr double kIntegralTolerance = 1e-11;
constexpr int kCases = 160;

using Random = test_support::SplitMixRandom;

struct Case {
  TransientPanel panel;
  std::array<Vector3d, 4> corners;
  int corner_count = 4;
  Vector3d p;
  Vector2d offset_per_second;  // (U, 0)
  double t = 0.0;
};

TransientPanelOptions TightPanel() {
  TransientPanelOptions o;
  o.tolerance = kIntegralTolerance;
  o.max_subpanels = kTransientPanelSubpanelCapacity;
  return o;
}

TransientDoubletOptions Tight() {
  TransientDoubletOptions o;
  o.panel = TightPanel();
  o.segment.tolerance = kIntegralTolerance;
  o.segment.max_intervals = 4096;
  return o;
}

// Distance from p to the image panel (corners reflected in z = 0), shifted by the offset: a
// lower bound from the corners and the centroid (enough for a step size).
double ImageDistance(const Case& c, const Vector2d& d) {
  const Vector3d q(c.p.x() + d.x(), c.p.y() + d.y(), c.p.z());
  double r = 1e300;
  auto consider = [&](const Vector3d& v) {
    r = std::min(r, (q - Vector3d(v.x(), v.y(), -v.z())).norm());
  };
  for (int k = 0; k < 4; ++k) consider(c.panel.corners[static_cast<std::size_t>(k)]);
  consider(c.panel.centroid);
  return std::max(r - c.panel.radius, 0.25 * r);
}

Case MakeCase(Random& rng) {
  Case c;
  const double h = rng.In(0.2, 2.0);
  // A random orthonormal frame: normal n, in-plane axes u, v.
  const double theta = std::acos(rng.In(-1.0, 1.0)), phi = rng.In(0.0, 2.0 * M_PI);
  const Vector3d n(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
  Vector3d u = n.unitOrthogonal();
  const Vector3d v = n.cross(u);
  c.corner_count = rng.Uniform() < 0.25 ? 3 : 4;
  std::array<Vector2d, 4> local = {Vector2d(-0.5, -0.5), Vector2d(0.55, -0.45), Vector2d(0.45, 0.5),
                                   Vector2d(-0.5, 0.4)};
  if (c.corner_count == 3) local = {Vector2d(-0.5, -0.4), Vector2d(0.5, -0.3), Vector2d(0.0, 0.5), Vector2d(0.0, 0.5)};
  const double aspect = rng.In(0.4, 1.0);
  for (int k = 0; k < 4; ++k) {
    c.corners[static_cast<std::size_t>(k)] = h * (local[k].x() * u + aspect * local[k].y() * v);
  }
  // Shift down so the top corner is 0 to 3 m below the surface (a quarter touching z = 0).
  double top = -1e300;
  for (int k = 0; k < c.corner_count; ++k) top = std::max(top, c.corners[static_cast<std::size_t>(k)].z());
  const double depth = rng.Uniform() < 0.25 ? 0.0 : rng.In(0.05, 3.0);
  const Vector3d centre_xy(rng.In(-2.0, 2.0), rng.In(-2.0, 2.0), 0.0);
  for (auto& corner : c.corners) corner += centre_xy + Vector3d(0.0, 0.0, -depth - top);
  EXPECT_TRUE(MakeTransientPanel(c.corners, c.corner_count, &c.panel));
  // Field point 0.7 .. 15 h from the centroid in a random direction, kept below z = -0.02 h.
  for (;;) {
    const double ct = rng.In(-1.0, 1.0), ph = rng.In(0.0, 2.0 * M_PI);
    const Vector3d dir(std::sqrt(1 - ct * ct) * std::cos(ph), std::sqrt(1 - ct * ct) * std::sin(ph), ct);
    c.p = c.panel.centroid + h * rng.In(0.7, 15.0) * dir;
    if (c.p.z() < -0.02 * h) break;
  }
  c.t = rng.In(0.1, 8.0);
  c.offset_per_second = rng.Uniform() < 0.5 ? Vector2d(rng.In(0.5, 8.0), 0.0) : Vector2d::Zero();
  return c;
}

TEST(TransientDoubletPanelTest, AgreesWithFiniteDifferencesOfSourceAndPotential) {
  Random rng(20261215);
  const TransientDoubletOptions tight = Tight();
  double worst_potential = 0, worst_velocity = 0, worst_potential_t = 0, worst_velocity_t = 0;
  for (int n = 0; n < kCases; ++n) {
    const Case c = MakeCase(rng);
    const Vector2d d = c.offset_per_second * c.t;
    const TransientDoubletIntegrals dp = IntegrateTransientDoubletPanel(c.panel, c.p, d, c.t, kGravity, tight);
    TransientPanelNorms norms;
    IntegrateTransientPanelComposite(c.panel, c.p, d, c.t, kGravity, 16, 8, &norms);
    const double rmin = ImageDistance(c, d);
    const double kappa = kGravity * c.t * c.t / (4.0 * rmin * rmin);
    const double e = kStepFraction * std::min(rmin, 1.0 / kappa);

    // Potential: the panel moved along its normal.
    auto source_at = [&](double shift) {
      std::array<Vector3d, 4> moved = c.corners;
      for (auto& corner : moved) corner += shift * c.panel.normal;
      TransientPanel p;
      EXPECT_TRUE(MakeTransientPanel(moved, c.corner_count, &p));
      return IntegrateTransientPanel(p, c.p, d, c.t, kGravity, TightPanel()).integrals;
    };
    // Keep the moved panel below z = 0: one-sided panels at the surface move down only... use a
    // central difference about a point e below when the panel touches z = 0.
    const TransientPanelIntegrals plus = source_at(e), minus = source_at(-e);
    const bool touches = c.panel.z_top > -e;
    double fd_potential = (plus.potential - minus.potential) / (2 * e);
    double fd_potential_t = (plus.potential_t - minus.potential_t) / (2 * e);
    if (touches) {  // the kernel is not defined above z = 0: second-order one-sided difference
      const TransientPanelIntegrals m2 = source_at(-2 * e), m0 = source_at(0.0);
      const double sign = c.panel.normal.z() > 0 ? -1.0 : 1.0;  // step away from the surface
      const TransientPanelIntegrals& a = sign < 0 ? minus : plus;
      const TransientPanelIntegrals b = sign < 0 ? m2 : source_at(2 * e);
      fd_potential = sign * (-3 * m0.potential + 4 * a.potential - b.potential) / (2 * e);
      fd_potential_t = sign * (-3 * m0.potential_t + 4 * a.potential_t - b.potential_t) / (2 * e);
    }
    worst_potential = std::max(worst_potential, std::abs(dp.potential - fd_potential) / norms.gradient);
    worst_potential_t = std::max(worst_potential_t, std::abs(dp.potential_t - fd_potential_t) / norms.gradient_t);

    // Velocity: the potential (surface integrals) differentiated in the field point.
    Vector3d fd_velocity, fd_velocity_t;
    for (int k = 0; k < 3; ++k) {
      Vector3d step = Vector3d::Zero();
      step[k] = e;
      TransientDoubletIntegrals a, b;
      DoubletPotentialFromSourceGradient(
          c.panel.normal, IntegrateTransientPanel(c.panel, c.p + step, d, c.t, kGravity, TightPanel()).integrals, &a);
      DoubletPotentialFromSourceGradient(
          c.panel.normal, IntegrateTransientPanel(c.panel, c.p - step, d, c.t, kGravity, TightPanel()).integrals, &b);
      fd_velocity[k] = (a.potential - b.potential) / (2 * e);
      fd_velocity_t[k] = (a.potential_t - b.potential_t) / (2 * e);
    }
    worst_velocity = std::max(worst_velocity, (dp.velocity - fd_velocity).norm() * rmin / norms.gradient);
    worst_velocity_t = std::max(worst_velocity_t, (dp.velocity_t - fd_velocity_t).norm() * rmin / norms.gradient_t);
  }
  std::printf("doublet memory panel, %d cases, worst |doublet - finite difference| / scale:\n"
              "  potential %.2e  potential_t %.2e  velocity %.2e  velocity_t %.2e  (bound %.0e)\n",
              kCases, worst_potential, worst_potential_t, worst_velocity, worst_velocity_t,
              kFiniteDifferenceBound);
  EXPECT_LT(worst_potential, kFiniteDifferenceBound);
  EXPECT_LT(worst_potential_t, kFiniteDifferenceBound);
  EXPECT_LT(worst_velocity, kFiniteDifferenceBound);
  EXPECT_LT(worst_velocity_t, kFiniteDifferenceBound);
}

// The _t kinds are the lag derivatives of the others (at a fixed offset): central differences
// in t with step ht = 3e-4 min(t, 1 / omega), omega = g t / (2 r'_min) bounding the kernel's
// local angular frequency g t R / (2 r'^2): truncation (3e-4)^2 / 6 = 1.5e-8 of the scale.
TEST(TransientDoubletPanelTest, TimeDerivativesAreLagDerivatives) {
  Random rng(7);
  const TransientDoubletOptions tight = Tight();
  double worst_p = 0, worst_v = 0;
  for (int n = 0; n < 40; ++n) {
    const Case c = MakeCase(rng);
    const Vector2d d = c.offset_per_second * c.t;
    const double omega = kGravity * c.t / (2.0 * ImageDistance(c, d));
    const double ht = kStepFraction * std::min(c.t, 1.0 / omega);
    const TransientDoubletIntegrals x = IntegrateTransientDoubletPanel(c.panel, c.p, d, c.t, kGravity, tight);
    const TransientDoubletIntegrals a = IntegrateTransientDoubletPanel(c.panel, c.p, d, c.t + ht, kGravity, tight);
    const TransientDoubletIntegrals b = IntegrateTransientDoubletPanel(c.panel, c.p, d, c.t - ht, kGravity, tight);
    TransientPanelNorms norms;
    IntegrateTransientPanelComposite(c.panel, c.p, d, c.t, kGravity, 16, 8, &norms);
    const double rmin = ImageDistance(c, d);
    worst_p = std::max(worst_p, std::abs(x.potential_t - (a.potential - b.potential) / (2 * ht)) / norms.gradient_t);
    worst_v = std::max(worst_v, (x.velocity_t - (a.velocity - b.velocity) / (2 * ht)).norm() * rmin / norms.gradient_t);
  }
  std::printf("lag derivatives, 40 cases: potential_t %.2e  velocity_t %.2e (bound %.0e)\n", worst_p,
              worst_v, kFiniteDifferenceBound);
  EXPECT_LT(worst_p, kFiniteDifferenceBound);
  EXPECT_LT(worst_v, kFiniteDifferenceBound);
}

// A closed surface of doublets of one strength induces no velocity outside it: the edges
// cancel pairwise. Here a box of six panels, every face at depth: sum of the face velocities is
// zero to round-off, while each face's is not (a conservation law of the vortex-ring form).
TEST(TransientDoubletPanelTest, ClosedSurfaceInducesNothing) {
  const double z0 = -1.5;
  const Vector3d lo(-0.4, -0.3, z0 - 0.5), hi(0.4, 0.3, z0);
  const std::array<Vector3d, 8> v = {Vector3d(lo.x(), lo.y(), lo.z()), Vector3d(hi.x(), lo.y(), lo.z()),
                                     Vector3d(hi.x(), hi.y(), lo.z()), Vector3d(lo.x(), hi.y(), lo.z()),
                                     Vector3d(lo.x(), lo.y(), hi.z()), Vector3d(hi.x(), lo.y(), hi.z()),
                                     Vector3d(hi.x(), hi.y(), hi.z()), Vector3d(lo.x(), hi.y(), hi.z())};
  // Faces counter-clockwise seen from outside.
  const int faces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};
  const Vector3d p(1.1, 0.4, -0.8);
  for (double t : {0.3, 1.7, 6.0}) {
    Vector3d sum = Vector3d::Zero(), sum_t = Vector3d::Zero();
    double largest = 0.0, largest_t = 0.0;
    for (const auto& f : faces) {
      std::array<Vector3d, 4> corners = {v[f[0]], v[f[1]], v[f[2]], v[f[3]]};
      TransientPanel panel;
      ASSERT_TRUE(MakeTransientPanel(corners, 4, &panel));
      const TransientDoubletIntegrals r = IntegrateTransientDoubletPanel(panel, p, Vector2d(0.8 * t, 0.0), t, kGravity, Tight());
      sum += r.velocity;
      sum_t += r.velocity_t;
      largest = std::max(largest, r.velocity.norm());
      largest_t = std::max(largest_t, r.velocity_t.norm());
    }
    std::printf("closed box t = %.1f s: |sum| / largest face = %.1e\n", t, sum.norm() / largest);
    // Each edge is integrated twice in opposite directions by the same rule on the same nodes
    // (reversed), so the sum cancels to round-off: 1e-12 of the largest face.
    EXPECT_LT(sum.norm(), 1e-12 * largest);
    EXPECT_LT(sum_t.norm(), 1e-12 * largest_t);
  }
}

TEST(TransientDoubletPanelTest, NonPositiveLagGivesZeros) {
  std::array<Vector3d, 4> corners = {Vector3d(0, 0, -1), Vector3d(1, 0, -1), Vector3d(1, 1, -1), Vector3d(0, 1, -1)};
  TransientPanel panel;
  ASSERT_TRUE(MakeTransientPanel(corners, 4, &panel));
  for (double t : {0.0, -1.0}) {
    const TransientDoubletIntegrals r = IntegrateTransientDoubletPanel(panel, Vector3d(2, 0, -1), Vector2d::Zero(), t, kGravity);
    EXPECT_EQ(r.potential, 0.0);
    EXPECT_EQ(r.velocity.norm(), 0.0);
  }
}

}  // namespace
}  // namespace seaway::green
