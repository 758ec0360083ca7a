// The adaptive panel integral of the transient kernel G^F (core/green/transient_panel_integral.h)
// against a much finer composite Gauss reference: the measured error of the rule per regime
// (printed as an error map) with the tolerance asserted, the centroid rule's order in the far
// field, symmetry, additivity over sub-panels, causality (t <= 0), the subdivision cap, the
// tolerance option and thread safety.
#include "core/green/transient_panel_integral.h"

#include <gtest/gtest.h>

#include "tests/support/split_mix_random.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "core/mesh/panel_mesh.h"

namespace seaway::green {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

constexpr double kGravity = 9.81;  // m/s^2

// The target: every output within 1e-6 of its envelope scale (header comment of
// transient_panel_integral.h), the default TransientPanelOptions::tolerance.
constexpr double kTolerance = 1e-6;
// The reference is accepted when two composite rules, 16 x 16 Gauss on m x m and on 2m x 2m
// parameter squares, agree to this fraction of the scale: five orders below the smallest
// tolerance asserted here (1e-8), so the reference's own error does not show in the figures
// (tighter is not reachable everywhere: 65536-term sums round at about 1e-13 of the scale).
constexpr double kReferenceAgreement = 1e-11;
constexpr int kReferenceOrder = 16;
constexpr int kReferenceFirstSubdivisions = 4;  // 64 points per direction
constexpr int kReferenceMaxSubdivisions = 64;   // 1024 points per direction
// The secondary (adaptive) reference, used only where the uniform one does not converge
// (near-singular near-surface pairs, where a uniform grid converges slowly): the rule itself
// at a tolerance 100 x tighter than the tightest asserted, with the largest cap.
constexpr double kSecondaryTolerance = 1e-10;
// Mirror-image nodes are not bitwise mirrored (the bilinear map rounds differently on each
// side), so a zero by symmetry comes out at round-off of the scale.
constexpr double kSymmetryTolerance = 1e-12;
// Centroid rule: error ~ C (h / r')^2, so doubling r' divides it by 4 (log2 ratio 2); the
// bounds leave room for the next order, (h / r')^3 at r'/h >= 25 (measured 1.96 to 2.00).
constexpr double kCentroidOrderMin = 1.8;
constexpr double kCentroidOrderMax = 2.2;
// Largest share of the sweep's cases allowed to hit the subdivision cap (measured: about 1.5 %,
// all of them near-surface or shallow pairs with r'_min < 10 h, the regime the cap is for).
constexpr double kMaxCappedFraction = 0.04;
// Evaluations of the point kernel per leaf are at most 8 x 8.
constexpr int kMaxEvaluationsPerLeaf = kTransientPanelMaxOrder * kTransientPanelMaxOrder;

using Random = test_support::SplitMixRandom;

// Panel shapes in their own plane, diameter about 1 (scaled by h): square, skewed convex quad,
// triangle, thin quad of aspect 5, trapezoid.
constexpr int kShapes = 5;
const char* const kShapeNames[kShapes] = {"square", "skewed", "triangle", "aspect-5", "trapezoid"};
std::array<Vector2d, 4> ShapeCorners(int shape, int* corner_count) {
  *corner_count = shape == 2 ? 3 : 4;
  switch (shape) {
    case 0:
      return {Vector2d(-.5, -.5), Vector2d(.5, -.5), Vector2d(.5, .5), Vector2d(-.5, .5)};
    case 1:
      return {Vector2d(-.5, -.3), Vector2d(.5, -.5), Vector2d(.3, .5), Vector2d(-.4, .2)};
    case 2:
      return {Vector2d(-.5, -.4), Vector2d(.5, -.4), Vector2d(0, .5), Vector2d(0, .5)};
    case 3:
      return {Vector2d(-.5, -.1), Vector2d(.5, -.1), Vector2d(.5, .1), Vector2d(-.5, .1)};
    default:
      return {Vector2d(-.5, -.3), Vector2d(.5, -.15), Vector2d(.5, .15), Vector2d(-.5, .3)};
  }
}

// Orientation: 0 horizontal (a bottom panel), 1 vertical (a side panel), 2 tilted 45 degrees.
std::array<Vector3d, 4> PanelCorners(int shape, int orientation, double h, const Vector3d& centre,
                                     int* corner_count) {
  const std::array<Vector2d, 4> s = ShapeCorners(shape, corner_count);
  const Vector3d ea(1, 0, 0);
  const Vector3d eb = orientation == 0   ? Vector3d(0, 1, 0)
                      : orientation == 1 ? Vector3d(0, 0, 1)
                                         : Vector3d(0, std::sqrt(0.5), std::sqrt(0.5));
  std::array<Vector3d, 4> c;
  for (int k = 0; k < 4; ++k) c[k] = centre + h * (s[k].x() * ea + s[k].y() * eb);
  return c;
}

TransientPanel MakePanel(const std::array<Vector3d, 4>& corners, int corner_count) {
  TransientPanel panel;
  EXPECT_TRUE(MakeTransientPanel(corners, corner_count, &panel));
  return panel;
}

struct Reference {
  TransientPanelIntegrals integrals;
  TransientPanelNorms scale;
  bool converged = false;
  int subdivisions = 0;
};

std::array<double, 4> Errors(const TransientPanelIntegrals& a, const TransientPanelIntegrals& b,
                             const TransientPanelNorms& s) {
  auto rel = [](double e, double scale) { return scale > 0.0 ? e / scale : e; };
  return {rel(std::abs(a.potential - b.potential), s.potential),
          rel((a.gradient - b.gradient).norm(), s.gradient),
          rel(std::abs(a.potential_t - b.potential_t), s.potential_t),
          rel((a.gradient_t - b.gradient_t).norm(), s.gradient_t)};
}

double MaxError(const TransientPanelIntegrals& a, const TransientPanelIntegrals& b,
                const TransientPanelNorms& s) {
  const std::array<double, 4> e = Errors(a, b, s);
  return *std::max_element(e.begin(), e.end());
}

// 16 x 16 Gauss on m x m parameter squares, m = 4, 8, ... until two successive m agree to
// kReferenceAgreement of the scale (the finer one is returned) or m = kReferenceMaxSubdivisions.
Reference ComputeReference(const TransientPanel& panel, const Vector3d& p, const Vector2d& d,
                           double t) {
  Reference ref;
  TransientPanelNorms coarse_scale;
  TransientPanelIntegrals coarse = IntegrateTransientPanelComposite(
      panel, p, d, t, kGravity, kReferenceOrder, kReferenceFirstSubdivisions, &coarse_scale);
  for (int m = 2 * kReferenceFirstSubdivisions; m <= kReferenceMaxSubdivisions; m *= 2) {
    ref.integrals =
        IntegrateTransientPanelComposite(panel, p, d, t, kGravity, kReferenceOrder, m, &ref.scale);
    ref.subdivisions = m;
    if (MaxError(coarse, ref.integrals, ref.scale) <= kReferenceAgreement) {
      ref.converged = true;
      return ref;
    }
    coarse = ref.integrals;
  }
  return ref;
}

// r'_min / h sampled on a 33 x 33 grid of the panel (for the classification only).
double ImageDistanceRatio(const std::array<Vector3d, 4>& c, int corner_count, const Vector3d& p,
                          const Vector2d& d, double h) {
  const Vector3d c3 = corner_count == 3 ? c[2] : c[3];
  double best = INFINITY;
  for (int i = 0; i <= 32; ++i) {
    for (int j = 0; j <= 32; ++j) {
      const double u = i / 32.0, v = j / 32.0;
      const Vector3d q =
          (1 - u) * (1 - v) * c[0] + u * (1 - v) * c[1] + u * v * c[2] + (1 - u) * v * c3;
      const Vector3d image(q.x() - d.x(), q.y() - d.y(), -q.z());
      best = std::min(best, (p - image).norm());
    }
  }
  return best / h;
}

// One case of the sweep: the ranges. Panel size h in [0.05, 2] m (log-uniform), five
// shapes, three orientations; 40 % near-surface pairs (panel top within 0.05 h of z = 0 or at
// it, field point 1e-3 h to 0.05 h below z = 0), the rest with the panel top at z = 0, within
// 0.1 h of it or 0.1 h to 5 m below, and the field point 1e-3 h to 0.1 h, 0.1 h to 1.1 h or
// 0.01 to 5 m deep; field point 0.5 h to 50 h from the panel centroid in a random horizontal
// direction (at least 0.6 h off the panel's axis when level with it); lag t in [0.05, 20] s
// (log-uniform); half the cases at forward speed U in [0, 10] m/s, offset d = (U t, 0).
struct Case {
  int shape = 0, orientation = 0, corner_count = 4;
  std::array<Vector3d, 4> corners;
  double h = 0.0, t = 0.0, speed = 0.0;
  Vector3d p;
  Vector2d d;
  std::string depth, band;
  double distance_ratio = 0.0;
};

Case MakeCase(Random& rng) {
  Case c;
  c.shape = rng.Index(kShapes);
  c.orientation = rng.Index(3);
  c.h = 0.05 * std::pow(40.0, rng.Uniform());
  int nc = 4;
  const std::array<Vector3d, 4> at_origin =
      PanelCorners(c.shape, c.orientation, c.h, Vector3d::Zero(), &nc);
  double z_top0 = -INFINITY;
  for (int k = 0; k < nc; ++k) z_top0 = std::max(z_top0, at_origin[k].z());
  const bool near_surface = rng.Uniform() < 0.4;
  const int depth_class = near_surface ? (rng.Index(2) == 0 ? 0 : 1) : rng.Index(3);
  double top = 0.0;
  if (depth_class == 1) top = -(near_surface ? 0.05 : 0.1) * c.h * rng.Uniform();
  if (depth_class == 2) top = -0.1 * c.h - 5.0 * rng.Uniform();
  c.corners = PanelCorners(c.shape, c.orientation, c.h, Vector3d(0, 0, top - z_top0), &nc);
  c.corner_count = nc;
  Vector3d centroid = Vector3d::Zero();
  for (int k = 0; k < nc; ++k) centroid += c.corners[k] / nc;
  const double distance = 0.5 * c.h * std::pow(100.0, rng.Uniform());
  const int point_class = near_surface ? 0 : rng.Index(3);
  double zp;
  if (point_class == 0) {
    zp = -c.h * std::pow(10.0, -3.0 + (near_surface ? 1.7 : 2.0) * rng.Uniform());
  } else if (point_class == 1) {
    zp = -c.h * (0.1 + rng.Uniform());
  } else {
    zp = -5.0 * rng.Uniform() - 0.01;
  }
  const double phi = 2.0 * M_PI * rng.Uniform();
  const double dz = zp - centroid.z();
  double horizontal = std::sqrt(std::max(0.0, distance * distance - dz * dz));
  if (horizontal < 0.6 * c.h && std::abs(dz) < 0.6 * c.h) horizontal = 0.6 * c.h;
  c.p = Vector3d(centroid.x() + horizontal * std::cos(phi),
                 centroid.y() + horizontal * std::sin(phi), zp);
  c.t = 0.05 * std::pow(400.0, rng.Uniform());
  c.speed = rng.Index(2) == 1 ? 10.0 * rng.Uniform() : 0.0;
  c.d = Vector2d(c.speed * c.t, 0.0);

  double z_top = -INFINITY;
  for (int k = 0; k < nc; ++k) z_top = std::max(z_top, c.corners[k].z());
  if (z_top > -0.05 * c.h && c.p.z() > -0.05 * c.h) {
    c.depth = "near-surface";
  } else if (z_top > -c.h || c.p.z() > -c.h) {
    c.depth = "shallow";
  } else {
    c.depth = "deep";
  }
  c.distance_ratio = ImageDistanceRatio(c.corners, nc, c.p, c.d, c.h);
  const double r = c.distance_ratio;
  c.band = r < 1 ? "r'/h < 1" : r < 3 ? "1-3" : r < 10 ? "3-10" : r < 50 ? "10-50" : ">= 50";
  return c;
}

struct Outcome {
  double error = 0.0;  // max over the four outputs, relative to the envelope scale
  bool converged = false, capped = false;
  int evaluations = 0;
  // Where the uniform reference does not converge but the rule is not capped: the difference
  // from the rule itself run at kSecondaryTolerance with the largest cap (a graded, adaptive
  // reference), and whether that one was capped.
  double secondary_error = 0.0;
  bool secondary_capped = false;
};

Outcome RunCase(const Case& c, const TransientPanelOptions& options) {
  const TransientPanel panel = MakePanel(c.corners, c.corner_count);
  const TransientPanelResult got = IntegrateTransientPanel(panel, c.p, c.d, c.t, kGravity, options);
  const Reference ref = ComputeReference(panel, c.p, c.d, c.t);
  Outcome o;
  o.converged = ref.converged;
  o.capped = got.summary.capped;
  o.evaluations = got.summary.kernel_evaluations;
  o.error = MaxError(got.integrals, ref.integrals, ref.scale);
  if (!o.converged && !o.capped) {
    TransientPanelOptions tight;
    tight.tolerance = kSecondaryTolerance;
    tight.max_subpanels = kTransientPanelSubpanelCapacity;
    const TransientPanelResult second =
        IntegrateTransientPanel(panel, c.p, c.d, c.t, kGravity, tight);
    o.secondary_error = MaxError(got.integrals, second.integrals, ref.scale);
    o.secondary_capped = second.summary.capped;
  }
  return o;
}

// Runs cases on up to 4 threads (the rule is thread-safe; the reference dominates the time).
std::vector<Outcome> RunCases(const std::vector<Case>& cases,
                              const TransientPanelOptions& options) {
  std::vector<Outcome> out(cases.size());
  const int threads = static_cast<int>(std::clamp(std::thread::hardware_concurrency(), 1u, 4u));
  std::vector<std::thread> pool;
  for (int w = 0; w < threads; ++w) {
    pool.emplace_back([&, w] {
      for (std::size_t i = w; i < cases.size(); i += threads) out[i] = RunCase(cases[i], options);
    });
  }
  for (std::thread& th : pool) th.join();
  return out;
}

struct RegimeStats {
  int cases = 0, capped = 0, unconverged = 0, measured = 0;
  double worst = 0.0;
  long long evaluations = 0;
  int max_evaluations = 0;
  void Add(const Outcome& o) {
    ++cases;
    if (o.capped) ++capped;
    if (!o.converged) ++unconverged;
    evaluations += o.evaluations;
    max_evaluations = std::max(max_evaluations, o.evaluations);
    if (o.converged && !o.capped) {
      ++measured;
      worst = std::max(worst, o.error);
    }
  }
};

void PrintMap(const char* title, const std::map<std::string, RegimeStats>& map) {
  std::printf("%s\n  %-34s %6s %6s %7s %11s %11s %9s\n", title, "regime", "cases", "capped",
              "unconv", "worst err", "mean evals", "max evals");
  for (const auto& [name, s] : map) {
    std::printf("  %-34s %6d %6d %7d %11.2e %11.1f %9d\n", name.c_str(), s.cases, s.capped,
                s.unconverged, s.worst, static_cast<double>(s.evaluations) / s.cases,
                s.max_evaluations);
  }
}

std::vector<Case> MakeCases(int n, std::uint64_t seed) {
  Random rng(seed);
  std::vector<Case> cases;
  for (int i = 0; i < n; ++i) cases.push_back(MakeCase(rng));
  return cases;
}

// (a) The measured error of the adaptive rule over the ranges, per regime.
void SweepAtTolerance(double tolerance, int n, std::uint64_t seed, bool print_bands) {
  const std::vector<Case> cases = MakeCases(n, seed);
  TransientPanelOptions options;
  options.tolerance = tolerance;
  ASSERT_TRUE(options.Validate().ok());
  const std::vector<Outcome> outcomes = RunCases(cases, options);

  std::map<std::string, RegimeStats> by_regime, by_depth, by_lag, by_shape;
  RegimeStats all;
  int unconverged_uncapped = 0;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const Case& c = cases[i];
    const Outcome& o = outcomes[i];
    const std::string speed = c.speed > 0.0 ? "U > 0" : "U = 0";
    by_regime[c.depth + ", " + c.band + ", " + speed].Add(o);
    by_depth[c.depth + ", " + speed].Add(o);
    const char* lag = c.t < 0.5 ? "t in [0.05, 0.5) s"
                      : c.t < 2 ? "t in [0.5, 2) s"
                      : c.t < 8 ? "t in [2, 8) s"
                                : "t in [8, 20] s";
    by_lag[lag].Add(o);
    by_shape[kShapeNames[c.shape]].Add(o);
    all.Add(o);
    if (!o.converged && !o.capped) {
      ++unconverged_uncapped;
      std::printf(
          "  uniform reference unconverged, rule not capped: case %zu, %s, h %.3g m, t "
          "%.3g s, U %.3g m/s, z_p %.3g m, r'_min/h %.3g, %d evaluations; difference "
          "from the finest uniform rule %.2e, from the rule at tolerance %.0e %.2e%s\n",
          i, kShapeNames[c.shape], c.h, c.t, c.speed, c.p.z(), c.distance_ratio, o.evaluations,
          o.error, kSecondaryTolerance, o.secondary_error, o.secondary_capped ? " (capped)" : "");
      if (!o.secondary_capped) {
        EXPECT_LE(o.secondary_error, tolerance) << "case " << i;
      }
    }
    if (o.converged && !o.capped) {
      EXPECT_LE(o.error, tolerance)
          << "case " << i << ": " << kShapeNames[c.shape] << " orientation " << c.orientation
          << " h " << c.h << " m, t " << c.t << " s, U " << c.speed << " m/s, p ("
          << c.p.transpose() << "), " << c.depth << ", r'_min/h " << c.distance_ratio
          << ", evaluations " << o.evaluations;
    }
    if (o.capped) {
      EXPECT_NE(c.depth, "deep") << "case " << i << " hit the cap in deep water";
      EXPECT_LT(c.distance_ratio, 10.0) << "case " << i << " hit the cap far from the image";
      EXPECT_LE(o.evaluations, options.max_subpanels * kMaxEvaluationsPerLeaf);
    }
  }
  std::printf(
      "tolerance %.0e: %d cases, worst error %.2e over %d measured (uncapped, reference "
      "converged), %d capped, %d reference unconverged (%d of them not capped), mean "
      "%.1f evaluations per call\n",
      tolerance, all.cases, all.worst, all.measured, all.capped, all.unconverged,
      unconverged_uncapped, static_cast<double>(all.evaluations) / all.cases);
  PrintMap("by depth and speed:", by_depth);
  if (print_bands) {
    PrintMap("by depth, r'_min / h and speed:", by_regime);
    PrintMap("by lag:", by_lag);
    PrintMap("by shape:", by_shape);
  }
  EXPECT_LE(all.capped, kMaxCappedFraction * all.cases);
  // Most of the sweep must actually be measured for the figures to mean anything.
  EXPECT_GE(all.measured, (1.0 - kMaxCappedFraction - 0.01) * all.cases);
}

TEST(TransientPanelIntegralTest, MeetsDefaultToleranceAgainstFineReferencePerRegime) {
  SweepAtTolerance(kTolerance, 1200, 20240611, true);
}

TEST(TransientPanelIntegralTest, MeetsLooserAndTighterTolerances) {
  SweepAtTolerance(1e-4, 400, 77, false);
  SweepAtTolerance(1e-8, 400, 78, false);
}

// (b) Far field: the centroid rule (area x G at the area centroid) is exact for linear
// integrands, so its error is ~ C (h / r')^2 with r' the image distance (the kernel's length
// scale): each doubling of r' divides it by 4, for the square and for the skewed quad.
TEST(TransientPanelIntegralTest, CentroidRuleIsSecondOrderInTheFarField) {
  // s; beta = t sqrt(g / r') <= 0.4 at r' >= 5 m: F ~ 2 mu beta, no oscillation and no zero
  // crossing, so the error relative to |int G^F dS| is meaningful.
  const double t = 0.3;
  const Vector3d direction = Vector3d(0.8, 0.3, -0.52).normalized();
  for (int shape : {0, 1}) {
    int nc;
    const std::array<Vector3d, 4> corners = PanelCorners(shape, 2, 0.2, Vector3d(0, 0, -1.0), &nc);
    const TransientPanel panel = MakePanel(corners, nc);
    std::vector<double> errors;
    for (double ratio : {25.0, 50.0, 100.0, 200.0}) {
      // r' = |p - image of the centroid| = ratio x h: the kernel depends on the image distance.
      const Vector3d image(panel.centroid.x(), panel.centroid.y(), -panel.centroid.z());
      const Vector3d p = image + ratio * panel.diameter * direction;
      const TransientPanelIntegrals centroid =
          IntegrateTransientPanelFixed(panel, p, Vector2d::Zero(), t, kGravity, 1);
      const Reference ref = ComputeReference(panel, p, Vector2d::Zero(), t);
      ASSERT_TRUE(ref.converged);
      const double e = std::abs(centroid.potential - ref.integrals.potential) /
                       std::abs(ref.integrals.potential);
      errors.push_back(e);
      const double order = errors.size() > 1 ? std::log2(errors[errors.size() - 2] / e) : 0.0;
      std::printf(
          "centroid rule, %s, r'/h = %4.0f: relative error of int G^F dS %.3e, order %.2f\n",
          kShapeNames[shape], ratio, e, order);
      if (errors.size() > 1) {
        EXPECT_GE(order, kCentroidOrderMin) << kShapeNames[shape] << " r/h " << ratio;
        EXPECT_LE(order, kCentroidOrderMax) << kShapeNames[shape] << " r/h " << ratio;
      }
    }
  }
  // And the adaptive rule takes the centroid rule (one evaluation) far enough away.
  int nc;
  const std::array<Vector3d, 4> corners = PanelCorners(1, 2, 0.2, Vector3d(0, 0, -1.0), &nc);
  const TransientPanel panel = MakePanel(corners, nc);
  const Vector3d far = panel.centroid + 2000.0 * panel.diameter * direction;
  const TransientPanelResult r = IntegrateTransientPanel(panel, far, Vector2d::Zero(), t, kGravity);
  EXPECT_EQ(r.summary.rule, TransientPanelRule::kCentroid);
  EXPECT_EQ(r.summary.kernel_evaluations, 1);
}

// (c) A panel symmetric about y = 0 with the field point on y = 0 (offset along x): zero
// y-gradient. For quads the rule's nodes are mirror images of each other (the bilinear map and
// its sub-squares are symmetric), so the zero holds to round-off whenever the subdivision is
// complete (not capped: a capped refinement may stop on one side first). A triangle's collapsed
// quad is not mirror-symmetric, so there the zero holds to the rule's tolerance.
TEST(TransientPanelIntegralTest, SymmetricPanelGivesZeroTransverseGradient) {
  const std::array<std::array<Vector3d, 4>, 4> panels = {{
      // bottom trapezoid, tilted quad reaching z = -0.01, vertical transom-like quad at x = 0
      // reaching z = 0, and a triangle just below z = 0
      {Vector3d(-0.5, -0.3, -0.4), Vector3d(0.5, -0.15, -0.4), Vector3d(0.5, 0.15, -0.4),
       Vector3d(-0.5, 0.3, -0.4)},
      {Vector3d(-0.2, -0.5, -0.6), Vector3d(0.3, -0.5, -0.01), Vector3d(0.3, 0.5, -0.01),
       Vector3d(-0.2, 0.5, -0.6)},
      {Vector3d(0.0, -0.4, -0.5), Vector3d(0.0, -0.4, 0.0), Vector3d(0.0, 0.4, 0.0),
       Vector3d(0.0, 0.4, -0.5)},
      {Vector3d(0.0, -0.4, -0.02), Vector3d(0.6, 0.0, -0.02), Vector3d(0.0, 0.4, -0.02),
       Vector3d(0.0, 0.4, -0.02)},
  }};
  const std::array<int, 4> counts = {4, 4, 4, 3};
  int checked = 0, capped = 0;
  for (int k = 0; k < 4; ++k) {
    const TransientPanel panel = MakePanel(panels[k], counts[k]);
    const double tolerance = counts[k] == 3 ? kTolerance : kSymmetryTolerance;
    for (const Vector3d& p :
         {Vector3d(1.5, 0.0, -0.3), Vector3d(-0.7, 0.0, -0.005), Vector3d(8.0, 0.0, -2.0)}) {
      for (double t : {0.1, 1.0, 4.0, 15.0}) {
        for (double speed : {0.0, 6.0}) {
          const Vector2d d(speed * t, 0.0);
          const TransientPanelResult r = IntegrateTransientPanel(panel, p, d, t, kGravity);
          if (r.summary.capped) {
            ++capped;
            continue;
          }
          TransientPanelNorms scale;
          IntegrateTransientPanelComposite(panel, p, d, t, kGravity, 8, 8, &scale);
          EXPECT_LE(std::abs(r.integrals.gradient.y()), tolerance * scale.gradient)
              << "panel " << k << " p " << p.transpose() << " t " << t << " U " << speed;
          EXPECT_LE(std::abs(r.integrals.gradient_t.y()), tolerance * scale.gradient_t)
              << "panel " << k << " p " << p.transpose() << " t " << t << " U " << speed;
          ++checked;
        }
      }
    }
  }
  std::printf("symmetry: %d configurations checked, %d capped (skipped)\n", checked, capped);
  EXPECT_GE(checked, 80);
}

// (d) Additivity: the four bilinear sub-panels of a quad (and the four midpoint triangles of a
// triangle) integrated separately sum to the whole panel within the rule's tolerance (each side
// is within the tolerance of the truth, and the children's scales add up to the parent's).
TEST(TransientPanelIntegralTest, SumOverFourSubPanelsEqualsWholePanel) {
  struct Config {
    Vector3d p;
    double t, speed;
  };
  const std::array<Config, 6> configs = {{{Vector3d(1.2, 0.4, -0.02), 3.0, 0.0},
                                          {Vector3d(1.2, 0.4, -0.02), 3.0, 5.0},
                                          {Vector3d(0.3, 1.0, -1.5), 10.0, 0.0},
                                          {Vector3d(4.0, -2.0, -0.5), 0.3, 8.0},
                                          {Vector3d(-0.8, 0.2, -0.01), 1.2, 0.0},
                                          {Vector3d(20.0, 3.0, -0.2), 18.0, 10.0}}};
  for (int shape : {0, 1, 2}) {
    int nc;
    const std::array<Vector3d, 4> c = PanelCorners(shape, 1, 0.8, Vector3d(0, 0, -0.45), &nc);
    const TransientPanel whole = MakePanel(c, nc);
    std::array<std::array<Vector3d, 4>, 4> parts;
    if (nc == 4) {
      const Vector3d m01 = 0.5 * (c[0] + c[1]), m12 = 0.5 * (c[1] + c[2]);
      const Vector3d m23 = 0.5 * (c[2] + c[3]), m30 = 0.5 * (c[3] + c[0]);
      const Vector3d mid = 0.25 * (c[0] + c[1] + c[2] + c[3]);
      parts = {{{c[0], m01, mid, m30},
                {m01, c[1], m12, mid},
                {mid, m12, c[2], m23},
                {m30, mid, m23, c[3]}}};
    } else {
      const Vector3d m01 = 0.5 * (c[0] + c[1]), m12 = 0.5 * (c[1] + c[2]);
      const Vector3d m20 = 0.5 * (c[2] + c[0]);
      parts = {{{c[0], m01, m20, m20},
                {m01, c[1], m12, m12},
                {m20, m12, c[2], c[2]},
                {m01, m12, m20, m20}}};
    }
    for (const Config& cfg : configs) {
      const Vector2d d(cfg.speed * cfg.t, 0.0);
      const TransientPanelResult w = IntegrateTransientPanel(whole, cfg.p, d, cfg.t, kGravity);
      ASSERT_FALSE(w.summary.capped);
      TransientPanelIntegrals sum;
      for (const std::array<Vector3d, 4>& part : parts) {
        const TransientPanel sub = MakePanel(part, nc);
        const TransientPanelResult r = IntegrateTransientPanel(sub, cfg.p, d, cfg.t, kGravity);
        ASSERT_FALSE(r.summary.capped);
        sum.potential += r.integrals.potential;
        sum.gradient += r.integrals.gradient;
        sum.potential_t += r.integrals.potential_t;
        sum.gradient_t += r.integrals.gradient_t;
      }
      const Reference ref = ComputeReference(whole, cfg.p, d, cfg.t);
      ASSERT_TRUE(ref.converged);
      EXPECT_LE(MaxError(w.integrals, sum, ref.scale), 2.0 * kTolerance)
          << "shape " << shape << " p " << cfg.p.transpose() << " t " << cfg.t;
      EXPECT_LE(MaxError(w.integrals, ref.integrals, ref.scale), kTolerance);
    }
  }
}

// (e) Causality: G^F vanishes before the impulse, and t = 0 is the impulse itself (the
// Rankine part carries it), so t <= 0 gives zeros without evaluating anything.
TEST(TransientPanelIntegralTest, NonPositiveLagGivesZeros) {
  int nc;
  const std::array<Vector3d, 4> corners = PanelCorners(0, 1, 0.5, Vector3d(0, 0, -0.3), &nc);
  const TransientPanel panel = MakePanel(corners, nc);
  for (double t : {0.0, -1e-9, -2.0}) {
    const TransientPanelResult r =
        IntegrateTransientPanel(panel, Vector3d(1, 0.2, -0.1), Vector2d(3, 0), t, kGravity);
    EXPECT_EQ(r.integrals.potential, 0.0);
    EXPECT_EQ(r.integrals.potential_t, 0.0);
    EXPECT_EQ(r.integrals.gradient, Vector3d::Zero());
    EXPECT_EQ(r.integrals.gradient_t, Vector3d::Zero());
    EXPECT_EQ(r.summary.rule, TransientPanelRule::kNone);
    EXPECT_EQ(r.summary.kernel_evaluations, 0);
    EXPECT_FALSE(r.summary.capped);
  }
  // A degenerate panel likewise.
  TransientPanel flat;
  EXPECT_FALSE(MakeTransientPanel(
      {Vector3d(0, 0, -1), Vector3d(1, 0, -1), Vector3d(2, 0, -1), Vector3d(3, 0, -1)}, 4, &flat));
  EXPECT_EQ(IntegrateTransientPanel(flat, Vector3d(1, 1, -1), Vector2d::Zero(), 1.0, kGravity)
                .summary.kernel_evaluations,
            0);
}

// The hard corner: both points within a small fraction of h of z = 0, large t (the kernel is
// ~ sqrt(2) g t / R^2 sin(g t^2 / (4 R)), thousands of wavelengths over the panel). The rule
// returns in bounded work, finite, and says that it hit the cap.
TEST(TransientPanelIntegralTest, NearSurfaceCapIsBoundedAndReported) {
  const std::array<Vector3d, 4> corners = {Vector3d(0, 0, -0.5), Vector3d(1, 0, -0.5),
                                           Vector3d(1, 0, 0), Vector3d(0, 0, 0)};
  const TransientPanel panel = MakePanel(corners, 4);
  for (int cap : {1, 16, 256, kTransientPanelSubpanelCapacity}) {
    TransientPanelOptions options;
    options.max_subpanels = cap;
    ASSERT_TRUE(options.Validate().ok());
    const TransientPanelResult r = IntegrateTransientPanel(
        panel, Vector3d(1.3, 0.01, -1e-4), Vector2d::Zero(), 20.0, kGravity, options);
    EXPECT_TRUE(r.summary.capped) << cap;
    EXPECT_LE(r.summary.subpanels, cap);
    EXPECT_LE(r.summary.kernel_evaluations, cap * kMaxEvaluationsPerLeaf);
    EXPECT_TRUE(std::isfinite(r.integrals.potential) && r.integrals.gradient.allFinite() &&
                std::isfinite(r.integrals.potential_t) && r.integrals.gradient_t.allFinite());
    std::printf("near-surface cap %4d: %5d sub-panels, %6d evaluations, capped %d\n", cap,
                r.summary.subpanels, r.summary.kernel_evaluations, r.summary.capped ? 1 : 0);
  }
  // A field point on z = 0 touching the image of the panel's top edge (r'_min = 0): still
  // bounded, capped, finite.
  const TransientPanelResult r =
      IntegrateTransientPanel(panel, Vector3d(0.5, 0.0, 0.0), Vector2d::Zero(), 2.0, kGravity);
  EXPECT_TRUE(r.summary.capped);
  EXPECT_TRUE(std::isfinite(r.integrals.potential) && r.integrals.gradient.allFinite());
}

TEST(TransientPanelIntegralTest, OptionsAreValidated) {
  TransientPanelOptions options;
  EXPECT_TRUE(options.Validate().ok());
  options.tolerance = 0.0;
  EXPECT_FALSE(options.Validate().ok());
  options.tolerance = 1e-6;
  options.max_subpanels = 0;
  EXPECT_FALSE(options.Validate().ok());
  options.max_subpanels = kTransientPanelSubpanelCapacity + 1;
  EXPECT_FALSE(options.Validate().ok());
}

// The mesh overload integrates the stored corners; the result does not depend on the thread.
TEST(TransientPanelIntegralTest, MeshOverloadAndThreadsGiveIdenticalResults) {
  std::vector<Vector3d> vertices = {Vector3d(0, -0.5, -0.2), Vector3d(1, -0.5, -0.2),
                                    Vector3d(1, -0.5, 0.0), Vector3d(0, -0.5, 0.0),
                                    Vector3d(1, -0.2, -0.6)};
  std::vector<mesh::Panel> panels(2);
  panels[0].vertices = {0, 1, 2, 3};
  panels[1].vertices = {0, 4, 1, mesh::kNoVertex};
  const mesh::PanelMesh m(vertices, panels, mesh::MeshSymmetry{});
  const std::vector<Case> cases = MakeCases(64, 5);
  for (int k = 0; k < 2; ++k) {
    std::array<Vector3d, 4> c;
    for (int j = 0; j < m.panels()[k].corner_count(); ++j) c[j] = m.Corner(k, j);
    if (k == 1) c[3] = c[2];
    const Vector3d p(1.4, 0.3, -0.05);
    const TransientPanelResult a =
        IntegrateTransientPanel(m, k, p, Vector2d(2.0, 0.0), 1.7, kGravity);
    const TransientPanelResult b = IntegrateTransientPanel(c, m.panels()[k].corner_count(), p,
                                                           Vector2d(2.0, 0.0), 1.7, kGravity);
    EXPECT_EQ(a.integrals.potential, b.integrals.potential);
    EXPECT_EQ(a.integrals.gradient_t, b.integrals.gradient_t);
    EXPECT_GT(a.summary.kernel_evaluations, 0);
  }
  std::vector<TransientPanelResult> serial(cases.size()), parallel(cases.size());
  for (std::size_t i = 0; i < cases.size(); ++i) {
    serial[i] = IntegrateTransientPanel(cases[i].corners, cases[i].corner_count, cases[i].p,
                                        cases[i].d, cases[i].t, kGravity);
  }
  std::vector<std::thread> pool;
  for (int w = 0; w < 4; ++w) {
    pool.emplace_back([&, w] {
      for (std::size_t i = w; i < cases.size(); i += 4) {
        parallel[i] = IntegrateTransientPanel(cases[i].corners, cases[i].corner_count, cases[i].p,
                                              cases[i].d, cases[i].t, kGravity);
      }
    });
  }
  for (std::thread& th : pool) th.join();
  for (std::size_t i = 0; i < cases.size(); ++i) {
    EXPECT_EQ(serial[i].integrals.potential, parallel[i].integrals.potential) << i;
    EXPECT_EQ(serial[i].integrals.gradient, parallel[i].integrals.gradient) << i;
    EXPECT_EQ(serial[i].summary.kernel_evaluations, parallel[i].summary.kernel_evaluations) << i;
  }
}

}  // namespace
}  // namespace seaway::green
