// Memory tables (core/bem/memory_table.h): y-symmetry against the explicitly mirrored mesh,
// zero-speed reciprocity of the potential kernel, entries against direct panel integrals,
// option validation and the progress callback.
#include "core/bem/memory_table.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "core/green/transient_panel_integral.h"
#include "core/mesh/clip.h"
#include "core/mesh/parametric/builtin_hull.h"
#include "tests/support/status_matchers.h"

namespace seaway::bem {
namespace {

using ::seaway::test_support::IsErrorWithMessage;
using ::testing::HasSubstr;

constexpr double kGravity = 9.81;
// float32 rounding of one entry is 2^-24 = 6e-8 relative to the entry; the half + image and the
// mirrored full mesh use the same corners (up to Mirrored's 1e-10 snap of on-plane vertices), so
// they agree to rounding; 1e-6 of the block maximum leaves a wide margin.
constexpr double kSymmetryTolerance = 1e-6;
// Entries against direct calls: same code path, so only the float32 rounding (2^-24 relative)
// separates them; twice that.
constexpr double kRoundingTolerance = 1.2e-7;

mesh::PanelMesh WettedHull(const char* spec) {
  absl::StatusOr<mesh::BuiltinHull> hull = mesh::MakeBuiltinHull(spec);
  EXPECT_TRUE(hull.ok()) << hull.status();
  absl::StatusOr<mesh::PanelMesh> wetted = mesh::ClipAtWaterplane(hull->surface, mesh::Attitude{});
  EXPECT_TRUE(wetted.ok()) << wetted.status();
  return *wetted;
}

const MemoryKernel kAllKinds[] = {MemoryKernel::kNormalVelocity, MemoryKernel::kPotential,
                                  MemoryKernel::kNormalVelocityDt, MemoryKernel::kPotentialDt};

TEST(MemoryTableTest, HalfMeshWithImageMatchesMirroredFullMesh) {
  const mesh::PanelMesh half = WettedHull("wigley:panels=200");
  ASSERT_TRUE(half.symmetry().about_y0);
  const mesh::PanelMesh full = half.Mirrored();
  const int n = half.panel_count();
  ASSERT_EQ(full.panel_count(), 2 * n);
  // Mirrored appends the images in order: panel n + j is the image of panel j.
  // (Corners are compared, not centroids: a warped quad's centroid depends on the diagonal of
  // its split, which the reversed corner order of the image changes.)
  for (int j = 0; j < n; ++j) {
    const int count = half.panels()[j].corner_count();
    for (int c = 0; c < count; ++c) {
      Eigen::Vector3d q = half.Corner(j, count - 1 - c);
      q.y() = -q.y();
      ASSERT_LT((full.Corner(n + j, c) - q).norm(), 1e-9);
    }
  }
  MemoryTableOptions options;
  options.lags = 4;
  options.time_step_s = 0.3;
  options.speed_m_s = 1.5;  // Fn 0.28 on L = 3 m
  options.threads = 2;
  absl::StatusOr<MemoryTables> th = BuildMemoryTables(half, options);
  absl::StatusOr<MemoryTables> tf = BuildMemoryTables(full, options);
  ASSERT_TRUE(th.ok()) << th.status();
  ASSERT_TRUE(tf.ok()) << tf.status();
  ASSERT_EQ(th->images(), 2);
  ASSERT_EQ(tf->images(), 1);
  const int nf = tf->panel_count();
  for (int m = 1; m <= options.lags; ++m) {
    for (MemoryKernel kind : kAllKinds) {
      const float* f = tf->Block(m, kind, 0);
      double scale = 0.0;
      for (int q = 0; q < nf * nf; ++q) scale = std::max(scale, std::abs(double{f[q]}));
      ASSERT_GT(scale, 0.0);
      double worst = 0.0;
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
          worst = std::max(worst, std::abs(double{th->At(m, kind, 0, i, j)} - f[i * nf + j]));
          worst = std::max(worst, std::abs(double{th->At(m, kind, 1, i, j)} - f[i * nf + n + j]));
        }
      }
      EXPECT_LE(worst, kSymmetryTolerance * scale)
          << "lag " << m << " kind " << static_cast<int>(kind);
    }
  }
}

// Reciprocity at U = 0: G^F(p, q, t) depends on p and q only through R = |p_h - q_h| and
// Z = z_p + z_q, so it is symmetric in p and q, and P_ij / A_j (the mean of G^F over panel j at
// centroid i) differs from P_ji / A_i only by the panels' second moments: expanding about the
// area centroid (the linear term vanishes there),
//   |P_ij / A_j - G^F(c_i, c_j)| <= (1/2) rho_j^2 max |Hessian of G^F|,
// rho_j = the panel's radius (max corner distance from the centroid). The Hessian is bounded by
// the kernel's amplitude A times its two length scales (transient_panel_integral.h): the
// geometric variation on r' (the r'^(-3/2) factor and its neighbours: second derivative <= ~4 /
// r'^2) and the phase wavenumber kappa = g t^2 / (4 r'^2), which give
//   |H| <= A (4 / r'^2 + 3 kappa / r' + kappa^2),
// and so the bound
//   |P_ij / A_j - P_ji / A_i| <= (1/2) (rho_i^2 + rho_j^2) A (4 / r'^2 + 3 kappa / r' + kappa^2)
// with A = the largest |P / A| of the pair over the lags (>= the envelope at each lag, since
// the kernel away from the surface does not grow with t over these lags) and kappa at the
// largest lag and the smallest r'. The panel integrals are taken at tolerance 1e-9 so that the
// quadrature error is negligible, and float32 rounding adds 1e-7 A.
TEST(MemoryTableTest, PotentialKernelIsReciprocalAtZeroSpeed) {
  // Four small panels of different sizes, shapes and orientations, 3-7 m apart, 0.4-1.5 m deep.
  std::vector<Eigen::Vector3d> v;
  std::vector<mesh::Panel> panels;
  auto add_quad = [&](const Eigen::Vector3d& c, const Eigen::Vector3d& e1,
                      const Eigen::Vector3d& e2) {
    const int b = static_cast<int>(v.size());
    v.push_back(c - e1 - e2);
    v.push_back(c + e1 - e2);
    v.push_back(c + e1 + e2);
    v.push_back(c - e1 + e2);
    mesh::Panel p;
    p.vertices = {b, b + 1, b + 2, b + 3};
    panels.push_back(p);
  };
  auto add_tri = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b2,
                     const Eigen::Vector3d& c) {
    const int b = static_cast<int>(v.size());
    v.push_back(a);
    v.push_back(b2);
    v.push_back(c);
    mesh::Panel p;
    p.vertices = {b, b + 1, b + 2, mesh::kNoVertex};
    panels.push_back(p);
  };
  add_quad({0.0, 0.0, -0.5}, {0.03, 0.0, 0.0}, {0.0, 0.02, 0.0});         // horizontal
  add_quad({4.0, 1.0, -1.0}, {0.02, 0.0, 0.0}, {0.0, 0.0, 0.025});        // vertical, facing y
  add_tri({-2.0, 3.0, -1.5}, {-1.96, 3.0, -1.5}, {-2.0, 3.03, -1.47});    // slanted triangle
  add_quad({1.5, -4.0, -0.4}, {0.02, 0.01, 0.0}, {-0.005, 0.01, -0.02});  // skewed
  const mesh::PanelMesh m(v, panels, mesh::MeshSymmetry{});
  MemoryTableOptions options;
  options.lags = 20;
  options.time_step_s = 0.1;  // t to 2 s
  options.panel_tolerance = 1e-9;
  options.threads = 1;
  absl::StatusOr<MemoryTables> t = BuildMemoryTables(m, options);
  ASSERT_TRUE(t.ok()) << t.status();
  const int n = m.panel_count();
  std::vector<double> radius(n, 0.0);
  for (int i = 0; i < n; ++i) {
    for (int c = 0; c < panels[i].corner_count(); ++c) {
      radius[i] = std::max(radius[i], (m.Corner(i, c) - m.geometry()[i].centroid).norm());
    }
  }
  // Negative control: at forward speed the offset (U t, 0) breaks the symmetry, and the same
  // bound must fail for some entry (so the check discriminates).
  MemoryTableOptions moving = options;
  moving.speed_m_s = 2.0;
  absl::StatusOr<MemoryTables> tu = BuildMemoryTables(m, moving);
  ASSERT_TRUE(tu.ok()) << tu.status();
  const double t_max = options.lags * options.time_step_s;
  int checked = 0, moving_violations = 0;
  double worst_ratio = 0.0, loosest_bound = 0.0;
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      const Eigen::Vector3d& ci = m.geometry()[i].centroid;
      const Eigen::Vector3d& cj = m.geometry()[j].centroid;
      const double r_image =
          std::hypot((ci - cj).head<2>().norm(), ci.z() + cj.z()) - radius[i] - radius[j];
      const double kappa = kGravity * t_max * t_max / (4.0 * r_image * r_image);
      const double ai = m.geometry()[i].area, aj = m.geometry()[j].area;
      double amplitude = 0.0;
      for (int lag = 1; lag <= options.lags; ++lag) {
        amplitude =
            std::max(amplitude, std::abs(t->At(lag, MemoryKernel::kPotential, 0, i, j) / aj));
      }
      const double bound = 0.5 * (radius[i] * radius[i] + radius[j] * radius[j]) * amplitude *
                               (4.0 / (r_image * r_image) + 3.0 * kappa / r_image + kappa * kappa) +
                           1e-7 * amplitude;
      ASSERT_LT(bound, 0.01 * amplitude) << "test is not sharp for pair " << i << ", " << j;
      loosest_bound = std::max(loosest_bound, bound / amplitude);
      for (int lag = 1; lag <= options.lags; ++lag) {
        const double pij = t->At(lag, MemoryKernel::kPotential, 0, i, j) / aj;
        const double pji = t->At(lag, MemoryKernel::kPotential, 0, j, i) / ai;
        EXPECT_LE(std::abs(pij - pji), bound) << "pair " << i << ", " << j << " lag " << lag;
        worst_ratio = std::max(worst_ratio, std::abs(pij - pji) / bound);
        const double uij = tu->At(lag, MemoryKernel::kPotential, 0, i, j) / aj;
        const double uji = tu->At(lag, MemoryKernel::kPotential, 0, j, i) / ai;
        if (std::abs(uij - uji) > bound) ++moving_violations;
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 6 * options.lags);
  EXPECT_GT(moving_violations, checked / 2);
  std::printf(
      "reciprocity: worst |P_ij/A_j - P_ji/A_i| / bound = %.3g, loosest bound / amplitude "
      "= %.3g; at U = 2 m/s %d of %d entries exceed the bound\n",
      worst_ratio, loosest_bound, moving_violations, checked);
}

TEST(MemoryTableTest, EntriesMatchDirectPanelIntegrals) {
  const mesh::PanelMesh half = WettedHull("wigley:panels=200");
  MemoryTableOptions options;
  options.lags = 6;
  options.time_step_s = 0.25;
  options.speed_m_s = 1.0;
  options.threads = 2;
  absl::StatusOr<MemoryTables> t = BuildMemoryTables(half, options);
  ASSERT_TRUE(t.ok()) << t.status();
  const int n = half.panel_count();
  green::TransientPanelOptions po;
  po.tolerance = options.panel_tolerance;
  po.max_subpanels = options.max_subpanels;
  std::mt19937 rng(12345);
  std::uniform_int_distribution<int> panel(0, n - 1), lag(1, options.lags), image(0, 1);
  for (int trial = 0; trial < 40; ++trial) {
    const int i = panel(rng), j = panel(rng), m = lag(rng), s = image(rng);
    const int count = half.panels()[j].corner_count();
    std::array<Eigen::Vector3d, 4> c;
    for (int k = 0; k < count; ++k) {
      c[k] = half.Corner(j, s == 0 ? k : count - 1 - k);
      if (s == 1) c[k].y() = -c[k].y();
    }
    if (count == 3) c[3] = c[2];
    const double time = m * options.time_step_s;
    const green::TransientPanelResult r = green::IntegrateTransientPanel(
        c, count, half.geometry()[i].centroid, Eigen::Vector2d(options.speed_m_s * time, 0.0), time,
        kGravity, po);
    const Eigen::Vector3d& normal = half.geometry()[i].normal;
    const double expected[4] = {normal.dot(r.integrals.gradient), r.integrals.potential,
                                normal.dot(r.integrals.gradient_t), r.integrals.potential_t};
    for (int k = 0; k < 4; ++k) {
      const double got = t->At(m, kAllKinds[k], s, i, j);
      EXPECT_LE(std::abs(got - expected[k]), kRoundingTolerance * std::abs(expected[k]) + 1e-30)
          << "i " << i << " j " << j << " lag " << m << " image " << s << " kind " << k;
    }
  }
  EXPECT_EQ(t->summary().panel_integrals, static_cast<std::int64_t>(n) * n * 2 * options.lags);
  EXPECT_GE(t->summary().kernel_evaluations, t->summary().panel_integrals);
  EXPECT_EQ(t->summary().bytes, t->data().size() * sizeof(float));
  EXPECT_EQ(t->summary().bytes, static_cast<std::size_t>(n) * n * 2 * 4 * options.lags * 4);
  EXPECT_GT(t->summary().last_lag_relative_magnitude, 0.0);
  EXPECT_LE(t->summary().last_lag_relative_magnitude, 1.0);
}

TEST(MemoryTableTest, ResultDoesNotDependOnThreadCountAndKindsAreOptional) {
  const mesh::PanelMesh half = WettedHull("wigley:panels=200");
  MemoryTableOptions options;
  options.lags = 2;
  options.time_step_s = 0.5;
  options.threads = 1;
  absl::StatusOr<MemoryTables> a = BuildMemoryTables(half, options);
  options.threads = 3;
  options.time_derivatives = false;
  absl::StatusOr<MemoryTables> b = BuildMemoryTables(half, options);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(b->kinds(), 2);
  EXPECT_FALSE(b->has_kind(MemoryKernel::kPotentialDt));
  for (int m = 1; m <= 2; ++m) {
    for (int k = 0; k < 2; ++k) {
      for (int s = 0; s < 2; ++s) {
        const int nn = half.panel_count() * half.panel_count();
        const float* x = a->Block(m, kAllKinds[k], s);
        const float* y = b->Block(m, kAllKinds[k], s);
        EXPECT_TRUE(std::equal(x, x + nn, y)) << m << " " << k << " " << s;
      }
    }
  }
}

TEST(MemoryTableTest, ValidationNamesFieldAndRange) {
  const mesh::PanelMesh half = WettedHull("wigley:panels=200");
  struct Case {
    void (*mutate)(MemoryTableOptions&);
    const char* field;
    const char* range;
  };
  const Case cases[] = {
      {[](MemoryTableOptions& o) { o.speed_m_s = -1.0; }, "speed_m_s", "[0, 100]"},
      {[](MemoryTableOptions& o) { o.speed_m_s = NAN; }, "speed_m_s", "[0, 100]"},
      {[](MemoryTableOptions& o) { o.time_step_s = 0.0; }, "time_step_s", "(0, 100]"},
      {[](MemoryTableOptions& o) { o.lags = 0; }, "lags", "[1, 100000]"},
      {[](MemoryTableOptions& o) { o.gravity_m_s2 = -9.81; }, "gravity_m_s2", "(0, 100]"},
      {[](MemoryTableOptions& o) { o.panel_tolerance = 0.5; }, "panel_tolerance", "[1e-12, 0.1]"},
      {[](MemoryTableOptions& o) { o.max_subpanels = 0; }, "max_subpanels", "[1, 512]"},
      {[](MemoryTableOptions& o) { o.threads = -2; }, "threads", "[0, 1024]"},
  };
  for (const Case& c : cases) {
    MemoryTableOptions o;
    c.mutate(o);
    EXPECT_THAT(o.Validate(), IsErrorWithMessage(HasSubstr(c.field), HasSubstr(c.range)));
    EXPECT_THAT(BuildMemoryTables(half, o), IsErrorWithMessage(HasSubstr(c.field)));
  }
  EXPECT_TRUE(MemoryTableOptions{}.Validate().ok());
  MemoryTableOptions big;
  big.max_bytes = 1000;
  EXPECT_THAT(BuildMemoryTables(half, big), IsErrorWithMessage(HasSubstr("max_bytes")));
  // A panel at the free surface (centroid z = 0) is refused, named 1-based.
  std::vector<Eigen::Vector3d> v = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  mesh::Panel p;
  p.vertices = {0, 1, 2, 3};
  EXPECT_THAT(BuildMemoryTables(mesh::PanelMesh(v, {p}, {}), MemoryTableOptions{}),
              IsErrorWithMessage(HasSubstr("panel 1"), HasSubstr("z = 0")));
  EXPECT_THAT(BuildMemoryTables(mesh::PanelMesh(), MemoryTableOptions{}),
              IsErrorWithMessage(HasSubstr("no panels")));
}

TEST(MemoryTableTest, ProgressIsMonotoneAndReachesOne) {
  const mesh::PanelMesh half = WettedHull("wigley:panels=200");
  MemoryTableOptions options;
  options.lags = 1;
  options.threads = 2;
  std::vector<double> seen;
  absl::StatusOr<MemoryTables> t =
      BuildMemoryTables(half, options, [&](double f) { seen.push_back(f); });
  ASSERT_TRUE(t.ok()) << t.status();
  ASSERT_FALSE(seen.empty());
  EXPECT_EQ(seen.back(), 1.0);
  EXPECT_LE(seen.size(), 102u);
  for (std::size_t k = 0; k < seen.size(); ++k) {
    EXPECT_GE(seen[k], 0.0);
    EXPECT_LE(seen[k], 1.0);
    if (k > 0) {
      EXPECT_GE(seen[k], seen[k - 1]);
    }
  }
}

}  // namespace
}  // namespace seaway::bem
