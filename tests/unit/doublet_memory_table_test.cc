// The doublet memory tables (core/bem/doublet_memory_table.h) on a closed submerged box of flat
// panels (tests/support/decked_box.h, deck at z = -1 m):
//   - entries equal the single-panel doublet integrals (core/green/transient_doublet_panel.h)
//     to float32 rounding and the quadrature tolerance;
//   - a closed surface of equal doublets induces nothing outside it: every row of DN sums to
//     zero (the shared edges cancel: round-off) and every row of DP sums to zero (the integral
//     of dG^F/dn over a closed surface is that of a harmonic function's Laplacian: quadrature);
//   - the half mesh's direct + image parts reproduce the full mesh (symmetry classes);
//   - the layout says doublet, and the version-1 file writer refuses such tables.
#include "core/bem/doublet_memory_table.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "core/bem/memory_table_file.h"
#include "core/green/transient_doublet_panel.h"
#include "tests/support/decked_box.h"
#include "tests/support/temp_dir.h"

namespace seaway::bem {
namespace {

mesh::PanelMesh SubmergedBox(bool half) {
  test_support::DeckedBoxSpec s;
  s.length = 4.0;
  s.beam = 2.0;
  s.draft = 2.5;       // bottom at z = -2.5 m
  s.freeboard = -1.0;  // deck at z = -1 m: the whole box below the surface
  s.nx = 4;
  s.ny = 2;
  s.nz = 2;
  s.half = half;
  return test_support::MakeDeckedBox(s);
}

MemoryTableOptions Options() {
  MemoryTableOptions o;
  o.speed_m_s = 2.0;
  o.time_step_s = 0.4;
  o.lags = 4;
  o.panel_tolerance = 1e-9;
  o.threads = 2;
  return o;
}

TEST(DoubletMemoryTableTest, EntriesAreThePanelIntegrals) {
  const mesh::PanelMesh box = SubmergedBox(false);
  auto tables = BuildDoubletMemoryTables(box, Options());
  ASSERT_TRUE(tables.ok()) << tables.status();
  EXPECT_TRUE(tables->layout().doublet);
  const int n = box.panel_count();
  green::TransientDoubletOptions tight;
  tight.panel.tolerance = 1e-9;
  tight.segment.tolerance = 1e-9;
  double worst = 0.0;
  for (int m : {1, 4}) {
    const double t = m * 0.4;
    for (int i = 0; i < n; i += 3) {
      for (int j = 0; j < n; j += 2) {
        std::array<Eigen::Vector3d, 4> corners;
        for (int c = 0; c < 4; ++c) corners[c] = box.Corner(j, c);
        green::TransientPanel panel;
        ASSERT_TRUE(green::MakeTransientPanel(corners, 4, &panel));
        const auto& field = box.geometry()[static_cast<std::size_t>(i)];
        const green::TransientDoubletIntegrals d = green::IntegrateTransientDoubletPanel(
            panel, field.centroid, Eigen::Vector2d(2.0 * t, 0.0), t, 9.81, tight);
        const double expect[4] = {field.normal.dot(d.velocity), d.potential,
                                  field.normal.dot(d.velocity_t), d.potential_t};
        for (int k = 0; k < 4; ++k) {
          const double got = tables->At(m, static_cast<MemoryKernel>(k), 0, i, j);
          // float32 rounding 6e-8 relative, plus 1e-8 of the block's largest entry.
          const float* block = tables->Block(m, static_cast<MemoryKernel>(k), 0);
          double block_max = 0.0;
          for (int q = 0; q < n * n; ++q) block_max = std::max(block_max, std::abs(double(block[q])));
          worst = std::max(worst, std::abs(got - expect[k]) / (1e-7 * std::abs(expect[k]) + 1e-8 * block_max));
        }
      }
    }
  }
  // worst <= 1: within the float32 rounding plus 1e-8 of the block maximum.
  EXPECT_LE(worst, 1.0);
}

TEST(DoubletMemoryTableTest, ClosedSurfaceOfEqualDoubletsInducesNothing) {
  const mesh::PanelMesh box = SubmergedBox(false);
  auto tables = BuildDoubletMemoryTables(box, Options());
  ASSERT_TRUE(tables.ok()) << tables.status();
  const int n = box.panel_count();
  double worst_n = 0.0, worst_p = 0.0;
  for (int m = 1; m <= 4; ++m) {
    for (int k : {0, 1, 2, 3}) {
      const float* block = tables->Block(m, static_cast<MemoryKernel>(k), 0);
      for (int i = 0; i < n; ++i) {
        double sum = 0.0, abs_sum = 0.0;
        for (int j = 0; j < n; ++j) {
          sum += block[i * n + j];
          abs_sum += std::abs(block[i * n + j]);
        }
        double& worst = (k == 0 || k == 2) ? worst_n : worst_p;
        if (abs_sum > 0.0) worst = std::max(worst, std::abs(sum) / abs_sum);
      }
    }
  }
  std::printf("closed box, |row sum| / row sum of |entries|: velocity kinds %.2e, potential kinds %.2e\n",
              worst_n, worst_p);
  // Velocity: the edges cancel exactly in double; the float32 entries round at 6e-8 each.
  EXPECT_LT(worst_n, 1e-6);
  // Potential: each flat panel's integral at tolerance 1e-9 of its envelope, plus rounding.
  EXPECT_LT(worst_p, 1e-6);
}

TEST(DoubletMemoryTableTest, HalfMeshImagesReproduceTheFullMesh) {
  const mesh::PanelMesh full = SubmergedBox(false);
  const mesh::PanelMesh half = SubmergedBox(true);
  auto tf = BuildDoubletMemoryTables(full, Options());
  auto th = BuildDoubletMemoryTables(half, Options());
  ASSERT_TRUE(tf.ok() && th.ok());
  ASSERT_EQ(th->images(), 2);
  // Row sums for a symmetric (s = +1) and an antisymmetric (s = -1) unit distribution with
  // density +1 on y > 0 and s on y < 0, for field panels of the stored half.
  auto full_index = [&](const Eigen::Vector3d& c) {
    for (int i = 0; i < full.panel_count(); ++i) {
      if ((full.geometry()[static_cast<std::size_t>(i)].centroid - c).norm() < 1e-9) return i;
    }
    return -1;
  };
  double worst = 0.0;
  for (int m : {1, 3}) {
    for (int k = 0; k < 4; ++k) {
      const auto kind = static_cast<MemoryKernel>(k);
      for (int i = 0; i < half.panel_count(); ++i) {
        const int fi = full_index(half.geometry()[static_cast<std::size_t>(i)].centroid);
        ASSERT_GE(fi, 0);
        for (double s : {1.0, -1.0}) {
          double hs = 0.0, fs = 0.0, scale = 0.0;
          for (int j = 0; j < half.panel_count(); ++j) {
            hs += th->At(m, kind, 0, i, j) + s * th->At(m, kind, 1, i, j);
          }
          for (int j = 0; j < full.panel_count(); ++j) {
            const double y = full.geometry()[static_cast<std::size_t>(j)].centroid.y();
            const double v = tf->At(m, kind, 0, fi, j);
            fs += (y > 0 ? 1.0 : s) * v;
            scale += std::abs(v);
          }
          worst = std::max(worst, std::abs(hs - fs) / scale);
        }
      }
    }
  }
  std::printf("half mesh direct + s image against the full mesh: worst %.2e of the row scale\n", worst);
  EXPECT_LT(worst, 1e-6);  // float32 rounding of the sums' terms
}

// The doublet potentials built with the source tables (BuildMemoryTables' second output) and
// the potential-only doublet build equal the full doublet build's potential kinds bit for bit
// (the same panel integrals, contracted the same way); their velocity kinds are zero.
TEST(DoubletMemoryTableTest, PotentialOnlyBuildsMatchTheFullBuild) {
  const mesh::PanelMesh box = SubmergedBox(true);
  MemoryTableOptions o = Options();
  auto full = BuildDoubletMemoryTables(box, o);
  ASSERT_TRUE(full.ok());
  MemoryTables with_sources;
  auto sources = BuildMemoryTables(box, o, {}, &with_sources);
  ASSERT_TRUE(sources.ok());
  o.doublet_velocities = false;
  auto potential_only = BuildDoubletMemoryTables(box, o);
  ASSERT_TRUE(potential_only.ok());
  for (const MemoryTables* t : {&with_sources, &*potential_only}) {
    EXPECT_TRUE(t->layout().doublet);
    EXPECT_FALSE(t->layout().normal_velocity_kinds);
    for (int m = 1; m <= o.lags; ++m) {
      for (int s = 0; s < 2; ++s) {
        for (MemoryKernel k : {MemoryKernel::kPotential, MemoryKernel::kPotentialDt}) {
          const float* a = full->Block(m, k, s);
          const float* b = t->Block(m, k, s);
          for (int q = 0; q < box.panel_count() * box.panel_count(); ++q) ASSERT_EQ(a[q], b[q]);
        }
        const float* v = t->Block(m, MemoryKernel::kNormalVelocity, s);
        for (int q = 0; q < box.panel_count() * box.panel_count(); ++q) ASSERT_EQ(v[q], 0.0f);
      }
    }
  }
}

TEST(DoubletMemoryTableTest, FileFormatOneRefusesDoubletTables) {
  const mesh::PanelMesh box = SubmergedBox(true);
  MemoryTableOptions o = Options();
  o.lags = 1;
  auto tables = BuildDoubletMemoryTables(box, o);
  ASSERT_TRUE(tables.ok());
  test_support::TempDir dir;
  MemoryTableFileInfo info;
  info.gravity_m_s2 = 9.81;
  const absl::Status s = WriteMemoryTables((dir.path() / "d.tables").string(), *tables, info);
  EXPECT_EQ(s.code(), absl::StatusCode::kFailedPrecondition) << s;
  EXPECT_NE(std::string(s.message()).find("doublet"), std::string::npos);
}

TEST(DoubletMemoryTableTest, RefusesAPanelAtTheSurface) {
  test_support::DeckedBoxSpec s;  // the default box pierces z = 0: centroids above it
  auto tables = BuildDoubletMemoryTables(test_support::MakeDeckedBox(s), Options());
  EXPECT_EQ(tables.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(std::string(tables.status().message()).find("BuildDoubletMemoryTables: panel"),
            std::string::npos)
      << tables.status();
}

}  // namespace
}  // namespace seaway::bem
