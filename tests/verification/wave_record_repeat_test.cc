// The discretised sea does not repeat early (core/waves/discretisation.h). The autocorrelation
// of a record of the components, averaged over time (equal to its average over the random
// phases), rho(tau) = sum_m a_m^2 cos(omega_m tau) / sum_m a_m^2, has the envelope
//   env(tau) = |sum_m a_m^2 exp(i omega_m tau)| / sum_m a_m^2   (>= |rho|),
// which for an equally spaced grid of frequencies returns to exactly 1 at tau = 2 pi / d omega:
// the record repeats (up to a constant phase). Here env is checked at lags from tau_0 (after
// which the target's envelope |int S exp(i omega tau) d omega| / m0 stays below 0.05) to the
// record length, 1800 s.
//
// Bound: with a random frequency in every bin, beyond the coherence time 2 pi / d omega the sum
// has independent uniform phases: env is Rayleigh distributed with mean square 1 / N_eff,
// N_eff = (sum a^2)^2 / sum a^4, P(env > r) = exp(-N_eff r^2). [tau_0, 1800 s] holds about
// (1800 s) B / pi ~ 300 independent lags (B ~ 0.5 rad/s, the spectrum's width), so
// env < 0.05 + 4 / sqrt(N_eff) fails with probability ~300 e^-16 = 3e-5 per record. The test
// computes N_eff and the bound and prints the largest env.

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "core/waves/discretisation.h"
#include "core/waves/spectrum.h"

namespace seaway::waves {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRecord = 1800.0;     // s
constexpr double kLagStep = 0.25;      // s; the envelope varies on ~2 pi / B = 12 s
constexpr double kTargetLevel = 0.05;  // the target's envelope stays below this after tau_0
constexpr double kRayleighSigmas = 4.0;

struct Lines {
  std::vector<double> omega, energy;
};

double Envelope(const Lines& l, double tau) {
  std::complex<double> sum = 0.0;
  double total = 0.0;
  for (std::size_t m = 0; m < l.omega.size(); ++m) {
    sum += l.energy[m] * std::polar(1.0, l.omega[m] * tau);
    total += l.energy[m];
  }
  return std::abs(sum) / total;
}

// The target's envelope by the midpoint rule on 0.0005 rad/s cells over [0.3, 8] rad/s (the
// rule's own repeat, 2 pi / 0.0005 = 12566 s, is far beyond the record); used to find tau_0.
double TargetEnvelope(const Spectrum& s, double tau) {
  constexpr double kCell = 0.0005;
  std::complex<double> sum = 0.0;
  for (double omega = 0.3 + 0.5 * kCell; omega < 8.0; omega += kCell) {
    sum += s.Density(omega) * kCell * std::polar(1.0, omega * tau);
  }
  return std::abs(sum) / s.Variance();
}

TEST(WaveRecordRepeatTest, AutocorrelationStaysBelowTheRandomBoundUpToTheRecordLength) {
  const Spectrum s = *Spectrum::Jonswap(3.5, 7.8, 3.3);
  double tau_0 = 0.0;  // one step past the last lag (1 s grid) with envelope >= kTargetLevel
  for (double tau = 0.0; tau <= kRecord; tau += 1.0) {
    if (TargetEnvelope(s, tau) >= kTargetLevel) tau_0 = tau + 1.0;
  }
  std::printf("tau_0 = %.0f s (target envelope < %.2f beyond)\n", tau_0, kTargetLevel);
  EXPECT_LT(tau_0, 200.0);

  for (const FrequencyBins bins : {FrequencyBins::kEqualWidth, FrequencyBins::kEqualEnergy}) {
    for (const int n : {200, 1000}) {
      for (const std::uint64_t seed : {1u, 2u, 3u}) {
        DiscretisationOptions o;
        o.components = n;
        o.bins = bins;
        o.seed = seed;
        const DiscreteSea sea = *DiscretiseSpectrum(s, 180.0, o);
        Lines lines;
        double e1 = 0.0, e2 = 0.0;
        for (const WaveComponent& c : sea.components) {
          const double e = c.amplitude_m * c.amplitude_m;
          lines.omega.push_back(c.omega_rad_s);
          lines.energy.push_back(e);
          e1 += e;
          e2 += e * e;
        }
        const double n_eff = e1 * e1 / e2;
        const double bound = kTargetLevel + kRayleighSigmas / std::sqrt(n_eff);
        double worst = 0.0, worst_tau = 0.0;
        for (double tau = tau_0; tau <= kRecord; tau += kLagStep) {
          const double env = Envelope(lines, tau);
          if (env > worst) {
            worst = env;
            worst_tau = tau;
          }
        }
        std::printf(
            "%s N %4d seed %llu: N_eff %6.1f, max envelope on [%.0f, %.0f] s = %.3f at "
            "%4.0f s (bound %.3f)\n",
            bins == FrequencyBins::kEqualWidth ? "equal-width " : "equal-energy", n,
            static_cast<unsigned long long>(seed), n_eff, tau_0, kRecord, worst, worst_tau, bound);
        EXPECT_LT(worst, bound);
      }
    }
  }
}

// Sensitivity of the check: the same bins with the frequencies at the bin centres.
TEST(WaveRecordRepeatTest, AnEquallySpacedGridRepeatsAndWouldFailTheBound) {
  const Spectrum s = *Spectrum::Jonswap(3.5, 7.8, 3.3);
  const DiscreteSea sea = *DiscretiseSpectrum(s, 180.0, DiscretisationOptions{});
  const int n = sea.components_per_direction;
  const double width = (sea.omega_max_rad_s - sea.omega_min_rad_s) / n;
  Lines grid;
  for (int i = 0; i < n; ++i) {
    grid.omega.push_back(sea.omega_min_rad_s + (i + 0.5) * width);
    grid.energy.push_back(std::pow(sea.components[static_cast<std::size_t>(i)].amplitude_m, 2));
  }
  const double repeat = 2.0 * kPi / width;
  std::printf("equally spaced grid: envelope %.6f at 2 pi / d omega = %.0f s\n",
              Envelope(grid, repeat), repeat);
  EXPECT_LT(repeat, kRecord);
  EXPECT_NEAR(Envelope(grid, repeat), 1.0, 1e-9);
}

}  // namespace
}  // namespace seaway::waves
