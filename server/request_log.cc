#include "server/request_log.h"

#include <cstdio>
#include <string>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/time/time.h"

namespace seaway::server {

RequestLog::RequestLog(std::string_view method, const grpc::ServerContext* context)
    : method_(method), context_(context), start_(absl::Now()) {}

grpc::Status RequestLog::Done(const grpc::Status& status, std::string_view detail) {
  const double ms = absl::ToDoubleMilliseconds(absl::Now() - start_);
  // gRPC and absl share the canonical code numbering; absl names them.
  const std::string code_name =
      absl::StatusCodeToString(static_cast<absl::StatusCode>(status.error_code()));
  const std::string peer = context_ != nullptr ? context_->peer() : "-";
  std::string line = absl::StrFormat("method=%s peer=%s code=%s ms=%.1f", method_, peer, code_name, ms);
  if (!status.ok()) absl::StrAppend(&line, " error=", QuotedLogValue(status.error_message()));
  if (!detail.empty()) absl::StrAppend(&line, " ", std::string(detail));
  LogLine(line);
  return status;
}

std::string QuotedLogValue(std::string_view text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c == '\n' ? ' ' : c;
  }
  return out + "\"";
}

void LogLine(std::string_view text) {
  const std::string stamp =
      absl::FormatTime("%Y-%m-%dT%H:%M:%E3SZ", absl::Now(), absl::UTCTimeZone());
  std::fprintf(stderr, "%s seaway-server: %.*s\n", stamp.c_str(), static_cast<int>(text.size()),
               text.data());
  std::fflush(stderr);
}

}  // namespace seaway::server
