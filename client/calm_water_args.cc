#include "client/calm_water_args.h"

#include "absl/strings/str_format.h"
#include "absl/strings/str_split.h"
#include "client/table_args.h"

namespace seaway::client {

absl::StatusOr<v1::CalmWaterRequest> ParseCalmWaterRequest(const std::string& hull_id,
                                                           const ParsedArgs& args) {
  v1::CalmWaterRequest request;
  request.set_hull_id(hull_id);
  const std::optional<std::string> speeds = args.Value("--speed-kn");
  if (!speeds || speeds->empty()) {
    return absl::InvalidArgumentError("--speed-kn V[,V...] is required (knots)");
  }
  for (const absl::string_view part : absl::StrSplit(*speeds, ',')) {
    absl::StatusOr<double> knots = ParseNumber("--speed-kn", std::string(part));
    if (!knots.ok()) return knots.status();
    request.add_speeds_m_s(*knots * kMetresPerSecondPerKnot);
  }
  if (auto dt = args.Value("--dt")) {
    absl::StatusOr<double> v = ParseNumber("--dt", *dt);
    if (!v.ok()) return v.status();
    request.set_time_step_s(*v);
  }
  if (auto k = args.Value("--memory-steps")) {
    absl::StatusOr<int> v = ParseInteger("--memory-steps", *k);
    if (!v.ok()) return v.status();
    request.set_memory_steps(*v);
  }
  if (auto n = args.Value("--max-iterations")) {
    absl::StatusOr<int> v = ParseInteger("--max-iterations", *n);
    if (!v.ok()) return v.status();
    request.set_max_iterations(*v);
  }
  return request;
}

}  // namespace seaway::client
