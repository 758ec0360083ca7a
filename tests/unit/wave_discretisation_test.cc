// Discretisation of a spectrum into seeded components (core/waves/discretisation.h): the
// cross-machine determinism pin of the random stream, the bins' energies, the options' errors.

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/waves/discretisation.h"
#include "core/waves/spectrum.h"
#include "core/waves/uniform_stream.h"
#include "tests/support/status_matchers.h"

namespace seaway::waves {
namespace {

using ::seaway::test_support::IsErrorWithMessage;
using ::testing::HasSubstr;

constexpr double kTwoPi = 6.28318530717958647692;
constexpr double kInf = std::numeric_limits<double>::infinity();

Spectrum PaperJonswap() { return *Spectrum::Jonswap(3.5, 7.8, 3.3); }

// The values the standard fixes: [rand.predef] gives the 10000th output of a default-constructed
// std::mt19937_64. If this fails the standard library is broken and no seed is portable.
TEST(WaveDiscretisationTest, StandardLibraryEngineIsTheStandardOne) {
  std::mt19937_64 engine;
  engine.discard(9999);
  EXPECT_EQ(engine(), 9981545732273789042ull);
}

// Computed once (g++ 12 / libstdc++ and clang 14, x86-64) and pinned: seed 42's first uniforms
// and the phases of the first components. Exact equality: (x >> 11) * 2^-53 is exact and
// 2 pi u is one correctly rounded IEEE product, so every conforming machine gives these bits.
TEST(WaveDiscretisationTest, SeedFortyTwoGivesThePinnedPhasesOnEveryMachine) {
  UniformStream stream(42);
  EXPECT_EQ(stream.Next(), 0x1.82a3befaddcbcp-1);  // 0.75515553295453897
  EXPECT_EQ(stream.Next(), 0x1.472f1f73724ap-1);   // 0.63903139385469743
  EXPECT_EQ(stream.Next(), 0x1.81192cfe1cbcfp-1);  // 0.7521452007480266

  DiscretisationOptions o;
  o.seed = 42;
  o.components = 50;
  absl::StatusOr<DiscreteSea> sea = DiscretiseSpectrum(PaperJonswap(), 180.0, o);
  ASSERT_TRUE(sea.ok()) << sea.status();
  const std::vector<WaveComponent>& c = sea->components;
  EXPECT_EQ(c[0].phase_rad, 4.0151526646943259);
  EXPECT_EQ(c[1].phase_rad, 0.85622652356926054);
  EXPECT_EQ(c[2].phase_rad, 0.59104863433944632);
  EXPECT_EQ(c[3].phase_rad, 2.3429225144510979);
  // The frequency positions are the even draws: omega_0 = lo + 0.75515553295453897 d omega.
  const double d_omega = (sea->omega_max_rad_s - sea->omega_min_rad_s) / o.components;
  EXPECT_NEAR(c[0].omega_rad_s, sea->omega_min_rad_s + 0.75515553295453897 * d_omega, 1e-14);
  EXPECT_NEAR(c[1].omega_rad_s, sea->omega_min_rad_s + 1.7521452007480266 * d_omega, 1e-14);
}

TEST(WaveDiscretisationTest, SameSeedSameRecordOtherSeedOtherPhases) {
  DiscretisationOptions o;
  o.seed = 7;
  const DiscreteSea a = *DiscretiseSpectrum(PaperJonswap(), 180.0, o);
  const DiscreteSea b = *DiscretiseSpectrum(PaperJonswap(), 180.0, o);
  o.seed = 8;
  const DiscreteSea c = *DiscretiseSpectrum(PaperJonswap(), 180.0, o);
  ASSERT_EQ(a.components.size(), 200u);
  int same_phase = 0;
  for (std::size_t m = 0; m < a.components.size(); ++m) {
    EXPECT_EQ(a.components[m].phase_rad, b.components[m].phase_rad);
    EXPECT_EQ(a.components[m].omega_rad_s, b.components[m].omega_rad_s);
    EXPECT_EQ(a.components[m].amplitude_m, b.components[m].amplitude_m);
    same_phase += a.components[m].phase_rad == c.components[m].phase_rad;
  }
  EXPECT_EQ(same_phase, 0);
}

TEST(WaveDiscretisationTest, EqualWidthBinsHoldTheirEnergyAndOneRandomFrequencyEach) {
  const Spectrum s = PaperJonswap();
  DiscretisationOptions o;
  o.components = 120;
  const DiscreteSea sea = *DiscretiseSpectrum(s, 180.0, o);
  // Automatic range: 0.1% of m0 below and above.
  EXPECT_NEAR(s.Integral(0.0, sea.omega_min_rad_s) / s.Variance(), 1e-3, 1e-9);
  EXPECT_NEAR(s.Integral(sea.omega_max_rad_s, kInf) / s.Variance(), 1e-3, 1e-9);
  const double width = (sea.omega_max_rad_s - sea.omega_min_rad_s) / o.components;
  EXPECT_NEAR(sea.max_bin_width_rad_s, width, 1e-12);
  double variance = 0.0;
  for (int i = 0; i < o.components; ++i) {
    const WaveComponent& c = sea.components[static_cast<std::size_t>(i)];
    const double lo = sea.omega_min_rad_s + i * width;
    EXPECT_GE(c.omega_rad_s, lo - 1e-12);
    EXPECT_LT(c.omega_rad_s, lo + width + 1e-12);
    EXPECT_NEAR(0.5 * c.amplitude_m * c.amplitude_m, s.Integral(lo, lo + width),
                1e-12 * s.Variance());
    EXPECT_GE(c.phase_rad, 0.0);
    EXPECT_LT(c.phase_rad, kTwoPi);
    EXPECT_EQ(c.heading_deg, 180.0);
    variance += 0.5 * c.amplitude_m * c.amplitude_m;
  }
  EXPECT_NEAR(variance, sea.discrete_variance_m2, 1e-14);
  EXPECT_NEAR(sea.discrete_variance_m2 / sea.target_variance_m2, 1.0 - 2e-3, 1e-9);
  EXPECT_DOUBLE_EQ(sea.target_variance_m2, 3.5 * 3.5 / 16.0);
}

TEST(WaveDiscretisationTest, EqualEnergyBinsHaveEqualAmplitudes) {
  const Spectrum s = PaperJonswap();
  DiscretisationOptions o;
  o.components = 64;
  o.bins = FrequencyBins::kEqualEnergy;
  o.omega_min_rad_s = 0.4;
  o.omega_max_rad_s = 3.0;
  const DiscreteSea sea = *DiscretiseSpectrum(s, 150.0, o);
  const double energy = s.Integral(0.4, 3.0);
  EXPECT_NEAR(sea.discrete_variance_m2, energy, 1e-13);
  double previous = 0.0;
  for (const WaveComponent& c : sea.components) {
    EXPECT_NEAR(0.5 * c.amplitude_m * c.amplitude_m, energy / 64, 1e-15);
    EXPECT_GT(c.omega_rad_s, previous);  // one frequency per bin, bins in order
    previous = c.omega_rad_s;
  }
  EXPECT_GT(sea.components.front().omega_rad_s, 0.4);
  EXPECT_LT(sea.components.back().omega_rad_s, 3.0);
  // The narrowest bins sit at the peak, the widest in the tails.
  EXPECT_GT(sea.max_bin_width_rad_s, 2.0 * (3.0 - 0.4) / 64);
}

TEST(WaveDiscretisationTest, SpreadingMakesNComponentsPerDirection) {
  DiscretisationOptions o;
  o.components = 30;
  o.spreading_s = 2.0;
  o.directions = 7;
  const DiscreteSea sea = *DiscretiseSpectrum(PaperJonswap(), 180.0, o);
  ASSERT_EQ(sea.components.size(), 210u);
  EXPECT_EQ(sea.directions, 7);
  EXPECT_EQ(sea.components_per_direction, 30);
  EXPECT_EQ(sea.components[3 * 30].heading_deg, 180.0);  // the middle bin is the mean heading
  EXPECT_NEAR(sea.components[0].heading_deg, 180.0 - 90.0 + 90.0 / 7.0, 1e-12);
  EXPECT_NEAR(sea.components[6 * 30].heading_deg, 180.0 + 90.0 - 90.0 / 7.0, 1e-12);
  EXPECT_NEAR(sea.discrete_variance_m2 / sea.target_variance_m2, 1.0 - 2e-3, 1e-9);
}

TEST(WaveDiscretisationTest, BadOptionsAreRefusedNamingFieldValueAndRange) {
  const Spectrum s = PaperJonswap();
  DiscretisationOptions o;
  o.components = 0;
  EXPECT_THAT(DiscretiseSpectrum(s, 180.0, o),
              IsErrorWithMessage(HasSubstr("components = 0"), HasSubstr("[1, 10000]")));
  o.components = 10001;
  EXPECT_THAT(DiscretiseSpectrum(s, 180.0, o), IsErrorWithMessage(HasSubstr("components = 10001")));
  o = {};
  o.omega_min_rad_s = 2.0;
  o.omega_max_rad_s = 1.0;
  EXPECT_THAT(
      DiscretiseSpectrum(s, 180.0, o),
      IsErrorWithMessage(HasSubstr("empty frequency range"), HasSubstr("= 2"), HasSubstr("= 1")));
  o.omega_max_rad_s = 2.0;
  EXPECT_THAT(DiscretiseSpectrum(s, 180.0, o),
              IsErrorWithMessage(HasSubstr("empty frequency range")));
  o = {};
  o.omega_min_rad_s = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THAT(DiscretiseSpectrum(s, 180.0, o),
              IsErrorWithMessage(HasSubstr("omega_min_rad_s = nan")));
  o = {};
  o.omega_max_rad_s = -1.0;
  EXPECT_THAT(DiscretiseSpectrum(s, 180.0, o),
              IsErrorWithMessage(HasSubstr("omega_max_rad_s = -1")));
  o = {};
  o.tail_fraction = 0.5;
  EXPECT_THAT(DiscretiseSpectrum(s, 180.0, o),
              IsErrorWithMessage(HasSubstr("tail_fraction = 0.5"), HasSubstr("[1e-09, 0.2]")));
  o = {};
  o.directions = 5;
  EXPECT_THAT(DiscretiseSpectrum(s, 180.0, o),
              IsErrorWithMessage(HasSubstr("directions = 5"), HasSubstr("spreading")));
  o.spreading_s = -1.0;
  EXPECT_THAT(DiscretiseSpectrum(s, 180.0, o), IsErrorWithMessage(HasSubstr("spreading_s = -1")));
  o.spreading_s = 1.0;
  o.directions = 66;
  EXPECT_THAT(DiscretiseSpectrum(s, 180.0, o),
              IsErrorWithMessage(HasSubstr("directions = 66"), HasSubstr("[1, 65]")));
  o.directions = 65;
  o.components = 2000;
  EXPECT_THAT(DiscretiseSpectrum(s, 180.0, o), IsErrorWithMessage(HasSubstr("<= 100000")));
  EXPECT_THAT(DiscretiseSpectrum(s, std::numeric_limits<double>::quiet_NaN(), {}),
              IsErrorWithMessage(HasSubstr("mean_heading_deg = nan")));
  // A range the spectrum has no energy in (a table ending below it).
  const Spectrum table = *Spectrum::FromTable({0.5, 1.0}, {1.0, 1.0}, "t");
  o = {};
  o.omega_min_rad_s = 2.0;
  o.omega_max_rad_s = 3.0;
  EXPECT_THAT(DiscretiseSpectrum(table, 180.0, o),
              IsErrorWithMessage(HasSubstr("empty frequency range [2, 3]"), HasSubstr("energy")));
}

}  // namespace
}  // namespace seaway::waves
