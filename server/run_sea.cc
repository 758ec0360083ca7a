#include "server/run_sea.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "absl/strings/str_format.h"
#include "core/bem/wave_excitation.h"
#include "core/waves/discretisation.h"
#include "core/waves/spectrum.h"

namespace seaway::server {
namespace {

constexpr double kPi = 3.14159265358979323846;
// The automatic cut sits this far (relative) below the exact root, so that rounding in the root
// and in the bin's random frequency never puts a component on the limit itself.
constexpr double kCutMargin = 1e-9;
constexpr double kMinOmega_rad_s = 2.0 * kPi / waves::kMaxPeriodS;  // DiscretisationOptions
constexpr double kMaxOmega_rad_s = 1000.0;

double MaxAbsEncounter(const std::vector<waves::WaveComponent>& components, double u, double g) {
  double m = 0.0;
  for (const waves::WaveComponent& w : components) {
    m = std::max(m, std::abs(bem::EncounterFrequency(w.omega_rad_s, w.heading_deg, u, g)));
  }
  return m;
}

absl::StatusOr<RunSea> RegularSea(const RunSpec& spec, double g, double limit) {
  const SeaSpec& sea = spec.sea;
  absl::StatusOr<waves::WaveComponent> wave =
      waves::RegularWaveFromPeriod(sea.amplitude_m, sea.period_s, spec.heading_deg);
  if (!wave.ok()) return wave.status();
  const double dt = spec.tables.time_step_s;
  const double we = std::abs(
      bem::EncounterFrequency(wave->omega_rad_s, spec.heading_deg, spec.tables.speed_m_s, g));
  if (!(we < limit)) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "sea.regular.period_s: T = %g s (omega = %g rad/s) meets the ship at U = %g m/s, heading "
        "%g deg with |omega_e| = %g rad/s, not below %g pi / dt = %g rad/s of "
        "tables.time_step_s = %g s; use dt below %g s or a longer period",
        sea.period_s, wave->omega_rad_s, spec.tables.speed_m_s, spec.heading_deg, we,
        kEncounterLimitFraction, limit, dt, kEncounterLimitFraction * kPi / we));
  }
  RunSea out;
  out.components = {*wave};
  v1::SeaDiscretisation& s = out.summary;
  s.set_components(1);
  s.set_omega_min_rad_s(wave->omega_rad_s);
  s.set_omega_max_rad_s(wave->omega_rad_s);
  s.set_target_variance_m2(0.5 * sea.amplitude_m * sea.amplitude_m);
  s.set_discrete_variance_m2(s.target_variance_m2());
  s.set_encounter_limit_rad_s(limit);
  s.set_max_encounter_frequency_rad_s(we);
  return out;
}

}  // namespace

double MaxResolvedWaveFrequency(double speed_m_s, double heading_deg, double gravity_m_s2,
                                double limit_rad_s) {
  const double c = speed_m_s * std::cos(heading_deg * kPi / 180.0) / gravity_m_s2;
  const double l = limit_rad_s;
  if (c <= 0.0) return 2.0 * l / (1.0 + std::sqrt(1.0 - 4.0 * c * l));  // -c omega^2 + omega = l
  if (1.0 / (4.0 * c) < l) return (1.0 + std::sqrt(1.0 + 4.0 * c * l)) / (2.0 * c);
  return 2.0 * l / (1.0 + std::sqrt(1.0 - 4.0 * c * l));  // first crossing of the hump
}

absl::StatusOr<RunSea> RunWaveComponents(const RunSpec& spec, double gravity_m_s2) {
  const SeaSpec& sea = spec.sea;
  const double dt = spec.tables.time_step_s;
  const double u = spec.tables.speed_m_s;
  const double limit = kEncounterLimitFraction * kPi / dt;
  if (sea.kind == SeaKind::kRegular) return RegularSea(spec, gravity_m_s2, limit);

  absl::StatusOr<waves::Spectrum> spectrum =
      sea.kind == SeaKind::kJonswap
          ? waves::Spectrum::Jonswap(sea.hs_m, sea.tp_s, sea.gamma)
          : waves::Spectrum::FromTable(sea.table_omega_rad_s, sea.table_density, "sea.table");
  if (!spectrum.ok()) return spectrum.status();
  waves::DiscretisationOptions options;
  options.components = sea.components;
  options.seed = sea.seed;
  absl::StatusOr<waves::DiscreteSea> discrete =
      waves::DiscretiseSpectrum(*spectrum, spec.heading_deg, options);
  if (!discrete.ok()) return discrete.status();

  const double omega_cut =
      MaxResolvedWaveFrequency(u, spec.heading_deg, gravity_m_s2, limit) * (1.0 - kCutMargin);
  const bool cut = discrete->omega_max_rad_s > omega_cut;
  if (cut) {
    const double lo = std::max(discrete->omega_min_rad_s, kMinOmega_rad_s);
    if (!(omega_cut > lo)) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "tables.time_step_s: dt = %g s resolves encounter frequencies below %g pi / dt = %g "
          "rad/s; at U = %g m/s, heading %g deg only waves below omega = %g rad/s meet the ship "
          "there, but the spectrum's range starts at %g rad/s; use a smaller dt",
          dt, kEncounterLimitFraction, limit, u, spec.heading_deg, omega_cut, lo));
    }
    options.omega_min_rad_s = lo;
    options.omega_max_rad_s = std::min(omega_cut, kMaxOmega_rad_s);
    discrete = waves::DiscretiseSpectrum(*spectrum, spec.heading_deg, options);
    if (!discrete.ok()) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "tables.time_step_s: dt = %g s at U = %g m/s, heading %g deg cuts the spectrum at omega "
          "= %g rad/s (|omega_e| below %g pi / dt = %g rad/s): %s; use a smaller dt",
          dt, u, spec.heading_deg, omega_cut, kEncounterLimitFraction, limit,
          discrete.status().message()));
    }
  }
  RunSea out;
  out.components = std::move(discrete->components);
  const double max_we = MaxAbsEncounter(out.components, u, gravity_m_s2);
  if (!(max_we < limit)) {  // cannot happen after the cut; the core would refuse it anyway
    return absl::InternalError(absl::StrFormat(
        "the sea's cut at omega = %g rad/s left a component at |omega_e| = %g rad/s >= %g rad/s",
        omega_cut, max_we, limit));
  }
  v1::SeaDiscretisation& s = out.summary;
  s.set_components(static_cast<int>(out.components.size()));
  s.set_omega_min_rad_s(discrete->omega_min_rad_s);
  s.set_omega_max_rad_s(discrete->omega_max_rad_s);
  s.set_target_variance_m2(discrete->target_variance_m2);
  s.set_discrete_variance_m2(discrete->discrete_variance_m2);
  s.set_encounter_limit_rad_s(limit);
  s.set_max_encounter_frequency_rad_s(max_we);
  s.set_cut_by_encounter_limit(cut);
  return out;
}

}  // namespace seaway::server
