// The parametric PHF and AXE hulls (core/mesh/parametric/fast_monohull.h) against the full-scale
// particulars of de Jong & van Walree (FAST 2009), Table 1, on the wetted part of the mesh at the
// panel count the paper used (about 800) and four times finer; and the mesh contracts: closed
// wetted hull, transom face and edge, shared aft body, panel count, input validation.
//
// The achieved particulars are printed (and recorded as test properties) for quoting.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "absl/strings/str_format.h"
#include "core/mesh/hydrostatics.h"
#include "core/mesh/parametric/fast_monohull.h"
#include "core/mesh/parametric/fast_monohull_form.h"

namespace seaway::mesh {
namespace {

// Table 1 gives particulars, not offsets; the form is fitted to them (docs/hulls.md) and 2% is
// the acceptance the fit promises at 800 and 3200 panels, discretisation included (achieved:
// under 1%).
constexpr double kParticularTolerance = 0.02;
// Vertices at or below this height belong to the wetted hull (z = 0 is a row boundary).
constexpr double kWaterlineZ = 1e-9;
// Coordinates computed by the same expressions agree to round-off (metres).
constexpr double kSameGeometry = 1e-9;
// The target panel count is a resolution request: met within 20% (the generator aims at 15%).
constexpr double kPanelCountTolerance = 0.20;
constexpr double kPanelCountAim = 0.15;
// Plausible KG of a fast patrol monohull of this size, metres above the keel of the shared aft
// body (the baseline at the transom): 2.5 to 5 m. The AXE's lowest point is its forefoot, 2.2 m
// deeper, so its KG over the lowest point is not comparable with the PHF's.
constexpr double kMinPlausibleKgM = 2.5;
constexpr double kMaxPlausibleKgM = 5.0;
constexpr double kFreeboardM = 2.0;

const char* Name(FastMonohullKind kind) { return kind == FastMonohullKind::kAxe ? "AXE" : "PHF"; }

bool Wet(const PanelMesh& mesh, const Panel& p) {
  for (int c = 0; c < p.corner_count(); ++c) {
    if (mesh.vertices()[p.vertices[c]].z() > kWaterlineZ) return false;
  }
  return true;
}

// The panels whose corners all lie at or below z = 0, with the mesh's vertices and the wetted
// part of the transom edge (a stand-in for the clipping module).
PanelMesh WettedPart(const PanelMesh& mesh) {
  std::vector<Panel> panels;
  for (const Panel& p : mesh.panels()) {
    if (Wet(mesh, p)) panels.push_back(p);
  }
  std::vector<Edge> edge;
  for (const Edge& e : mesh.transom_edge()) {
    if (mesh.vertices()[e[0]].z() <= kWaterlineZ && mesh.vertices()[e[1]].z() <= kWaterlineZ) {
      edge.push_back(e);
    }
  }
  return PanelMesh(mesh.vertices(), panels, mesh.symmetry(), edge);
}

// Undirected edge -> panels using it.
std::map<std::pair<int, int>, std::vector<int>> EdgeUse(const PanelMesh& mesh) {
  std::map<std::pair<int, int>, std::vector<int>> use;
  for (int p = 0; p < mesh.panel_count(); ++p) {
    const Panel& panel = mesh.panels()[p];
    for (int c = 0; c < panel.corner_count(); ++c) {
      const int a = panel.vertices[c], b = panel.vertices[(c + 1) % panel.corner_count()];
      use[{std::min(a, b), std::max(a, b)}].push_back(p);
    }
  }
  return use;
}

struct Achieved {
  int wetted_panels = 0;  // full hull (both halves)
  double length_wl_m = 0.0, beam_wl_m = 0.0, max_draft_m = 0.0;
  double volume_m3 = 0.0, wetted_area_m2 = 0.0, transom_area_m2 = 0.0, lcb_from_transom_m = 0.0;
  double waterplane_area_m2 = 0.0;
  Eigen::Vector3d volume_estimates_m3 = Eigen::Vector3d::Zero();
  // KG = KB + BM_T - GM with Table 1's GM, above the lowest point; VCG above the waterline.
  double kb_m = 0.0, bm_t_m = 0.0, kg_m = 0.0, vcg_m = 0.0;
};

absl::StatusOr<Achieved> Measure(const PanelMesh& mesh, FastMonohullKind kind) {
  const PanelMesh wetted = WettedPart(mesh);
  absl::StatusOr<Hydrostatics> h = ComputeHydrostatics(wetted, {}, std::nullopt);
  if (!h.ok()) return h.status();
  Achieved a;
  a.wetted_panels = 2 * wetted.panel_count();
  double x_min = std::numeric_limits<double>::infinity(), x_max = -x_min, y_max = 0.0;
  double z_min = 0.0;
  for (int p = 0; p < wetted.panel_count(); ++p) {
    for (int c = 0; c < wetted.panels()[p].corner_count(); ++c) {
      const Eigen::Vector3d& v = wetted.Corner(p, c);
      z_min = std::min(z_min, v.z());
      if (std::abs(v.z()) > kWaterlineZ) continue;
      x_min = std::min(x_min, v.x());
      x_max = std::max(x_max, v.x());
      y_max = std::max(y_max, v.y());
    }
  }
  a.length_wl_m = x_max - x_min;
  a.beam_wl_m = 2.0 * y_max;
  a.max_draft_m = -z_min;
  a.volume_m3 = h->volume_m3;
  a.volume_estimates_m3 = h->volume_estimates_m3;
  a.wetted_area_m2 = h->wetted_area_m2;
  a.transom_area_m2 = h->transom_area_m2;
  a.waterplane_area_m2 = h->waterplane_area_m2;
  a.lcb_from_transom_m = h->centre_of_buoyancy_m.x() - x_min;
  a.kb_m = h->kb_m;
  a.bm_t_m = h->bm_t_m;
  a.kg_m = h->kb_m + h->bm_t_m - PublishedParticulars(kind).gm_t_m;
  a.vcg_m = a.kg_m + h->keel_z_m;
  return a;
}

double Relative(double achieved, double published) { return (achieved - published) / published; }

// Keel depth of the shared aft body (the baseline at the transom), metres.
double AftKeelDepth() {
  return SectionAt(FittedFastMonohullForm(FastMonohullKind::kPhf), 0.0).keel_depth_m;
}

std::string Report(FastMonohullKind kind, int panels, const Achieved& a) {
  const FastMonohullParticulars t = PublishedParticulars(kind);
  auto row = [](const char* name, double got, double want) {
    return absl::StrFormat("  %-22s %10.3f %10.3f %+7.2f%%\n", name, got, want,
                           100.0 * Relative(got, want));
  };
  std::string s = absl::StrFormat("%s, target %d panels: %d wetted panels (full hull)\n",
                                  Name(kind), panels, a.wetted_panels);
  s += absl::StrFormat("  %-22s %10s %10s %8s\n", "particular", "mesh", "Table 1", "error");
  s += row("L_wl [m]", a.length_wl_m, t.length_wl_m);
  s += row("B_wl [m]", a.beam_wl_m, t.beam_wl_m);
  s += row("max draft [m]", a.max_draft_m, t.max_draft_m);
  s += row("volume [m^3]", a.volume_m3, t.volume_m3);
  s += row("wetted area [m^2]", a.wetted_area_m2, t.wetted_area_m2);
  s += row("LCB from transom [m]", a.lcb_from_transom_m, t.lcb_from_transom_m);
  s += absl::StrFormat(
      "  transom area %.2f m^2, waterplane %.2f m^2 (C_WP %.3f), C_B %.3f\n"
      "  KB %.3f m, BM_T %.3f m, KG = KB + BM_T - GM = %.3f m above the lowest point, %.3f m "
      "above the aft-body keel; VCG %+.3f m\n",
      a.transom_area_m2, a.waterplane_area_m2, a.waterplane_area_m2 / (a.length_wl_m * a.beam_wl_m),
      a.volume_m3 / (a.length_wl_m * a.beam_wl_m * a.max_draft_m), a.kb_m, a.bm_t_m, a.kg_m,
      a.vcg_m + AftKeelDepth(), a.vcg_m);
  return s;
}

class FastMonohullParticularsTest
    : public ::testing::TestWithParam<std::tuple<FastMonohullKind, int>> {};

TEST_P(FastMonohullParticularsTest, MatchesTable1) {
  const auto [kind, panels] = GetParam();
  absl::StatusOr<PanelMesh> mesh = MakeFastMonohull({kind, panels, kFreeboardM});
  ASSERT_TRUE(mesh.ok()) << mesh.status();
  // ComputeHydrostatics errors if its three volume estimates disagree (an open wetted hull).
  absl::StatusOr<Achieved> a = Measure(*mesh, kind);
  ASSERT_TRUE(a.ok()) << a.status();
  std::cout << Report(kind, panels, *a);
  const FastMonohullParticulars t = PublishedParticulars(kind);
  EXPECT_NEAR(Relative(a->length_wl_m, t.length_wl_m), 0.0, kParticularTolerance);
  EXPECT_NEAR(Relative(a->beam_wl_m, t.beam_wl_m), 0.0, kParticularTolerance);
  EXPECT_NEAR(Relative(a->max_draft_m, t.max_draft_m), 0.0, kParticularTolerance);
  EXPECT_NEAR(Relative(a->volume_m3, t.volume_m3), 0.0, kParticularTolerance);
  EXPECT_NEAR(Relative(a->wetted_area_m2, t.wetted_area_m2), 0.0, kParticularTolerance);
  EXPECT_NEAR(Relative(a->lcb_from_transom_m, t.lcb_from_transom_m), 0.0, kParticularTolerance);
  const Eigen::Vector3d& e = a->volume_estimates_m3;
  EXPECT_NEAR(e.x(), e.z(), 1e-9 * e.z());
  EXPECT_NEAR(e.y(), e.z(), 1e-9 * e.z());
  EXPECT_NEAR(a->wetted_panels, panels, kPanelCountTolerance * panels);
  const double kg_over_aft_keel = a->vcg_m + AftKeelDepth();
  EXPECT_GT(kg_over_aft_keel, kMinPlausibleKgM);
  EXPECT_LT(kg_over_aft_keel, kMaxPlausibleKgM);
  RecordProperty("volume_m3", absl::StrFormat("%.3f", a->volume_m3));
  RecordProperty("wetted_area_m2", absl::StrFormat("%.3f", a->wetted_area_m2));
  RecordProperty("lcb_from_transom_m", absl::StrFormat("%.3f", a->lcb_from_transom_m));
  RecordProperty("bm_t_m", absl::StrFormat("%.3f", a->bm_t_m));
  RecordProperty("kb_m", absl::StrFormat("%.3f", a->kb_m));
  RecordProperty("kg_m", absl::StrFormat("%.3f", a->kg_m));
}

// Closed except along the waterline and the centreline; no panel straddles z = 0; the half
// y >= 0 flagged symmetric about y = 0; shell normals outboard and downward or level (into the
// fluid: every section runs outward and upward from the keel).
TEST_P(FastMonohullParticularsTest, WettedHullIsClosedHalfMesh) {
  const auto [kind, panels] = GetParam();
  absl::StatusOr<PanelMesh> mesh = MakeFastMonohull({kind, panels, kFreeboardM});
  ASSERT_TRUE(mesh.ok()) << mesh.status();
  EXPECT_EQ(mesh->symmetry(), (MeshSymmetry{false, true}));
  for (const Eigen::Vector3d& v : mesh->vertices()) EXPECT_GE(v.y(), 0.0);
  for (int p = 0; p < mesh->panel_count(); ++p) {
    if (mesh->panels()[p].tag != PanelTag::kHull) continue;
    EXPECT_GT(mesh->geometry()[p].normal.y(), 0.0) << "panel " << p;
    EXPECT_LE(mesh->geometry()[p].normal.z(), kSameGeometry) << "panel " << p;
  }
  for (const Panel& p : mesh->panels()) {
    bool below = false, above = false;
    for (int c = 0; c < p.corner_count(); ++c) {
      const double z = mesh->vertices()[p.vertices[c]].z();
      below = below || z < -kWaterlineZ;
      above = above || z > kWaterlineZ;
    }
    EXPECT_FALSE(below && above) << "panel straddles the waterline";
  }
  const PanelMesh wetted = WettedPart(*mesh);
  int open = 0;
  for (const auto& [edge, users] : EdgeUse(wetted)) {
    if (users.size() == 2) continue;
    const Eigen::Vector3d& a = wetted.vertices()[edge.first];
    const Eigen::Vector3d& b = wetted.vertices()[edge.second];
    const bool on_waterline = std::abs(a.z()) <= kWaterlineZ && std::abs(b.z()) <= kWaterlineZ;
    const bool on_centreline = a.y() <= kSameGeometry && b.y() <= kSameGeometry;
    EXPECT_TRUE(users.size() == 1 && (on_waterline || on_centreline))
        << "edge used by " << users.size() << " panels at " << a.transpose() << " - "
        << b.transpose();
    ++open;
  }
  EXPECT_GT(open, 0);
}

// The transom: a flat face at x = -L/2 tagged kTransom, normals aft (into the fluid), wetted
// with a finite beam and draft; its edge with the shell runs from the keel up the side.
TEST_P(FastMonohullParticularsTest, TransomFaceAndEdge) {
  const auto [kind, panels] = GetParam();
  absl::StatusOr<PanelMesh> mesh = MakeFastMonohull({kind, panels, kFreeboardM});
  ASSERT_TRUE(mesh.ok()) << mesh.status();
  const double x_transom = -0.5 * PublishedParticulars(kind).length_wl_m;
  double wet_beam = 0.0, wet_draft = 0.0;
  int transom_panels = 0;
  for (int p = 0; p < mesh->panel_count(); ++p) {
    const Panel& panel = mesh->panels()[p];
    if (panel.tag != PanelTag::kTransom) continue;
    ++transom_panels;
    EXPECT_LT(mesh->geometry()[p].normal.x(), -1.0 + 1e-12);
    for (int c = 0; c < panel.corner_count(); ++c) {
      const Eigen::Vector3d& v = mesh->Corner(p, c);
      EXPECT_NEAR(v.x(), x_transom, kSameGeometry);
      if (std::abs(v.z()) <= kWaterlineZ) wet_beam = std::max(wet_beam, 2.0 * v.y());
      wet_draft = std::max(wet_draft, -v.z());
    }
  }
  EXPECT_GT(transom_panels, 0);
  const HullSection transom = SectionAt(FittedFastMonohullForm(kind), 0.0);
  EXPECT_GT(transom.keel_depth_m, 1.0);
  EXPECT_NEAR(wet_beam, 2.0 * transom.half_beam_m, kSameGeometry);
  EXPECT_NEAR(wet_draft, transom.keel_depth_m, kSameGeometry);

  ASSERT_FALSE(mesh->transom_edge().empty());
  const auto use = EdgeUse(*mesh);
  bool reaches_keel = false, reaches_waterline = false;
  for (const Edge& e : mesh->transom_edge()) {
    const Eigen::Vector3d& a = mesh->vertices()[e[0]];
    const Eigen::Vector3d& b = mesh->vertices()[e[1]];
    EXPECT_NEAR(a.x(), x_transom, kSameGeometry);
    EXPECT_NEAR(b.x(), x_transom, kSameGeometry);
    reaches_keel = reaches_keel || std::min(a.z(), b.z()) <= -wet_draft + kSameGeometry;
    reaches_waterline =
        reaches_waterline || std::abs(a.z()) <= kWaterlineZ || std::abs(b.z()) <= kWaterlineZ;
    // Each edge is where a shell panel meets a transom panel.
    const auto it = use.find({std::min(e[0], e[1]), std::max(e[0], e[1])});
    ASSERT_NE(it, use.end()) << "transom edge is not a panel edge";
    int hull = 0, transom = 0;
    for (int p : it->second) {
      (mesh->panels()[p].tag == PanelTag::kTransom ? transom : hull) += 1;
    }
    EXPECT_EQ(hull, 1);
    EXPECT_EQ(transom, 1);
  }
  EXPECT_TRUE(reaches_keel);
  EXPECT_TRUE(reaches_waterline);
  EXPECT_FALSE(WettedPart(*mesh).transom_edge().empty());
}

INSTANTIATE_TEST_SUITE_P(Hulls, FastMonohullParticularsTest,
                         ::testing::Combine(::testing::Values(FastMonohullKind::kPhf,
                                                              FastMonohullKind::kAxe),
                                            ::testing::Values(800, 3200)),
                         [](const auto& info) {
                           return absl::StrFormat("%s_%d", Name(std::get<0>(info.param)),
                                                  std::get<1>(info.param));
                         });

// Aft of the end of the shared aft body every vertex of the PHF is a vertex of the AXE and
// the other way round: the two hulls share the mesh there, not just the shape.
TEST(FastMonohullTest, AftBodiesCoincide) {
  const FastMonohullForm form = FittedFastMonohullForm(FastMonohullKind::kPhf);
  const double x_cut =
      -0.5 * form.aft.length_wl_m + form.aft.aft_body_end_xi * form.aft.length_wl_m - kSameGeometry;
  for (int panels : {800, 3200}) {
    absl::StatusOr<PanelMesh> phf = MakeFastMonohull({FastMonohullKind::kPhf, panels, 2.0});
    absl::StatusOr<PanelMesh> axe = MakeFastMonohull({FastMonohullKind::kAxe, panels, 2.0});
    ASSERT_TRUE(phf.ok() && axe.ok());
    auto aft = [&](const PanelMesh& m) {
      std::vector<std::array<double, 3>> v;
      for (const Eigen::Vector3d& p : m.vertices()) {
        if (p.x() < x_cut) v.push_back({p.x(), p.y(), p.z()});
      }
      std::sort(v.begin(), v.end());
      return v;
    };
    const auto a = aft(*phf), b = aft(*axe);
    ASSERT_EQ(a.size(), b.size()) << panels << " panels";
    EXPECT_GT(a.size(), 50u);
    for (std::size_t i = 0; i < a.size(); ++i) {
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(a[i][k], b[i][k], kSameGeometry);
    }
  }
  // The fore bodies do differ: the AXE's stem is vertical, its forefoot the maximum draft.
  const FastMonohullForm axe = FittedFastMonohullForm(FastMonohullKind::kAxe);
  EXPECT_NEAR(SectionAt(axe, 1.0).keel_depth_m, 4.38, kSameGeometry);
  EXPECT_NEAR(SectionAt(form, 1.0).keel_depth_m, 0.0, kSameGeometry);
}

TEST(FastMonohullTest, PanelCountFollowsTarget) {
  for (FastMonohullKind kind : {FastMonohullKind::kPhf, FastMonohullKind::kAxe}) {
    for (int panels : {100, 400, 1600, 10000}) {
      absl::StatusOr<PanelMesh> mesh = MakeFastMonohull({kind, panels, kFreeboardM});
      ASSERT_TRUE(mesh.ok()) << mesh.status();
      EXPECT_NEAR(2 * WettedPart(*mesh).panel_count(), panels, kPanelCountAim * panels)
          << Name(kind) << " " << panels;
    }
  }
}

// The freeboard adds rows above the waterline only: the wetted hull does not change.
TEST(FastMonohullTest, FreeboardLeavesWettedHullUnchanged) {
  absl::StatusOr<PanelMesh> low = MakeFastMonohull({FastMonohullKind::kAxe, 800, 0.5});
  absl::StatusOr<PanelMesh> high = MakeFastMonohull({FastMonohullKind::kAxe, 800, 6.0});
  ASSERT_TRUE(low.ok() && high.ok());
  absl::StatusOr<Achieved> a = Measure(*low, FastMonohullKind::kAxe);
  absl::StatusOr<Achieved> b = Measure(*high, FastMonohullKind::kAxe);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a->wetted_panels, b->wetted_panels);
  EXPECT_NEAR(a->volume_m3, b->volume_m3, 1e-9 * a->volume_m3);
  double z_max = 0.0;
  for (const Eigen::Vector3d& v : high->vertices()) z_max = std::max(z_max, v.z());
  EXPECT_NEAR(z_max, 6.0, kSameGeometry);
}

TEST(FastMonohullTest, RejectsInvalidSpec) {
  for (int panels : {7, 0, -5, 200001}) {
    absl::StatusOr<PanelMesh> mesh = MakeFastMonohull({FastMonohullKind::kPhf, panels, 2.0});
    ASSERT_FALSE(mesh.ok()) << panels;
    EXPECT_EQ(mesh.status().code(), absl::StatusCode::kInvalidArgument);
    EXPECT_NE(mesh.status().message().find("panels"), std::string::npos) << mesh.status();
  }
  for (double freeboard : {0.0, -1.0, 20.5, std::nan(""), HUGE_VAL}) {
    absl::StatusOr<PanelMesh> mesh = MakeFastMonohull({FastMonohullKind::kAxe, 800, freeboard});
    ASSERT_FALSE(mesh.ok()) << freeboard;
    EXPECT_EQ(mesh.status().code(), absl::StatusCode::kInvalidArgument);
    EXPECT_NE(mesh.status().message().find("freeboard_m"), std::string::npos) << mesh.status();
    EXPECT_NE(mesh.status().message().find("(0, 20]"), std::string::npos) << mesh.status();
  }
  EXPECT_TRUE(MakeFastMonohull({FastMonohullKind::kPhf, 8, 20.0}).ok());
  EXPECT_TRUE(MakeFastMonohull({FastMonohullKind::kAxe, 200000, 0.1}).ok());
}

// ---------------------------------------------------------------------------------------------
// The fit, run by hand after changing the form (about two minutes):
//   fast_monohull_particulars_test --gtest_also_run_disabled_tests --gtest_filter=*Refit*
// Levenberg-Marquardt on the form parameters within design bounds. Residuals: the relative
// errors of volume, wetted area, LCB and maximum draft of both hulls, each the mean over the
// 800- and 3200-panel meshes (so that the discretisation errors of the two split evenly), a
// penalty keeping the waterplane coefficient under kFitMaxWaterplaneCoefficient, and a weak pull
// towards the designer's values (kFitPriorWeight per design scale) that makes the
// under-determined problem well posed. It starts from the constants in fast_monohull.cc
// (FIT_FROM_PRIOR=1: from the designer's values) and prints the parameters to paste back.

constexpr double kFitPriorWeight = 1e-3;
constexpr double kFitMaxWaterplaneCoefficient = 0.83;

struct FitParameter {
  const char* name;
  double* (*slot)(FastMonohullForm& phf, FastMonohullForm& axe);
  double prior, scale, lower, upper;  // designer's value, its scale, design bounds
};

#define SEAWAY_AFT(field) [](FastMonohullForm& p, FastMonohullForm&) { return &p.aft.field; }
#define SEAWAY_PHF(field) [](FastMonohullForm& p, FastMonohullForm&) { return &p.fore.field; }
#define SEAWAY_AXE(field) [](FastMonohullForm&, FastMonohullForm& a) { return &a.fore.field; }

const std::vector<FitParameter>& FitParameters() {
  static const std::vector<FitParameter> params = {
      {"aft.join_keel_depth_m", SEAWAY_AFT(join_keel_depth_m), 2.5, 0.3, 2.0, 2.66},
      {"aft.transom_keel_rise_m", SEAWAY_AFT(transom_keel_rise_m), 0.2, 0.3, 0.0, 0.8},
      {"aft.transom_half_beam_m", SEAWAY_AFT(transom_half_beam_m), 4.0, 0.2, 3.6, 4.23},
      {"aft.transom_chine_height_ratio", SEAWAY_AFT(transom_chine_height_ratio), 0.5, 0.15, 0.3,
       0.8},
      {"aft.chine_height_ratio", SEAWAY_AFT(chine_height_ratio), 0.6, 0.15, 0.3, 0.85},
      {"aft.flare_deg", SEAWAY_AFT(flare_deg), 10.0, 5.0, 0.0, 20.0},
      {"aft.transom_section_exponent", SEAWAY_AFT(transom_section_exponent), 1.5, 0.5, 1.0, 2.5},
      {"aft.section_exponent", SEAWAY_AFT(section_exponent), 1.5, 0.5, 1.0, 2.5},
      {"phf.waterline_parallel_eta", SEAWAY_PHF(waterline_parallel_eta), 0.1, 0.2, 0.0, 0.5},
      {"phf.waterline_exponent", SEAWAY_PHF(waterline_exponent), 2.0, 0.4, 1.2, 4.0},
      {"phf.waterline_hollowness", SEAWAY_PHF(waterline_hollowness), 1.0, 0.3, 1.0, 2.0},
      {"phf.max_draft_eta", SEAWAY_PHF(max_draft_eta), 0.3, 0.15, 0.2, 0.6},
      {"phf.keel_exponent", SEAWAY_PHF(keel_exponent), 4.0, 2.0, 2.0, 10.0},
      {"phf.bow_chine_height_ratio", SEAWAY_PHF(bow_chine_height_ratio), 0.5, 0.15, 0.2, 0.8},
      {"phf.bow_flare_deg", SEAWAY_PHF(bow_flare_deg), 25.0, 8.0, 10.0, 35.0},
      {"phf.bow_section_exponent", SEAWAY_PHF(bow_section_exponent), 1.0, 0.4, 0.7, 2.0},
      {"axe.waterline_parallel_eta", SEAWAY_AXE(waterline_parallel_eta), 0.1, 0.2, 0.0, 0.5},
      {"axe.waterline_exponent", SEAWAY_AXE(waterline_exponent), 1.5, 0.3, 1.0, 4.0},
      {"axe.waterline_hollowness", SEAWAY_AXE(waterline_hollowness), 1.0, 0.3, 1.0, 2.0},
      {"axe.keel_exponent", SEAWAY_AXE(keel_exponent), 2.0, 1.0, 1.05, 6.0},
      {"axe.bow_chine_height_ratio", SEAWAY_AXE(bow_chine_height_ratio), 0.3, 0.15, 0.1, 0.6},
      {"axe.bow_section_exponent", SEAWAY_AXE(bow_section_exponent), 3.0, 1.0, 1.5, 6.0},
  };
  return params;
}

#undef SEAWAY_AFT
#undef SEAWAY_PHF
#undef SEAWAY_AXE

constexpr int kFitRowsPerHull = 5;

// Target rows (kFitRowsPerHull per hull) then one prior row per parameter; a form that admits no
// section or mesh scores 1e3 everywhere.
Eigen::VectorXd FitResiduals(const Eigen::VectorXd& theta) {
  const std::vector<FitParameter>& params = FitParameters();
  const int n = static_cast<int>(params.size());
  FastMonohullForm phf = FittedFastMonohullForm(FastMonohullKind::kPhf);
  FastMonohullForm axe = FittedFastMonohullForm(FastMonohullKind::kAxe);
  for (int k = 0; k < n; ++k) *params[k].slot(phf, axe) = theta[k];
  axe.aft = phf.aft;
  Eigen::VectorXd r = Eigen::VectorXd::Constant(2 * kFitRowsPerHull + n, 1e3);
  int row = 0;
  for (const auto& [form, kind] :
       {std::pair{&phf, FastMonohullKind::kPhf}, std::pair{&axe, FastMonohullKind::kAxe}}) {
    Achieved mean;
    double cwp = 0.0;
    for (int panels : {800, 3200}) {
      absl::StatusOr<PanelMesh> mesh = MeshFastMonohullForm(*form, GridFor(panels, form->aft), 1.0);
      if (!mesh.ok()) return r;
      absl::StatusOr<Achieved> a = Measure(*mesh, kind);
      if (!a.ok()) return r;
      mean.volume_m3 += 0.5 * a->volume_m3;
      mean.wetted_area_m2 += 0.5 * a->wetted_area_m2;
      mean.lcb_from_transom_m += 0.5 * a->lcb_from_transom_m;
      mean.max_draft_m += 0.5 * a->max_draft_m;
      cwp += 0.5 * a->waterplane_area_m2 / (a->length_wl_m * a->beam_wl_m);
    }
    const FastMonohullParticulars t = PublishedParticulars(kind);
    r[row++] = Relative(mean.volume_m3, t.volume_m3);
    r[row++] = Relative(mean.wetted_area_m2, t.wetted_area_m2);
    r[row++] = Relative(mean.lcb_from_transom_m, t.lcb_from_transom_m);
    r[row++] = Relative(mean.max_draft_m, t.max_draft_m);
    r[row++] = std::max(0.0, cwp - kFitMaxWaterplaneCoefficient) / kFitMaxWaterplaneCoefficient;
  }
  for (int k = 0; k < n; ++k) {
    r[row++] = kFitPriorWeight * (theta[k] - params[k].prior) / params[k].scale;
  }
  return r;
}

TEST(FastMonohullFitTest, DISABLED_RefitFormParameters) {
  const std::vector<FitParameter>& params = FitParameters();
  const int n = static_cast<int>(params.size());
  const int iterations =
      std::getenv("FIT_ITERATIONS") ? std::atoi(std::getenv("FIT_ITERATIONS")) : 100;
  Eigen::VectorXd theta(n);
  {
    FastMonohullForm phf = FittedFastMonohullForm(FastMonohullKind::kPhf);
    FastMonohullForm axe = FittedFastMonohullForm(FastMonohullKind::kAxe);
    for (int k = 0; k < n; ++k) {
      theta[k] = std::getenv("FIT_FROM_PRIOR") ? params[k].prior : *params[k].slot(phf, axe);
    }
  }
  Eigen::VectorXd r = FitResiduals(theta);
  double lambda = 1e-3;
  for (int it = 0; it < iterations; ++it) {
    Eigen::MatrixXd J(r.size(), n);
    for (int k = 0; k < n; ++k) {
      Eigen::VectorXd t = theta;
      const double dt =
          (t[k] + 1e-3 * params[k].scale > params[k].upper ? -1e-3 : 1e-3) * params[k].scale;
      t[k] += dt;
      J.col(k) = (FitResiduals(t) - r) / dt;
    }
    bool improved = false;
    for (int tries = 0; tries < 12 && !improved; ++tries) {
      Eigen::MatrixXd A = J.transpose() * J;
      A.diagonal() += lambda * A.diagonal().cwiseMax(1e-12);
      Eigen::VectorXd next = theta + A.ldlt().solve(-J.transpose() * r);
      for (int k = 0; k < n; ++k) next[k] = std::clamp(next[k], params[k].lower, params[k].upper);
      const Eigen::VectorXd r_next = FitResiduals(next);
      if (r_next.squaredNorm() < r.squaredNorm()) {
        theta = next;
        r = r_next;
        lambda = std::max(1e-9, lambda / 5);
        improved = true;
      } else {
        lambda *= 10;
      }
    }
    std::cout << absl::StrFormat("iteration %d: |r| = %.4e; V S LCB T C_WP (PHF, AXE) %%:", it,
                                 r.norm());
    for (int i = 0; i < 2 * kFitRowsPerHull; ++i)
      std::cout << absl::StrFormat(" %+.3f", 100 * r[i]);
    std::cout << "\n";
    if (!improved) break;
  }
  for (int k = 0; k < n; ++k) {
    std::cout << absl::StrFormat("  %-32s = %.6g\n", params[k].name, theta[k]);
  }
}

}  // namespace
}  // namespace seaway::mesh
