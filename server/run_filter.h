#pragma once
// Validation of a ListRunsRequest (runs.proto) into the store's filter. Errors are
// INVALID_ARGUMENT naming the field, its value and the allowed range; a range's minimum above
// its maximum is an error naming both. The hull id is kept as given (the caller resolves a
// prefix to the full id).

#include "absl/status/statusor.h"
#include "seaway/v1/runs.pb.h"
#include "storage/run_store.h"

namespace seaway::server {

inline constexpr int kDefaultListLimit = 1000;
inline constexpr int kMaxListLimit = 100000;

absl::StatusOr<storage::RunFilter> ValidateListRunsRequest(const v1::ListRunsRequest& request);

}  // namespace seaway::server
