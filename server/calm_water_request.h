#pragma once
// Validation of a wire CalmWaterRequest (calm_water.proto) with defaults filled in, and the key
// of one speed's result: the text naming everything the attitude depends on (full hull id, U,
// dt, K, g, rho bit for bit, the calm-water code version) and its SHA-256, the result id.
// Errors are INVALID_ARGUMENT naming the wire field ("speeds_m_s[2]"), the value and the range.

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "seaway/v1/calm_water.pb.h"

namespace seaway::server {

inline constexpr int kMaxCalmWaterSpeeds = 100;
inline constexpr int kDefaultCalmWaterIterations = 20;  // motion::CalmWaterOptions
inline constexpr int kMaxCalmWaterIterations = 100;

struct CalmWaterSpec {
  std::string hull_id;             // as given: full id or prefix
  std::vector<double> speeds_m_s;  // each in [0, 100], -0 normalised to +0
  double time_step_s = 0.0;        // (0, 100]
  int memory_steps = 0;            // [1, 100000]
  int max_iterations = 0;          // [1, 100]
};

absl::StatusOr<CalmWaterSpec> ValidateCalmWaterRequest(const v1::CalmWaterRequest& request);

// "seaway.calm_water code=<v> hull=<id> U=<%.17g> dt=... K=... g=... rho=...".
std::string CalmWaterKeyText(const std::string& full_hull_id, double speed_m_s,
                             double time_step_s, int memory_steps, double gravity_m_s2,
                             double density_kg_m3, int code_version);

}  // namespace seaway::server
