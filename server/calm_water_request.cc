#include "server/calm_water_request.h"

#include <cmath>

#include "absl/strings/str_format.h"
#include "server/table_settings.h"

namespace seaway::server {

absl::StatusOr<CalmWaterSpec> ValidateCalmWaterRequest(const v1::CalmWaterRequest& request) {
  CalmWaterSpec spec;
  if (request.hull_id().empty()) {
    return absl::InvalidArgumentError(
        "hull_id: empty; give the hull's full id or a unique prefix of at least 8 hex characters");
  }
  spec.hull_id = request.hull_id();
  const int n = request.speeds_m_s_size();
  if (n < 1 || n > kMaxCalmWaterSpeeds) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "speeds_m_s: %d speeds given; allowed 1..%d", n, kMaxCalmWaterSpeeds));
  }
  for (int i = 0; i < n; ++i) {
    const double u = request.speeds_m_s(i);
    if (!(std::isfinite(u) && u >= 0.0 && u <= kMaxSpeed_m_s)) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "speeds_m_s[%d] = %g m/s is outside [0, %g] m/s", i, u, kMaxSpeed_m_s));
    }
    spec.speeds_m_s.push_back(u == 0.0 ? 0.0 : u);
  }
  spec.time_step_s = request.has_time_step_s() ? request.time_step_s() : kDefaultTimeStep_s;
  if (!(std::isfinite(spec.time_step_s) && spec.time_step_s > 0.0 &&
        spec.time_step_s <= kMaxTimeStep_s)) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "time_step_s = %g s is outside (0, %g] s", spec.time_step_s, kMaxTimeStep_s));
  }
  spec.memory_steps = request.has_memory_steps() ? request.memory_steps() : kDefaultMemorySteps;
  if (spec.memory_steps < 1 || spec.memory_steps > kMaxMemorySteps) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "memory_steps = %d is outside [1, %d]", spec.memory_steps, kMaxMemorySteps));
  }
  spec.max_iterations =
      request.has_max_iterations() ? request.max_iterations() : kDefaultCalmWaterIterations;
  if (spec.max_iterations < 1 || spec.max_iterations > kMaxCalmWaterIterations) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "max_iterations = %d is outside [1, %d]", spec.max_iterations, kMaxCalmWaterIterations));
  }
  return spec;
}

std::string CalmWaterKeyText(const std::string& full_hull_id, double speed_m_s,
                             double time_step_s, int memory_steps, double gravity_m_s2,
                             double density_kg_m3, int code_version) {
  return absl::StrFormat(
      "seaway.calm_water code=%d hull=%s U=%.17g dt=%.17g K=%d g=%.17g rho=%.17g", code_version,
      full_hull_id, speed_m_s, time_step_s, memory_steps, gravity_m_s2, density_kg_m3);
}

}  // namespace seaway::server
