// The time-domain source-doublet solver of a lifting body (core/lifting/unsteady_lifting.h) on a
// submerged rectangular wing (NACA 0004, aspect ratio 6, chord 1 m, alpha 4 deg) started
// impulsively at U = 1 m/s (d phi/dn = U n_x from t = 0+):
//   - the lift grows monotonically to a steady value, which must equal the steady lifting
//     solution with the same wake (core/lifting/steady_lifting_solver.h, rows of U dt up to
//     K U dt): at steady state the two solve the same discrete equations, so they agree to the
//     time march's own convergence (bound below);
//   - that steady value lies near the vortex-lattice lift slope of the wing
//     (submerged_foil_lift_test.cc, a wake of 50 spans there, 20 chords here);
//   - the start is printed (not checked: the pressure form of the Kutta condition with a
//     backward difference is not Wagner's finite-velocity condition at t = 0+; measured: 7 % of
//     the final circulation after the first step, 49 % at t U / c = 0.5, 84 % at 2, 96 % at 5,
//     against 2D Wagner 66, 80, 89 %);
//   - the closing (Kutta) residual is zero to round-off at every step;
//   - with the free-surface memory at 2 chords depth and low speed (U / sqrt(g c) = 0.16, where
//     the free surface acts as a rigid wall), the steady lift moves from the impulsive-image
//     (phi = 0 on z = 0) value to the rigid-wall value;
//   - bad steps are refused and change nothing.
#include "core/lifting/unsteady_lifting.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/bem/doublet_memory_table.h"
#include "core/bem/memory_table.h"
#include "core/lifting/rectangular_foil.h"
#include "core/lifting/steady_lifting_solver.h"

namespace seaway::lifting {
namespace {

constexpr double kDeg = M_PI / 180.0;

RectangularFoil Foil(double depth, int chordwise, int spanwise) {
  RectangularFoilOptions o;
  o.aspect_ratio = 6.0;
  o.thickness_ratio = 0.04;
  o.angle_of_attack_rad = 4.0 * kDeg;
  o.submergence_m = depth;
  o.chordwise_panels = chordwise;
  o.spanwise_panels = spanwise;
  auto foil = MakeRectangularFoil(o);
  EXPECT_TRUE(foil.ok()) << foil.status();
  return *std::move(foil);
}

Eigen::VectorXd StreamSources(const LiftingSurface& s, double u) {
  Eigen::VectorXd sigma(s.body.panel_count());
  for (int j = 0; j < s.body.panel_count(); ++j) {
    sigma[j] = u * s.body.geometry()[static_cast<std::size_t>(j)].normal.x();
  }
  return sigma;
}

TEST(UnsteadyLiftingTest, ImpulsiveStartReachesTheSteadyLiftingSolution) {
  const RectangularFoil foil = Foil(10.0, 10, 6);
  const double u = 1.0, dt = 0.1;
  const int rows = 200;  // a wake of 20 chords
  UnsteadyLiftingOptions o;
  o.speed_m_s = u;
  o.time_step_s = dt;
  o.wake_rows = rows;
  auto stepper = UnsteadyLiftingStepper::Create(foil.surface, o);
  ASSERT_TRUE(stepper.ok()) << stepper.status();
  const Eigen::VectorXd sigma = StreamSources(foil.surface, u);
  const Eigen::VectorXd extra = Eigen::VectorXd::Zero(static_cast<int>(foil.surface.strips.size()));
  double cl_first = 0.0, cl_three_quarters = 0.0;
  double worst_residual = 0.0, previous = 0.0;
  bool monotone = true;
  const int steps = 2 * rows;
  std::printf("wing AR 6, NACA 0004, alpha 4 deg, %d panels, dt U / c = %.2f; C_L(t):\n",
              foil.surface.body.panel_count(), u * dt);
  for (int n = 1; n <= steps; ++n) {
    ASSERT_TRUE(stepper->Step(sigma, extra).ok());
    const double cl = stepper->CirculationLiftCoefficient(foil.planform_area_m2);
    worst_residual = std::max(worst_residual, stepper->closing_residual().cwiseAbs().maxCoeff());
    if (n > 1 && cl < previous - 1e-12) monotone = false;
    previous = cl;
    if (n == 1) cl_first = cl;
    if (n == 3 * steps / 4) cl_three_quarters = cl;
    if (n == 1 || n == 5 || n == 20 || n == 50 || n == 100 || n == 200 || n == steps) {
      std::printf("  t U / c = %5.1f  C_L = %.5f\n", n * u * dt, cl);
    }
  }
  SteadyLiftingOptions so;
  so.speed_m_s = u;
  so.image = o.image;
  so.wake_length_m = rows * u * dt;
  so.first_wake_panel_length_m = u * dt;
  so.wake_growth = 1.0;
  auto steady = SolveSteadyLifting(foil.surface, so);
  ASSERT_TRUE(steady.ok()) << steady.status();
  const double cl_end = previous;
  const double slope = cl_end / (4.0 * kDeg);
  std::printf("  steady solver, same wake: C_L = %.5f (time domain %+.2f%%); lift slope %.4f /rad "
              "(vortex lattice + thickness 4.3023)\n",
              steady->lift_coefficient_circulation,
              100.0 * (cl_end / steady->lift_coefficient_circulation - 1.0), slope);
  std::printf("  worst closing residual %.2e m/s\n", worst_residual);
  std::printf("  C_L(first step) / C_L(end) = %.3f; last quarter of the march moved C_L by %.2e\n",
              cl_first / cl_end, std::abs(cl_end - cl_three_quarters) / cl_end);
  EXPECT_TRUE(monotone);
  EXPECT_LT(worst_residual, 1e-10);
  // The march's convergence: 10 x the change over its last quarter.
  const double march_tolerance = 10.0 * std::abs(cl_end - cl_three_quarters) / cl_end + 1e-9;
  EXPECT_NEAR(cl_end / steady->lift_coefficient_circulation, 1.0, march_tolerance);
  EXPECT_LT(std::abs(cl_end / steady->lift_coefficient_circulation - 1.0), 1e-3);
}

// The free-surface memory: the wing 2 chords deep at U = 0.5 m/s (U / sqrt(g c) = 0.16: the
// steady Kelvin waves decay like exp(-2 g h / U^2) = e^-157 at that depth, so the steady free
// surface is a rigid wall, d phi/dz = 0). The time-domain solution starts with the impulsive
// image (phi = 0 on z = 0) and the memory must carry it to the rigid-wall steady value.
// Reference: the steady solver with the rigid-wall image and the same wake. Tolerance: the
// memory is cut at K dt = 10 s, where the lag integral of G^F still misses 4 / (g T^2) of the
// rigid-wall image 2 / r' (docs/theory.md 4.5: 0.8 % of the image term at r' = 4 m), and the
// kernel tables are float32; bound 10 % of the image effect (rigid wall minus impulsive image).
TEST(UnsteadyLiftingTest, FreeSurfaceMemoryTurnsTheImpulsiveImageIntoARigidWall) {
  const RectangularFoil foil = Foil(2.0, 6, 3);
  const double u = 0.5, dt = 0.2;
  const int rows = 50;
  bem::MemoryTableOptions mo;
  mo.speed_m_s = u;
  mo.time_step_s = dt;
  mo.lags = rows;
  mo.time_derivatives = false;
  mo.threads = 2;
  auto source_tables = bem::BuildMemoryTables(foil.surface.body, mo);
  auto doublet_tables = bem::BuildDoubletMemoryTables(foil.surface.body, mo);
  ASSERT_TRUE(source_tables.ok()) << source_tables.status();
  ASSERT_TRUE(doublet_tables.ok()) << doublet_tables.status();
  const bem::MemoryTableView sv = source_tables->view(), dv = doublet_tables->view();
  auto march = [&](bool memory) {
    UnsteadyLiftingOptions o;
    o.speed_m_s = u;
    o.time_step_s = dt;
    o.wake_rows = rows;
    if (memory) {
      o.source_memory = &sv;
      o.doublet_memory = &dv;
    }
    auto stepper = UnsteadyLiftingStepper::Create(foil.surface, o);
    EXPECT_TRUE(stepper.ok()) << stepper.status();
    const Eigen::VectorXd sigma = StreamSources(foil.surface, u);
    const Eigen::VectorXd extra = Eigen::VectorXd::Zero(static_cast<int>(foil.surface.strips.size()));
    for (int n = 0; n < 3 * rows; ++n) EXPECT_TRUE(stepper->Step(sigma, extra).ok());
    // The one-solve steady state equals the end of the march (3 K steps) to the march's own
    // convergence, which is slow at the end (the wake's starting vortex recedes like 1/t):
    // measured 1.3e-5 (no memory) and 7.9e-5 (memory) relative; bound 3e-4.
    auto steady_state = stepper->SolveSteady(sigma, extra);
    EXPECT_TRUE(steady_state.ok()) << steady_state.status();
    const double cl = stepper->CirculationLiftCoefficient(foil.planform_area_m2);
    const double cl_steady = stepper->CirculationLiftCoefficient(
        steady_state->tail(static_cast<int>(foil.surface.strips.size())), foil.planform_area_m2);
    std::printf("  memory %d: march end C_L %.6f, one-solve steady state %.6f\n", memory ? 1 : 0, cl, cl_steady);
    EXPECT_NEAR(cl_steady, cl, 3e-4 * std::abs(cl));
    return cl;
  };
  auto steady = [&](bem::FreeSurfaceImage image) {
    SteadyLiftingOptions so;
    so.speed_m_s = u;
    so.image = image;
    so.wake_length_m = rows * u * dt;
    so.first_wake_panel_length_m = u * dt;
    so.wake_growth = 1.0;
    auto r = SolveSteadyLifting(foil.surface, so);
    EXPECT_TRUE(r.ok()) << r.status();
    return r->lift_coefficient_circulation;
  };
  const double impulsive = march(false), with_memory = march(true);
  const double steady_impulsive = steady(bem::FreeSurfaceImage::kInfiniteFrequency);
  const double steady_wall = steady(bem::FreeSurfaceImage::kRigidWall);
  std::printf("wing 2 chords deep, U / sqrt(g c) = 0.16, %d panels: C_L time domain without memory "
              "%.5f (steady, phi = 0 image %.5f), with memory %.5f (steady, rigid wall %.5f); "
              "memory - wall = %+.1f %% of the image effect\n",
              foil.surface.body.panel_count(), impulsive, steady_impulsive, with_memory, steady_wall,
              100.0 * (with_memory - steady_wall) / (steady_wall - steady_impulsive));
  EXPECT_NEAR(impulsive, steady_impulsive, 1e-3 * steady_impulsive);
  EXPECT_LT(std::abs(with_memory - steady_wall), 0.1 * std::abs(steady_wall - steady_impulsive));
}

// Without strips nothing is shed: the non-lifting Morino flow, no circulation.
TEST(UnsteadyLiftingTest, BodyWithoutStripsCarriesNoCirculation) {
  RectangularFoil foil = Foil(10.0, 6, 3);
  foil.surface.strips.clear();
  UnsteadyLiftingOptions o;
  o.wake_rows = 5;
  auto stepper = UnsteadyLiftingStepper::Create(foil.surface, o);
  ASSERT_TRUE(stepper.ok()) << stepper.status();
  ASSERT_TRUE(stepper->Step(StreamSources(foil.surface, 1.0), Eigen::VectorXd()).ok());
  EXPECT_EQ(stepper->CirculationLiftCoefficient(foil.planform_area_m2), 0.0);
}

TEST(UnsteadyLiftingTest, WrongClosingSizeIsRefusedAndChangesNothing) {
  const RectangularFoil foil = Foil(10.0, 6, 3);
  UnsteadyLiftingOptions o;
  o.wake_rows = 5;
  auto stepper = UnsteadyLiftingStepper::Create(foil.surface, o);
  ASSERT_TRUE(stepper.ok()) << stepper.status();
  const int n = foil.surface.body.panel_count(), k = static_cast<int>(foil.surface.strips.size());
  EXPECT_EQ(stepper->Step(Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(1)).code(),
            absl::StatusCode::kInvalidArgument);
  Eigen::VectorXd bad = Eigen::VectorXd::Zero(n);
  bad[3] = std::nan("");
  EXPECT_EQ(stepper->Step(bad, Eigen::VectorXd::Zero(k)).code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(stepper->steps(), 0);
}

}  // namespace
}  // namespace seaway::lifting
