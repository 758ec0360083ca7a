#pragma once
// The gRPC side of job_gate.h: a handler takes a worker for its call, waiting while the call
// is alive (ServerContext::IsCancelled turns true when the client cancels or its deadline
// passes).

#include <grpcpp/server_context.h>

#include <string_view>

#include "absl/status/statusor.h"
#include "server/job_gate.h"

namespace seaway::server {

// Without a gate (nullptr): an empty ticket at once. Else JobGate::Acquire's result.
absl::StatusOr<JobGate::Ticket> AdmitJob(JobGate* gate, std::string_view what,
                                         grpc::ServerContext* context);

}  // namespace seaway::server
