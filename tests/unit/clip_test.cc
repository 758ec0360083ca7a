// ClipAtWaterplane and the attitude conventions: sign conventions, identity at zero attitude,
// symmetry handling, shared cut vertices, pentagon splitting, tags and transom edge, errors.
#include "core/mesh/clip.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "core/mesh/hydrostatics.h"
#include "core/mesh/mesh_quality.h"
#include "core/mesh/parametric/builtin_hull.h"
#include "core/mesh/parametric/primitives.h"
#include "tests/support/decked_box.h"

namespace seaway::mesh {
namespace {

using test_support::DeckedBoxSpec;
using test_support::MakeDeckedBox;
using ::testing::HasSubstr;

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
// Sums over a few hundred flat panels of exact integrands: only round-off remains.
constexpr double kRoundOff = 1e-11;
// Unit vectors rotated by two 3x3 products: a few ulps.
constexpr double kRotationRoundOff = 1e-14;

DeckedBoxSpec HalfBox() {
  DeckedBoxSpec s;
  s.half = true;
  return s;
}

// A unit cube of one panel per face, centred on the origin.
DeckedBoxSpec UnitCube() {
  DeckedBoxSpec s;
  s.length = s.beam = 1.0;
  s.draft = s.freeboard = 0.5;
  s.nx = s.ny = s.nz = 1;
  return s;
}

Hydrostatics HydrostaticsOf(const PanelMesh& wetted) {
  auto h = ComputeHydrostatics(wetted, {}, std::nullopt);
  EXPECT_TRUE(h.ok()) << h.status();
  return h.ok() ? *h : Hydrostatics{};
}

TEST(AttitudeTest, SignConventions) {
  const double a = 10.0 * kDeg;
  // Positive heel puts the starboard side (y < 0) down.
  EXPECT_NEAR(BodyToEarth({0.0, a, 0.0}, {0, -1, 0}).z(), -std::sin(a), kRotationRoundOff);
  EXPECT_NEAR(BodyToEarth({0.0, a, 0.0}, {0, 1, 0}).z(), std::sin(a), kRotationRoundOff);
  // Positive trim puts the bow (x > 0) down.
  EXPECT_NEAR(BodyToEarth({0.0, 0.0, a}, {1, 0, 0}).z(), -std::sin(a), kRotationRoundOff);
  // Positive heave lifts the body.
  EXPECT_EQ(BodyToEarth({0.25, 0.0, 0.0}, {0, 0, -1}).z(), -0.75);
  // Heel first about the body x axis, then trim about y: the mast top (0, 0, 1).
  const Eigen::Vector3d top = BodyToEarth({0.0, a, a}, {0, 0, 1});
  const Eigen::Vector3d expected(std::cos(a) * std::sin(a), -std::sin(a),
                                 std::cos(a) * std::cos(a));
  EXPECT_NEAR((top - expected).norm(), 0.0, kRotationRoundOff);
  EXPECT_TRUE(BodyToEarthRotation({}) == Eigen::Matrix3d::Identity());
}

TEST(ClipTest, ZeroAttitudeKeepsWettedPrimitivesUnchanged) {
  std::vector<PanelMesh> meshes;
  meshes.push_back(*MakeBoxBarge({12.0, 4.0, 1.5, 400}));
  meshes.push_back(*MakeHemisphere({2.0, 600}));
  meshes.push_back(*MakeVerticalCylinder({1.5, 2.0, 600}));
  for (const PanelMesh& mesh : meshes) {
    auto clipped = ClipAtWaterplane(mesh, {});
    ASSERT_TRUE(clipped.ok()) << clipped.status();
    EXPECT_EQ(clipped->symmetry(), mesh.symmetry());
    ASSERT_EQ(clipped->panel_count(), mesh.panel_count());
    ASSERT_EQ(clipped->vertex_count(), mesh.vertex_count());
    for (int p = 0; p < mesh.panel_count(); ++p) {
      EXPECT_EQ(clipped->panels()[p].vertices, mesh.panels()[p].vertices) << "panel " << p;
    }
    for (int v = 0; v < mesh.vertex_count(); ++v) {
      EXPECT_EQ(clipped->vertices()[v], mesh.vertices()[v]) << "vertex " << v;
    }
    const Hydrostatics before = HydrostaticsOf(mesh), after = HydrostaticsOf(*clipped);
    EXPECT_NEAR(after.volume_m3, before.volume_m3, kRoundOff * before.volume_m3);
  }
}

TEST(ClipTest, LiftedBoxBargeHasExactVolume) {
  const double L = 12.0, B = 4.0, T = 1.5, heave = 0.3;
  auto clipped = ClipAtWaterplane(*MakeBoxBarge({L, B, T, 400}), {heave, 0.0, 0.0});
  ASSERT_TRUE(clipped.ok()) << clipped.status();
  EXPECT_TRUE(clipped->symmetry().about_y0);
  const double V = L * B * (T - heave);
  EXPECT_NEAR(HydrostaticsOf(*clipped).volume_m3, V, kRoundOff * V);
  EXPECT_TRUE(CheckMeshQuality(*clipped, {}).ok()) << CheckMeshQuality(*clipped, {});
}

TEST(ClipTest, HalfMeshStaysHalfUnlessHeeled) {
  const PanelMesh half = MakeDeckedBox(HalfBox());
  auto trimmed = ClipAtWaterplane(half, {0.1, 0.0, 3.0 * kDeg});
  ASSERT_TRUE(trimmed.ok()) << trimmed.status();
  EXPECT_TRUE(trimmed->symmetry().about_y0);

  auto heeled = ClipAtWaterplane(half, {0.1, 3.0 * kDeg, 3.0 * kDeg});
  ASSERT_TRUE(heeled.ok()) << heeled.status();
  EXPECT_FALSE(heeled->symmetry().about_y0);
  EXPECT_GT(heeled->panel_count(), trimmed->panel_count());
  // The mirrored halves are welded along y = 0: the result is closed except at z = 0.
  EXPECT_TRUE(CheckMeshQuality(*heeled, {}).ok()) << CheckMeshQuality(*heeled, {});
  // The same result as clipping the full box.
  auto full = ClipAtWaterplane(MakeDeckedBox({}), {0.1, 3.0 * kDeg, 3.0 * kDeg});
  ASSERT_TRUE(full.ok()) << full.status();
  const Hydrostatics a = HydrostaticsOf(*heeled), b = HydrostaticsOf(*full);
  EXPECT_NEAR(a.volume_m3, b.volume_m3, kRoundOff * b.volume_m3);
  EXPECT_NEAR((a.centre_of_buoyancy_m - b.centre_of_buoyancy_m).norm(), 0.0, kRoundOff);
}

TEST(ClipTest, CutVerticesLieOnTheWaterplaneAndAreShared) {
  const PanelMesh box = MakeDeckedBox({});
  auto clipped = ClipAtWaterplane(box, {0.2, 7.0 * kDeg, 3.0 * kDeg});
  ASSERT_TRUE(clipped.ok()) << clipped.status();
  int on_waterline = 0;
  for (const Eigen::Vector3d& v : clipped->vertices()) {
    EXPECT_LE(v.z(), 0.0);
    on_waterline += v.z() == 0.0;
  }
  EXPECT_GT(on_waterline, 0);
  // No two vertices at the same place: every cut point was made once and shared.
  for (int a = 0; a < clipped->vertex_count(); ++a) {
    for (int b = a + 1; b < clipped->vertex_count(); ++b) {
      EXPECT_GT((clipped->vertices()[a] - clipped->vertices()[b]).norm(), 1e-6)
          << "vertices " << a << " and " << b;
    }
  }
  // Closed except along the waterline, consistently oriented.
  EXPECT_TRUE(CheckMeshQuality(*clipped, {}).ok()) << CheckMeshQuality(*clipped, {});
}

TEST(ClipTest, SplitsPentagonsIntoQuadAndTriangle) {
  // A unit cube of six panels, cut through its centre by a plane whose normal is far from
  // every axis: the section is a hexagon, so three faces keep a pentagon below the water
  // (split into a quad and a triangle) and three keep a corner triangle.
  const PanelMesh cube = MakeDeckedBox(UnitCube());
  ASSERT_EQ(cube.panel_count(), 6);
  const Attitude attitude{0.0, 45.0 * kDeg, 35.0 * kDeg};
  auto clipped = ClipAtWaterplane(cube, attitude);
  ASSERT_TRUE(clipped.ok()) << clipped.status();
  int quads = 0, triangles = 0;
  for (const Panel& p : clipped->panels()) (p.is_triangle() ? triangles : quads)++;
  EXPECT_EQ(quads, 3);
  EXPECT_EQ(triangles, 6);
  // Every piece is a positive-area part of a face: its normal is a rotated face normal.
  const Eigen::Matrix3d R = BodyToEarthRotation(attitude);
  for (const PanelGeometry& g : clipped->geometry()) {
    EXPECT_GT(g.area, 0.01);
    double best = -1.0;
    for (const Eigen::Vector3d& n :
         {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(-1, 0, 0), Eigen::Vector3d(0, 1, 0),
          Eigen::Vector3d(0, -1, 0), Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0, 0, -1)}) {
      best = std::max(best, g.normal.dot(R * n));
    }
    EXPECT_NEAR(best, 1.0, kRotationRoundOff);
  }
  // A plane through the centre of a centrally symmetric body halves its volume.
  EXPECT_NEAR(HydrostaticsOf(*clipped).volume_m3, 0.5, kRoundOff);
  EXPECT_TRUE(CheckMeshQuality(*clipped, {}).ok()) << CheckMeshQuality(*clipped, {});
}

TEST(ClipTest, LeavesNoSliversWhereTheWaterlineGrazesAVertex) {
  // Put the waterline 1e-5 above and below each corner of the tilted unit cube in turn: cut
  // exactly, the corner's faces keep pieces of ~1e-10 m^2, which the quality check rejects;
  // by default the corner is moved onto the waterline instead.
  const PanelMesh cube = MakeDeckedBox(UnitCube());
  const Attitude tilt{0.0, 45.0 * kDeg, 35.0 * kDeg};
  // m: inside the default snap band (1e-3 of the 1 m edges), outside the smallest (1e-6).
  constexpr double kGraze = 1e-5;
  // m^2: the smallest honest piece here is ~5e-5 m^2 (two corners lie 5 mm apart in depth).
  constexpr double kSizeable = 1e-6;
  ClipOptions exact;
  exact.waterline_snap_fraction = 1e-6;
  int slivers_without_snap = 0;
  for (const Eigen::Vector3d& corner : cube.vertices()) {
    const double z = BodyToEarth(tilt, corner).z();
    if (std::abs(z) > 0.8) continue;  // the lowest and highest corners: nothing to graze
    for (double offset : {-kGraze, kGraze}) {
      const Attitude att{-z + offset, tilt.heel_rad, tilt.trim_rad};
      auto clipped = ClipAtWaterplane(cube, att);
      ASSERT_TRUE(clipped.ok()) << clipped.status();
      for (const PanelGeometry& g : clipped->geometry()) EXPECT_GT(g.area, kSizeable);
      EXPECT_TRUE(CheckMeshQuality(*clipped, {}).ok()) << CheckMeshQuality(*clipped, {});
      auto sliced = ClipAtWaterplane(cube, att, exact);
      ASSERT_TRUE(sliced.ok()) << sliced.status();
      slivers_without_snap += !CheckMeshQuality(*sliced, {}).ok();
      // Closer than the smallest band (1e-6 m here), the corner is snapped even so: no piece
      // at round-off level, and no crack where one would have been dropped.
      const Attitude closer{-z + 1e-3 * offset, tilt.heel_rad, tilt.trim_rad};
      auto close_cut = ClipAtWaterplane(cube, closer, exact);
      ASSERT_TRUE(close_cut.ok()) << close_cut.status();
      EXPECT_TRUE(CheckMeshQuality(*close_cut, {}).ok()) << CheckMeshQuality(*close_cut, {});
    }
  }
  EXPECT_GT(slivers_without_snap, 0);
}

// A hydrodynamic mesh (waterline_snap_fraction 0.3): over a heave scan of the PHF in 7 mm
// steps at a trim, no wetted panel is a sliver (shape area / longest side^2 at least 0.015,
// measured 0.019; the PHF's own narrow bow panels are 0.07; the exact clip leaves slivers below
// 0.015 at some heaves, so the check can fail), none lies in z = 0 (corners all snapped: dropped), the mesh passes
// the quality check (the clip itself refuses an open edge below the waterline), and the wetted
// volume is within 2 % of the exact clip's (rows moved by at most 0.3 of an edge).
TEST(ClipTest, HydrodynamicSnapLeavesNoSlivers) {
  absl::StatusOr<BuiltinHull> phf = MakeBuiltinHull("phf:panels=800");
  ASSERT_TRUE(phf.ok()) << phf.status();
  ClipOptions hydrodynamic;
  hydrodynamic.waterline_snap_fraction = 0.3;
  auto thinnest = [](const PanelMesh& m) {
    double worst = 1.0;
    for (int j = 0; j < m.panel_count(); ++j) {
      const int n = m.panels()[static_cast<std::size_t>(j)].corner_count();
      double longest2 = 0.0;
      for (int c = 0; c < n; ++c) longest2 = std::max(longest2, (m.Corner(j, (c + 1) % n) - m.Corner(j, c)).squaredNorm());
      worst = std::min(worst, m.geometry()[static_cast<std::size_t>(j)].area / longest2);
    }
    return worst;
  };
  int exact_slivers = 0;
  double worst_volume = 0.0, worst_shape = 1.0, exact_worst = 1.0;
  for (int k = 0; k < 40; ++k) {
    const Attitude att{-0.1 + 0.007 * k, 0.0, -0.0073};
    auto exact = ClipAtWaterplane(phf->surface, att);
    auto snapped = ClipAtWaterplane(phf->surface, att, hydrodynamic);
    ASSERT_TRUE(exact.ok()) << exact.status();
    ASSERT_TRUE(snapped.ok()) << snapped.status();
    exact_slivers += thinnest(*exact) < 0.015;
    exact_worst = std::min(exact_worst, thinnest(*exact));
    worst_shape = std::min(worst_shape, thinnest(*snapped));
    EXPECT_GE(thinnest(*snapped), 0.015) << "heave " << att.heave_m;
    for (const PanelGeometry& g : snapped->geometry()) EXPECT_LT(g.centroid.z(), 0.0);
    EXPECT_TRUE(CheckMeshQuality(*snapped, {}).ok()) << CheckMeshQuality(*snapped, {});
    const double v0 = HydrostaticsOf(*exact).volume_m3, v1 = HydrostaticsOf(*snapped).volume_m3;
    worst_volume = std::max(worst_volume, std::abs(v1 / v0 - 1.0));
  }
  std::printf("PHF heave scan: exact clip thinnest panel %.2e, slivers at %d of 40 heaves; "
              "hydrodynamic snap: thinnest panel %.3f, volume change worst %.4f\n", exact_worst,
              exact_slivers, worst_shape, worst_volume);
  EXPECT_GT(exact_slivers, 0);
  EXPECT_LT(worst_volume, 0.02);
}

TEST(ClipTest, ValidatesOptions) {
  ClipOptions options;
  EXPECT_TRUE(options.Validate().ok());
  for (double bad : {0.0, 1e-7, 0.5, std::nan("")}) {
    options.waterline_snap_fraction = bad;
    auto clipped = ClipAtWaterplane(MakeDeckedBox(UnitCube()), {}, options);
    EXPECT_EQ(clipped.status().code(), absl::StatusCode::kInvalidArgument);
    EXPECT_THAT(clipped.status().message(), HasSubstr("waterline_snap_fraction"));
  }
}

TEST(ClipTest, KeepsTagsAndClipsTheTransomEdge) {
  DeckedBoxSpec spec = HalfBox();
  spec.transom = true;
  const double heave = 0.3, T = spec.draft, b = 0.5 * spec.beam;
  const PanelMesh box = MakeDeckedBox(spec);
  auto clipped = ClipAtWaterplane(box, {heave, 0.0, 0.0});
  ASSERT_TRUE(clipped.ok()) << clipped.status();
  const Hydrostatics h = HydrostaticsOf(*clipped);
  // Wetted transom face of the half box, both halves counted.
  EXPECT_NEAR(h.transom_area_m2, 2.0 * b * (T - heave), kRoundOff * b * T);
  double vertical = 0.0, bottom = 0.0;
  for (const Edge& e : clipped->transom_edge()) {
    const Eigen::Vector3d& a = clipped->vertices()[e[0]];
    const Eigen::Vector3d& c = clipped->vertices()[e[1]];
    EXPECT_LE(std::max(a.z(), c.z()), 0.0);
    EXPECT_GE(c.z(), a.z());  // the corner segments still run upwards
    (a.z() == c.z() ? bottom : vertical) += (c - a).norm();
  }
  EXPECT_NEAR(vertical, T - heave, kRoundOff * T);  // clipped at the waterline
  EXPECT_NEAR(bottom, b, kRoundOff * b);            // wholly wetted: kept
}

TEST(ClipTest, DropsPanelsTouchingTheWaterplaneFromAbove) {
  // Rows at z = -1.5, -1, ..., 1 in the body; sinking by 0.5 puts the row z = 0.5 exactly on
  // the waterplane, so nothing is cut and the panels above touch z = 0 only along an edge.
  const DeckedBoxSpec spec{};
  const double heave = -0.5;
  auto clipped = ClipAtWaterplane(MakeDeckedBox(spec), {heave, 0.0, 0.0});
  ASSERT_TRUE(clipped.ok()) << clipped.status();
  for (const PanelGeometry& g : clipped->geometry()) EXPECT_GT(g.area, 0.1);
  const double V = spec.length * spec.beam * (spec.draft - heave);
  EXPECT_NEAR(HydrostaticsOf(*clipped).volume_m3, V, kRoundOff * V);
  EXPECT_TRUE(CheckMeshQuality(*clipped, {}).ok()) << CheckMeshQuality(*clipped, {});
}

TEST(ClipTest, ReturnsAFullySubmergedClosedBodyWhole) {
  const DeckedBoxSpec spec{};
  const PanelMesh box = MakeDeckedBox(spec);
  auto clipped = ClipAtWaterplane(box, {-spec.freeboard - 1.0, 0.0, 0.0});
  ASSERT_TRUE(clipped.ok()) << clipped.status();
  EXPECT_EQ(clipped->panel_count(), box.panel_count());
  const Hydrostatics h = HydrostaticsOf(*clipped);
  const double V = spec.length * spec.beam * (spec.draft + spec.freeboard);
  EXPECT_NEAR(h.volume_m3, V, kRoundOff * V);
  EXPECT_NEAR(h.waterplane_area_m2, 0.0, kRoundOff * V);
}

TEST(ClipTest, RejectsInvalidAttitudes) {
  const PanelMesh box = MakeDeckedBox({});
  auto nan_heave = ClipAtWaterplane(box, {std::nan(""), 0.0, 0.0});
  EXPECT_EQ(nan_heave.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(nan_heave.status().message(), HasSubstr("heave_m"));
  auto inf_heel = ClipAtWaterplane(box, {0.0, INFINITY, 0.0});
  EXPECT_EQ(inf_heel.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(inf_heel.status().message(), HasSubstr("heel_rad"));
  auto steep_trim = ClipAtWaterplane(box, {0.0, 0.0, -61.0 * kDeg});
  EXPECT_EQ(steep_trim.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(steep_trim.status().message(), HasSubstr("|trim_rad|"));
  EXPECT_THAT(steep_trim.status().message(), HasSubstr("60 deg"));
  EXPECT_TRUE(ClipAtWaterplane(box, {0.0, 60.0 * kDeg, 0.0}).ok());
}

TEST(ClipTest, RejectsEmptyOrNonFiniteMeshes) {
  auto empty = ClipAtWaterplane(PanelMesh(), {});
  EXPECT_EQ(empty.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(empty.status().message(), HasSubstr("no panels"));
  const PanelMesh box = MakeDeckedBox({});
  std::vector<Eigen::Vector3d> vertices = box.vertices();
  vertices[4].y() = std::nan("");
  auto bad = ClipAtWaterplane(PanelMesh(vertices, box.panels(), box.symmetry()), {});
  EXPECT_EQ(bad.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(bad.status().message(), HasSubstr("vertex 5 (1-based)"));
}

TEST(ClipTest, RejectsABodyOutOfTheWater) {
  const DeckedBoxSpec spec{};
  auto flying = ClipAtWaterplane(MakeDeckedBox(spec), {spec.draft + 0.1, 0.0, 0.0});
  EXPECT_EQ(flying.status().code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_THAT(flying.status().message(), HasSubstr("out of the water"));
  EXPECT_THAT(flying.status().message(), HasSubstr("z = 0.1 m"));
}

TEST(ClipTest, RejectsSinkingOrHeelingAWettedOnlyMesh) {
  const PanelMesh barge = *MakeBoxBarge({12.0, 4.0, 1.5, 400});
  auto sunk = ClipAtWaterplane(barge, {-0.1, 0.0, 0.0});
  EXPECT_EQ(sunk.status().code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_THAT(sunk.status().message(),
              HasSubstr("ends below the new waterline at panel 1 (1-based)"));
  auto heeled = ClipAtWaterplane(barge, {0.0, 2.0 * kDeg, 0.0});
  EXPECT_EQ(heeled.status().code(), absl::StatusCode::kFailedPrecondition);
  // Starboard goes down: the open edge is on the mirrored (starboard) half.
  EXPECT_THAT(heeled.status().message(), HasSubstr("(1-based, mirror image)"));
  auto trimmed = ClipAtWaterplane(barge, {0.0, 0.0, 1.0 * kDeg});
  EXPECT_EQ(trimmed.status().code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_THAT(trimmed.status().message(), HasSubstr("ends below the new waterline"));
}

}  // namespace
}  // namespace seaway::mesh
