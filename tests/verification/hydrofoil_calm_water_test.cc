// A panelled hydrofoil in the calm-water iteration (core/motion/calm_water.h with
// CalmWaterOptions::appendages.foils): the foil is solved with the hull in its source-doublet steady flow
// and the equilibrium moves by the foil's load over the hull's restoring. Reference: linear
// hydrostatics, C (d heave, d trim) = (L, M), C the heave-pitch block of the restoring at the
// bare running attitude, (L, M) the foil's lift and moment at the new attitude (foil_loads).
// The bare hull takes the same route (source_doublet_for_every_hull), so the difference is the
// foil's.
//
// Case: the classic Wigley (`wigley:model=classic,length=1.8,panels=200`) at Fn 0.3 with the
// foil of hydrofoil_on_hull_test.cc (NACA 0012, chord 0.1 m, span 0.4 m, set at 4 deg) at
// x = -0.5 m, 0.3 m below the waterplane: a lift of 6 % of the weight.
// Measured: lift 9.40 N (weight 156.1 N); d heave 4.11 mm (hydrostatics 4.45 mm), d trim
// 0.818 deg (hydrostatics 0.809 deg).
// Tolerances: heave 10 %, trim 20 %. The reference leaves out the steady flow's own change with
// the attitude (10 % of the trim change in the flap test, appendage_calm_water_test.cc) and the
// foil's: its incidence falls with bow-down trim (d trim 0.8 deg against its 4 deg setting).
#include <cmath>
#include <cstdio>

#include <Eigen/LU>
#include <gtest/gtest.h>

#include "core/appendages/hydrofoil.h"
#include "core/mesh/hydrostatics.h"
#include "core/motion/calm_water.h"
#include "tests/support/classic_wigley_afloat.h"
#include "tests/support/heave_pitch_restoring.h"

namespace seaway::motion {
namespace {

constexpr double kG = 9.81;
constexpr double kRho = 1000.0;
constexpr double kL = 1.8;

TEST(HydrofoilCalmWaterTest, AFoilMovesTheEquilibriumByItsLoadOverTheRestoring) {
  const test_support::ClassicWigleyAfloat wigley = test_support::MakeClassicWigleyAfloat();
  ASSERT_TRUE(wigley.ok);
  const mesh::MassProperties& mp = wigley.mass;
  const mesh::HydrostaticsOptions& ho = wigley.water;
  const mesh::PanelMesh* const hull = &wigley.surface;

  CalmWaterOptions o;
  o.density_kg_m3 = kRho;
  o.gravity_m_s2 = kG;
  o.heave_tolerance_m = 2e-5 * kL;
  o.trim_tolerance_rad = 2e-5;
  o.source_doublet_for_every_hull = true;
  o.max_iterations = 40;
  const double u = 0.3 * std::sqrt(kG * kL);
  absl::StatusOr<CalmWaterResult> bare = SolveCalmWaterAttitude(*hull, mp, u, o);
  ASSERT_TRUE(bare.ok()) << bare.status();

  appendages::Hydrofoil foil;
  foil.name = "tfoil";
  foil.geometry.span_m = 0.4;
  foil.geometry.chord_m = 0.1;
  foil.geometry.x_m = -0.5;
  foil.geometry.z_m = -0.3;
  foil.geometry.setting_deg = 4.0;
  foil.geometry.chordwise_panels = 6;
  foil.geometry.spanwise_panels = 4;
  o.appendages.foils = {foil};
  absl::StatusOr<CalmWaterResult> with = SolveCalmWaterAttitude(*hull, mp, u, o);
  ASSERT_TRUE(with.ok()) << with.status();
  ASSERT_EQ(with->foil_loads.size(), 1u);
  const Eigen::Vector2d load = with->foil_loads[0];

  const Eigen::Matrix2d c = test_support::HeavePitchRestoringAt(*hull, mp, ho, bare->running);
  const Eigen::Vector2d expected = c.partialPivLu().solve(load);
  const double d_heave = with->running.heave_m - bare->running.heave_m;
  const double d_trim = with->running.trim_rad - bare->running.trim_rad;
  std::printf("  foil lift %.3f N (weight %.1f N), moment %.3f N m; %zu + %zu iterations: d heave %.5f m "
              "(hydrostatics %.5f), d trim %.4f deg (hydrostatics %.4f)\n",
              load(0), mp.mass_kg * kG, load(1), bare->iterations.size(), with->iterations.size(), d_heave,
              expected(0), d_trim * 180 / M_PI, expected(1) * 180 / M_PI);
  EXPECT_GT(load(0), 0.03 * mp.mass_kg * kG);
  EXPECT_NEAR(d_heave / expected(0), 1.0, 0.10);
  EXPECT_NEAR(d_trim / expected(1), 1.0, 0.20);
  EXPECT_GT(d_trim, 0.0);  // lift aft of the centre: bow down
}

}  // namespace
}  // namespace seaway::motion
