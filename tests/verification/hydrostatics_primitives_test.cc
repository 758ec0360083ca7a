// Hydrostatics of the parametric test bodies against their closed forms, and convergence
// under mesh refinement.
#include <cmath>

#include <gtest/gtest.h>

#include "core/mesh/hydrostatics.h"
#include "core/mesh/parametric/primitives.h"

namespace seaway::mesh {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Flat panels on plane faces are exact: only round-off remains.
constexpr double kExactTolerance = 1e-10;
// A 2400-panel hemisphere inscribes the sphere; the chordal volume deficit is O(h^2), about
// 0.3% at this resolution (measured 0.27%). 0.5% bounds it.
constexpr double kHemisphere2400Tolerance = 5e-3;

TEST(HydrostaticsPrimitivesTest, BoxBargeMatchesClosedForm) {
  const double L = 12.0, B = 4.0, T = 1.5;
  auto mesh = MakeBoxBarge({L, B, T, 400});
  ASSERT_TRUE(mesh.ok()) << mesh.status();
  auto h = ComputeHydrostatics(*mesh, {}, std::nullopt);
  ASSERT_TRUE(h.ok()) << h.status();
  const double V = L * B * T;
  EXPECT_NEAR(h->volume_m3, V, kExactTolerance * V);
  EXPECT_NEAR(h->centre_of_buoyancy_m.z(), -T / 2, kExactTolerance * T);
  EXPECT_NEAR(h->centre_of_buoyancy_m.x(), 0.0, kExactTolerance * L);
  EXPECT_NEAR(h->waterplane_area_m2, L * B, kExactTolerance * L * B);
  EXPECT_NEAR(h->wetted_area_m2, L * B + 2 * L * T + 2 * B * T, kExactTolerance * L * B);
  EXPECT_NEAR(h->waterplane_it_m4, L * B * B * B / 12, kExactTolerance * L * B * B * B);
  EXPECT_NEAR(h->waterplane_il_m4, B * L * L * L / 12, kExactTolerance * B * L * L * L);
  EXPECT_NEAR(h->bm_t_m, B * B / (12 * T), kExactTolerance * B);
  // G assumed on the waterplane: GM_T = -T/2 + B^2 / (12 T).
  EXPECT_NEAR(h->gm_t_m, -T / 2 + B * B / (12 * T), kExactTolerance * B);
  const double rho_g = 1025.0 * 9.81;
  EXPECT_NEAR(h->restoring(2, 2), rho_g * L * B, kExactTolerance * rho_g * L * B);
  EXPECT_NEAR(h->restoring(3, 3), rho_g * (L * B * B * B / 12 - V * T / 2),
              kExactTolerance * rho_g * L * B * B * B);
}

TEST(HydrostaticsPrimitivesTest, MassPropertiesEnterGmAndRestoringAsWamitDefines) {
  const double L = 12.0, B = 4.0, T = 1.5;
  auto mesh = MakeBoxBarge({L, B, T, 400});
  ASSERT_TRUE(mesh.ok()) << mesh.status();
  HydrostaticsOptions options;
  MassProperties mass;
  mass.mass_kg = 0.9 * options.water_density_kg_m3 * L * B * T;  // not in equilibrium: allowed
  mass.centre_of_gravity_m = {0.7, 0.0, 0.5};
  auto h = ComputeHydrostatics(*mesh, options, mass);
  ASSERT_TRUE(h.ok()) << h.status();
  const double rho_g = options.water_density_kg_m3 * options.gravity_m_s2;
  const double mg = mass.mass_kg * options.gravity_m_s2;
  const double V = L * B * T;
  const double scale = rho_g * L * B * B * B;
  EXPECT_NEAR(h->gm_t_m, -T / 2 + B * B / (12 * T) - 0.5, kExactTolerance * B);
  EXPECT_NEAR(h->kg_m, T + 0.5, kExactTolerance * T);
  EXPECT_NEAR(h->restoring(3, 3), rho_g * (L * B * B * B / 12 - V * T / 2) - mg * 0.5,
              kExactTolerance * scale);
  EXPECT_NEAR(h->restoring(3, 5), mg * 0.7, kExactTolerance * scale);  // x_B = 0
  EXPECT_EQ(h->restoring(5, 3), 0.0);  // WAMIT: C64 = C65 = 0
  EXPECT_FALSE(h->mass_assumed);
  // Applying the same mass to free-floating hydrostatics gives the same result.
  auto floating = ComputeHydrostatics(*mesh, options, std::nullopt);
  ASSERT_TRUE(floating.ok()) << floating.status();
  EXPECT_TRUE(floating->mass_assumed);
  ApplyMassProperties(mass, options, *floating);
  EXPECT_TRUE(floating->restoring.isApprox(h->restoring, 1e-14));
  EXPECT_DOUBLE_EQ(floating->gm_l_m, h->gm_l_m);
}

TEST(HydrostaticsPrimitivesTest, SymmetryZerosAreExact) {
  // A half mesh flagged symmetric about y = 0: every quantity odd in y is zero by symmetry,
  // not merely small, so reports and later solvers see clean zeros.
  auto mesh = MakeHemisphere({1.0, 600});
  ASSERT_TRUE(mesh.ok()) << mesh.status();
  auto h = ComputeHydrostatics(*mesh, {}, std::nullopt);
  ASSERT_TRUE(h.ok()) << h.status();
  EXPECT_EQ(h->centre_of_buoyancy_m.y(), 0.0);
  EXPECT_EQ(h->waterplane_centroid_m.y(), 0.0);
  EXPECT_EQ(h->restoring(2, 3), 0.0);
  EXPECT_EQ(h->restoring(3, 4), 0.0);
  EXPECT_EQ(h->restoring(4, 5), 0.0);
}

TEST(HydrostaticsPrimitivesTest, CylinderMatchesInscribedPrismExactly) {
  const double R = 2.0, T = 3.0;
  auto mesh = MakeVerticalCylinder({R, T, 800});
  ASSERT_TRUE(mesh.ok()) << mesh.status();
  auto h = ComputeHydrostatics(*mesh, {}, std::nullopt);
  ASSERT_TRUE(h.ok()) << h.status();
  // The half mesh has n + 1 waterline vertices at azimuths k pi / n: the full section is the
  // inscribed regular 2n-gon of area n R^2 sin(pi / n), exact for flat panels.
  int waterline_vertices = 0;
  for (const Eigen::Vector3d& v : mesh->vertices()) waterline_vertices += v.z() == 0.0;
  const int n = waterline_vertices - 1;
  ASSERT_GE(n, 8);
  const double section = n * R * R * std::sin(kPi / n);
  EXPECT_NEAR(h->volume_m3, section * T, kExactTolerance * section * T);
  EXPECT_NEAR(h->waterplane_area_m2, section, kExactTolerance * section);
  EXPECT_NEAR(h->centre_of_buoyancy_m.z(), -T / 2, kExactTolerance * T);
  // And the polygon converges to the circle: within 1% at this resolution (n >= 8 gives
  // 1 - sin(pi/n) n / pi <= 2.6%; measured n here is larger).
  EXPECT_NEAR(h->volume_m3, kPi * R * R * T, 0.01 * kPi * R * R * T);
}

TEST(HydrostaticsPrimitivesTest, CylinderVolumeEstimatesAgree) {
  auto mesh = MakeVerticalCylinder({2.0, 3.0, 800});
  ASSERT_TRUE(mesh.ok()) << mesh.status();
  auto h = ComputeHydrostatics(*mesh, {}, std::nullopt);
  ASSERT_TRUE(h.ok()) << h.status();
  const Eigen::Vector3d& e = h->volume_estimates_m3;
  EXPECT_NEAR(e.x(), e.z(), 1e-12 * e.z());
  EXPECT_NEAR(e.y(), e.z(), 1e-12 * e.z());
}

TEST(HydrostaticsPrimitivesTest, HemisphereConvergesToClosedForm) {
  const double R = 1.0;
  const double V = 2.0 / 3.0 * kPi * R * R * R;
  double previous_error = 1.0;
  for (int panels : {150, 600, 2400}) {
    auto mesh = MakeHemisphere({R, panels});
    ASSERT_TRUE(mesh.ok()) << mesh.status();
    auto h = ComputeHydrostatics(*mesh, {}, std::nullopt);
    ASSERT_TRUE(h.ok()) << h.status();
    const double error = std::abs(h->volume_m3 - V) / V;
    // O(h^2): each 4x refinement divides the error by about 4; demand at least 3.
    EXPECT_LT(error, previous_error / 3.0) << panels << " panels";
    previous_error = error;
    if (panels == 2400) {
      EXPECT_LT(error, kHemisphere2400Tolerance);
      EXPECT_NEAR(h->centre_of_buoyancy_m.z(), -3.0 * R / 8.0, kHemisphere2400Tolerance * R);
      EXPECT_NEAR(h->waterplane_area_m2, kPi * R * R, kHemisphere2400Tolerance * kPi);
      // The metacentre of a floating hemisphere is at its centre: KM = VCB + BM = 0.
      EXPECT_NEAR(h->centre_of_buoyancy_m.z() + h->bm_t_m, 0.0, kHemisphere2400Tolerance);
    }
  }
}

}  // namespace
}  // namespace seaway::mesh
