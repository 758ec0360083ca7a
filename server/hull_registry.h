#pragma once
// The hull service's logic, independent of gRPC plumbing: builds a hull from a request
// (built-in spec or uploaded mesh), checks it, computes its hydrostatics, stores it under its
// content id, and reads it back. Thread-safe (the store serialises database access).

#include <cstdint>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "seaway/v1/hull.pb.h"
#include "seaway/v1/hull_service.pb.h"
#include "storage/hull_store.h"

namespace seaway::server {

struct HullLimits {
  std::int64_t max_mesh_bytes = 64 << 20;  // uploaded mesh file size
  int max_panels = 200000;                 // panels of the wetted mesh (as stored)
};

class HullRegistry {
 public:
  HullRegistry(storage::HullStore* store, HullLimits limits) : store_(store), limits_(limits) {}

  // INVALID_ARGUMENT names the field (or the mesh file and line); nothing is stored then.
  absl::StatusOr<v1::RegisterHullResponse> Register(const v1::RegisterHullRequest& request);
  absl::StatusOr<v1::Hull> Get(const std::string& id);
  absl::StatusOr<std::vector<v1::Hull>> List();
  absl::StatusOr<std::string> Delete(const std::string& id);
  absl::StatusOr<v1::ExportHullResponse> Export(const v1::ExportHullRequest& request);

 private:
  storage::HullStore* store_;
  HullLimits limits_;
};

}  // namespace seaway::server
