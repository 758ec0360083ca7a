#pragma once
// The CSV file of a run (`seaway run --out`, `seaway runs export`): '#' lines giving the run id,
// hull, speed, heading, sea state (seed and components for spectra), dt, steps, duration, free
// modes, route, Froude-Krylov model, points, frame and units, then the header line
// `time_s,<channel>,...` and one row per time step t = n dt, n = 0 .. steps, 10 significant
// digits, SI units (those of the '# units' line).

#include <string>

#include "seaway/v1/runs.pb.h"

namespace seaway::client {

// `record.values` holds (steps + 1) x channels values, row-major; rows beyond the values given
// are not written.
std::string RunCsv(const v1::RunRecord& record);

}  // namespace seaway::client
