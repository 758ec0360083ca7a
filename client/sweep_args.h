#pragma once
// The grid of `seaway sweep` (run_args.h for the per-run flags):
//   --speed-kn LIST          knots, e.g. 25,35,50
//   --heading LIST           degrees, 180 = head seas
//   --jonswap-grid hs=LIST,tp=LIST[,gamma=G]   every (hs, tp) pair; a key starts each list
//   --concurrency N          runs in flight at once (default 2, 1..64)
//   --out FILE.csv           the summary (required); rows already in it are kept and skipped
// Cases are ordered speed, heading, hs, tp (outermost first).

#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "client/cli_args.h"
#include "seaway/v1/runs.pb.h"

namespace seaway::client {

struct SweepCase {
  double speed_kn = 0.0;
  double heading_deg = 0.0;
  double hs_m = 0.0;
  double tp_s = 0.0;
};

struct SweepPlan {
  std::vector<SweepCase> cases;
  std::optional<double> gamma;
  int concurrency = 2;
  std::string out;
};

// "25,35,50" -> numbers; InvalidArgument naming the flag and the item (empty, not a number,
// a repeat).
absl::StatusOr<std::vector<double>> ParseValueList(const std::string& flag, const std::string& text);

// InvalidArgument naming the flag: a missing or empty list, an unknown key, a bad number, more
// than 10000 cases.
absl::StatusOr<SweepPlan> ParseSweepPlan(const ParsedArgs& args);

// One case's run request: the common run flags of `args` (duration, dt, seed, modes, points,
// ...; no sea state or heading of their own) with the case's speed, heading and JONSWAP sea.
absl::StatusOr<v1::RunRequest> SweepRunRequest(const std::string& hull_id, const ParsedArgs& args,
                                               const SweepPlan& plan, const SweepCase& c);

// The routing key a proxy hashes on (deploy/nginx): the hull id and the speed, "ID@25kn".
std::string SweepRoutingKey(const std::string& hull_id, double speed_kn);

// The summary's key columns of a case ("25,180,3.5,7.8"), and whether a summary row holds it.
std::string SweepCaseKey(const SweepCase& c);
bool RowIsCase(const std::string& row, const SweepCase& c);

}  // namespace seaway::client
