#pragma once
// The sea of a run as regular wave components (core/waves): a regular wave is one component of
// amplitude a and period T; a JONSWAP or tabulated spectrum is discretised into N components
// (equal-width bins, a random frequency inside each, seeded phases: waves/discretisation.h), all
// at the run's heading (long-crested). The same spec gives the same components on every machine.

#include <vector>

#include "absl/status/statusor.h"
#include "core/waves/wave_component.h"
#include "server/run_request.h"

namespace seaway::server {

// Errors of the core (INVALID_ARGUMENT naming the field) for a spec that slipped past
// ValidateRunRequest.
absl::StatusOr<std::vector<waves::WaveComponent>> RunWaveComponents(const RunSpec& spec);

}  // namespace seaway::server
