#pragma once
// One log line per request on stderr: time, method, peer, gRPC code, duration, detail.

#include <grpcpp/server_context.h>
#include <grpcpp/support/status.h>

#include <string_view>

#include "absl/time/clock.h"

namespace seaway::server {

class RequestLog {
 public:
  RequestLog(std::string_view method, const grpc::ServerContext* context);
  // Logs the outcome and returns it, so handlers can `return log.Done(status, detail);`.
  grpc::Status Done(const grpc::Status& status, std::string_view detail = "");

 private:
  std::string_view method_;
  const grpc::ServerContext* context_;
  absl::Time start_;
};

// A free-form line in the same format ("seaway-server: ...").
void LogLine(std::string_view text);

}  // namespace seaway::server
