#pragma once
// The one mapping from absl::Status (core, storage, server logic) to grpc::Status.

#include <grpcpp/support/status.h>

#include "absl/status/status.h"

namespace seaway::server {

grpc::Status ToGrpcStatus(const absl::Status& status);

}  // namespace seaway::server
