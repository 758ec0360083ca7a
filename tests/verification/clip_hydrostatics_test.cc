// Hydrostatics of hull surfaces clipped at the waterplane (ClipAtWaterplane) against exact
// references: closed boxes, vertical cylinders and spheres extending above the waterline,
// positioned at heave, heel and trim.
//
// References (all exact for the flat-panel polyhedra used, so only round-off remains):
// - Wall-sided bodies (vertical prisms whose waterline stays on the walls): in the body frame
//   the waterline is the plane z = w(x, y) = a x + b y + c with a = tan(trim) / cos(heel),
//   b = -tan(heel), c = -heave / (cos(heel) cos(trim)) (from z_e = 0 with
//   p_e = (0, 0, heave) + Ry(trim) Rx(heel) p_b). For a base polygon centred on the origin with
//   area A and second moments Ixx = int y^2, Iyy = int x^2 (int x = int y = int x y = 0):
//       V = A (T + c),  M_x = a Iyy,  M_y = b Ixx,  M_z = (a^2 Iyy + b^2 Ixx + (c^2 - T^2) A) / 2,
//   B_body = M / V, B_earth = (0, 0, heave) + Ry Rx B_body, and the inclined waterplane has
//   area A / (cos(heel) cos(trim)). For heel only this is the textbook wall-sided formula
//   y_B = -B^2 tan(heel) / (12 T), z_B = -T / 2 + B^2 tan^2(heel) / (24 T) (body frame).
// - A box with the deck or the bilge immersed or emerged, at heel or trim only: the wetted
//   section is a polygon, clipped here independently in 2D; V = length x section area.
// - A centrally symmetric closed body (p -> -p) cut by any plane through its centre holds
//   exactly half its volume below the plane, at any heel and trim.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "core/mesh/clip.h"
#include "core/mesh/hydrostatics.h"
#include "core/mesh/mesh_builder.h"
#include "core/mesh/mesh_quality.h"
#include "core/mesh/parametric/primitives.h"
#include "tests/support/decked_box.h"

namespace seaway::mesh {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
// Sums over a few hundred to a few thousand flat panels of exact integrands, and the rotation
// of the vertices: round-off only (measured below 1e-13 relative).
constexpr double kRoundOff = 1e-11;
// The three divergence-theorem volume estimates of a clipped closed polyhedron agree to
// round-off; demand far more than ComputeHydrostatics' default 1e-6.
constexpr double kVolumeEstimateAgreement = 1e-10;

// ---- Test bodies --------------------------------------------------------------------------

using test_support::DeckedBoxSpec;
using test_support::MakeDeckedBox;

// The decked box of these tests: nz rows over draft + freeboard, so that z = 0 is not a row.
DeckedBoxSpec ReferenceBox() {
  DeckedBoxSpec s;
  s.nx = 10;
  s.ny = 6;
  s.nz = 7;
  return s;
}

struct Cylinder {
  double radius = 1.0, draft = 1.2, freeboard = 0.8;
  int sides = 32;  // of the full regular polygon; even
  int nz = 5;
  bool half = false;
};

// Closed vertical prism on a regular `sides`-gon inscribed in the circle, from z = -draft to
// +freeboard, with fan-triangulated bottom and top.
PanelMesh MakeDeckedCylinder(const Cylinder& s) {
  const double R = s.radius, T = s.draft, H = s.draft + s.freeboard;
  const int n = s.half ? s.sides / 2 : s.sides;  // polygon sides in the stored part
  auto rim = [&](int j, double z) {
    const double phi = 2.0 * kPi * (s.half ? j : j % s.sides) / s.sides;
    return Eigen::Vector3d(R * std::cos(phi), R * std::sin(phi), z);
  };
  MeshBuilder builder(1e-9 * R);
  for (int j = 0; j < n; ++j) {
    for (int k = 0; k < s.nz; ++k) {
      const double z0 = -T + H * k / s.nz, z1 = -T + H * (k + 1) / s.nz;
      builder.AddQuad(rim(j, z0), rim(j + 1, z0), rim(j + 1, z1), rim(j, z1));
    }
    builder.AddTriangle({0, 0, -T}, rim(j + 1, -T), rim(j, -T));
    builder.AddTriangle({0, 0, s.freeboard}, rim(j, s.freeboard), rim(j + 1, s.freeboard));
  }
  return builder.Build(MeshSymmetry{false, s.half});
}

// Closed polyhedral sphere on a latitude-longitude grid (even counts: centrally symmetric).
PanelMesh MakeSphere(double radius, int n_latitude, int n_longitude) {
  std::vector<std::vector<Eigen::Vector3d>> grid(static_cast<std::size_t>(n_latitude + 1));
  for (int i = 0; i <= n_latitude; ++i) {
    const double theta = -0.5 * kPi + kPi * i / n_latitude;
    for (int j = 0; j <= n_longitude; ++j) {
      const double phi = 2.0 * kPi * j / n_longitude;
      grid[static_cast<std::size_t>(i)].push_back(
          radius * Eigen::Vector3d(std::cos(theta) * std::cos(phi), std::cos(theta) * std::sin(phi),
                                   std::sin(theta)));
    }
  }
  MeshBuilder builder(1e-9 * radius);
  builder.AddGrid(grid, /*flip=*/true);
  return builder.Build(MeshSymmetry{});
}

// ---- References ---------------------------------------------------------------------------

struct Reference {
  double volume;
  Eigen::Vector3d centre_of_buoyancy;  // earth-aligned frame
  double waterplane_area;
};

// Wall-sided prism with a centred base (area A, Ixx = int y^2, Iyy = int x^2) of draft T.
Reference WallSided(double A, double Ixx, double Iyy, double T, const Attitude& att) {
  const double ch = std::cos(att.heel_rad), ct = std::cos(att.trim_rad);
  const double a = std::tan(att.trim_rad) / ch, b = -std::tan(att.heel_rad);
  const double c = -att.heave_m / (ch * ct);
  const double V = A * (T + c);
  const Eigen::Vector3d M(a * Iyy, b * Ixx,
                          0.5 * (a * a * Iyy + b * b * Ixx + (c * c - T * T) * A));
  return {V, Eigen::Vector3d(0, 0, att.heave_m) + BodyToEarthRotation(att) * (M / V),
          A / (ch * ct)};
}

// Area and centroid of the part z <= 0 of a polygon in the (u, z) plane (Sutherland-Hodgman
// and the shoelace formulas; independent of the mesh code).
struct Section {
  double area = 0.0;
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
};
Section WetSection(const std::vector<Eigen::Vector2d>& polygon) {
  std::vector<Eigen::Vector2d> wet;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Eigen::Vector2d& p = polygon[i];
    const Eigen::Vector2d& q = polygon[(i + 1) % polygon.size()];
    if (p.y() <= 0.0) wet.push_back(p);
    if ((p.y() < 0.0 && q.y() > 0.0) || (p.y() > 0.0 && q.y() < 0.0)) {
      wet.push_back(p + (q - p) * (p.y() / (p.y() - q.y())));
    }
  }
  Section s;
  for (std::size_t i = 0; i < wet.size(); ++i) {
    const Eigen::Vector2d& p = wet[i];
    const Eigen::Vector2d& q = wet[(i + 1) % wet.size()];
    const double cross = p.x() * q.y() - q.x() * p.y();
    s.area += 0.5 * cross;
    s.centroid += (p + q) * cross / 6.0;
  }
  s.centroid /= s.area;
  return s;
}

// The box's wetted volume and centre of buoyancy at heel or trim (not both) from its section.
Reference BoxBySection(const DeckedBoxSpec& box, const Attitude& att) {
  const bool heel = att.heel_rad != 0.0;
  const double angle = heel ? att.heel_rad : att.trim_rad;
  const double half_width = 0.5 * (heel ? box.beam : box.length);
  const double c = std::cos(angle), s = std::sin(angle);
  std::vector<Eigen::Vector2d> polygon;
  for (const auto& [u, z] :
       {std::pair{-half_width, -box.draft}, std::pair{half_width, -box.draft},
        std::pair{half_width, box.freeboard}, std::pair{-half_width, box.freeboard}}) {
    // Heel (y, z): y' = y c - z s, z' = y s + z c. Trim (x, z): x' = x c + z s, z' = -x s + z c.
    polygon.push_back(heel ? Eigen::Vector2d(u * c - z * s, u * s + z * c + att.heave_m)
                           : Eigen::Vector2d(u * c + z * s, -u * s + z * c + att.heave_m));
  }
  const Section wet = WetSection(polygon);
  const double extent = heel ? box.length : box.beam;
  const Eigen::Vector3d B = heel ? Eigen::Vector3d(0.0, wet.centroid.x(), wet.centroid.y())
                                 : Eigen::Vector3d(wet.centroid.x(), 0.0, wet.centroid.y());
  return {extent * wet.area, B, std::nan("")};
}

// ---- Checks -------------------------------------------------------------------------------

// The exact clip of the polyhedron for all practical purposes: the smallest snap band, 1e-6 of
// an edge, which no vertex enters at the attitudes below (the default band, 1e-3 of an edge,
// would perturb the references by up to ~1e-6 of the volume at attitudes that put a vertex
// that close to the waterline; DefaultWaterlineSnapStaysWithinItsBound shows one).
ClipOptions Exact() {
  ClipOptions options;
  options.waterline_snap_fraction = 1e-6;
  return options;
}

// Clips exactly, checks that the result is a good wetted mesh, and returns its hydrostatics.
Hydrostatics ClipAndMeasure(const PanelMesh& surface, const Attitude& att,
                            const ClipOptions& clip = Exact()) {
  auto wetted = ClipAtWaterplane(surface, att, clip);
  EXPECT_TRUE(wetted.ok()) << wetted.status();
  if (!wetted.ok()) return {};
  const absl::Status quality = CheckMeshQuality(*wetted, {});
  EXPECT_TRUE(quality.ok()) << quality;
  HydrostaticsOptions options;
  options.volume_estimate_tolerance = kVolumeEstimateAgreement;
  auto h = ComputeHydrostatics(*wetted, options, std::nullopt);
  EXPECT_TRUE(h.ok()) << h.status();
  return h.ok() ? *h : Hydrostatics{};
}

void ExpectMatches(const Hydrostatics& h, const Reference& ref, double size,
                   const std::string& where) {
  EXPECT_NEAR(h.volume_m3, ref.volume, kRoundOff * ref.volume) << where;
  EXPECT_NEAR((h.centre_of_buoyancy_m - ref.centre_of_buoyancy).norm(), 0.0, kRoundOff * size)
      << where << ": B = " << h.centre_of_buoyancy_m.transpose() << ", reference "
      << ref.centre_of_buoyancy.transpose();
  if (!std::isnan(ref.waterplane_area)) {
    EXPECT_NEAR(h.waterplane_area_m2, ref.waterplane_area, kRoundOff * ref.waterplane_area)
        << where;
  }
}

std::string Describe(const Attitude& a) {
  return "heave " + std::to_string(a.heave_m) + " m, heel " + std::to_string(a.heel_rad / kDeg) +
         " deg, trim " + std::to_string(a.trim_rad / kDeg) + " deg";
}

// ---- Tests --------------------------------------------------------------------------------

TEST(ClipHydrostaticsTest, DeckedBoxAtHeaveHasExactDraft) {
  for (bool half : {false, true}) {
    DeckedBoxSpec box = ReferenceBox();
    box.half = half;
    const PanelMesh mesh = MakeDeckedBox(box);
    const double L = box.length, B = box.beam, T = box.draft;
    for (double heave : {-0.7, -0.3, 0.0, 0.3, 1.2}) {
      const Attitude att{heave, 0.0, 0.0};
      const Hydrostatics h = ClipAndMeasure(mesh, att);
      ExpectMatches(h, {L * B * (T - heave), {0.0, 0.0, -(T - heave) / 2}, L * B}, L,
                    Describe(att));
    }
  }
}

TEST(ClipHydrostaticsTest, LiftedBoxBargeHasExactVolume) {
  const double L = 12.0, B = 4.0, T = 1.5;
  const PanelMesh barge = *MakeBoxBarge({L, B, T, 600});
  for (double heave : {0.3, 1.0}) {
    const Hydrostatics h = ClipAndMeasure(barge, {heave, 0.0, 0.0});
    ExpectMatches(h, {L * B * (T - heave), {0.0, 0.0, -(T - heave) / 2}, L * B}, L,
                  "heave " + std::to_string(heave));
  }
}

TEST(ClipHydrostaticsTest, DeckedBoxHeelMatchesWallSidedFormula) {
  DeckedBoxSpec box = ReferenceBox();
  const PanelMesh mesh = MakeDeckedBox(box);
  const double L = box.length, B = box.beam, T = box.draft;
  for (double heel_deg : {-10.0, 3.0, 10.0}) {
    const Attitude att{0.0, heel_deg * kDeg, 0.0};
    const Hydrostatics h = ClipAndMeasure(mesh, att);
    const Reference ref = WallSided(L * B, L * B * B * B / 12, B * L * L * L / 12, T, att);
    ExpectMatches(h, ref, L, Describe(att));
    // The textbook form of the same reference, body frame.
    const double t = std::tan(att.heel_rad);
    const Eigen::Vector3d body(0.0, -B * B * t / (12 * T), -T / 2 + B * B * t * t / (24 * T));
    EXPECT_NEAR((BodyToEarthRotation(att) * body - h.centre_of_buoyancy_m).norm(), 0.0,
                kRoundOff * L);
    EXPECT_NEAR(h.volume_m3, L * B * T, kRoundOff * L * B * T);  // a pure rotation: V kept
  }
}

TEST(ClipHydrostaticsTest, DeckedBoxTrimMatchesWallSidedFormula) {
  DeckedBoxSpec box = ReferenceBox();
  box.half = true;  // trim keeps the y symmetry
  const PanelMesh mesh = MakeDeckedBox(box);
  const double L = box.length, B = box.beam, T = box.draft;
  for (double trim_deg : {-5.0, 2.0, 5.0}) {
    const Attitude att{0.0, 0.0, trim_deg * kDeg};
    const Hydrostatics h = ClipAndMeasure(mesh, att);
    ExpectMatches(h, WallSided(L * B, L * B * B * B / 12, B * L * L * L / 12, T, att), L,
                  Describe(att));
    const double t = std::tan(att.trim_rad);
    const Eigen::Vector3d body(L * L * t / (12 * T), 0.0, -T / 2 + L * L * t * t / (24 * T));
    EXPECT_NEAR((BodyToEarthRotation(att) * body - h.centre_of_buoyancy_m).norm(), 0.0,
                kRoundOff * L);
  }
}

TEST(ClipHydrostaticsTest, DeckedBoxCombinedAttitudeMatchesWallSidedPlaneIntegral) {
  for (bool half : {false, true}) {
    DeckedBoxSpec box = ReferenceBox();
    box.half = half;
    const PanelMesh mesh = MakeDeckedBox(box);
    const double L = box.length, B = box.beam, T = box.draft;
    for (const Attitude& att :
         {Attitude{0.2, 4.0 * kDeg, 2.0 * kDeg}, Attitude{-0.3, -6.0 * kDeg, 1.5 * kDeg},
          Attitude{0.4, 8.0 * kDeg, -2.5 * kDeg}}) {
      ExpectMatches(ClipAndMeasure(mesh, att),
                    WallSided(L * B, L * B * B * B / 12, B * L * L * L / 12, T, att), L,
                    Describe(att));
    }
  }
}

TEST(ClipHydrostaticsTest, DeckedBoxWithDeckOrBilgeImmersedMatchesSection) {
  // Large angles: the deck edge goes under and the bilge comes out (b tan 40 deg > F, T).
  DeckedBoxSpec box = ReferenceBox();
  const PanelMesh mesh = MakeDeckedBox(box);
  for (const Attitude& att : {Attitude{0.0, 40.0 * kDeg, 0.0}, Attitude{-0.3, 55.0 * kDeg, 0.0},
                              Attitude{0.2, -30.0 * kDeg, 0.0}, Attitude{0.0, 0.0, 20.0 * kDeg},
                              Attitude{-0.4, 0.0, -35.0 * kDeg}, Attitude{0.5, 0.0, 60.0 * kDeg}}) {
    ExpectMatches(ClipAndMeasure(mesh, att), BoxBySection(box, att), box.length, Describe(att));
  }
}

TEST(ClipHydrostaticsTest, CentrallySymmetricBodiesHoldHalfTheirVolume) {
  DeckedBoxSpec box = ReferenceBox();
  box.freeboard = box.draft;  // symmetric under p -> -p
  Cylinder cylinder;
  cylinder.freeboard = cylinder.draft;
  cylinder.half = true;  // mirrored by the clip when heeled
  const PanelMesh bodies[] = {MakeDeckedBox(box), MakeDeckedCylinder(cylinder),
                              MakeSphere(1.5, 16, 32)};
  for (const PanelMesh& body : bodies) {
    auto whole = ComputeHydrostatics(body, {}, std::nullopt);
    ASSERT_TRUE(whole.ok()) << whole.status();
    for (const Attitude& att :
         {Attitude{0.0, 50.0 * kDeg, 30.0 * kDeg}, Attitude{0.0, -20.0 * kDeg, 45.0 * kDeg},
          Attitude{0.0, 7.0 * kDeg, -60.0 * kDeg}, Attitude{0.0, 0.0, 0.0}}) {
      const Hydrostatics h = ClipAndMeasure(body, att);
      EXPECT_NEAR(h.volume_m3, 0.5 * whole->volume_m3, kRoundOff * whole->volume_m3)
          << Describe(att);
    }
  }
}

TEST(ClipHydrostaticsTest, DefaultWaterlineSnapStaysWithinItsBound) {
  // At heel 7 deg, trim -60 deg a corner of the box lies within 1e-3 of an edge of the
  // waterline; the default clip moves it onto z = 0. The volume change is bounded by the snap
  // band times the wetted area (each moved vertex sweeps at most its panels' area).
  DeckedBoxSpec box = ReferenceBox();
  box.freeboard = box.draft;
  const PanelMesh mesh = MakeDeckedBox(box);
  const Attitude att{0.0, 7.0 * kDeg, -60.0 * kDeg};
  const Hydrostatics exact = ClipAndMeasure(mesh, att);
  const Hydrostatics snapped = ClipAndMeasure(mesh, att, ClipOptions{});
  const double longest_edge = box.length / box.nx;
  const double bound = ClipOptions{}.waterline_snap_fraction * longest_edge * exact.wetted_area_m2;
  EXPECT_GT(std::abs(snapped.volume_m3 - exact.volume_m3), 0.0);  // this attitude does snap
  EXPECT_LT(std::abs(snapped.volume_m3 - exact.volume_m3), bound);
  EXPECT_NEAR(exact.volume_m3, box.length * box.beam * box.draft,
              kRoundOff * box.length * box.beam * box.draft);
}

TEST(ClipHydrostaticsTest, DeckedCylinderHeelMatchesWallSidedFormula) {
  for (bool half : {false, true}) {
    Cylinder c;
    c.half = half;
    const PanelMesh mesh = MakeDeckedCylinder(c);
    // The regular polygon: area and (isotropic) second moment J / 2.
    const double alpha = 2.0 * kPi / c.sides;
    const double A = 0.5 * c.sides * c.radius * c.radius * std::sin(alpha);
    const double I =
        c.sides * std::pow(c.radius, 4) * std::sin(alpha) * (2.0 + std::cos(alpha)) / 24.0;
    for (const Attitude& att : {Attitude{0.0, 8.0 * kDeg, 0.0}, Attitude{0.1, -12.0 * kDeg, 0.0},
                                Attitude{-0.2, 5.0 * kDeg, 10.0 * kDeg}}) {
      ExpectMatches(ClipAndMeasure(mesh, att), WallSided(A, I, I, c.draft, att), c.radius,
                    Describe(att) + (half ? " (half mesh)" : ""));
    }
  }
}

TEST(ClipHydrostaticsTest, LiftedHemisphereConvergesToSphericalCap) {
  // A wetted-only hemisphere lifted by h: a cap of height R - h, V = pi (R - h)^2 (2R + h) / 3.
  const double R = 2.0, heave = 0.55;
  const double V = kPi * (R - heave) * (R - heave) * (2 * R + heave) / 3.0;
  // Inscribed polyhedron: O(h^2) volume deficit; 3x per 4x refinement, as for the unclipped
  // hemisphere (HydrostaticsPrimitivesTest), and 0.5% at 2400 panels (measured 0.2%).
  constexpr double kCap2400Tolerance = 5e-3;
  double previous = 1.0;
  for (int panels : {150, 600, 2400}) {
    const Hydrostatics h = ClipAndMeasure(*MakeHemisphere({R, panels}), {heave, 0.0, 0.0});
    const double error = std::abs(h.volume_m3 - V) / V;
    EXPECT_LT(error, previous / 3.0) << panels << " panels";
    previous = error;
    if (panels == 2400) {
      EXPECT_LT(error, kCap2400Tolerance);
    }
  }
}

}  // namespace
}  // namespace seaway::mesh
