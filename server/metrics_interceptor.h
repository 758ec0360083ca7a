#pragma once
// A gRPC server interceptor that records every RPC's method, status code and wall time in
// Metrics (metrics.h), from its creation (the call's start) to the status it sends.

#include <grpcpp/support/server_interceptor.h>

#include <memory>

#include "server/metrics.h"

namespace seaway::server {

// `metrics` must outlive the server.
std::unique_ptr<grpc::experimental::ServerInterceptorFactoryInterface> MakeMetricsInterceptorFactory(
    Metrics* metrics);

}  // namespace seaway::server
