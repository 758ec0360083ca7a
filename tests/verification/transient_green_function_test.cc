// The production transient Green function (table + large-time expansion) against the independent
// arbitrary-precision reference tables (tests/data/reference/green_function_dense.md and
// green_function_reference.md), region by region, with the worst error of every returned
// quantity printed per region; plus the switch between methods, the free-surface limit, and the
// dimensional wrapper against finite differences.
#include "core/green/transient_green_function.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "tests/support/reference_csv.h"

namespace seaway::green {
namespace {

// Issue 3's accuracy bounds, |error| / max(1, |exact|) for every returned quantity: 1e-8 where
// mu >= 0.05 and 1e-6 over the rest of mu in [0.001, 1], beta in [0, 60]. The free-surface strip
// mu < 0.001 returns the mu -> 0+ limit (header), held to the same 1e-6.
constexpr double kToleranceDeep = 1e-8;
constexpr double kToleranceNearSurface = 1e-6;
constexpr double kDeepMu = 0.05;

constexpr int kQuantities = 7;
constexpr std::array<const char*, kQuantities> kNames = {"F",   "F_beta",   "F_betabeta", "F_R",
                                                         "F_Z", "F_R_beta", "F_Z_beta"};

std::array<double, kQuantities> Values(const TransientKernel& k) {
  return {k.F, k.F_beta, k.F_betabeta, k.F_R, k.F_Z, k.F_R_beta, k.F_Z_beta};
}

double ScaledError(double value, double exact) {
  return std::abs(value - exact) / std::max(1.0, std::abs(exact));
}

// s = R/r' for a point given by mu on the unit sphere, without cancellation near mu = 1.
double SFromMu(double mu) { return std::sqrt((1.0 - mu) * (1.0 + mu)); }

struct Region {
  std::string name;
  double tolerance;
  std::array<double, kQuantities> worst{};
  std::array<double, kQuantities> worst_mu{}, worst_beta{};
  int points = 0;
};

TEST(TransientGreenFunctionTest, DenseGridWithinIssueBoundsPerRegion) {
  const test_support::ReferenceTable table =
      test_support::ReadReferenceTable("reference/green_function_dense.csv");
  const int mu_col = table.Column("mu"), beta_col = table.Column("beta");
  std::array<int, kQuantities> cols;
  for (int q = 0; q < kQuantities; ++q) cols[q] = table.Column(kNames[q]);
  ASSERT_GE(mu_col, 0);
  ASSERT_GE(beta_col, 0);
  for (int c : cols) ASSERT_GE(c, 0);

  std::vector<Region> regions = {
      {"mu < 0.001 (free-surface limit), table", kToleranceNearSurface},
      {"mu < 0.001 (free-surface limit), asymptotic", kToleranceNearSurface},
      {"0.001 <= mu < 0.05, table", kToleranceNearSurface},
      {"0.001 <= mu < 0.05, asymptotic", kToleranceNearSurface},
      {"mu >= 0.05, table", kToleranceDeep},
      {"mu >= 0.05, asymptotic", kToleranceDeep},
  };
  for (const std::vector<double>& row : table.rows) {
    const double mu = row[mu_col], beta = row[beta_col];
    const int band = mu < 0.001 ? 0 : (mu < kDeepMu ? 2 : 4);
    Region& region = regions[band + (beta > kTableBetaMax ? 1 : 0)];
    ++region.points;
    const std::array<double, kQuantities> got = Values(EvaluateTransientKernel(mu, SFromMu(mu), beta));
    for (int q = 0; q < kQuantities; ++q) {
      const double e = ScaledError(got[q], row[cols[q]]);
      ASSERT_TRUE(std::isfinite(got[q])) << kNames[q] << " at mu " << mu << " beta " << beta;
      if (e > region.worst[q]) {
        region.worst[q] = e;
        region.worst_mu[q] = mu;
        region.worst_beta[q] = beta;
      }
      EXPECT_LE(e, region.tolerance) << kNames[q] << " at mu " << mu << " beta " << beta
                                     << ": got " << got[q] << ", exact " << row[cols[q]];
    }
  }
  std::printf("Worst |error| / max(1, |exact|) per region (dense reference, %zu points):\n",
              table.rows.size());
  for (const Region& region : regions) {
    EXPECT_GT(region.points, 0) << region.name;
    std::printf("  %-44s %4d points, bound %.0e\n", region.name.c_str(), region.points,
                region.tolerance);
    for (int q = 0; q < kQuantities; ++q) {
      std::printf("      %-10s %.2e  (mu %.4g, beta %.4g)\n", kNames[q], region.worst[q],
                  region.worst_mu[q], region.worst_beta[q]);
    }
  }
}

// The older, coarser reference table (13 mu x 23 beta, columns F, F_beta, F_betabeta, F_mu),
// converted to the returned quantities with the chain rule (exact in the reference's 17 digits up
// to a few ulps of the largest term).
TEST(TransientGreenFunctionTest, AgreesWithCoarseReferenceTable) {
  const test_support::ReferenceTable table =
      test_support::ReadReferenceTable("reference/green_function_reference.csv");
  const int mu_col = table.Column("mu"), beta_col = table.Column("beta");
  const int f_col = table.Column("F"), fb_col = table.Column("F_beta");
  const int fbb_col = table.Column("F_betabeta"), fm_col = table.Column("F_mu");
  for (const std::vector<double>& row : table.rows) {
    const double mu = row[mu_col], beta = row[beta_col], s = SFromMu(mu);
    const double f = row[f_col], fb = row[fb_col], fbb = row[fbb_col], fm = row[fm_col];
    const TransientKernel k = EvaluateTransientKernel(mu, s, beta);
    const double tolerance = mu >= kDeepMu ? kToleranceDeep : kToleranceNearSurface;
    EXPECT_LE(ScaledError(k.F, f), tolerance) << "F at mu " << mu << " beta " << beta;
    EXPECT_LE(ScaledError(k.F_beta, fb), tolerance) << "F_beta at mu " << mu << " beta " << beta;
    EXPECT_LE(ScaledError(k.F_betabeta, fbb), tolerance)
        << "F_betabeta at mu " << mu << " beta " << beta;
    const double f_r = -s * (1.5 * f + mu * fm + 0.5 * beta * fb);
    const double f_z = 1.5 * mu * f - s * s * fm + 0.5 * beta * mu * fb;
    EXPECT_LE(ScaledError(k.F_R, f_r), tolerance) << "F_R at mu " << mu << " beta " << beta;
    EXPECT_LE(ScaledError(k.F_Z, f_z), tolerance) << "F_Z at mu " << mu << " beta " << beta;
  }
}

// The free-surface condition G_tt + g G_Z = 0 gives F_Z = -F_betabeta; the evaluator computes the
// two independently (F_Z from the mu-derivative of the table or the chain rule of the algebraic
// part, F_betabeta from beta-derivatives), so their agreement checks both on points between the
// reference rows. Bound: the deep-water accuracy bound, as each side is held to it.
TEST(TransientGreenFunctionTest, SatisfiesFreeSurfaceConditionBetweenReferencePoints) {
  std::mt19937_64 random(20261214);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  double worst = 0.0;
  for (int i = 0; i < 200000; ++i) {
    const double mu = kDeepMu + (1.0 - kDeepMu) * unit(random);
    const double beta = 60.0 * unit(random);
    const TransientKernel k = EvaluateTransientKernel(mu, SFromMu(mu), beta);
    worst = std::max(worst, ScaledError(k.F_Z, -k.F_betabeta));
  }
  std::printf("max |F_Z + F_betabeta| / max(1, |F_betabeta|) over 2e5 random points: %.2e\n",
              worst);
  EXPECT_LE(worst, 2.0 * kToleranceDeep);
}

// At the table's upper end the evaluator switches to the large-time expansion: both sides must
// meet (each is within 1e-8 of the exact value, so the jump is bounded by 2e-8).
TEST(TransientGreenFunctionTest, ContinuousAcrossTheSwitchToTheExpansion) {
  for (double mu : {0.0, 0.001, 0.01, 0.05, 0.2, 0.5, 0.9, 0.99, 1.0}) {
    const double below = std::nextafter(kTableBetaMax, 0.0);
    const double above = std::nextafter(kTableBetaMax, 100.0);
    const std::array<double, kQuantities> a = Values(EvaluateTransientKernel(mu, SFromMu(mu), below));
    const std::array<double, kQuantities> b = Values(EvaluateTransientKernel(mu, SFromMu(mu), above));
    for (int q = 0; q < kQuantities; ++q) {
      EXPECT_LE(ScaledError(a[q], b[q]), 2.0 * kToleranceDeep) << kNames[q] << " at mu " << mu;
    }
  }
}

// Points at and near the free surface return the mu -> 0+ limit: finite everywhere, and continuous
// in mu at 0: mu = 1e-15 agrees with mu = 0 to the deep bound (the mu-derivatives of the returned
// quantities are below about beta^4 / 4 = 3.2e6 in size at beta <= 60, so the true change is below
// 4e-9). At mu = 0 and large beta, F also approaches the Cauchy-Poisson form
// sqrt(2) beta sin(beta^2/4) - 8/beta^3, whose next correction is O(1/beta^2) relative: at
// beta = 60 the bound is 1e-3 x sqrt(2) beta.
TEST(TransientGreenFunctionTest, FreeSurfaceLimitIsFiniteAndContinuous) {
  for (int i = 0; i <= 6000; ++i) {
    const double beta = 0.01 * i;
    const std::array<double, kQuantities> at0 = Values(EvaluateTransientKernel(0.0, 1.0, beta));
    const std::array<double, kQuantities> near0 =
        Values(EvaluateTransientKernel(1e-15, SFromMu(1e-15), beta));
    for (int q = 0; q < kQuantities; ++q) {
      ASSERT_TRUE(std::isfinite(at0[q])) << kNames[q] << " at beta " << beta;
      EXPECT_LE(ScaledError(near0[q], at0[q]), kToleranceDeep) << kNames[q] << " beta " << beta;
    }
  }
  const double beta = 60.0;
  const double cauchy_poisson = std::sqrt(2.0) * beta * std::sin(beta * beta / 4) - 8 / (beta * beta * beta);
  EXPECT_NEAR(EvaluateTransientKernel(0.0, 1.0, beta).F, cauchy_poisson,
              1e-3 * std::sqrt(2.0) * beta);
}

// The dimensional wrapper: scaling by r' and g, and the derivatives against central differences
// of G itself, compared in nondimensional units (the error divided by the quantity's scale, e.g.
// sqrt(g/r'^5) for G_R, against 1e-6 x max(1, |nondimensional value|)). Step h = 1e-6 x the
// variable's scale: the kernel's phase changes by at most about beta^2/4 <= 400 per unit of
// R/r' and s beta/2 <= 20 per unit of beta, so the truncation error (omega h)^2/6 is below 3e-8;
// round-off is about 1e-16/1e-6 = 1e-10 of the value; the table's patch-to-patch steps (about
// 1e-13) add 1e-13/h = 1e-7. All well inside the 1e-6 bound.
TEST(TransientGreenFunctionTest, DimensionalDerivativesMatchFiniteDifferences) {
  constexpr double g = 9.81;
  constexpr double kFiniteDifferenceTolerance = 1e-6;
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < 2000; ++i) {
    const double r = 0.2 + 20.0 * unit(random);
    const double mu = 0.02 + 0.97 * unit(random);
    const double R = r * SFromMu(mu), Z = -r * mu;
    const double beta = 0.05 + 40.0 * unit(random);
    const double omega = std::sqrt(g / r);
    const double t = beta / omega;
    const TransientGreen v = EvaluateTransientGreenFunction(R, Z, t, g);
    const TransientKernel k = EvaluateTransientKernel(mu, SFromMu(mu), beta);
    const double scale0 = omega / r, scale1 = scale0 / r;  // sqrt(g/r'^3), sqrt(g/r'^5)
    EXPECT_NEAR(v.G / scale0, k.F, 1e-12 * std::max(1.0, std::abs(k.F)));
    auto G = [&](double dR, double dZ, double dt) {
      return EvaluateTransientGreenFunction(R + dR, Z + dZ, t + dt, g);
    };
    const double hx = 1e-6 * r, ht = 1e-6 * t;
    auto check = [&](const char* what, double analytic, double numeric, double unit_scale) {
      const double a = analytic / unit_scale, n = numeric / unit_scale;
      EXPECT_LE(std::abs(a - n), kFiniteDifferenceTolerance * std::max(1.0, std::abs(a)))
          << what << " at R " << R << " Z " << Z << " t " << t << " (mu " << mu << ", beta "
          << beta << ")";
    };
    check("G_R", v.G_R, (G(hx, 0, 0).G - G(-hx, 0, 0).G) / (2 * hx), scale1);
    check("G_Z", v.G_Z, (G(0, hx, 0).G - G(0, -hx, 0).G) / (2 * hx), scale1);
    check("G_t", v.G_t, (G(0, 0, ht).G - G(0, 0, -ht).G) / (2 * ht), g / (r * r));
    check("G_tt", v.G_tt, (G(0, 0, ht).G_t - G(0, 0, -ht).G_t) / (2 * ht), g / (r * r) * omega);
    check("G_Rt", v.G_Rt, (G(0, 0, ht).G_R - G(0, 0, -ht).G_R) / (2 * ht), g / (r * r * r));
    check("G_Zt", v.G_Zt, (G(0, 0, ht).G_Z - G(0, 0, -ht).G_Z) / (2 * ht), g / (r * r * r));
  }
}

TEST(TransientGreenFunctionTest, DegenerateArgumentsGiveDocumentedValues) {
  const TransientGreen before = EvaluateTransientGreenFunction(1.0, -1.0, -0.5, 9.81);
  EXPECT_EQ(before.G, 0.0);  // causality
  EXPECT_EQ(before.G_t, 0.0);
  const TransientGreen coincident = EvaluateTransientGreenFunction(0.0, 0.0, 1.0, 9.81);
  EXPECT_EQ(coincident.G, 0.0);  // r' = 0 has no limit: zeros by contract
  EXPECT_EQ(coincident.G_R, 0.0);
  // Z > 0 is clamped to the free surface.
  const TransientGreen above = EvaluateTransientGreenFunction(2.0, 0.3, 1.0, 9.81);
  const TransientGreen on = EvaluateTransientGreenFunction(2.0, 0.0, 1.0, 9.81);
  EXPECT_EQ(above.G, on.G);
  // On the vertical axis (R = 0) the horizontal derivative vanishes by symmetry.
  EXPECT_EQ(EvaluateTransientGreenFunction(0.0, -2.0, 1.5, 9.81).G_R, 0.0);
  // Far beyond the tested range the expansion stays finite.
  for (double t : {1e2, 1e4, 1e6}) {
    const TransientGreen far = EvaluateTransientGreenFunction(3.0, -0.01, t, 9.81);
    EXPECT_TRUE(std::isfinite(far.G) && std::isfinite(far.G_Rt)) << t;
  }
}

// The table is built once, on first use, under a function-local static: concurrent first calls
// from several threads must all see the finished table and agree bit for bit.
TEST(TransientGreenFunctionTest, ConcurrentEvaluationAgreesBitForBit) {
  constexpr int kThreads = 4;
  std::vector<double> sums(kThreads, 0.0);
  std::vector<std::thread> threads;
  for (int i = 0; i < kThreads; ++i) {
    threads.emplace_back([i, &sums] {
      double sum = 0.0;
      for (int j = 0; j < 20000; ++j) {
        sum += EvaluateTransientGreenFunction(0.1 + 0.001 * j, -0.5, 0.01 * (j % 700), 9.81).G;
      }
      sums[i] = sum;
    });
  }
  for (std::thread& t : threads) t.join();
  for (int i = 1; i < kThreads; ++i) EXPECT_EQ(sums[i], sums[0]);
  const TransientTableInfo info = GetTransientTableInfo();
  std::printf("table: %d x %d patches, degree %d, %zu bytes, built in %.3f s\n", info.mu_patches,
              info.beta_patches, info.degree, info.bytes, info.build_seconds);
  EXPECT_LT(info.bytes, 4u << 20);  // "under a few MiB"
}

}  // namespace
}  // namespace seaway::green
