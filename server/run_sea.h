#pragma once
// The sea of a run as regular wave components (core/waves): a regular wave is one component of
// amplitude a and period T; a JONSWAP or tabulated spectrum is discretised into N components
// (equal-width bins, a random frequency inside each, seeded phases: waves/discretisation.h), all
// at the run's heading (long-crested). The same spec gives the same components on every machine.
//
// The time step resolves encounter frequencies below pi / dt only (core/motion/seakeeping_run.cc
// refuses any component at or beyond it). The server keeps a margin: every component must meet
// the ship at |omega_e| < kEncounterLimitFraction pi / dt, with
//   omega_e(omega) = omega - omega^2 U cos(beta) / g.
// A spectrum's discretised range [omega_min, omega_max] (automatic: waves/discretisation.h) is
// cut at MaxResolvedWaveFrequency when that is lower; the N components then span the cut range
// and the variance they represent (RunSea::discrete_variance_m2) falls below the spectrum's m0
// (target_variance_m2) by the energy above the cut. A regular wave beyond the limit, or a cut
// below the spectrum's lowest frequency, is INVALID_ARGUMENT, before anything is computed.

#include <vector>

#include "absl/status/statusor.h"
#include "core/waves/wave_component.h"
#include "seaway/v1/runs.pb.h"
#include "server/run_request.h"

namespace seaway::server {

// Components must meet the ship below this fraction of the Nyquist frequency pi / dt.
inline constexpr double kEncounterLimitFraction = 0.9;

// The largest wave frequency omega (rad/s) such that every omega' in (0, omega) has
// |omega_e(omega')| < limit (limit > 0, rad/s; U >= 0, g > 0). Infinity when there is none.
// - U cos(beta) <= 0 (head to beam seas): |omega_e| = omega + c omega^2 (c = -U cos(beta) / g)
//   increases with omega: the root of c omega^2 + omega = limit.
// - U cos(beta) > 0 (following to quartering seas, c = U cos(beta) / g): omega_e rises to its
//   maximum 1 / (4 c) at omega = 1 / (2 c), falls through 0 at omega = 1 / c and then
//   |omega_e| = c omega^2 - omega grows without bound. If 1 / (4 c) < limit the hump is harmless
//   and the answer is the root of c omega^2 - omega = limit beyond 1 / c. Otherwise the hump
//   crosses the limit: the answer is its first crossing, the smaller root of
//   c omega^2 - omega + limit = 0. This is conservative: the band of admissible frequencies
//   between the hump's far side and the final root is dropped too (it lies above 1 / (2 c),
//   i.e. only matters for U cos(beta) below g dt / (3.6 pi), 0.04 m/s at dt = 0.05 s, where it
//   is beyond 100 rad/s).
double MaxResolvedWaveFrequency(double speed_m_s, double heading_deg, double gravity_m_s2,
                                double limit_rad_s);

struct RunSea {
  std::vector<waves::WaveComponent> components;
  v1::SeaDiscretisation summary;  // range, variances, encounter limit, whether it was cut
};

// `gravity_m_s2`: the hull's g. INVALID_ARGUMENT naming the field for a component beyond the
// encounter limit that cannot be cut away (a regular wave; a spectrum with no energy below
// the cut), and the core's errors for a spec that slipped past ValidateRunRequest.
absl::StatusOr<RunSea> RunWaveComponents(const RunSpec& spec, double gravity_m_s2);

}  // namespace seaway::server
