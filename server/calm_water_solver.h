#pragma once
// The calm-water physics behind an interface, so that the service's logic (validation, caching,
// streaming, storage) is tested without it: CoreCalmWaterSolver calls
// motion::SolveCalmWaterAttitude; tests inject fakes.

#include "absl/status/statusor.h"
#include "core/mesh/hydrostatics.h"
#include "core/motion/calm_water.h"
#include "server/stored_hull.h"

namespace seaway::server {

class CalmWaterSolver {
 public:
  virtual ~CalmWaterSolver() = default;
  // `mass`: the hull's mass properties as runs use them (StoredHydrostatics). `progress` is
  // called on the calling thread once per iteration at speed U. FAILED_PRECONDITION when the
  // iteration does not converge; INVALID_ARGUMENT for bad options.
  virtual absl::StatusOr<motion::CalmWaterResult> Solve(
      const StoredHull& hull, const mesh::MassProperties& mass, double speed_m_s,
      const motion::CalmWaterOptions& options, const motion::CalmWaterProgress& progress) = 0;
};

class CoreCalmWaterSolver final : public CalmWaterSolver {
 public:
  absl::StatusOr<motion::CalmWaterResult> Solve(
      const StoredHull& hull, const mesh::MassProperties& mass, double speed_m_s,
      const motion::CalmWaterOptions& options,
      const motion::CalmWaterProgress& progress) override {
    return motion::SolveCalmWaterAttitude(hull.surface, mass, speed_m_s, options, progress);
  }
};

}  // namespace seaway::server
