#pragma once
// One regular (Airy, deep-water) wave component and the regular wave of a run.
//
// Convention (docs/conventions.md): heading beta, 180 deg = head seas (waves meet the bow),
// 0 deg = following seas, 90 deg = waves travelling towards +y (from starboard). The component's
// elevation in the earth frame is
//   zeta(x0, y0, t) = a cos(k (x0 cos beta + y0 sin beta) - omega t + eps),  k = omega^2 / g.
// A regular wave is a field of one component (wave_field.h).

#include "absl/status/status.h"
#include "absl/status/statusor.h"

namespace seaway::waves {

// Allowed ranges, shared by every input that names these quantities.
inline constexpr double kMaxAmplitudeM = 50.0;      // a in [0, 50] m
inline constexpr double kMaxPeriodS = 1000.0;       // T in (0, 1000] s
inline constexpr double kMaxAbsHeadingDeg = 360.0;  // beta in [-360, 360] deg

struct WaveComponent {
  double amplitude_m = 0.0;    // a >= 0, m
  double omega_rad_s = 0.0;    // wave (not encounter) frequency omega > 0, rad/s
  double heading_deg = 180.0;  // beta, deg
  double phase_rad = 0.0;      // eps, rad
};

// InvalidArgumentError naming `what` (e.g. "component 3") and the field when a value is NaN or
// outside its range: amplitude in [0, kMaxAmplitudeM], omega in [2 pi / kMaxPeriodS, 1e3] rad/s,
// heading in [-360, 360] deg, phase finite.
absl::Status ValidateWaveComponent(const WaveComponent& component, const char* what);

// A regular wave of amplitude a (m), period T (s) or frequency omega (rad/s), heading (deg) and
// phase eps (rad). InvalidArgumentError as ValidateWaveComponent, the period as "period_s".
absl::StatusOr<WaveComponent> RegularWaveFromPeriod(double amplitude_m, double period_s,
                                                    double heading_deg, double phase_rad = 0.0);
absl::StatusOr<WaveComponent> RegularWaveFromOmega(double amplitude_m, double omega_rad_s,
                                                   double heading_deg, double phase_rad = 0.0);

}  // namespace seaway::waves
