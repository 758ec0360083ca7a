#pragma once
// One log line per request on stderr, in logfmt after the time stamp and program name:
//   2026-12-25T09:00:00.000Z seaway-server: method=Run peer=ipv4:127.0.0.1:5000 code=OK ms=12.3 run=... cached=1
// (error="..." for a failed call, then the handler's own key=value detail).

#include <grpcpp/server_context.h>
#include <grpcpp/support/status.h>

#include <string>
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

// `text` in double quotes, with '"' and '\\' escaped and newlines as spaces (a logfmt value).
std::string QuotedLogValue(std::string_view text);

// A free-form line in the same format ("seaway-server: ...").
void LogLine(std::string_view text);

}  // namespace seaway::server
