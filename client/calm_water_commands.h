#pragma once
// `seaway calm-water HULL --speed-kn V[,V...] [--dt S] [--memory-steps K] [--json]` over the run
// service's CalmWater call: one progress line per iteration (stderr with --json), then a table
// of speed (kn), Froude number, trim (deg, bow down), rise of the centre of gravity (m, up),
// iterations and whether each result was computed or served from the store. No deadline unless
// --timeout is given.

#include "absl/status/status.h"
#include "client/cli_args.h"
#include "client/hull_commands.h"

namespace seaway::client {

// args.positional starts after "calm-water".
absl::Status RunCalmWaterCommand(const CommandContext& context, const ParsedArgs& args);

}  // namespace seaway::client
