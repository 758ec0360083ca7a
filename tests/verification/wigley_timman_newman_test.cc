// Timman-Newman for a SURFACE-PIERCING hull: the symmetry relation with its waterline terms.
//
// Green's second identity for the displacement potentials phi_j(U) (speed U) and phi_k(-U)
// (speed -U), over the fluid bounded by the mean hull S, the free surface F and infinity, with
// the Neumann-Kelvin free-surface condition (i w -/+ U d/dx)^2 phi + g phi_z = 0 on z = 0
// (exp(+i w t), ship frame), gives (docs/theory.md section 5.5, derived there):
//
//   T_kj(U) - T_jk(-U) = W_jk,
//   T_kj(U) = int_S phi_j(U) (i w n_k - m_k(U)) dS        (the Ogilvie-Tuck force integral:
//                                                          rho T_kj = w^2 A_kj - i w B_kj)
//   W_jk = (1/g) oint_Gamma [ 2 i w U phi_j(U) phi_k(-U)
//                             + U^2 ( phi_j(U) d/dx phi_k(-U) - phi_k(-U) d/dx phi_j(U) ) ] N_1 dl
//
// (N: horizontal normal of the waterline Gamma out of the waterplane, dl > 0). The free-surface
// integral is a pure x-divergence and leaves only this line integral. For a submerged body
// W = 0 and the plain relation A_jk(U) = A_kj(-U) holds (forward_speed_symmetry_test.cc, to
// 0.2%); for a surface-piercing hull W is not zero, so the plain relation is NOT a property of
// the Neumann-Kelvin problem, and the independent check of the solver is the relation with W.
// This test computes both sides from the solver's harmonic potentials (harmonic_response.h,
// the same tables and march as the impulse route) on the Wigley III at Fn 0.2 (wigley:model=III,
// panels=400, 196 stored panels, L = 3 m, fresh water, dt 0.05 s), heave-pitch:
// the Wigley is fore-aft symmetric, so phi_k(-U)(x, y, z) = s_k phi_k(U)(-x, y, z) with s_3 = 1,
// s_5 = -1 (pitch about midships changes sign under x -> -x), T_53(-U) = -T_53(U), and the
// relation reads
//   T_35 + T_53 = W_53   (both at +U).
//
// The waterline values come from the panels: phi at z = 0 by linear extrapolation from the top
// panel and the one below it (collocation points half a panel height below the waterline),
// d/dx phi from the body condition (normal derivative) and finite differences along the
// waterline and down the hull. That is a first-order estimate of W; its error is what the
// tolerance below covers.

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <map>
#include <set>
#include <vector>

#include <gtest/gtest.h>

#include "core/bem/harmonic_response.h"
#include "core/bem/influence_tables.h"
#include "core/bem/waterline_table.h"
#include "core/mesh/clip.h"
#include "core/mesh/parametric/builtin_hull.h"

namespace seaway::bem {
namespace {

using cd = std::complex<double>;

constexpr double kG = 9.81;
constexpr double kRho = 1000.0;
constexpr double kL = 3.0;
constexpr double kFroude = 0.2;

// Memory: K = 400 lags (a 20 s record, hard cut as in harmonic_response.h). The identity needs
// the untruncated kernel; measured, K = 100 and 200 leave residuals up to 14% (B) that K = 400
// removes where the waterline estimate is good (omega' 2-3: A within 0.64%).
constexpr int kLags = 400;
// Measured (K = 400), residual |T_35 + T_53 - W_53| / max(|T_35|, |T_53|) in A and B at
// omega' = 2, 2.5, .., 4.5, against the plain relation |T_35 + T_53| / max:
//   A: 0.08, 0.12, 0.64, 4.7, 65, 18%   (plain 11, 15, 22, 38, 32, 54%)
//   B: 2.5, 5.0, 3.5, 1.8, 2.8, 0.08%   (plain 28, 88, 181, 129, 86, 59%)
// The large residuals are where A35 and A53 cross zero (|A35| < 1.5 kg m against 26 at omega' 2)
// and where the first-order waterline estimate is least accurate: changing the extrapolation
// from linear to zero order moves W by 1 to 116% of the larger term (printed as "W estimate").
// Bounds: everywhere, residual < kTruncationAllowance + that estimate spread; where the spread
// is below kTruncationAllowance, the 3% of the larger term.
constexpr double kTruncationAllowance = 0.01;  // K = 400 against 200 moves the residual ~1%
constexpr double kWaterlineRelationBound = 0.03;

struct WaterlinePoint {
  int top = 0;    // stored panel whose top edge is the segment
  int below = 0;  // the stored panel sharing the top panel's lower edge
  Eigen::Vector3d mid = Eigen::Vector3d::Zero();
  Eigen::Vector3d tangent = Eigen::Vector3d::Zero();  // unit, along the waterline (+x order)
  double n1_length = 0.0;                             // N_1 dl, m
};

const mesh::PanelMesh& WettedWigley() {
  static const mesh::PanelMesh wetted = [] {
    absl::StatusOr<mesh::BuiltinHull> hull = mesh::MakeBuiltinHull("wigley:model=III,panels=400");
    EXPECT_TRUE(hull.ok()) << hull.status();
    absl::StatusOr<mesh::PanelMesh> w = mesh::ClipAtWaterplane(hull->surface, mesh::Attitude{});
    EXPECT_TRUE(w.ok()) << w.status();
    return *w;
  }();
  return wetted;
}

// The waterline segments sorted by x, each with its top panel and the panel below it.
std::vector<WaterlinePoint> WaterlinePoints(const mesh::PanelMesh& m, double u) {
  absl::StatusOr<std::vector<WaterlineSegment>> segments = FindWaterlineSegments(m, u, kG);
  EXPECT_TRUE(segments.ok()) << segments.status();
  std::vector<WaterlinePoint> out;
  for (const WaterlineSegment& s : *segments) {
    const mesh::Panel& top = m.panels()[static_cast<std::size_t>(s.source_panel)];
    const int cc = top.corner_count();
    std::set<int> lower;  // the top panel's corners off the waterline
    for (int c = 0; c < cc; ++c) {
      if (c != s.corner && c != (s.corner + 1) % cc) lower.insert(top.vertices[static_cast<std::size_t>(c)]);
    }
    int below = -1;
    for (int p = 0; p < m.panel_count() && below < 0; ++p) {
      if (p == s.source_panel) continue;
      int shared = 0;
      for (const std::int32_t v : m.panels()[static_cast<std::size_t>(p)].vertices) shared += lower.count(v) > 0;
      if (shared == 2) below = p;
    }
    EXPECT_GE(below, 0) << "no panel below waterline panel " << s.source_panel;
    WaterlinePoint w;
    w.top = s.source_panel;
    w.below = below;
    w.mid = 0.5 * (s.start + s.end);
    w.tangent = (s.end - s.start).normalized();
    if (w.tangent.x() < 0) w.tangent = -w.tangent;
    w.n1_length = s.normal.x() * s.length_m;
    out.push_back(w);
  }
  std::sort(out.begin(), out.end(), [](const WaterlinePoint& a, const WaterlinePoint& b) {
    return a.mid.x() < b.mid.x();
  });
  return out;
}

// W_53 = (1/g) oint [2 i w U phi_5(U) phi_3(-U) + U^2 (phi_5(U) d/dx phi_3(-U)
// - phi_3(-U) d/dx phi_5(U))] N_1 dl over the whole waterline (2 x the stored half), with
// phi_3(-U)(x) = phi_3(U)(-x) and d/dx phi_3(-U)(x) = -(d/dx phi_3(U))(-x) (fore-aft mirror).
// phi3, phi5: displacement potentials at +U on the stored panels. Waterline phi: linear
// extrapolation to z = 0 from the top panel and the one below (linear), or the top panel's
// value (zero order). d/dx phi: the body condition's normal derivative plus finite differences
// along the waterline (central in arc length, one-sided at the ends) and down the hull.
cd WaterlineTerm53(const mesh::PanelMesh& m, const InfluenceTables& t,
                   const std::vector<WaterlinePoint>& wl, const std::vector<int>& mirror, double w,
                   const Eigen::VectorXcd& phi3, const Eigen::VectorXcd& phi5, bool linear) {
  const double u = t.options().speed_m_s;
  const auto& normals = t.rankine().generalized_normals();
  const std::vector<mesh::PanelGeometry>& geo = m.geometry();
  const cd iw(0.0, w);
  const std::size_t nw = wl.size();
  std::vector<cd> f3(nw), f5(nw), g3(nw), g5(nw);
  for (int mode = 0; mode < 2; ++mode) {
    const Eigen::VectorXcd& ph = mode == 0 ? phi3 : phi5;
    std::vector<cd>& f = mode == 0 ? f3 : f5;
    for (std::size_t a = 0; a < nw; ++a) {
      const double zt = geo[static_cast<std::size_t>(wl[a].top)].centroid.z();
      const double zb = geo[static_cast<std::size_t>(wl[a].below)].centroid.z();
      f[a] = ph(wl[a].top);
      if (linear) f[a] += (ph(wl[a].top) - ph(wl[a].below)) * (0.0 - zt) / (zt - zb);
    }
  }
  for (int mode = 0; mode < 2; ++mode) {
    const Eigen::VectorXcd& ph = mode == 0 ? phi3 : phi5;
    const std::vector<cd>& f = mode == 0 ? f3 : f5;
    std::vector<cd>& g = mode == 0 ? g3 : g5;
    for (std::size_t a = 0; a < nw; ++a) {
      const int top = wl[a].top;
      const Eigen::Vector3d nrm = geo[static_cast<std::size_t>(top)].normal;
      const cd dn = mode == 0 ? iw * normals(top, 2) : iw * normals(top, 4) + u * normals(top, 2);
      const std::size_t lo = a == 0 ? 0 : a - 1, hi = a + 1 == nw ? a : a + 1;
      const cd along = (f[hi] - f[lo]) / (wl[hi].mid - wl[lo].mid).norm();
      const Eigen::Vector3d tan = (wl[a].tangent - wl[a].tangent.dot(nrm) * nrm).normalized();
      const Eigen::Vector3d d = geo[static_cast<std::size_t>(wl[a].below)].centroid -
                                geo[static_cast<std::size_t>(top)].centroid;
      const Eigen::Vector3d down = (d - d.dot(nrm) * nrm - d.dot(tan) * tan).normalized();
      const cd downward = (ph(wl[a].below) - ph(top)) / d.dot(down);
      g[a] = dn * nrm.x() + along * tan.x() + downward * down.x();
    }
  }
  cd sum = 0.0;
  for (std::size_t a = 0; a < nw; ++a) {
    const std::size_t b = static_cast<std::size_t>(mirror[a]);
    const cd p3m = f3[b], dp3m = -g3[b];
    sum += 2.0 * (2.0 * iw * u * f5[a] * p3m + u * u * (f5[a] * dp3m - p3m * g5[a])) * wl[a].n1_length;
  }
  return sum / kG;
}

TEST(WigleyTimmanNewmanTest, HeavePitchRelationHoldsWithItsWaterlineTerm) {
  const mesh::PanelMesh& m = WettedWigley();
  InfluenceTableOptions o;
  o.speed_m_s = kFroude * std::sqrt(kG * kL);
  o.time_step_s = 0.05;
  o.lags = kLags;
  o.water_density_kg_m3 = kRho;
  o.gravity_m_s2 = kG;
  absl::StatusOr<InfluenceTables> t = InfluenceTables::Build(m, o);
  ASSERT_TRUE(t.ok()) << t.status();
  ASSERT_TRUE(t->y_symmetric());
  const double u = o.speed_m_s;
  const int n = t->stored_panels();
  const auto& normals = t->rankine().generalized_normals();
  const Eigen::VectorXd& areas = t->rankine().areas();
  const std::vector<WaterlinePoint> wl = WaterlinePoints(m, u);
  ASSERT_GE(wl.size(), 6u);
  // Fore-aft mirror of each waterline point.
  std::vector<int> mirror(wl.size());
  for (std::size_t a = 0; a < wl.size(); ++a) {
    double best = 1e30;
    for (std::size_t b = 0; b < wl.size(); ++b) {
      const double d = (wl[b].mid - Eigen::Vector3d(-wl[a].mid.x(), wl[a].mid.y(), 0.0)).norm();
      if (d < best) best = d, mirror[a] = static_cast<int>(b);
    }
    ASSERT_LT(best, 1e-9) << "the mesh is not fore-aft symmetric at waterline point " << a;
  }

  double worst_plain = 0.0, worst_relation = 0.0;
  std::printf("Wigley III Fn 0.2, %d stored panels, %zu waterline segments, dt 0.05 s, K 100\n", n,
              wl.size());
  for (const double wn : {2.0, 2.5, 3.0, 3.5, 4.0, 4.5}) {
    const double w = wn / std::sqrt(kL / kG);
    const HarmonicSolver solver(*t, w);
    Eigen::MatrixXcd v(n, 2);
    v.col(0) = normals.col(2).cast<cd>();
    v.col(1) = normals.col(4).cast<cd>();
    const Eigen::MatrixXcd phi_v = solver.Potential(SymmetryClass::kSymmetric,
                                                    solver.Sources(SymmetryClass::kSymmetric, v));
    const cd iw(0.0, w);
    // Displacement potentials at +U: d phi_3/dn = i w n_3, d phi_5/dn = i w n_5 + U n_3.
    const Eigen::VectorXcd phi3 = iw * phi_v.col(0);
    const Eigen::VectorXcd phi5 = iw * phi_v.col(1) + u * phi_v.col(0);
    // T_kj = int phi_j (i w n_k - m_k) dS over the whole hull (2 x the stored half).
    cd t35 = 0.0, t53 = 0.0;
    for (int i = 0; i < n; ++i) {
      t35 += 2.0 * phi5(i) * iw * normals(i, 2) * areas(i);
      t53 += 2.0 * phi3(i) * (iw * normals(i, 4) - u * normals(i, 2)) * areas(i);
    }
    // W_53 with the waterline values extrapolated linearly (the estimate) and taken at the top
    // collocation point (zero order; the difference measures the estimate's own error).
    const cd w53 = WaterlineTerm53(m, *t, wl, mirror, w, phi3, phi5, /*linear=*/true);
    const cd w53_zero = WaterlineTerm53(m, *t, wl, mirror, w, phi3, phi5, /*linear=*/false);
    // In A and B: rho T = w^2 A - i w B.
    const auto a_of = [&](cd x) { return kRho * x.real() / (w * w); };
    const auto b_of = [&](cd x) { return -kRho * x.imag() / w; };
    const double scale_a = std::max(std::abs(a_of(t35)), std::abs(a_of(t53)));
    const double scale_b = std::max(std::abs(b_of(t35)), std::abs(b_of(t53)));
    const double plain_a = std::abs(a_of(t35 + t53)) / scale_a;
    const double plain_b = std::abs(b_of(t35 + t53)) / scale_b;
    const double rel_a = std::abs(a_of(t35 + t53 - w53)) / scale_a;
    const double rel_b = std::abs(b_of(t35 + t53 - w53)) / scale_b;
    const double est_a = std::abs(a_of(w53 - w53_zero)) / scale_a;
    const double est_b = std::abs(b_of(w53 - w53_zero)) / scale_b;
    std::printf(
        "  omega' %.1f  A35 %+.4g A53 %+.4g A_W %+.4g: plain %.1f%%, with W %.2f%% (W estimate +-%.1f%%)"
        " | B35 %+.4g B53 %+.4g B_W %+.4g: plain %.1f%%, with W %.2f%% (+-%.1f%%)\n",
        wn, a_of(t35), a_of(t53), a_of(w53), 100 * plain_a, 100 * rel_a, 100 * est_a, b_of(t35),
        b_of(t53), b_of(w53), 100 * plain_b, 100 * rel_b, 100 * est_b);
    worst_plain = std::max({worst_plain, plain_a, plain_b});
    worst_relation = std::max({worst_relation, rel_a, rel_b});
    EXPECT_LT(rel_a, kTruncationAllowance + est_a) << "A, omega' " << wn;
    EXPECT_LT(rel_b, kTruncationAllowance + est_b) << "B, omega' " << wn;
    if (est_a < kTruncationAllowance) {
      EXPECT_LT(rel_a, kWaterlineRelationBound) << "A, omega' " << wn;
    }
    if (est_b < kTruncationAllowance) {
      EXPECT_LT(rel_b, kWaterlineRelationBound) << "B, omega' " << wn;
    }
  }
  std::printf("  worst: plain relation %.1f%%, with the waterline term %.2f%%\n", 100 * worst_plain,
              100 * worst_relation);
}

}  // namespace
}  // namespace seaway::bem
