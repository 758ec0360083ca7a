// CheckMeshQuality and MeshQualityWarnings: good parametric meshes pass, and each kind of
// defect is reported with the panel, edge or field it concerns (1-based numbers).
#include "core/mesh/mesh_quality.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "core/mesh/parametric/primitives.h"

namespace seaway::mesh {
namespace {

using ::testing::HasSubstr;
using ::testing::IsEmpty;

PanelMesh Barge() { return *MakeBoxBarge({12.0, 4.0, 1.5, 400}); }

PanelMesh WithPanels(const PanelMesh& m, std::vector<Panel> panels) {
  return PanelMesh(m.vertices(), std::move(panels), m.symmetry(), m.transom_edge());
}

PanelMesh WithVertices(const PanelMesh& m, std::vector<Eigen::Vector3d> vertices) {
  return PanelMesh(std::move(vertices), m.panels(), m.symmetry(), m.transom_edge());
}

Panel Reversed(Panel p) {
  std::reverse(p.vertices.begin(), p.vertices.begin() + p.corner_count());
  return p;
}

// Whether panels a and b of `m` share an edge (two common vertices, adjacent in both).
bool ShareEdge(const PanelMesh& m, int a, int b) {
  auto edges = [&](int p) {
    std::vector<std::pair<int, int>> e;
    const Panel& panel = m.panels()[p];
    for (int c = 0; c < panel.corner_count(); ++c) {
      const int u = panel.vertices[c], v = panel.vertices[(c + 1) % panel.corner_count()];
      e.emplace_back(std::min(u, v), std::max(u, v));
    }
    return e;
  };
  for (const auto& ea : edges(a)) {
    for (const auto& eb : edges(b)) {
      if (ea == eb) return true;
    }
  }
  return false;
}

// An interior vertex of the barge bottom (z = -T, away from the sides and ends).
int InteriorBottomVertex(const PanelMesh& m) {
  for (int v = 0; v < m.vertex_count(); ++v) {
    const Eigen::Vector3d& q = m.vertices()[v];
    if (q.z() == -1.5 && q.y() > 0.1 && q.y() < 1.9 && std::abs(q.x()) < 5.0) return v;
  }
  return -1;
}

TEST(MeshQualityTest, AcceptsParametricPrimitives) {
  for (int panels : {8, 150, 2400, 20000}) {
    for (const auto& mesh :
         {MakeHemisphere({1.0, panels}), MakeVerticalCylinder({1.0, 2.0, panels}),
          MakeBoxBarge({12.0, 4.0, 1.5, panels})}) {
      ASSERT_TRUE(mesh.ok()) << mesh.status();
      EXPECT_TRUE(CheckMeshQuality(*mesh, {}).ok())
          << panels << ": " << CheckMeshQuality(*mesh, {});
    }
  }
  EXPECT_THAT(MeshQualityWarnings(Barge()), IsEmpty());
}

TEST(MeshQualityTest, ValidateNamesTheBadField) {
  MeshQualityOptions o;
  EXPECT_TRUE(o.Validate().ok());
  o.max_panels = 0;
  EXPECT_THAT(o.Validate().message(), HasSubstr("max_panels"));
  o = {};
  o.min_panel_area_fraction = -1.0;
  EXPECT_THAT(o.Validate().message(), HasSubstr("min_panel_area_fraction"));
  o = {};
  o.max_warp = std::nan("");
  EXPECT_THAT(o.Validate().message(), HasSubstr("max_warp"));
  o = {};
  o.waterline_tolerance_m = -1e-3;
  EXPECT_THAT(o.Validate().message(), HasSubstr("waterline_tolerance_m"));
  EXPECT_EQ(CheckMeshQuality(Barge(), o).code(), absl::StatusCode::kInvalidArgument);
}

TEST(MeshQualityTest, RejectsEmptyMesh) {
  const absl::Status s = CheckMeshQuality(PanelMesh(), {});
  EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(s.message(), HasSubstr("no panels"));
}

TEST(MeshQualityTest, RejectsTooManyPanels) {
  MeshQualityOptions o;
  o.max_panels = 10;
  const absl::Status s = CheckMeshQuality(Barge(), o);
  EXPECT_EQ(s.code(), absl::StatusCode::kResourceExhausted);  // a limit, not a malformed mesh
  EXPECT_THAT(s.message(), HasSubstr("more than max_panels = 10"));
}

TEST(MeshQualityTest, RejectsNonFiniteCoordinatesNamingVertexAndPanel) {
  const PanelMesh barge = Barge();
  const int bad = 17;
  std::vector<Eigen::Vector3d> vertices = barge.vertices();
  vertices[bad].x() = INFINITY;
  // The first panel (and corner) using the vertex.
  int panel = -1, corner = -1;
  for (int p = 0; p < barge.panel_count() && panel < 0; ++p) {
    for (int c = 0; c < barge.panels()[p].corner_count(); ++c) {
      if (barge.panels()[p].vertices[c] == bad) {
        panel = p;
        corner = c;
        break;
      }
    }
  }
  const absl::Status s = CheckMeshQuality(WithVertices(barge, vertices), {});
  EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(s.message(), HasSubstr(absl::StrCat("panel ", panel + 1, ", corner ", corner + 1,
                                                  " (vertex v", bad + 1, ") has non-finite")));
}

TEST(MeshQualityTest, RejectsRepeatedCorners) {
  const PanelMesh barge = Barge();
  std::vector<Panel> panels = barge.panels();
  panels[4].vertices[2] = panels[4].vertices[1];
  const absl::Status s = CheckMeshQuality(WithPanels(barge, panels), {});
  EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(s.message(), HasSubstr("panel 5 is degenerate: corners 2 and 3"));
  EXPECT_THAT(s.message(), HasSubstr("same vertex"));
}

TEST(MeshQualityTest, RejectsCoincidentCorners) {
  const PanelMesh barge = Barge();
  std::vector<Eigen::Vector3d> vertices = barge.vertices();
  std::vector<Panel> panels = barge.panels();
  vertices.push_back(vertices[panels[9].vertices[3]]);  // a duplicate of corner 4 of panel 10
  panels[9].vertices[0] = static_cast<std::int32_t>(vertices.size() - 1);
  const absl::Status s = CheckMeshQuality(PanelMesh(vertices, panels, barge.symmetry()), {});
  EXPECT_THAT(s.message(), HasSubstr("panel 10 is degenerate: corners 1 and 4"));
  EXPECT_THAT(s.message(), HasSubstr("coincide"));
}

TEST(MeshQualityTest, RejectsTinyPanel) {
  const PanelMesh barge = Barge();
  std::vector<Eigen::Vector3d> vertices = barge.vertices();
  std::vector<Panel> panels = barge.panels();
  const auto base = static_cast<std::int32_t>(vertices.size());
  vertices.insert(vertices.end(), {{0.0, 1.0, -0.5}, {1e-6, 1.0, -0.5}, {0.0, 1.0, -0.5 + 1e-6}});
  Panel tiny;
  tiny.vertices = {base, base + 1, base + 2, kNoVertex};
  panels.push_back(tiny);
  const absl::Status s = CheckMeshQuality(PanelMesh(vertices, panels, barge.symmetry()), {});
  EXPECT_THAT(s.message(),
              HasSubstr(absl::StrCat("panel ", panels.size(), " is degenerate: area")));
  EXPECT_THAT(s.message(), HasSubstr("min_panel_area_fraction"));
}

TEST(MeshQualityTest, RejectsWarpedQuad) {
  const PanelMesh barge = Barge();
  const int v = InteriorBottomVertex(barge);
  ASSERT_GE(v, 0);
  std::vector<Eigen::Vector3d> vertices = barge.vertices();
  vertices[v].z() += 0.3;  // about 0.6 of the panel size: a warp of ~0.15
  int first = -1;
  for (int p = 0; p < barge.panel_count() && first < 0; ++p) {
    const auto& c = barge.panels()[p].vertices;
    if (std::find(c.begin(), c.end(), v) != c.end()) first = p;
  }
  const absl::Status s = CheckMeshQuality(WithVertices(barge, vertices), {});
  EXPECT_THAT(s.message(), HasSubstr(absl::StrCat("panel ", first + 1, " is warped")));
  EXPECT_THAT(s.message(), HasSubstr("max_warp = 0.05"));
  MeshQualityOptions lenient;
  lenient.max_warp = 0.5;
  EXPECT_TRUE(CheckMeshQuality(WithVertices(barge, vertices), lenient).ok());
}

TEST(MeshQualityTest, RejectsPanelAboveTheWaterline) {
  const PanelMesh raised =
      Barge().Transformed(Eigen::Matrix3d::Identity(), {0.0, 0.0, 0.1}, MeshSymmetry{false, true});
  const absl::Status s = CheckMeshQuality(raised, {});
  EXPECT_THAT(s.message(), HasSubstr("panel 1 is above the waterline: corner 1 (v1) at z = 0.1 m"));
  MeshQualityOptions lenient;  // 0.1 m is within this tolerance of the waterline
  lenient.waterline_tolerance_m = 0.2;
  EXPECT_TRUE(CheckMeshQuality(raised, lenient).ok()) << CheckMeshQuality(raised, lenient);
}

TEST(MeshQualityTest, RejectsInconsistentOrientation) {
  const PanelMesh barge = Barge();
  const int flipped = 30;
  std::vector<Panel> panels = barge.panels();
  panels[flipped] = Reversed(panels[flipped]);
  int neighbour = -1;
  for (int p = 0; p < barge.panel_count() && neighbour < 0; ++p) {
    if (p != flipped && ShareEdge(barge, p, flipped)) neighbour = p;
  }
  const int a = std::min(neighbour, flipped) + 1, b = std::max(neighbour, flipped) + 1;
  const absl::Status s = CheckMeshQuality(WithPanels(barge, panels), {});
  EXPECT_THAT(s.message(), HasSubstr(absl::StrCat("panels ", a, " and ", b,
                                                  " have opposite orientations across edge (v")));
}

TEST(MeshQualityTest, RejectsInvertedMesh) {
  const PanelMesh barge = Barge();
  std::vector<Panel> panels;
  for (const Panel& p : barge.panels()) panels.push_back(Reversed(p));
  const absl::Status s = CheckMeshQuality(WithPanels(barge, panels), {});
  EXPECT_THAT(s.message(), HasSubstr("normals point into the body"));
  EXPECT_THAT(s.message(), HasSubstr("-72 m^3"));  // -L B T: both halves of the barge
}

TEST(MeshQualityTest, RejectsOpenEdgeNamingEdgeAndPanel) {
  const PanelMesh barge = Barge();
  const int v = InteriorBottomVertex(barge);
  int removed = -1;
  for (int p = 0; p < barge.panel_count() && removed < 0; ++p) {
    const auto& c = barge.panels()[p].vertices;
    if (std::find(c.begin(), c.end(), v) != c.end()) removed = p;
  }
  std::vector<Panel> panels = barge.panels();
  panels.erase(panels.begin() + removed);
  // The lowest-numbered former neighbour, in the new numbering.
  int neighbour = -1;
  for (int p = 0; p < barge.panel_count() && neighbour < 0; ++p) {
    if (p != removed && ShareEdge(barge, p, removed)) neighbour = p < removed ? p : p - 1;
  }
  const PanelMesh holed = WithPanels(barge, panels);
  const absl::Status s = CheckMeshQuality(holed, {});
  EXPECT_THAT(s.message(), HasSubstr("open edge (v"));
  EXPECT_THAT(s.message(), HasSubstr(absl::StrCat("used by panel ", neighbour + 1, " only")));
  MeshQualityOptions open;
  open.require_closed = false;
  EXPECT_TRUE(CheckMeshQuality(holed, open).ok());
}

TEST(MeshQualityTest, HalfMeshIsClosedOnlyWithItsSymmetryFlag) {
  const PanelMesh barge = Barge();
  const PanelMesh unflagged(barge.vertices(), barge.panels(), MeshSymmetry{});
  const absl::Status s = CheckMeshQuality(unflagged, {});
  EXPECT_THAT(std::string(s.message()), HasSubstr("open edge"));
  EXPECT_THAT(std::string(s.message()), ::testing::EndsWith("except along the waterline z = 0"));
}

TEST(MeshQualityTest, RejectsNonManifoldEdge) {
  // A fin hanging from a bottom edge: three panels on that edge.
  const PanelMesh barge = Barge();
  const int v = InteriorBottomVertex(barge);
  int w = -1;  // a neighbour of v along the bottom
  for (const Panel& p : barge.panels()) {
    for (int c = 0; c < p.corner_count() && w < 0; ++c) {
      if (p.vertices[c] == v &&
          barge.vertices()[p.vertices[(c + 1) % p.corner_count()]].z() == -1.5) {
        w = p.vertices[(c + 1) % p.corner_count()];
      }
    }
  }
  ASSERT_GE(w, 0);
  std::vector<Eigen::Vector3d> vertices = barge.vertices();
  std::vector<Panel> panels = barge.panels();
  vertices.push_back(0.5 * (vertices[v] + vertices[w]) + Eigen::Vector3d(0.0, 0.0, -0.5));
  Panel fin;
  fin.vertices = {v, w, static_cast<std::int32_t>(vertices.size() - 1), kNoVertex};
  panels.push_back(fin);
  const PanelMesh finned(vertices, panels, barge.symmetry());
  // Closure is checked before manifoldness: the fin's free edges come first.
  EXPECT_THAT(CheckMeshQuality(finned, {}).message(), HasSubstr("open edge"));
  MeshQualityOptions open;
  open.require_closed = false;
  const absl::Status s = CheckMeshQuality(finned, open);
  EXPECT_THAT(s.message(), HasSubstr(absl::StrCat("non-manifold edge (v", std::min(v, w) + 1, ", v",
                                                  std::max(v, w) + 1, ")")));
  EXPECT_THAT(s.message(), HasSubstr("shared by 3 panels"));
  EXPECT_THAT(s.message(), HasSubstr(absl::StrCat(panels.size(), ")")));
}

TEST(MeshQualityTest, ReportsTheFirstProblemInTheDocumentedOrder) {
  const PanelMesh barge = Barge();
  // Warped and above the waterline: warp comes first.
  std::vector<Eigen::Vector3d> vertices = barge.vertices();
  vertices[InteriorBottomVertex(barge)].z() += 0.3;
  for (Eigen::Vector3d& q : vertices) q.z() += 0.1;
  EXPECT_THAT(CheckMeshQuality(WithVertices(barge, vertices), {}).message(), HasSubstr("warped"));
  // Above the waterline and inverted: above comes first.
  std::vector<Panel> panels;
  for (const Panel& p : barge.panels()) panels.push_back(Reversed(p));
  const PanelMesh inverted_raised =
      WithPanels(barge, panels)
          .Transformed(Eigen::Matrix3d::Identity(), {0.0, 0.0, 0.1}, barge.symmetry());
  EXPECT_THAT(CheckMeshQuality(inverted_raised, {}).message(), HasSubstr("above the waterline"));
}

// Correctness at the panel limit; its speed is a benchmark's business, not a test's.
TEST(MeshQualityTest, ChecksTwoHundredThousandPanels) {
  auto mesh = MakeHemisphere({1.0, 200000});
  ASSERT_TRUE(mesh.ok()) << mesh.status();
  const absl::Status s = CheckMeshQuality(*mesh, {});
  const std::vector<std::string> warnings = MeshQualityWarnings(*mesh);
  EXPECT_TRUE(s.ok()) << s;
  EXPECT_FALSE(warnings.empty());  // the polar triangles of so fine a grid are stretched
}

TEST(MeshQualityTest, WarnsAboutStretchedPanelsAndAreaJumps) {
  // A unit square next to a 0.08 x 1 strip (area ratio 12.5), then a 0.04 x 1 strip (aspect 25).
  std::vector<Eigen::Vector3d> vertices = {{0, 0, -1},    {1, 0, -1},    {1, 1, -1},
                                           {0, 1, -1},    {1.08, 0, -1}, {1.08, 1, -1},
                                           {1.12, 0, -1}, {1.12, 1, -1}};
  auto quad = [](int a, int b, int c, int d) {
    Panel p;
    p.vertices = {a, b, c, d};
    return p;
  };
  const PanelMesh mesh(vertices, {quad(0, 3, 2, 1), quad(1, 2, 5, 4), quad(4, 5, 7, 6)},
                       MeshSymmetry{});
  const std::vector<std::string> warnings = MeshQualityWarnings(mesh);
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_THAT(warnings[0], HasSubstr("1 panel has an aspect ratio above 20 (worst: panel 3, 25)"));
  EXPECT_THAT(warnings[1], HasSubstr("1 pair of neighbouring panels differ in area by more than "
                                     "10x (worst: panels 1 and 2, 12.5x)"));
}

}  // namespace
}  // namespace seaway::mesh
