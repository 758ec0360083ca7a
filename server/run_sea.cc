#include "server/run_sea.h"

#include <utility>

#include "core/waves/discretisation.h"
#include "core/waves/spectrum.h"

namespace seaway::server {

absl::StatusOr<std::vector<waves::WaveComponent>> RunWaveComponents(const RunSpec& spec) {
  const SeaSpec& sea = spec.sea;
  if (sea.kind == SeaKind::kRegular) {
    absl::StatusOr<waves::WaveComponent> wave =
        waves::RegularWaveFromPeriod(sea.amplitude_m, sea.period_s, spec.heading_deg);
    if (!wave.ok()) return wave.status();
    return std::vector<waves::WaveComponent>{*wave};
  }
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
  return std::move(discrete->components);
}

}  // namespace seaway::server
