#pragma once
// `seaway sweep`: a grid of runs (sweep_args.h) with bounded concurrency, over one server or a
// proxy that routes on the "seaway-route" metadata (deploy/nginx: hull and speed), writing one
// summary CSV.
//
//   seaway sweep HULL_ID [run flags] --speed-kn LIST --heading LIST --jonswap-grid ... --out F
//   seaway sweep NAME (--builtin SPEC | --mesh FILE) [hull add flags] [run flags] ...
// With a hull definition the hull is registered (idempotent) on every route before its first
// run, so each replica behind a proxy holds it; with an id it must exist where the runs go.
//
// Each finished case is appended to FILE at once (so an interrupted sweep keeps its rows) and
// the file is rewritten in grid order at the end; a new sweep with the same FILE skips the cases
// already in it (FILE records the settings every case shares, "# sweep settings: ...", and a
// sweep with other settings refuses it), and cases whose runs the server stored are answered
// from its store. A call refused because the server is busy (UNAVAILABLE, or RESOURCE_EXHAUSTED
// with a "retry after N s") is retried after that time (else 2 s; at most 30 attempts); a
// request over a server limit is not. The command fails, after finishing the others, when a case
// failed; the message lists them.

#include "absl/status/status.h"
#include "client/cli_args.h"
#include "client/hull_commands.h"

namespace seaway::client {

absl::Status RunSweepCommand(const CommandContext& context, const ParsedArgs& args);

}  // namespace seaway::client
