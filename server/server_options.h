#pragma once
// Command-line options of seaway-server.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "server/hull_registry.h"
#include "server/job_gate.h"
#include "server/run_request.h"

namespace seaway::server {

struct ServerOptions {
  std::string listen = "127.0.0.1:50051";  // HOST:PORT; port 0 picks a free port
  std::string data_dir = "seaway-data";    // holds seaway.sqlite (created if absent)
  std::string port_file;                   // if set, the bound port is written there
  std::string metrics_listen;              // HOST:PORT of the metrics page; empty = none
  std::string metrics_port_file;           // if set, the metrics page's bound port
  // Security (call_auth.h; TLS by grpc::SslServerCredentials): PEM files.
  std::string tls_cert, tls_key;  // both or neither
  std::string tls_client_ca;      // requires and verifies client certificates; needs tls_cert
  std::string token_file;         // bearer token for every Seaway call
  bool allow_insecure_remote = false;  // listen beyond loopback without TLS or token
  std::size_t table_memory_bytes = std::size_t{16} << 30;  // TableRegistryOptions budget
  HullLimits limits;
  JobGateOptions jobs;  // --workers, --queue, --retry-after-s
  RunLimits run_limits;  // --max-run-steps, --max-wave-components
  bool help = false;
};

// Parses argv[1..]; errors name the flag and what it accepts.
absl::StatusOr<ServerOptions> ParseServerOptions(const std::vector<std::string>& args);
std::string ServerUsage();

}  // namespace seaway::server
