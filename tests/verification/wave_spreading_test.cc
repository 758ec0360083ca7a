// Directional spreading (core/waves/spreading.h): D(theta) = C(s) cos^(2s)(theta) integrates to 1
// (independent quadrature), equals the ITTC (2 / pi) cos^2 at s = 1, and its direction bins carry
// the integral of D over each bin, symmetric about the mean and summing to 1.

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "core/waves/spreading.h"
#include "tests/support/gauss_legendre.h"

namespace seaway::waves {
namespace {

constexpr double kPi = 3.14159265358979323846;

// int_a^b D by 40-point Gauss-Legendre on `panels` panels; for s >= 1 (D ~ (pi/2 - |theta|)^2s at
// the ends, smooth enough) 200 panels are exact to ~1e-15.
double Reference(const CosineSpreading& d, double a, double b, int panels = 200) {
  std::vector<double> x, w;
  test_support::GaussLegendre<double>(40, 1e-15, &x, &w);
  const double h = (b - a) / panels;
  double sum = 0.0;
  for (int p = 0; p < panels; ++p) {
    for (std::size_t i = 0; i < x.size(); ++i) {
      sum += 0.5 * h * w[i] * d.Density(a + (p + 0.5) * h + 0.5 * h * x[i]);
    }
  }
  return sum;
}

TEST(WaveSpreadingTest, DensityIntegratesToOne) {
  for (const double s : {0.5, 1.0, 2.0, 5.0, 15.0, 100.0}) {
    const CosineSpreading d = *CosineSpreading::Create(s);
    // s = 1/2: |cos| has a kink-free but non-analytic end (~(pi/2 - theta)^1): 1e-9 with 200
    // panels of 40 points.
    EXPECT_NEAR(Reference(d, -0.5 * kPi, 0.5 * kPi), 1.0, s < 1.0 ? 1e-9 : 1e-13) << "s " << s;
    EXPECT_EQ(d.Density(0.6 * kPi), 0.0);
    EXPECT_EQ(d.Density(-0.5 * kPi), 0.0);
  }
  const CosineSpreading ittc = *CosineSpreading::Create(1.0);
  for (double t = -1.5; t <= 1.5; t += 0.1) {
    EXPECT_NEAR(ittc.Density(t), 2.0 / kPi * std::pow(std::cos(t), 2), 1e-15);
  }
}

TEST(WaveSpreadingTest, DirectionBinsCarryTheIntegralOfTheirBin) {
  for (const double s : {1.0, 2.0, 8.0}) {
    const CosineSpreading d = *CosineSpreading::Create(s);
    for (const int k : {1, 5, 9, 16}) {
      const std::vector<DirectionBin> bins = *d.Discretise(k);
      ASSERT_EQ(bins.size(), static_cast<std::size_t>(k));
      double total = 0.0;
      for (int j = 0; j < k; ++j) {
        const double lo = -0.5 * kPi + j * kPi / k;
        const DirectionBin& b = bins[static_cast<std::size_t>(j)];
        EXPECT_NEAR(b.offset_deg, (lo + 0.5 * kPi / k) * 180.0 / kPi, 1e-12);
        EXPECT_NEAR(b.weight, Reference(d, lo, lo + kPi / k, 50), 1e-12) << s << " " << k;
        EXPECT_NEAR(b.weight, bins[static_cast<std::size_t>(k - 1 - j)].weight, 1e-14);
        total += b.weight;
      }
      EXPECT_NEAR(total, 1.0, 1e-15);
    }
  }
  EXPECT_EQ(CosineSpreading::Create(1.0)->Discretise(1)->front().weight, 1.0);
}

TEST(WaveSpreadingTest, RefusesBadExponentsAndDirectionCounts) {
  EXPECT_FALSE(CosineSpreading::Create(0.0).ok());
  EXPECT_FALSE(CosineSpreading::Create(std::nan("")).ok());
  EXPECT_FALSE(CosineSpreading::Create(101.0).ok());
  EXPECT_EQ(CosineSpreading::Create(-1.0).status().message(),
            "cos^2s spreading: s = -1 must be in (0, 100]");
  EXPECT_EQ(CosineSpreading::Create(1.0)->Discretise(0).status().message(),
            "cos^2s spreading: directions = 0 must be in [1, 65]");
}

}  // namespace
}  // namespace seaway::waves
