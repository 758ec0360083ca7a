// Exact Rankine panel integrals against independent references: the far-field multipole
// expansion, Gauss's solid-angle theorem on a closed cube, and fine tensor Gauss quadrature.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <vector>

#include "core/green/rankine_panel.h"

namespace seaway::green {
namespace {

using Eigen::Vector3d;
using Corners = std::array<Vector3d, 4>;

constexpr double kPi = 3.14159265358979323846;
// Sum of 216 solid angles of magnitude <= 2 pi: round-off only (issue 3 asks 1e-10).
constexpr double kSolidAngleTolerance = 1e-10;
// 64 x 64 Gauss-Legendre on a panel seen from >= 0.5 panel size converges like
// (1 + sqrt 2)^-128 ~ 1e-49, so the reference is exact to round-off; the exact formulas are
// asked to agree to 1e-10 relative (issue 3).
constexpr int kGaussOrder = 64;
constexpr double kQuadratureTolerance = 1e-10;

// Gauss-Legendre nodes and weights on [0, 1] by Newton on P_n (Abramowitz & Stegun 25.4.29).
void GaussLegendre01(int n, std::vector<double>* x, std::vector<double>* w) {
  x->assign(n, 0.0);
  w->assign(n, 0.0);
  for (int i = 0; i < n; ++i) {
    double t = std::cos(kPi * (i + 0.75) / (n + 0.5));
    double dp = 0.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = t;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2 * k - 1) * t * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (t * p1 - p0) / (t * t - 1);
      const double step = p1 / dp;
      t -= step;
      if (std::abs(step) < 1e-17) break;
    }
    (*x)[i] = 0.5 * (1 + t);
    (*w)[i] = 1.0 / ((1 - t * t) * dp * dp);  // 2 / ((1 - t^2) P'^2), halved for [0, 1]
  }
}

// The four integrals by Gauss quadrature over the bilinear map of the corners (a triangle is
// the quad with its last corner repeated), on `split` x `split` equal cells of (u, v).
RankinePanelIntegrals Quadrature(const Corners& c, int nc, const Vector3d& p, int split = 1) {
  static std::vector<double> x, w;
  if (x.empty()) GaussLegendre01(kGaussOrder, &x, &w);
  const Vector3d c3 = nc == 3 ? c[2] : c[3];
  const Vector3d n =
      (nc == 3 ? (c[1] - c[0]).cross(c[2] - c[0]) : (c[2] - c[0]).cross(c3 - c[1])).normalized();
  RankinePanelIntegrals out;
  const int nodes = kGaussOrder * split;
  for (int i = 0; i < nodes; ++i) {
    for (int j = 0; j < nodes; ++j) {
      const double u = (i / kGaussOrder + x[i % kGaussOrder]) / split;
      const double v = (j / kGaussOrder + x[j % kGaussOrder]) / split;
      const Vector3d q =
          (1 - u) * (1 - v) * c[0] + u * (1 - v) * c[1] + u * v * c[2] + (1 - u) * v * c3;
      const Vector3d qu = (1 - v) * (c[1] - c[0]) + v * (c[2] - c3);
      const Vector3d qv = (1 - u) * (c3 - c[0]) + u * (c[2] - c[1]);
      const double jw =
          qu.cross(qv).norm() * w[i % kGaussOrder] * w[j % kGaussOrder] / (split * split);
      const Vector3d R = p - q;
      const double r = R.norm(), r3 = r * r * r, nr = n.dot(R);
      out.source += jw / r;
      out.source_gradient += -jw * R / r3;
      out.dipole += jw * nr / r3;
      out.dipole_gradient += jw * (n / r3 - 3 * nr * R / (r3 * r * r));
    }
  }
  return out;
}

// Unit-free measures: errors relative to max(|reference|, natural scale A/rho^k), where rho is
// the distance to the panel centre, because D and components of the gradients vanish exactly
// at some points (in-plane points outside the panel).
struct Errors {
  double s = 0, ds = 0, d = 0, dd = 0;
};
Errors Compare(const RankinePanelIntegrals& a, const RankinePanelIntegrals& b, double area,
               double rho) {
  Errors e;
  e.s = std::abs(a.source - b.source) / std::max(std::abs(b.source), area / rho);
  e.ds = (a.source_gradient - b.source_gradient).norm() /
         std::max(b.source_gradient.norm(), area / (rho * rho));
  e.d = std::abs(a.dipole - b.dipole) / std::max(std::abs(b.dipole), area / (rho * rho));
  e.dd = (a.dipole_gradient - b.dipole_gradient).norm() /
         std::max(b.dipole_gradient.norm(), area / (rho * rho * rho));
  return e;
}

Corners TiltedQuad() {
  const Vector3d o(0.3, -0.2, 0.5), e1(0.8, 0.3, 0.1), e2(-0.2, 0.7, 0.4);
  return {o, o + 1.1 * e1, o + 0.9 * e1 + 1.2 * e2, o - 0.1 * e1 + 0.8 * e2};
}

TEST(RankinePanelVerificationTest, AgreesWithFineGaussQuadrature) {
  const std::vector<std::pair<Corners, int>> panels = {
      {{Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(1, 1, 0), Vector3d(0, 1, 0)}, 4},
      {TiltedQuad(), 4},
      {{Vector3d(0.1, 0, 0.2), Vector3d(1.0, 0.3, -0.1), Vector3d(0.4, 0.9, 0.3), Vector3d()}, 3},
      // A long thin quad (aspect ratio 5) and a trapezoid.
      {{Vector3d(0, 0, 0), Vector3d(2.5, 0, 0), Vector3d(2.5, 0.5, 0), Vector3d(0, 0.5, 0)}, 4},
      {{Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(0.7, 0.6, 0.1), Vector3d(0.2, 0.6, 0.1)},
       4}};
  Errors worst;
  int count = 0;
  for (const auto& [c, nc] : panels) {
    Vector3d centre = Vector3d::Zero();
    for (int k = 0; k < nc; ++k) centre += c[k];
    centre /= nc;
    double size = 0;
    for (int i = 0; i < nc; ++i)
      for (int j = 0; j < nc; ++j) size = std::max(size, (c[i] - c[j]).norm());
    const Vector3d n =
        (nc == 3 ? (c[1] - c[0]).cross(c[2] - c[0]) : (c[2] - c[0]).cross(c[3] - c[1]));
    const double area = n.norm() / 2;
    // Points on shells of radius 0.5 .. 10 panel sizes beyond the bounding sphere (so their
    // distance to the panel exceeds 0.5 size), in a fixed quasi-random set of directions,
    // including in-plane directions.
    for (double shell : {0.5, 0.8, 1.5, 3.0, 10.0}) {
      for (int k = 0; k < 40; ++k) {
        const double zeta = k < 4 ? 0.0 : std::cos(kPi * (k + 0.5) / 40);
        const double phi = 2.399963229728653 * k;  // golden angle
        const double s = std::sqrt(1 - zeta * zeta);
        Vector3d dir(s * std::cos(phi), s * std::sin(phi), zeta);
        if (k < 4) dir = (dir - dir.dot(n.normalized()) * n.normalized()).normalized();
        const double rho = size * (0.5 + shell);
        const Vector3d p = centre + rho * dir;
        const Errors e = Compare(IntegrateRankinePanel(c, nc, p), Quadrature(c, nc, p), area, rho);
        EXPECT_LT(e.s, kQuadratureTolerance) << p.transpose();
        EXPECT_LT(e.ds, kQuadratureTolerance) << p.transpose();
        EXPECT_LT(e.d, kQuadratureTolerance) << p.transpose();
        EXPECT_LT(e.dd, kQuadratureTolerance) << p.transpose();
        worst.s = std::max(worst.s, e.s);
        worst.ds = std::max(worst.ds, e.ds);
        worst.d = std::max(worst.d, e.d);
        worst.dd = std::max(worst.dd, e.dd);
        ++count;
      }
    }
  }
  std::printf(
      "%d points, worst relative error vs %dx%d Gauss: S %.2e, grad S %.2e, D %.2e, "
      "grad D %.2e\n",
      count, kGaussOrder, kGaussOrder, worst.s, worst.ds, worst.d, worst.dd);
}

TEST(RankinePanelVerificationTest, NearFieldAgreesWithCompositeQuadrature) {
  // Points 0.02 .. 0.3 panel sizes from a unit square, over the interior, an edge, a corner and
  // outside. 16 x 16 cells of 64 x 64 Gauss points: each cell (0.0625) is seen from >= 0.3 of
  // its size, so the composite rule converges like 1.8^-128 ~ 1e-33 per cell.
  const Corners sq = {Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(1, 1, 0), Vector3d(0, 1, 0)};
  Errors worst;
  for (const Vector3d& p :
       {Vector3d(0.5, 0.5, 0.02), Vector3d(0.3, 0.0, 0.03), Vector3d(0.0, 0.0, -0.05),
        Vector3d(1.02, 0.5, 0.02), Vector3d(0.7, 0.2, -0.3), Vector3d(1.1, 1.1, 0.02)}) {
    const Errors e = Compare(IntegrateRankinePanel(sq, 4, p), Quadrature(sq, 4, p, 16), 1.0,
                             (p - Vector3d(0.5, 0.5, 0)).norm());
    EXPECT_LT(std::max({e.s, e.ds, e.d, e.dd}), kQuadratureTolerance) << p.transpose();
    worst.s = std::max(worst.s, e.s);
    worst.ds = std::max(worst.ds, e.ds);
    worst.d = std::max(worst.d, e.d);
    worst.dd = std::max(worst.dd, e.dd);
  }
  std::printf(
      "near field, worst relative error vs composite Gauss: S %.2e, grad S %.2e, D %.2e, "
      "grad D %.2e\n",
      worst.s, worst.ds, worst.d, worst.dd);
}

TEST(RankinePanelVerificationTest, FarFieldApproachesMonopoleAtThirdOrder) {
  // About its centroid a panel has no first moment, so S = A/r + O(A L^2 / r^3): r^3 (S - A/r)
  // tends to a constant (the quadrupole term). Unit square centred at the origin, tilted view.
  const Corners sq = {Vector3d(-0.5, -0.5, 0), Vector3d(0.5, -0.5, 0), Vector3d(0.5, 0.5, 0),
                      Vector3d(-0.5, 0.5, 0)};
  const Vector3d dir = Vector3d(0.3, 0.5, 0.8).normalized();
  // Quadrupole of the unit square: S - A/r -> (3 (d.J d) - tr J)/(2 r^3), J = int x x^T dA
  // = diag(1/12, 1/12, 0).
  const double j = 1.0 / 12;
  const double quad = (3 * j * (dir.x() * dir.x() + dir.y() * dir.y()) - 2 * j) / 2;
  std::printf("  r        S - A/r       r^3 (S - A/r)   quadrupole %.6e\n", quad);
  for (double r : {5.0, 10.0, 20.0, 40.0, 80.0}) {
    const auto res = IntegrateRankinePanel(sq, 4, r * dir);
    const double err = res.source - 1.0 / r;
    std::printf("  %-6.0f  %+.6e  %+.6e\n", r, err, err * r * r * r);
    // Next term is O(L^4 / r^5): relative to the quadrupole it is O(1/r^2); 1/r^2 x 2 bounds it.
    EXPECT_NEAR(err * r * r * r, quad, 2.0 / (r * r)) << r;
    // Dipole likewise: D -> A (n.d) / r^2.
    EXPECT_NEAR(res.dipole * r * r, dir.z(), 2.0 / (r * r)) << r;
  }
  // Far away the edge sum cancels: about log10(r / L) digits are lost. Against the two-term
  // expansion (remainder O(L^4 / r^5), below 1e-12 relative for r >= 1e3):
  std::printf("  r        relative error of S vs A/r + quadrupole/r^3\n");
  for (double r : {1e3, 1e4, 1e5, 1e6}) {
    const double s = IntegrateRankinePanel(sq, 4, r * dir).source;
    const double expansion = 1.0 / r + quad / (r * r * r);
    const double rel = std::abs(s - expansion) * r;
    std::printf("  %-7.0e  %.2e\n", r, rel);
    // Cancellation bound: 16 eps x r / L.
    EXPECT_LT(rel, 16 * 2.2e-16 * r + 1e-12) << r;
  }
}

// A closed cube [-1, 1]^3 of 6 x 6 x 6 = 216 quads, normals outward (into the fluid).
std::vector<Corners> Cube(int m) {
  std::vector<Corners> panels;
  for (int axis = 0; axis < 3; ++axis) {
    for (int side : {-1, 1}) {
      const int a = (axis + 1) % 3, b = (axis + 2) % 3;  // (a, b, axis) is right-handed
      for (int i = 0; i < m; ++i) {
        for (int k = 0; k < m; ++k) {
          auto pt = [&](int ii, int kk) {
            Vector3d v;
            v[axis] = side;
            v[a] = -1 + 2.0 * ii / m;
            v[b] = -1 + 2.0 * kk / m;
            return v;
          };
          // Counter-clockwise seen from outside: e_a then e_b for +side, reversed for -side.
          if (side > 0) {
            panels.push_back({pt(i, k), pt(i + 1, k), pt(i + 1, k + 1), pt(i, k + 1)});
          } else {
            panels.push_back({pt(i, k), pt(i, k + 1), pt(i + 1, k + 1), pt(i + 1, k)});
          }
        }
      }
    }
  }
  return panels;
}

TEST(RankinePanelVerificationTest, ClosedCubeSolidAngle) {
  const std::vector<Corners> cube = Cube(6);
  auto total = [&](const Vector3d& p, int skip) {
    double sum = 0;
    for (int i = 0; i < static_cast<int>(cube.size()); ++i)
      if (i != skip) sum += IntegrateRankinePanel(cube[i], 4, p).dipole;
    return sum;
  };
  double worst = 0;
  // Inside (incl. 1e-6 under a face and near a corner): -4 pi.
  for (const Vector3d& p : {Vector3d(0, 0, 0), Vector3d(0.3, -0.7, 0.55),
                            Vector3d(0.999999, 0.1, 0.2), Vector3d(-0.99, -0.99, 0.99)}) {
    const double e = std::abs(total(p, -1) + 4 * kPi);
    EXPECT_LT(e, kSolidAngleTolerance) << p.transpose();
    worst = std::max(worst, e);
  }
  // Outside (incl. 1e-6 above a face, and a point in a face's plane): 0.
  for (const Vector3d& p : {Vector3d(3, 0.2, -0.4), Vector3d(1.000001, 0.1, 0.2),
                            Vector3d(0.2, 1.5, 1.0), Vector3d(-5, 7, 9)}) {
    const double e = std::abs(total(p, -1));
    EXPECT_LT(e, kSolidAngleTolerance) << p.transpose();
    worst = std::max(worst, e);
  }
  // At every panel centroid: with the self-panel's +2 pi (limit from the fluid side) the sum is
  // the outside value 0; without it (the principal value) it is -2 pi.
  for (int i = 0; i < static_cast<int>(cube.size()); ++i) {
    const Vector3d c = (cube[i][0] + cube[i][1] + cube[i][2] + cube[i][3]) / 4;
    const double e_all = std::abs(total(c, -1));
    const double e_pv = std::abs(total(c, i) + 2 * kPi);
    EXPECT_LT(e_all, kSolidAngleTolerance) << i;
    EXPECT_LT(e_pv, kSolidAngleTolerance) << i;
    worst = std::max({worst, e_all, e_pv});
  }
  std::printf("worst closed-cube solid-angle error: %.2e\n", worst);
}

}  // namespace
}  // namespace seaway::green
