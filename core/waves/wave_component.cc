#include "core/waves/wave_component.h"

#include <cmath>

#include "absl/strings/str_format.h"

namespace seaway::waves {
namespace {

constexpr double kTwoPi = 6.28318530717958647692;
constexpr double kMaxOmegaRadS = 1e3;

}  // namespace

absl::Status ValidateWaveComponent(const WaveComponent& c, const char* what) {
  if (!(c.amplitude_m >= 0.0 && c.amplitude_m <= kMaxAmplitudeM)) {
    return absl::InvalidArgumentError(absl::StrFormat("%s: amplitude_m = %g must be in [0, %g] m",
                                                      what, c.amplitude_m, kMaxAmplitudeM));
  }
  const double omega_min = kTwoPi / kMaxPeriodS;
  if (!(c.omega_rad_s >= omega_min && c.omega_rad_s <= kMaxOmegaRadS)) {
    return absl::InvalidArgumentError(
        absl::StrFormat("%s: omega_rad_s = %g must be in [%g, %g] rad/s (period <= %g s)", what,
                        c.omega_rad_s, omega_min, kMaxOmegaRadS, kMaxPeriodS));
  }
  if (!(std::abs(c.heading_deg) <= kMaxAbsHeadingDeg)) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "%s: heading_deg = %g must be finite in [-360, 360] deg", what, c.heading_deg));
  }
  if (!std::isfinite(c.phase_rad)) {
    return absl::InvalidArgumentError(
        absl::StrFormat("%s: phase_rad = %g must be finite", what, c.phase_rad));
  }
  return absl::OkStatus();
}

absl::StatusOr<WaveComponent> RegularWaveFromPeriod(double amplitude_m, double period_s,
                                                    double heading_deg, double phase_rad) {
  const double period_min = kTwoPi / kMaxOmegaRadS;
  if (!(period_s >= period_min && period_s <= kMaxPeriodS)) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "regular wave: period_s = %g must be in [%g, %g] s", period_s, period_min, kMaxPeriodS));
  }
  return RegularWaveFromOmega(amplitude_m, kTwoPi / period_s, heading_deg, phase_rad);
}

absl::StatusOr<WaveComponent> RegularWaveFromOmega(double amplitude_m, double omega_rad_s,
                                                   double heading_deg, double phase_rad) {
  const WaveComponent c{amplitude_m, omega_rad_s, heading_deg, phase_rad};
  if (absl::Status s = ValidateWaveComponent(c, "regular wave"); !s.ok()) return s;
  return c;
}

}  // namespace seaway::waves
