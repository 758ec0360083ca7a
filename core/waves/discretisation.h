#pragma once
// Discretisation of a wave spectrum (and optional cos^2s spreading) into regular components
// with seeded random phases:
//   zeta(x0, y0, t) = sum_j sum_i a_ij cos(k_i (x0 cos beta_j + y0 sin beta_j) - omega_i t +
//   eps_ij).
//
// Frequency bins over [omega_min, omega_max] (automatic: the frequencies with tail_fraction / 2
// of m0 below and above them):
// - kEqualWidth: N bins of width d omega = (omega_max - omega_min) / N;
// - kEqualEnergy: N bins of equal energy int_bin S d omega (edges from the tabulated cumulative
//   energy, refined by bisection to 1e-13 relative).
// In each bin the component's frequency is drawn uniformly at random inside the bin and its
// amplitude is a = sqrt(2 W_j int_bin S d omega) ("sqrt(2 S d omega)" with the bin's exact
// energy, so sum a^2 / 2 = int_{omega_min}^{omega_max} S d omega exactly, whatever the draw);
// W_j is the weight of direction bin j (spreading.h; W = 1 long-crested). Every direction bin has
// its own N draws, so a short-crested sea has N K components.
//
// Repeat period: equally spaced frequencies make a record whose envelope repeats exactly after
// 2 pi / d omega (about 300 s for 200 components over 4 rad/s; the autocorrelation's envelope
// returns to 1 there). With a random frequency inside every bin the frequencies are
// incommensurate and the record has no period. Its autocorrelation
//   R(tau) / R(0) = sum a^2 cos(omega tau) / sum a^2
// follows the target spectrum's for tau well below 2 pi / d omega and beyond that is a sum of
// cosines with independent uniform phases 2 pi u d omega tau: noise of standard deviation about
// 1 / sqrt(2 N_eff), N_eff = (sum a^2)^2 / sum a^4, instead of the return to 1 of an equally
// spaced grid (tests/verification/wave_record_repeat_test.cc bounds it up to the record length).
// Equal-energy bins give N_eff = N; equal-width bins give fewer (the paper's JONSWAP, Hs 3.5 m,
// Tp 7.8 s, gamma 3.3: N_eff = 28 of N = 200, largest autocorrelation envelope on 40..1800 s
// about 0.4, against 0.15 for 200 equal-energy bins), but resolve the tails evenly. Equal width
// is the default; choose equal energy (or more components) for long-record statistics.
//
// Random numbers (uniform_stream.h, seed `seed`) are drawn in this order, which is part of the
// contract: for direction bin j = 0..K-1, for frequency bin i = 0..N-1 (increasing omega): first
// u_f, the position in the bin (omega = lo_i + u_f (hi_i - lo_i)), then u_p, the phase
// (eps = 2 pi u_p). The same seed therefore gives the same phases bit for bit on every machine;
// frequencies and amplitudes involve a few roundings of libm functions (1e-15 relative).

#include <cstdint>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "core/waves/spectrum.h"
#include "core/waves/wave_component.h"

namespace seaway::waves {

inline constexpr int kMaxFrequencyComponents = 10000;  // N in [1, 10000]
inline constexpr int kMaxWaveComponents = 100000;      // N K, and the components of a field

enum class FrequencyBins { kEqualWidth, kEqualEnergy };

struct DiscretisationOptions {
  // N, components per direction, in [1, kMaxFrequencyComponents].
  int components = 200;
  FrequencyBins bins = FrequencyBins::kEqualWidth;
  // The frequency range, rad/s; 0 = automatic (from tail_fraction). Otherwise finite, in
  // [2 pi / 1000, 1000] rad/s, and omega_min < omega_max when both are given.
  double omega_min_rad_s = 0.0;
  double omega_max_rad_s = 0.0;
  // Energy left out by the automatic range, half below omega_min and half above omega_max, as a
  // fraction of m0, in [1e-9, 0.2]. The default 2e-3 puts omega_max at 5.95 omega_p for
  // Pierson-Moskowitz and keeps 99.8% of m0.
  double tail_fraction = 2e-3;
  std::uint64_t seed = 1;
  // cos^2s spreading exponent: 0 = long-crested (all components at the mean heading); else s in
  // (0, kMaxSpreadingExponent] (spreading.h).
  double spreading_s = 0.0;
  // K direction bins, in [1, kMaxDirections]; must be 1 for a long-crested sea. N K <=
  // kMaxWaveComponents.
  int directions = 1;

  // InvalidArgumentError naming the field, its value and its range.
  absl::Status Validate() const;
};

struct DiscreteSea {
  // N K components, direction bin by direction bin, each in increasing frequency.
  std::vector<WaveComponent> components;
  int components_per_direction = 0;  // N
  int directions = 0;                // K
  double omega_min_rad_s = 0.0;      // the range used
  double omega_max_rad_s = 0.0;
  double max_bin_width_rad_s = 0.0;   // the widest frequency bin; 2 pi / it: coherence time, s
  double target_variance_m2 = 0.0;    // m0 of the spectrum
  double discrete_variance_m2 = 0.0;  // sum a^2 / 2 = energy in [omega_min, omega_max]
};

// InvalidArgumentError: options out of range (Validate), mean_heading_deg NaN or not in
// [-360, 360], or an empty frequency range (omega_min >= omega_max once the automatic ends are
// filled in, or no energy of the spectrum in it).
absl::StatusOr<DiscreteSea> DiscretiseSpectrum(const Spectrum& spectrum, double mean_heading_deg,
                                               const DiscretisationOptions& options);

}  // namespace seaway::waves
