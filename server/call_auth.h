#pragma once
// Bearer-token authorisation of the server's calls: with a token configured, every call of the
// Seaway services must carry the metadata "authorization: Bearer <token>" (the gRPC health
// service stays open, for load balancers and probes). The comparison takes a time that depends
// only on the configured token's length, never on how much of a guess matched, and the error
// never echoes what was sent.

#include <grpcpp/server_context.h>
#include <grpcpp/support/status.h>

#include <string>
#include <string_view>

#include "absl/status/statusor.h"

namespace seaway::server {

// True when a == b; the time depends on b's length only (b = the secret).
bool ConstantTimeEquals(std::string_view given, std::string_view secret);

// The token in `path`: its content with surrounding whitespace removed; INVALID_ARGUMENT (the
// file named) when unreadable, shorter than 16 characters, or holding a character outside
// printable ASCII or a space.
absl::StatusOr<std::string> ReadTokenFile(const std::string& path);

class CallAuthorizer {
 public:
  // An empty token allows every call.
  explicit CallAuthorizer(std::string token = "") : token_(std::move(token)) {}
  bool enabled() const { return !token_.empty(); }
  // OK, or UNAUTHENTICATED ("missing or wrong bearer token").
  grpc::Status Check(const grpc::ServerContext& context) const;

 private:
  std::string token_;
};

// auth == nullptr: OK (no authorisation configured), else auth->Check(context).
inline grpc::Status Authorize(const CallAuthorizer* auth, const grpc::ServerContext& context) {
  return auth == nullptr ? grpc::Status::OK : auth->Check(context);
}

}  // namespace seaway::server
