#pragma once
// Command-line options of seaway-server.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "server/hull_registry.h"
#include "server/job_gate.h"

namespace seaway::server {

struct ServerOptions {
  std::string listen = "127.0.0.1:50051";  // HOST:PORT; port 0 picks a free port
  std::string data_dir = "seaway-data";    // holds seaway.sqlite (created if absent)
  std::string port_file;                   // if set, the bound port is written there
  std::string metrics_listen;              // HOST:PORT of the metrics page; empty = none
  std::string metrics_port_file;           // if set, the metrics page's bound port
  std::size_t table_memory_bytes = std::size_t{16} << 30;  // TableRegistryOptions budget
  HullLimits limits;
  JobGateOptions jobs;  // --workers, --queue, --retry-after-s
  bool help = false;
};

// Parses argv[1..]; errors name the flag and what it accepts.
absl::StatusOr<ServerOptions> ParseServerOptions(const std::vector<std::string>& args);
std::string ServerUsage();

}  // namespace seaway::server
