// A trim flap in the calm-water iteration (core/motion/calm_water.h with
// CalmWaterOptions::appendages): the equilibrium moves by the flap's load over the hull's
// restoring. Reference: linear hydrostatics, C (d heave, d trim) = (L, M), with C the
// heave-pitch block of the restoring matrix at the bare running attitude and (L, M) the flap's
// lift and moment at the new attitude.
//
// Case: the classic Wigley of the Insel test (`wigley:model=classic,length=1.8,panels=200`)
// at Fn 0.3 with a flap on a nominal transom at its stern (x = -0.9 m, the draught's depth,
// beam 0.18 m; chord 0.09 m, full span, 5 deg: a lift of 1.9 % of the weight).
// Measured: d heave 1.41 mm (hydrostatics 1.40 mm), d trim 0.444 deg (hydrostatics 0.402).
// Tolerances: heave 5 %: its reference misses only the change of the steady flow's heave
// force, under 1 % here, and the convergence tolerance is 2.5 % of the change. Trim 15 %: the
// steady flow's pitch moment grows with bow-down trim (the flow's own pitch stiffness, which
// the reference leaves out), adding 10 % to the change here; the records' estimate of that
// change is itself noisy (about 5 % of the flap's lift between iterations), so it is not used
// to tighten the bound.
#include <cmath>
#include <cstdio>

#include <Eigen/LU>
#include <gtest/gtest.h>

#include "core/mesh/hydrostatics.h"
#include "core/mesh/parametric/builtin_hull.h"
#include "core/motion/calm_water.h"
#include "tests/support/classic_wigley_afloat.h"
#include "tests/support/heave_pitch_restoring.h"

namespace seaway::motion {
namespace {

constexpr double kG = 9.81;
constexpr double kRho = 1000.0;
constexpr double kL = 1.8;

TEST(AppendageCalmWaterTest, AFlapMovesTheEquilibriumByItsLoadOverTheRestoring) {
  const test_support::ClassicWigleyAfloat wigley = test_support::MakeClassicWigleyAfloat();
  ASSERT_TRUE(wigley.ok);
  const mesh::MassProperties& mp = wigley.mass;
  const mesh::HydrostaticsOptions& ho = wigley.water;
  const mesh::PanelMesh* const hull = &wigley.surface;

  CalmWaterOptions o;
  o.density_kg_m3 = kRho;
  o.gravity_m_s2 = kG;
  o.heave_tolerance_m = 2e-5 * kL;  // 36 um: 2.5 % of the heave change
  o.trim_tolerance_rad = 2e-5;       // 0.3 % of the trim change
  const double u = 0.3 * std::sqrt(kG * kL);
  absl::StatusOr<CalmWaterResult> bare = SolveCalmWaterAttitude(*hull, mp, u, o);
  ASSERT_TRUE(bare.ok()) << bare.status();

  appendages::Appendage flap;
  flap.name = "flap";
  flap.flap = {0.09, 0.18, 5.0};
  o.appendages.transom = {-0.9, -0.1125, 0.18, kL};
  o.appendages.items = {flap};
  absl::StatusOr<CalmWaterResult> with = SolveCalmWaterAttitude(*hull, mp, u, o);
  ASSERT_TRUE(with.ok()) << with.status();
  ASSERT_EQ(with->appendage_loads.size(), 1u);
  const appendages::AppendageLoad& load = with->appendage_loads[0];
  EXPECT_EQ(load.name, "flap");

  // The restoring of the hull at the bare running attitude (earth-aligned clip, G placed with it).
  const Eigen::Matrix2d c = test_support::HeavePitchRestoringAt(*hull, mp, ho, bare->running);
  const Eigen::Vector2d expected = c.partialPivLu().solve(Eigen::Vector2d(load.heave_force_n, load.pitch_moment_nm));
  const double d_heave = with->running.heave_m - bare->running.heave_m;
  const double d_trim = with->running.trim_rad - bare->running.trim_rad;
  std::printf("  flap lift %.3f N (weight %.1f N), moment %.3f N m: d heave %.5f m (hydrostatics %.5f), "
              "d trim %.4f deg (hydrostatics %.4f)\n",
              load.lift_n, mp.mass_kg * kG, load.pitch_moment_nm, d_heave, expected(0),
              d_trim * 180 / M_PI, expected(1) * 180 / M_PI);
  EXPECT_GT(load.lift_n, 0.015 * mp.mass_kg * kG);
  EXPECT_NEAR(d_heave / expected(0), 1.0, 0.05);
  EXPECT_NEAR(d_trim / expected(1), 1.0, 0.15);
  EXPECT_GT(d_trim, 0.0);  // lift at the stern: bow down
  // The iteration's record carries the flap's share of the imbalance.
  EXPECT_NEAR(with->iterations.back().appendage_force(0), load.heave_force_n, 0.05 * load.heave_force_n);
}

}  // namespace
}  // namespace seaway::motion
