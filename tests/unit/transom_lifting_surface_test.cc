// The dry-transom lifting body (core/lifting/transom_lifting_surface.h) and the surface
// gradient used for its pressures (core/lifting/surface_gradient.h):
//   - the built-in PHF loses exactly its 20 transom panels, gets one strip per submerged edge
//     segment (6), each with the shell panel at the edge and the one ahead of it, weights -1
//     (bottom panels below a wake of normal +z), the hydrostatic closing term -w g z / U;
//   - a sliver of the edge left by the clip at the waterline sheds no strip;
//   - a hull without a transom is refused with FailedPrecondition;
//   - the surface gradient is exact for a linear function on a flat mesh (here a plane of
//     quads and a half mesh whose mirror neighbours carry the symmetric class) and first order
//     on the curved hull.
#include "core/lifting/transom_lifting_surface.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/lifting/surface_gradient.h"
#include "core/mesh/clip.h"
#include "core/mesh/mesh_builder.h"
#include "core/mesh/parametric/builtin_hull.h"

namespace seaway::lifting {
namespace {

mesh::PanelMesh Wetted(const char* spec) {
  auto hull = mesh::MakeBuiltinHull(spec);
  EXPECT_TRUE(hull.ok()) << hull.status();
  auto w = mesh::ClipAtWaterplane(hull->surface, mesh::Attitude{});
  EXPECT_TRUE(w.ok()) << w.status();
  return *std::move(w);
}

TEST(TransomLiftingSurfaceTest, PhfDryTransomAndStrips) {
  const mesh::PanelMesh wetted = Wetted("phf:panels=800");
  int transom_panels = 0;
  for (const mesh::Panel& p : wetted.panels()) transom_panels += p.tag == mesh::PanelTag::kTransom;
  ASSERT_EQ(transom_panels, 20);
  auto t = MakeTransomLiftingSurface(wetted);
  ASSERT_TRUE(t.ok()) << t.status();
  EXPECT_EQ(t->surface.body.panel_count(), wetted.panel_count() - 20);
  ASSERT_EQ(t->surface.strips.size(), 6u);
  double x_aft = 1e300;
  for (const Eigen::Vector3d& v : wetted.vertices()) x_aft = std::min(x_aft, v.x());
  const auto& g = t->surface.body.geometry();
  for (std::size_t k = 0; k < t->surface.strips.size(); ++k) {
    const TrailingEdgeStrip& s = t->surface.strips[k];
    EXPECT_LT(s.edge[0].y(), s.edge[1].y());
    ASSERT_EQ(s.last_row.size(), 1u);
    const int last = s.last_row[0].panel, ahead = s.row_ahead[0].panel;
    EXPECT_EQ(s.last_row[0].weight, -1.0);
    EXPECT_EQ(t->last_row_weight[k], -1.0);
    // The last row touches the transom (its centroid half a panel ahead of the aft end), the
    // row ahead is the next one forward, in the same column (same y within a panel width).
    EXPECT_LT(g[static_cast<std::size_t>(last)].centroid.x(), x_aft + 0.6);
    EXPECT_GT(g[static_cast<std::size_t>(ahead)].centroid.x(), g[static_cast<std::size_t>(last)].centroid.x() + 0.3);
    EXPECT_NEAR(g[static_cast<std::size_t>(ahead)].centroid.y(), g[static_cast<std::size_t>(last)].centroid.y(), 0.2);
    EXPECT_DOUBLE_EQ(t->last_row_z_m[k], g[static_cast<std::size_t>(last)].centroid.z());
  }
  const Eigen::VectorXd extra = t->HydrostaticClosingTerm(10.0, 9.81);
  for (int k = 0; k < extra.size(); ++k) {
    EXPECT_DOUBLE_EQ(extra[k], 9.81 * t->last_row_z_m[static_cast<std::size_t>(k)] / 10.0);
  }
}

// Trimmed 0.0055 rad bow up, the clip leaves a sliver of the transom edge at the waterline
// (a seventh segment, 0.151 m long against 0.83-0.85 m for the others): it sheds no strip.
TEST(TransomLiftingSurfaceTest, WaterlineSliverShedsNoStrip) {
  auto hull = mesh::MakeBuiltinHull("phf:panels=800");
  ASSERT_TRUE(hull.ok());
  mesh::Attitude a;
  a.trim_rad = -0.0055;
  auto w = mesh::ClipAtWaterplane(hull->surface, a);
  ASSERT_TRUE(w.ok());
  int submerged = 0;
  for (const mesh::Edge& e : w->transom_edge()) {
    submerged += w->vertices()[static_cast<std::size_t>(e[0])].z() < -1e-6 ||
                 w->vertices()[static_cast<std::size_t>(e[1])].z() < -1e-6;
  }
  auto t = MakeTransomLiftingSurface(*w);
  ASSERT_TRUE(t.ok()) << t.status();
  std::printf("trimmed PHF: %zu edge segments (%d submerged), %zu strips\n", w->transom_edge().size(),
              submerged, t->surface.strips.size());
  EXPECT_EQ(submerged, 7);
  EXPECT_EQ(t->surface.strips.size(), 6u);
}

TEST(TransomLiftingSurfaceTest, HullWithoutTransomIsRefused) {
  auto t = MakeTransomLiftingSurface(Wetted("wigley:model=III,panels=200"));
  EXPECT_EQ(t.status().code(), absl::StatusCode::kFailedPrecondition) << t.status();
}

// f = a . x on a flat plane z = -1 of 6 x 4 quads (normal -z), and the half y >= 0 of it.
TEST(SurfaceGradientTest, ExactForLinearFunctionsOnAFlatMesh) {
  for (bool half : {false, true}) {
    mesh::MeshBuilder b(1e-9);
    const int nx = 6, ny = 4;
    const double y0 = half ? 0.0 : -2.0;
    for (int i = 0; i < nx; ++i) {
      for (int j = 0; j < ny; ++j) {
        const double x0 = i * 0.7, x1 = (i + 1) * 0.7;
        const double ya = y0 + j * (half ? 0.5 : 1.0), yb = y0 + (j + 1) * (half ? 0.5 : 1.0);
        // Corners counter-clockwise seen from below (normal -z).
        b.AddQuad({x0, ya, -1.0}, {x0, yb, -1.0}, {x1, yb, -1.0}, {x1, ya, -1.0}, mesh::PanelTag::kHull);
      }
    }
    const mesh::PanelMesh m = b.Build(mesh::MeshSymmetry{false, half});
    const SurfaceGradient grad(m, 1.0);
    EXPECT_EQ(grad.reduced_panels(), 0);
    // Symmetric class: f even in y, so only its x-gradient survives at the mirror plane; take
    // f = 0.3 x (+ 0.2 y on the full mesh).
    const Eigen::Vector3d a(0.3, half ? 0.0 : 0.2, 0.0);
    Eigen::VectorXd f(m.panel_count());
    for (int i = 0; i < m.panel_count(); ++i) f[i] = a.dot(m.geometry()[static_cast<std::size_t>(i)].centroid);
    double worst = 0.0;
    for (int i = 0; i < m.panel_count(); ++i) worst = std::max(worst, (grad.Apply(i, f) - a).norm());
    EXPECT_LT(worst, 1e-12) << (half ? "half" : "full");
  }
}

// On the PHF hull (curved, with chines and the transom knuckle), the gradient of f = x (the
// tangential projection of e_x) is first order: measured worst 0.038 (0.038 of |e_x|; 1.15 on
// the transom face before neighbours across knuckles were excluded); bound 0.1.
TEST(SurfaceGradientTest, FirstOrderOnTheHull) {
  const mesh::PanelMesh m = Wetted("phf:panels=800");
  const SurfaceGradient grad(m, 1.0);
  Eigen::VectorXd f(m.panel_count());
  for (int i = 0; i < m.panel_count(); ++i) f[i] = m.geometry()[static_cast<std::size_t>(i)].centroid.x();
  double worst = 0.0;
  for (int i = 0; i < m.panel_count(); ++i) {
    const Eigen::Vector3d n = m.geometry()[static_cast<std::size_t>(i)].normal;
    const Eigen::Vector3d exact = Eigen::Vector3d::UnitX() - n.x() * n;
    worst = std::max(worst, (grad.Apply(i, f) - exact).norm());
  }
  std::printf("PHF, gradient of x: worst |error| %.3f (exact |P e_x| <= 1)\n", worst);
  EXPECT_LT(worst, 0.1);
}

}  // namespace
}  // namespace seaway::lifting
