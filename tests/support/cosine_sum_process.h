#pragma once
// Test signals for the statistics of core/analysis: sums of cosines with seeded random phases,
//   x(t_i) = sum_m a_m cos(omega_m t_i + phi_m),  t_i = i dt,
// the standard model of a Gaussian random process with a given one-sided spectrum S(omega):
// a_m = sqrt(2 S(omega_m) d_omega). Random numbers come from std::mt19937_64 with our own [0, 1)
// mapping (the top 53 bits), so a seed gives the same record with every standard library.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <random>
#include <vector>

namespace seaway::test_support {

inline constexpr double kPi = 3.14159265358979323846;

// Uniform on [0, 1): the top 53 bits of one 64-bit draw, times 2^-53.
inline double UniformUnit(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0);
}

struct CosineComponents {
  std::vector<double> amplitude;  // a_m, unit of x
  std::vector<double> omega;      // omega_m, rad/s
  std::vector<double> phase;      // phi_m, rad
  // The variance of the process, sum a_m^2 / 2 (unit of x)^2.
  double Variance() const {
    double v = 0.0;
    for (double a : amplitude) v += 0.5 * a * a;
    return v;
  }
};

// M components over [omega_lo, omega_hi] rad/s: bin m of width d_omega = (hi - lo) / M holds one
// component at a uniformly jittered frequency (so the record has no repeat period),
// a_m = sqrt(2 S(omega_m) d_omega), phase uniform in [0, 2 pi).
inline CosineComponents SampleSpectrum(const std::function<double(double)>& spectrum,
                                       double omega_lo, double omega_hi, int components,
                                       std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  CosineComponents c;
  const double d_omega = (omega_hi - omega_lo) / components;
  for (int m = 0; m < components; ++m) {
    const double w = omega_lo + (m + UniformUnit(rng)) * d_omega;
    c.omega.push_back(w);
    c.amplitude.push_back(std::sqrt(2.0 * spectrum(w) * d_omega));
    c.phase.push_back(2.0 * kPi * UniformUnit(rng));
  }
  return c;
}

// The sampled record x(t_i), i = 0..n-1. Each component advances by a rotation (re-started
// from exact cos/sin every 1024 samples, so the recurrence's rounding stays below 1e-13).
inline Eigen::VectorXd Synthesize(const CosineComponents& c, double dt, int n) {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  constexpr int kRestart = 1024;
  for (std::size_t m = 0; m < c.omega.size(); ++m) {
    const double cs = std::cos(c.omega[m] * dt), sn = std::sin(c.omega[m] * dt);
    for (int start = 0; start < n; start += kRestart) {
      const double theta = c.omega[m] * start * dt + c.phase[m];
      double re = std::cos(theta), im = std::sin(theta);
      const int end = std::min(n, start + kRestart);
      for (int i = start; i < end; ++i) {
        x(i) += c.amplitude[m] * re;
        const double next_re = re * cs - im * sn;
        im = re * sn + im * cs;
        re = next_re;
      }
    }
  }
  return x;
}

}  // namespace seaway::test_support
