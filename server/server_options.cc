#include "server/server_options.h"

#include "absl/strings/numbers.h"
#include "absl/strings/str_format.h"
#include "absl/strings/string_view.h"

namespace seaway::server {
namespace {

absl::StatusOr<std::int64_t> ParseInt(const std::string& flag, const std::string& value,
                                      std::int64_t min, std::int64_t max) {
  std::int64_t v = 0;
  if (!absl::SimpleAtoi(value, &v) || v < min || v > max) {
    return absl::InvalidArgumentError(
        absl::StrFormat("%s = '%s': expected an integer in [%d, %d]", flag, value, min, max));
  }
  return v;
}

// "HOST:PORT" with a port in [0, 65535]; errors name the flag.
absl::Status CheckListenAddress(const std::string& flag, const std::string& value) {
  const std::size_t colon = value.rfind(':');
  if (colon == std::string::npos || colon == 0) {
    return absl::InvalidArgumentError(absl::StrFormat("%s = '%s': expected HOST:PORT", flag, value));
  }
  return ParseInt(flag + " port", value.substr(colon + 1), 0, 65535).status();
}

// An integer flag in [min, max] into *out.
absl::Status SetInt(const std::string& flag, const std::string& value, int min, int max, int* out) {
  absl::StatusOr<std::int64_t> n = ParseInt(flag, value, min, max);
  if (!n.ok()) return n.status();
  *out = static_cast<int>(*n);
  return absl::OkStatus();
}

}  // namespace

std::string ServerUsage() {
  return R"(usage: seaway-server [--listen HOST:PORT] [--data-dir DIR] [--port-file FILE]
                     [--max-mesh-mib N] [--max-panels N] [--max-run-steps N]
                     [--max-wave-components N] [--workers N] [--queue N]
                     [--retry-after-s N] [--table-memory-gib N]
                     [--metrics-listen HOST:PORT] [--metrics-port-file FILE]
                     [--tls-cert FILE --tls-key FILE [--tls-client-ca FILE]]
                     [--token-file FILE] [--allow-insecure-remote]

Serves Seaway's gRPC API (seaway.v1.HullService and grpc.health.v1.Health).
  --listen HOST:PORT  address to listen on (default 127.0.0.1:50051; port 0 = any free port).
                      Beyond loopback the server needs TLS or a token (or --allow-insecure-remote)
  --data-dir DIR      data directory, created if absent; holds seaway.sqlite (default ./seaway-data)
  --port-file FILE    write the bound port number to FILE once serving
  --max-mesh-mib N    largest uploaded mesh file, MiB (default 64, 1..1024)
  --max-panels N      most panels in a wetted mesh (default 200000, 8..2000000)
  --max-run-steps N   most time steps of a computed run (default 1000000, 2..1000000)
  --max-wave-components N  most frequency components of a spectrum run (default 10000, 1..10000)
                      (beyond these limits: RESOURCE_EXHAUSTED naming the limit)
  --workers N         heavy jobs (table builds, computed runs, calm water, coefficients) run
                      at once (default 2, 1..1024); stored results are served without one
  --queue N           heavy jobs that may wait for a worker (default 16, 0..100000); beyond
                      that a request gets RESOURCE_EXHAUSTED with a retry hint
  --retry-after-s N   the retry hint, s (default 10, 1..3600)
  --table-memory-gib N  influence tables held in memory, GiB (default 16, 1..4096); beyond it
                      the least recently used leave and are mapped from their files again
  --metrics-listen HOST:PORT  serve Prometheus metrics (GET /metrics) over plain HTTP there
                      (default: none; port 0 = any free port)
  --metrics-port-file FILE    write the metrics page's bound port number to FILE
  --tls-cert FILE, --tls-key FILE  serve TLS with this PEM certificate chain and private key
  --tls-client-ca FILE  also require client certificates signed by these PEM CAs (mutual TLS)
  --token-file FILE   require "authorization: Bearer <token>" on every Seaway call; the file
                      holds the token (at least 16 printable characters). Health stays open.
  --allow-insecure-remote  listen beyond loopback with neither TLS nor a token
Stops cleanly on SIGTERM or SIGINT; everything stored is kept across restarts.
)";
}

absl::StatusOr<ServerOptions> ParseServerOptions(const std::vector<std::string>& args) {
  ServerOptions options;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& flag = args[i];
    if (flag == "--help" || flag == "-h") {
      options.help = true;
      continue;
    }
    if (flag == "--allow-insecure-remote") {
      options.allow_insecure_remote = true;
      continue;
    }
    if (i + 1 >= args.size()) {
      if (flag.rfind("--", 0) == 0) {
        return absl::InvalidArgumentError(absl::StrFormat("%s needs a value", flag));
      }
      return absl::InvalidArgumentError(absl::StrFormat("unknown argument '%s'", flag));
    }
    const std::string& value = args[++i];
    absl::Status s = absl::OkStatus();
    if (flag == "--listen") {
      s = CheckListenAddress(flag, value);
      options.listen = value;
    } else if (flag == "--data-dir") {
      if (value.empty()) return absl::InvalidArgumentError("--data-dir: empty path");
      options.data_dir = value;
    } else if (flag == "--port-file") {
      options.port_file = value;
    } else if (flag == "--max-mesh-mib") {
      auto mib = ParseInt(flag, value, 1, 1024);
      if (!mib.ok()) return mib.status();
      options.limits.max_mesh_bytes = *mib << 20;
    } else if (flag == "--max-panels") {
      s = SetInt(flag, value, 8, 2000000, &options.limits.max_panels);
    } else if (flag == "--table-memory-gib") {
      auto gib = ParseInt(flag, value, 1, 4096);
      if (!gib.ok()) return gib.status();
      options.table_memory_bytes = static_cast<std::size_t>(*gib) << 30;
    } else if (flag == "--metrics-listen") {
      s = CheckListenAddress(flag, value);
      options.metrics_listen = value;
    } else if (flag == "--metrics-port-file") {
      options.metrics_port_file = value;
    } else if (flag == "--tls-cert" || flag == "--tls-key" || flag == "--tls-client-ca" ||
               flag == "--token-file") {
      if (value.empty()) return absl::InvalidArgumentError(absl::StrFormat("%s: empty path", flag));
      std::string& field = flag == "--tls-cert"  ? options.tls_cert
                           : flag == "--tls-key" ? options.tls_key
                           : flag == "--token-file" ? options.token_file
                                                    : options.tls_client_ca;
      field = value;
    } else if (flag == "--max-run-steps") {
      s = SetInt(flag, value, 2, 1000000, &options.run_limits.max_steps);
    } else if (flag == "--max-wave-components") {
      s = SetInt(flag, value, 1, 10000, &options.run_limits.max_components);
    } else if (flag == "--workers") {
      s = SetInt(flag, value, 1, 1024, &options.jobs.workers);
    } else if (flag == "--queue") {
      s = SetInt(flag, value, 0, 100000, &options.jobs.queue);
    } else if (flag == "--retry-after-s") {
      s = SetInt(flag, value, 1, 3600, &options.jobs.retry_after_s);
    } else {
      return absl::InvalidArgumentError(
          absl::StrFormat("unknown flag '%s' (see seaway-server --help)", flag));
    }
    if (!s.ok()) return s;
  }
  if (options.tls_cert.empty() != options.tls_key.empty()) {
    return absl::InvalidArgumentError("--tls-cert and --tls-key go together: give both or neither");
  }
  if (!options.tls_client_ca.empty() && options.tls_cert.empty()) {
    return absl::InvalidArgumentError("--tls-client-ca needs --tls-cert and --tls-key (mutual TLS)");
  }
  return options;
}

}  // namespace seaway::server
