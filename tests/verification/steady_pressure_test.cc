// The steady dynamic pressure of the calm-water flow (core/motion/calm_water.h), two checks:
//
// 1. The quadratic Bernoulli term -(rho / 2) |grad phi|^2 (lifting::QuadraticBernoulliPressure)
//    on a sphere in a uniform stream, against the analytic dipole potential. A sphere of radius
//    a with d phi/dn = U n_x (the steady body condition, n out of the body) has
//    phi = -(U a^3 / 2) x / r^3, on r = a: phi = -(U a / 2) n_x, |grad phi|^2 =
//    U^2 (n_x^2 + (1 - n_x^2) / 4), so int -(rho / 2) |grad phi|^2 dS = -(rho / 2) U^2 2 pi a^2
//    over the whole sphere (half of it over the half below z = 0, the built-in hemisphere's
//    wetted surface; the plane z = 0 is a symmetry plane of this flow, so the half has half).
//    Measured with the analytic phi at the panel centroids (the gradient's tangential part from
//    the mesh, its normal part from the body condition): 400 panels +0.72 %, 1600 panels +0.17 %
//    (first order near the rim, where the panels have no neighbour above). Bound 2 %.
// 2. The source route's steady pressure rho U dphi/dx in its direct form (Rankine x-velocity and
//    the memory's pressure rate, the surge step response of core/bem/radiation_impulse.h) against
//    the surface gradient of the same route's potential (plus n_x dphi/dn): two independent
//    evaluations of one flow's dphi/dx. Classic Wigley L 1.8 m, 100 stored panels, Fn 0.4, dt
//    0.05 s, K 100: heave force direct -13.44 N, surface gradient -13.59 N (+1.1 %; 396 panels
//    -13.53 / -13.65 N, +0.9 %). Bound 3 % (the Rankine problem's two forms differ by 3.6 % on
//    the Wigley at 396 panels, morino_source_agreement_test.cc; here the memory part dominates and
//    agrees within 0.5 %). Before the fix of the impulse response's step 0 (which kept the
//    discrete delta of the impulsive -U V sigma_inf term in b as well) the direct form gave
//    -15.80 N, 16 % off, and this check fails.
// 3. On a hull with a dry transom (the PHF, 25 kn) the quadratic term leaves the last rows at
//    the closing condition's pressure rho g z (atmospheric total pressure, exactly), and adds
//    suction (<= 0) everywhere else.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/bem/influence_tables.h"
#include "core/bem/radiation_impulse.h"
#include "core/bem/response_transform.h"
#include "core/lifting/lifting_pressure.h"
#include "core/lifting/surface_gradient.h"
#include "core/lifting/transom_lifting_surface.h"
#include "core/mesh/clip.h"
#include "core/mesh/parametric/builtin_hull.h"
#include "core/motion/calm_water.h"
#include "core/motion/transom_steady_flow.h"
#include "tests/support/wetted_builtin.h"

namespace seaway::motion {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(SteadyPressureTest, QuadraticTermOnASphereInAUniformStream) {
  constexpr double kRho = 1000.0, kU = 2.0, kA = 1.0;
  for (const int panels : {400, 1600}) {
    absl::StatusOr<mesh::BuiltinHull> hull =
        mesh::MakeBuiltinHull("hemisphere:radius=1,panels=" + std::to_string(panels));
    ASSERT_TRUE(hull.ok()) << hull.status();
    absl::StatusOr<mesh::PanelMesh> wetted = mesh::ClipAtWaterplane(hull->surface, mesh::Attitude{});
    ASSERT_TRUE(wetted.ok()) << wetted.status();
    const int n = wetted->panel_count();
    Eigen::VectorXd phi(n), dphi_dn(n);
    for (int i = 0; i < n; ++i) {
      const mesh::PanelGeometry& g = wetted->geometry()[static_cast<std::size_t>(i)];
      const Eigen::Vector3d& c = g.centroid;
      phi[i] = -0.5 * kU * kA * kA * kA * c.x() / std::pow(c.norm(), 3);
      dphi_dn[i] = kU * g.normal.x();
    }
    const lifting::SurfaceGradient gradient(*wetted);
    const Eigen::VectorXd p = lifting::QuadraticBernoulliPressure(*wetted, gradient, phi, dphi_dn, kRho);
    double integral = 0.0;
    const double halves = wetted->symmetry().about_y0 ? 2.0 : 1.0;
    for (int i = 0; i < n; ++i) integral += halves * p[i] * wetted->geometry()[static_cast<std::size_t>(i)].area;
    const double exact = -0.5 * kRho * kU * kU * kPi * kA * kA;  // half of -(rho/2) U^2 2 pi a^2
    std::printf("hemisphere, %d panels: int -(rho/2)|grad phi|^2 dS = %.5g N, exact %.5g N (%+.2f%%)\n",
                panels, integral, exact, 100.0 * (integral / exact - 1.0));
    EXPECT_LT(std::abs(integral / exact - 1.0), 0.02) << panels << " panels";
  }
}

TEST(SteadyPressureTest, SourceRoutePressureFormsAgreeOnTheWigley) {
  constexpr double kG = 9.81, kRho = 1000.0;
  const double u = 0.4 * std::sqrt(kG * 1.8);
  absl::StatusOr<mesh::PanelMesh> wetted = test_support::WettedBuiltinAtRest(test_support::kClassicWigley100);
  ASSERT_TRUE(wetted.ok()) << wetted.status();
  TransomSteadyOptions so;
  so.density_kg_m3 = kRho;
  so.gravity_m_s2 = kG;
  absl::StatusOr<bem::InfluenceTables> t = bem::InfluenceTables::Build(*wetted, SteadyTableOptions(u, so));
  ASSERT_TRUE(t.ok()) << t.status();
  absl::StatusOr<bem::RadiationImpulseResponse> r = bem::ComputeRadiationImpulseResponse(*t);
  ASSERT_TRUE(r.ok()) << r.status();
  const bem::ResponseTransform record(r->steps, r->time_step_s, bem::kDefaultTaperFraction);
  const bem::SymmetryClass s = bem::SymmetryClass::kSymmetric;
  const int n = wetted->panel_count();
  // Direct: rho U dphi/dx = -rho U (-U V sigma_inf + sum_n w_n b^n) (calm_water.cc).
  const Eigen::VectorXd direct =
      -kRho * u * (-u * (t->rankine().velocity_x(s) * r->sigma_inf.col(0)) + r->panel_b[0] * record.weights());
  // Surface gradient of phi = u (P sigma_inf + sum_n w_n chi^n), plus n_x dphi/dn = n_x u n_x.
  const Eigen::VectorXd phi =
      u * (t->rankine().potential(s) * r->sigma_inf.col(0) + r->panel_chi[0] * record.weights());
  const lifting::SurfaceGradient gradient(*wetted);
  Eigen::VectorXd from_gradient(n);
  for (int i = 0; i < n; ++i) {
    const double nx = wetted->geometry()[static_cast<std::size_t>(i)].normal.x();
    from_gradient[i] = kRho * u * (gradient.Apply(i, phi).x() + nx * u * nx);
  }
  const double fd = HeaveForceAndPitchMoment(*wetted, direct, 0.0)(0);
  const double fg = HeaveForceAndPitchMoment(*wetted, from_gradient, 0.0)(0);
  std::printf("Wigley Fn 0.4 source route, linear steady heave force: direct %.4f N, surface gradient %.4f N (%+.2f%%)\n",
              fd, fg, 100.0 * (fg / fd - 1.0));
  EXPECT_LT(std::abs(fg / fd - 1.0), 0.03);
}

TEST(SteadyPressureTest, DryTransomLastRowsKeepTheirClosingPressure) {
  constexpr double kG = 9.81, kRho = 1025.0;
  const double u = 25.0 * 1852.0 / 3600.0;
  absl::StatusOr<mesh::BuiltinHull> hull = mesh::MakeBuiltinHull("phf:panels=200");
  ASSERT_TRUE(hull.ok()) << hull.status();
  absl::StatusOr<mesh::PanelMesh> wetted = mesh::ClipAtWaterplane(hull->surface, mesh::Attitude{});
  ASSERT_TRUE(wetted.ok()) << wetted.status();
  absl::StatusOr<lifting::TransomLiftingSurface> body = lifting::MakeTransomLiftingSurface(*wetted);
  ASSERT_TRUE(body.ok()) << body.status();
  ASSERT_GT(body->surface.strips.size(), 0u);
  TransomSteadyOptions o;
  o.density_kg_m3 = kRho;
  o.gravity_m_s2 = kG;
  absl::StatusOr<TransomSteadyFlow> with = SolveTransomSteadyFlow(*wetted, 0.0, u, o);
  ASSERT_TRUE(with.ok()) << with.status();
  o.quadratic_pressure = false;
  absl::StatusOr<TransomSteadyFlow> without = SolveTransomSteadyFlow(*wetted, 0.0, u, o);
  ASSERT_TRUE(without.ok()) << without.status();
  ASSERT_EQ(with->pressure_pa.size(), body->surface.body.panel_count());
  std::vector<bool> last(static_cast<std::size_t>(body->surface.body.panel_count()), false);
  for (std::size_t k = 0; k < body->surface.strips.size(); ++k) {
    for (const lifting::WeightedPanel& w : body->surface.strips[k].last_row) {
      last[static_cast<std::size_t>(w.panel)] = true;
      EXPECT_DOUBLE_EQ(with->pressure_pa[w.panel], kRho * kG * body->last_row_z_m[k]) << "panel " << w.panel;
    }
  }
  const Eigen::VectorXd added = with->pressure_pa - without->pressure_pa;
  double most = 0.0;
  for (int i = 0; i < added.size(); ++i) {
    if (last[static_cast<std::size_t>(i)]) {
      EXPECT_EQ(added[i], 0.0) << "last-row panel " << i;
    } else {
      EXPECT_LE(added[i], 0.0) << "panel " << i;
      most = std::min(most, added[i]);
    }
  }
  std::printf("PHF 25 kn: quadratic term down to %.4g Pa; heave force %.4g kN with it, %.4g kN without\n", most,
              with->heave_force_n / 1e3, without->heave_force_n / 1e3);
  EXPECT_LT(most, 0.0);
}

}  // namespace
}  // namespace seaway::motion
