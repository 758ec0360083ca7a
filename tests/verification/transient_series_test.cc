// The small-beta Legendre series of the transient free-surface Green function against the
// arbitrary-precision reference table (tests/data/reference/green_function_reference.md), the
// closed form on mu = 1 with an independently computed Dawson function, and the free-surface
// identity on a dense grid.
#include "core/green/transient_series.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "absl/strings/numbers.h"
#include "absl/strings/str_split.h"
#include "absl/strings/strip.h"

namespace seaway::green {
namespace {

// Round-off of the alternating series in double precision: the largest term grows like
// e^(beta^2/4), and F_mu's terms also carry P'_m(mu) <= m(m+1)/2. Measured worst
// |error| / max(1, |exact|) over the table rows with beta <= 5: F 1.5e-13, F_beta 3.1e-13,
// F_betabeta 4.6e-12, F_mu 5.7e-12 (beta = 5); on a dense grid against a quad-precision series the
// worst is 3.8e-11 (F_mu, mu near 0.97, beta = 5). 1e-10 is the budget set for the series region
// (inside issue 3's 1e-8) and leaves a margin of 2.6 over the dense-grid worst case, 17 over the
// table.
constexpr double kSeriesTolerance = 1e-10;  // relative to max(1, |exact|)
// The mu = 1 closed form is evaluated with a positive-term series (no cancellation) times
// e^(-x^2); its own error is a few ulps, so the comparison is limited by the series round-off
// above (measured worst 4.6e-12, F_betabeta at beta = 5).
constexpr double kClosedFormTolerance = 1e-10;  // relative to max(1, |F|)
// The free-surface identity s^2 F_mu = F_bb + 1.5 mu F + 0.5 beta mu F_beta combines four
// columns with the round-off above; measured residual / largest term <= 5.9e-12 on the dense
// grid below, so 1e-10 leaves a margin of about 17.
constexpr double kIdentityTolerance = 1e-10;  // relative to max(1, largest term)

struct ReferenceRow {
  double mu, beta;
  std::array<double, 4> exact;  // F, F_beta, F_betabeta, F_mu
};

std::vector<ReferenceRow> ReadReferenceTable() {
  const std::string path = SEAWAY_TEST_DATA_DIR "/reference/green_function_reference.csv";
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << "cannot open " << path;
  std::vector<ReferenceRow> rows;
  std::string line;
  bool header_seen = false;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    const absl::string_view text = absl::StripAsciiWhitespace(line);
    if (text.empty() || text[0] == '#') continue;
    if (!header_seen) {  // the column names
      header_seen = true;
      continue;
    }
    const std::vector<absl::string_view> fields = absl::StrSplit(text, ',');
    EXPECT_EQ(fields.size(), 6u) << path << ":" << line_number;
    if (fields.size() != 6) continue;
    std::array<double, 6> v;
    bool ok = true;
    for (int i = 0; i < 6; ++i) ok = ok && absl::SimpleAtod(fields[i], &v[i]);
    EXPECT_TRUE(ok) << path << ":" << line_number << ": " << text;
    if (!ok) continue;
    rows.push_back({v[0], v[1], {v[2], v[3], v[4], v[5]}});
  }
  return rows;
}

std::array<double, 4> Columns(const TransientSeriesValues& k) {
  return {k.F, k.F_beta, k.F_betabeta, k.F_mu};
}

TEST(TransientSeriesTest, MatchesReferenceTableInSeriesRegion) {
  const std::vector<ReferenceRow> rows = ReadReferenceTable();
  ASSERT_EQ(rows.size(), 299u);  // 13 mu x 23 beta, see the .md
  const char* names[4] = {"F", "F_beta", "F_betabeta", "F_mu"};
  std::array<double, 4> worst = {0, 0, 0, 0};
  std::array<const ReferenceRow*, 4> worst_row = {nullptr, nullptr, nullptr, nullptr};
  int checked = 0;
  for (const ReferenceRow& row : rows) {
    if (row.beta > kSeriesBetaMax) continue;
    ++checked;
    const std::array<double, 4> got = Columns(EvaluateTransientSeries(row.mu, row.beta));
    for (int c = 0; c < 4; ++c) {
      const double err = std::abs(got[c] - row.exact[c]) / std::max(1.0, std::abs(row.exact[c]));
      EXPECT_LE(err, kSeriesTolerance)
          << names[c] << " at mu = " << row.mu << ", beta = " << row.beta << ": got " << got[c]
          << ", exact " << row.exact[c];
      if (err >= worst[c]) {
        worst[c] = err;
        worst_row[c] = &row;
      }
    }
  }
  EXPECT_EQ(checked, 13 * 8);  // beta in {0, 0.1, 0.5, 1, 2, 3, 4, 5}
  for (int c = 0; c < 4; ++c) {
    std::printf(
        "series vs table, beta <= %g: worst %-10s |err|/max(1,|exact|) = %.2e (mu = %g, "
        "beta = %g)\n",
        kSeriesBetaMax, names[c], worst[c], worst_row[c]->mu, worst_row[c]->beta);
  }
}

// Dawson's integral D(x) = e^(-x^2) int_0^x e^(t^2) dt, from the positive-term series
// int_0^x e^(t^2) dt = sum_k x^(2k+1)/(k! (2k+1)), independent of the code under test. Accurate to
// a few ulps for the x <= 3 used here (about 40 terms).
double Dawson(double x) {
  const double x2 = x * x;
  double power = x;  // x^(2k+1)/k!
  double sum = 0.0;
  for (int k = 0; k < 200; ++k) {
    const double term = power / (2.0 * k + 1.0);
    sum += term;
    if (term < 1e-18 * sum) break;
    power *= x2 / (k + 1.0);
  }
  return std::exp(-x2) * sum;
}

TEST(TransientSeriesTest, MatchesDawsonClosedFormOnVerticalLine) {
  // mu = 1: F = beta + (2 - beta^2) D(beta/2); with D' = 1 - 2xD and D'' = -2D - 2xD' at x =
  // beta/2, F_beta = 1 - 2 beta D + (2 - beta^2) D'/2, F_betabeta = -2D - 2 beta D' + (2 - beta^2)
  // D''/4.
  double worst = 0.0;
  for (double beta = 0.0; beta <= kSeriesBetaMax + 1e-12; beta += 0.25) {
    const double x = 0.5 * beta;
    const double d = Dawson(x);
    const double d1 = 1.0 - 2.0 * x * d;
    const double d2 = -2.0 * d - 2.0 * x * d1;
    const double q = 2.0 - beta * beta;
    const std::array<double, 3> exact = {beta + q * d, 1.0 - 2.0 * beta * d + 0.5 * q * d1,
                                         -2.0 * d - 2.0 * beta * d1 + 0.25 * q * d2};
    const TransientSeriesValues k = EvaluateTransientSeries(1.0, beta);
    const std::array<double, 3> got = {k.F, k.F_beta, k.F_betabeta};
    for (int c = 0; c < 3; ++c) {
      const double err = std::abs(got[c] - exact[c]) / std::max(1.0, std::abs(exact[c]));
      EXPECT_LE(err, kClosedFormTolerance) << "column " << c << " at beta = " << beta;
      worst = std::max(worst, err);
    }
  }
  std::printf("series vs Dawson closed form at mu = 1: worst |err|/max(1,|exact|) = %.2e\n", worst);
}

TEST(TransientSeriesTest, SatisfiesFreeSurfaceIdentityOnDenseGrid) {
  // s^2 F_mu = F_betabeta + 1.5 mu F + 0.5 beta mu F_beta (green-function-notes section 1.3):
  // ties F_mu, the only column not a beta-derivative, to the others between table points.
  double worst = 0.0;
  for (int i = 0; i <= 100; ++i) {
    const double mu = 0.01 * i;
    for (int j = 0; j <= 120; ++j) {
      const double beta = kSeriesBetaMax * j / 120.0;
      const TransientSeriesValues k = EvaluateTransientSeries(mu, beta);
      const double lhs = (1.0 - mu * mu) * k.F_mu;
      const double r1 = k.F_betabeta, r2 = 1.5 * mu * k.F, r3 = 0.5 * beta * mu * k.F_beta;
      const double scale = std::max({1.0, std::abs(lhs), std::abs(r1), std::abs(r2), std::abs(r3)});
      const double residual = std::abs(lhs - (r1 + r2 + r3)) / scale;
      EXPECT_LE(residual, kIdentityTolerance) << "mu = " << mu << ", beta = " << beta;
      worst = std::max(worst, residual);
    }
  }
  std::printf("free-surface identity, mu in [0,1], beta in [0,%g]: worst residual = %.2e\n",
              kSeriesBetaMax, worst);
}

TEST(TransientSeriesTest, ExactAtZeroTime) {
  // beta = 0: F = F_betabeta = F_mu = 0 and F_beta = 2 mu, exactly.
  for (double mu : {0.0, 0.3, 1.0}) {
    const TransientSeriesValues k = EvaluateTransientSeries(mu, 0.0);
    EXPECT_EQ(k.F, 0.0);
    EXPECT_EQ(k.F_beta, 2.0 * mu);
    EXPECT_EQ(k.F_betabeta, 0.0);
    EXPECT_EQ(k.F_mu, 0.0);
  }
}

}  // namespace
}  // namespace seaway::green
