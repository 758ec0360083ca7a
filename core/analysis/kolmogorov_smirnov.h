#pragma once
// One-sample Kolmogorov-Smirnov test of peak amplitudes against the Rayleigh law of a given
// standard deviation (exceedance.h): does a run's peak list look like that of a linear
// (Gaussian, narrow-band) response?
//
//   F(a) = 1 - exp(-a^2 / (2 sigma^2)),
//   D = max_i max(F(a_(i)) - (i - 1) / n, i / n - F(a_(i))),  a_(1) <= ... <= a_(n),
//   p = Q_KS((sqrt(n) + 0.12 + 0.11 / sqrt(n)) D)     (Stephens' approximation, Numerical
//       Recipes 14.3), Q_KS(lambda) = 2 sum_{k>=1} (-1)^{k-1} exp(-2 k^2 lambda^2).
// The p-value assumes independent amplitudes and a sigma not fitted to them. Peaks of one record
// are correlated over the envelope's correlation time (about 2 pi / bandwidth), which widens the
// spread of D; and sigma is normally the record's own standard deviation (estimated from the
// samples, not from the peaks, so the Lilliefors correction is small for long records). Read p
// as a screening number, not an exact significance.

#include <vector>

#include "absl/status/statusor.h"

namespace seaway::analysis {

struct KolmogorovSmirnovResult {
  int n = 0;             // amplitudes tested
  double statistic = 0;  // D, in [0, 1]
  double p_value = 1;    // probability of a D at least this large under the Rayleigh law
};

// InvalidArgumentError when amplitudes is empty, sigma is not finite and > 0, or an amplitude is
// not finite and >= 0 (named by index).
absl::StatusOr<KolmogorovSmirnovResult> KolmogorovSmirnovRayleigh(
    const std::vector<double>& amplitudes, double sigma);

// Q_KS of the effective lambda above, for n >= 1 samples and statistic d in [0, 1].
double KolmogorovSmirnovPValue(double d, int n);

}  // namespace seaway::analysis
