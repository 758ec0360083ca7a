// A run's sea against its time step: the frequency cut solves omega_e(omega) = 0.9 pi / dt in
// head seas and handles the non-monotone following-sea case; the paper's 50 kn head-sea case is
// cut, keeps N components, all below the limit, and reports the variance removed; a regular wave
// beyond the limit is refused naming the field.
#include "server/run_sea.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/bem/wave_excitation.h"

namespace seaway::server {
namespace {

using ::testing::HasSubstr;

constexpr double kPi = 3.14159265358979323846;
constexpr double kG = 9.81;
constexpr double kKnot = 1852.0 / 3600.0;
constexpr double kRootTolerance = 1e-9;  // relative: the closed-form root, a few roundings

double AbsEncounter(double omega, double heading, double u) {
  return std::abs(bem::EncounterFrequency(omega, heading, u, kG));
}

RunSpec JonswapSpec(double speed_m_s, double heading_deg, double dt_s) {
  RunSpec s;
  s.tables.hull_id = std::string(64, 'a');
  s.tables.speed_m_s = speed_m_s;
  s.tables.time_step_s = dt_s;
  s.tables.memory_steps = 100;
  s.heading_deg = heading_deg;
  s.sea.kind = SeaKind::kJonswap;
  s.sea.hs_m = 3.5;
  s.sea.tp_s = 7.8;
  s.sea.gamma = 3.3;
  s.duration_s = 100.0;
  s.steps = static_cast<int>(std::lround(100.0 / dt_s));
  return s;
}

TEST(RunSeaTest, HeadSeaCutMeetsTheLimitExactly) {
  const double limit = 0.9 * kPi / 0.05;
  for (double kn : {0.0, 25.0, 50.0}) {
    const double w = MaxResolvedWaveFrequency(kn * kKnot, 180.0, kG, limit);
    EXPECT_NEAR(AbsEncounter(w, 180.0, kn * kKnot), limit, kRootTolerance * limit) << kn;
  }
  EXPECT_NEAR(MaxResolvedWaveFrequency(0.0, 180.0, kG, limit), limit, 1e-12 * limit);
  // Beam seas: no Doppler shift.
  EXPECT_NEAR(MaxResolvedWaveFrequency(20.0, 90.0, kG, limit), limit, 1e-9 * limit);
}

TEST(RunSeaTest, FollowingSeaCutIsBelowTheLimitEverywhereBelowIt) {
  // Two regimes: the hump 1 / (4c) below the limit (fast ship) and above it (very slow ship).
  const double dt = 0.05;
  const double limit = 0.9 * kPi / dt;
  for (double u : {25.0 * kKnot, 0.03}) {
    const double w = MaxResolvedWaveFrequency(u, 0.0, kG, limit);
    ASSERT_TRUE(std::isfinite(w)) << u;
    double worst = 0.0;
    for (int i = 1; i < 20000; ++i) worst = std::max(worst, AbsEncounter(w * i / 20000.0, 0.0, u));
    EXPECT_LT(worst, limit) << u;
    EXPECT_NEAR(AbsEncounter(w, 0.0, u), limit, kRootTolerance * limit) << u;
  }
  // Fast ship: the cut lies beyond omega = 1 / c where omega_e changes sign.
  const double u = 25.0 * kKnot;
  EXPECT_GT(MaxResolvedWaveFrequency(u, 0.0, kG, limit), kG / u);
}

TEST(RunSeaTest, PaperSeaAtFiftyKnotsFitsAtTheDefaultStep) {
  // JONSWAP Hs 3.5 m, Tp 7.8 s: the automatic range ends at 4.31 rad/s; at 50 kn and dt 0.05 s
  // the limit 0.9 pi / dt = 56.5 rad/s is met at omega = 4.46 rad/s, so nothing is cut.
  absl::StatusOr<RunSea> sea = RunWaveComponents(JonswapSpec(50.0 * kKnot, 180.0, 0.05), kG);
  ASSERT_TRUE(sea.ok()) << sea.status();
  EXPECT_FALSE(sea->summary.cut_by_encounter_limit()) << sea->summary.DebugString();
  EXPECT_LT(sea->summary.max_encounter_frequency_rad_s(), sea->summary.encounter_limit_rad_s());
}

TEST(RunSeaTest, CoarserStepCutsThePaperSeaAndReportsTheVarianceKept) {
  const double dt = 0.1;  // limit 28.3 rad/s: met at omega = 3.11 rad/s at 50 kn
  const RunSpec spec = JonswapSpec(50.0 * kKnot, 180.0, dt);
  absl::StatusOr<RunSea> sea = RunWaveComponents(spec, kG);
  ASSERT_TRUE(sea.ok()) << sea.status();
  const v1::SeaDiscretisation& s = sea->summary;
  EXPECT_TRUE(s.cut_by_encounter_limit()) << s.DebugString();
  EXPECT_EQ(s.components(), 200);
  ASSERT_EQ(sea->components.size(), 200u);
  EXPECT_DOUBLE_EQ(s.encounter_limit_rad_s(), 0.9 * kPi / dt);
  EXPECT_NEAR(s.omega_max_rad_s(),
              MaxResolvedWaveFrequency(50.0 * kKnot, 180.0, kG, 0.9 * kPi / dt), 1e-6);
  EXPECT_LT(s.max_encounter_frequency_rad_s(), s.encounter_limit_rad_s());
  for (const waves::WaveComponent& w : sea->components) {
    EXPECT_LT(AbsEncounter(w.omega_rad_s, 180.0, 50.0 * kKnot), s.encounter_limit_rad_s());
  }
  EXPECT_NEAR(s.target_variance_m2(), 3.5 * 3.5 / 16.0, 1e-12);  // JONSWAP m0 = Hs^2 / 16
  EXPECT_LT(s.discrete_variance_m2(), 0.998 * s.target_variance_m2());  // less than the tails
  EXPECT_GT(s.discrete_variance_m2(), 0.9 * s.target_variance_m2());    // the cut is in the tail
}

TEST(RunSeaTest, SlowShipIsNotCut) {
  absl::StatusOr<RunSea> sea = RunWaveComponents(JonswapSpec(5.0, 180.0, 0.05), kG);
  ASSERT_TRUE(sea.ok()) << sea.status();
  EXPECT_FALSE(sea->summary.cut_by_encounter_limit());
  EXPECT_GT(sea->summary.discrete_variance_m2(), 0.99 * sea->summary.target_variance_m2());
}

TEST(RunSeaTest, TimeStepTooCoarseForTheWholeSpectrumNamesTheField) {
  absl::StatusOr<RunSea> sea = RunWaveComponents(JonswapSpec(50.0 * kKnot, 180.0, 5.0), kG);
  ASSERT_EQ(sea.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(sea.status().message()), HasSubstr("tables.time_step_s"));
}

TEST(RunSeaTest, RegularWaveBeyondTheLimitIsRefused) {
  RunSpec spec = JonswapSpec(50.0 * kKnot, 180.0, 0.05);
  spec.sea.kind = SeaKind::kRegular;
  spec.sea.amplitude_m = 0.5;
  spec.sea.period_s = 1.0;  // omega 6.3 rad/s, omega_e about 110 rad/s at 50 kn
  absl::StatusOr<RunSea> sea = RunWaveComponents(spec, kG);
  ASSERT_EQ(sea.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(sea.status().message()), HasSubstr("sea.regular.period_s"));
  spec.sea.period_s = 8.0;
  sea = RunWaveComponents(spec, kG);
  ASSERT_TRUE(sea.ok()) << sea.status();
  EXPECT_DOUBLE_EQ(sea->summary.discrete_variance_m2(), 0.125);
  EXPECT_FALSE(sea->summary.cut_by_encounter_limit());
}

}  // namespace
}  // namespace seaway::server
