#pragma once
// `seaway calm-water HULL --speed-kn V[,V...] [--dt S] [--memory-steps K]` into a wire
// CalmWaterRequest (speeds converted from knots to m/s; the server checks the ranges).

#include <string>

#include "absl/status/statusor.h"
#include "client/cli_args.h"
#include "seaway/v1/calm_water.pb.h"

namespace seaway::client {

absl::StatusOr<v1::CalmWaterRequest> ParseCalmWaterRequest(const std::string& hull_id,
                                                           const ParsedArgs& args);

}  // namespace seaway::client
