#pragma once
// The gRPC port's credentials from the server options: TLS from PEM files (with client
// certificates required and verified when a client CA is given), else plain text; and the
// rule that a port identifying no caller (no token, no client certificates) stays on loopback
// unless --allow-insecure-remote.

#include <grpcpp/security/server_credentials.h>

#include <memory>
#include <string>

#include "absl/status/statusor.h"
#include "server/server_options.h"

namespace seaway::server {

// True for numeric 127.x.x.x, localhost and [::1] listen addresses (HOST:PORT).
bool IsLoopbackListen(const std::string& listen);

// INVALID_ARGUMENT naming the file when a PEM file cannot be read or is not PEM;
// FAILED_PRECONDITION when the address is beyond loopback and identifies no caller (neither a
// token nor client certificates) without --allow-insecure-remote.
absl::StatusOr<std::shared_ptr<grpc::ServerCredentials>> MakeServerCredentials(const ServerOptions& options);

// One start-up line describing the port's security ("TLS with client certificates, bearer
// token" ...), with a warning where it is weak.
std::string SecuritySummary(const ServerOptions& options);

}  // namespace seaway::server
