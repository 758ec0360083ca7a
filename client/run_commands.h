#pragma once
// The `seaway run` and `seaway runs list|show|export` commands over the run service. `run`
// streams: a progress bar (tables, then the run; on a terminal, plain lines otherwise; on stderr
// with --json) and then the statistics table; it has no deadline unless --timeout is given, and
// interrupting it (Ctrl-C) cancels the run on the server, which stores nothing.

#include "absl/status/status.h"
#include "client/cli_args.h"
#include "client/hull_commands.h"

namespace seaway::client {

// args.positional starts after the command word ("run" / "runs").
absl::Status RunRunCommand(const CommandContext& context, const ParsedArgs& args);
absl::Status RunRunsCommand(const CommandContext& context, const ParsedArgs& args);

}  // namespace seaway::client
