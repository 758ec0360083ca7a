// Wave spectra (core/waves/spectrum.h) against their definitions, by an independent quadrature:
// m0 = Hs^2 / 16 for JONSWAP (gamma 1..10), Pierson-Moskowitz and Bretschneider / ITTC; the
// peak at Tp; Pierson-Moskowitz equal to JONSWAP with gamma = 1 and to its textbook formula; the
// Bretschneider periods T1 = 2 pi m0 / m1 and Tz = 2 pi sqrt(m0 / m2) as given, and the ITTC
// 1978 constants 173 and 691.

#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "core/waves/spectrum.h"
#include "tests/support/gauss_legendre.h"

namespace seaway::waves {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The reference moment m_n = int_0^inf omega^n S d omega: 20-point Gauss-Legendre on panels of
// omega_p / kPanelsPerPeak from 0.15 omega_p (S < 1e-100 m0 below) to 40 omega_p, plus the tail
// beyond 40 omega_p in closed form from the asymptotic shape S -> c omega^-5 exp(-B omega^-4)
// (gamma^r = 1 there to 1e-300), c read off the density at 40 omega_p. Error of the panel sum:
// the difference between kPanelsPerPeak and twice that is checked below to be < 1e-13 (it is
// ~2e-14, the rounding of the ~10^5-term sums).
constexpr int kPanelsPerPeak = 100;
// m0 = Hs^2 / 16 to 1e-12 relative: the reference quadrature is converged to < 1e-13 (checked;
// measured agreement 1e-15 to 2e-14, the rounding of its ~10^5 terms).
constexpr double kMomentTolerance = 1e-12;

double ReferenceMoment(const Spectrum& s, int n, int panels_per_peak = kPanelsPerPeak) {
  std::vector<double> x, w;
  test_support::GaussLegendre<double>(20, 1e-15, &x, &w);
  const double wp = s.PeakFrequency();
  const double lo = 0.15 * wp;
  const double hi = 40.0 * wp;
  const int panels = static_cast<int>(std::ceil((hi - lo) / wp * panels_per_peak));
  const double h = (hi - lo) / panels;
  double sum = 0.0;
  for (int p = 0; p < panels; ++p) {
    const double mid = lo + (p + 0.5) * h;
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double omega = mid + 0.5 * h * x[i];
      sum += 0.5 * h * w[i] * std::pow(omega, n) * s.Density(omega);
    }
  }
  // Tail: int_hi^inf omega^n c omega^-5 exp(-B omega^-4) ~ c hi^(n-4) / (4 - n) (B hi^-4 ~ 1e-7:
  // first-order correction included).
  const double b = 1.25 * std::pow(wp, 4);
  const double c = s.Density(hi) * std::pow(hi, 5) * std::exp(b / std::pow(hi, 4));
  const double tail = c * std::pow(hi, n - 4) * (1.0 / (4 - n) - b / std::pow(hi, 4) / (8 - n));
  return sum + tail;
}

TEST(WaveSpectrumMomentsTest, JonswapVarianceIsHsSquaredOver16ForEveryGamma) {
  for (const double gamma : {1.0, 1.5, 2.0, 3.3, 5.0, 7.0, 10.0}) {
    for (const double tp : {4.0, 7.8, 15.0}) {
      const Spectrum s = *Spectrum::Jonswap(3.5, tp, gamma);
      const double m0 = ReferenceMoment(s, 0);
      const double m0_fine = ReferenceMoment(s, 0, 2 * kPanelsPerPeak);
      EXPECT_LT(std::abs(m0 - m0_fine) / m0, 1e-13) << "reference quadrature not converged";
      EXPECT_NEAR(m0 / (3.5 * 3.5 / 16.0), 1.0, kMomentTolerance)
          << "gamma " << gamma << " Tp " << tp;
      EXPECT_NEAR(s.Integral(0.0, std::numeric_limits<double>::infinity()) / s.Variance(), 1.0,
                  1e-14);
      if (tp == 7.8) {
        // Goda's approximate normalisation 1 - 0.287 ln(gamma) (DNV-RP-C205) of the Pierson-
        // Moskowitz level, for comparison: it is what the exact I(gamma) replaces. Measured
        // difference 0.0016 at gamma 3.3, 0.008 at 7, 0.025 at 10 (the approximation is meant
        // for gamma <= 7); a sanity check of the exact factor within 0.01 there.
        const double exact = 0.2 / s.ShapeIntegral();
        std::printf("gamma %4.1f: m0 / (Hs^2/16) - 1 = %+.2e; A_gamma exact %.6f, Goda %.6f\n",
                    gamma, m0 / (3.5 * 3.5 / 16.0) - 1.0, exact, 1.0 - 0.287 * std::log(gamma));
        if (gamma <= 7.0) {
          EXPECT_NEAR(exact, 1.0 - 0.287 * std::log(gamma), 0.01);
        }
      }
    }
  }
}

TEST(WaveSpectrumMomentsTest, JonswapPeaksAtTp) {
  for (const double gamma : {1.0, 3.3, 10.0}) {
    const Spectrum s = *Spectrum::Jonswap(2.0, 7.8, gamma);
    const double wp = 2.0 * kPi / 7.8;
    EXPECT_DOUBLE_EQ(s.PeakFrequency(), wp);
    // Golden-section search for the maximum on [0.8, 1.25] omega_p.
    double a = 0.8 * wp, b = 1.25 * wp;
    const double r = 0.5 * (std::sqrt(5.0) - 1.0);
    for (int i = 0; i < 200 && b - a > 1e-12; ++i) {
      const double c = b - r * (b - a), d = a + r * (b - a);
      (s.Density(c) > s.Density(d) ? b : a) = s.Density(c) > s.Density(d) ? d : c;
    }
    // The maximum is flat (S'' finite), so its location is found to ~sqrt(eps) ~ 1e-8.
    EXPECT_NEAR(0.5 * (a + b) / wp, 1.0, 1e-6) << "gamma " << gamma;
    EXPECT_GT(s.Density(wp), s.Density(wp * (1.0 - 1e-3)));
    EXPECT_GT(s.Density(wp), s.Density(wp * (1.0 + 1e-3)));
  }
}

TEST(WaveSpectrumMomentsTest, PiersonMoskowitzIsJonswapWithGammaOneAndItsTextbookFormula) {
  const double hs = 4.0, tp = 9.0, wp = 2.0 * kPi / tp;
  const Spectrum pm = *Spectrum::PiersonMoskowitz(hs, tp);
  const Spectrum j1 = *Spectrum::Jonswap(hs, tp, 1.0);
  const Spectrum b = *Spectrum::Bretschneider(hs, tp, SpectrumPeriod::kPeak);
  EXPECT_EQ(pm.ShapeIntegral(), 0.2);
  for (double omega = 0.2; omega < 5.0; omega += 0.05) {
    const double textbook = 5.0 / 16.0 * hs * hs * std::pow(wp, 4) * std::pow(omega, -5) *
                            std::exp(-1.25 * std::pow(wp / omega, 4));
    EXPECT_NEAR(pm.Density(omega), textbook, 1e-13 * textbook + 1e-300) << omega;
    EXPECT_EQ(pm.Density(omega), j1.Density(omega)) << omega;
    EXPECT_NEAR(b.Density(omega), textbook, 1e-13 * textbook + 1e-300) << omega;
  }
  EXPECT_NEAR(ReferenceMoment(pm, 0) / (hs * hs / 16.0), 1.0, kMomentTolerance);
}

TEST(WaveSpectrumMomentsTest, BretschneiderPeriodsAreTheMomentPeriods) {
  const double hs = 3.0;
  for (const double period : {5.0, 8.0, 12.0}) {
    const Spectrum t1 = *Spectrum::Bretschneider(hs, period, SpectrumPeriod::kMean);
    const Spectrum tz = *Spectrum::Bretschneider(hs, period, SpectrumPeriod::kZeroCrossing);
    const Spectrum tp = *Spectrum::Bretschneider(hs, period, SpectrumPeriod::kPeak);
    for (const Spectrum* s : {&t1, &tz, &tp}) {
      EXPECT_NEAR(ReferenceMoment(*s, 0) / (hs * hs / 16.0), 1.0, kMomentTolerance);
    }
    EXPECT_NEAR(2.0 * kPi * ReferenceMoment(t1, 0) / ReferenceMoment(t1, 1) / period, 1.0, 1e-10);
    EXPECT_NEAR(2.0 * kPi * std::sqrt(ReferenceMoment(tz, 0) / ReferenceMoment(tz, 2)) / period,
                1.0, 1e-10);
    EXPECT_NEAR(2.0 * kPi / tp.PeakFrequency() / period, 1.0, 1e-15);
    // Tp = 1.2957 T1 = 1.4077 Tz for this shape.
    EXPECT_NEAR(2.0 * kPi / t1.PeakFrequency() / period, 1.2957, 1e-4);
    EXPECT_NEAR(2.0 * kPi / tz.PeakFrequency() / period, 1.4077, 1e-4);
    // ITTC 1978: S = 173 Hs^2 / T1^5 ... written A / omega^5 exp(-B / omega^4) with A = 173 Hs^2
    // / T1^4, B = 691 / T1^4; the constants are rounded to 3 digits (0.2%).
    for (double omega = 0.3; omega < 3.0; omega += 0.1) {
      const double ittc = 173.0 * hs * hs / std::pow(period, 4) / std::pow(omega, 5) *
                          std::exp(-691.0 / std::pow(period, 4) / std::pow(omega, 4));
      const double rel = std::abs(t1.Density(omega) - ittc) / t1.Density(t1.PeakFrequency());
      EXPECT_LT(rel, 3e-3) << "T1 " << period << " omega " << omega;
    }
  }
}

}  // namespace
}  // namespace seaway::waves
