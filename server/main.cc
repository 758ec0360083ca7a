// seaway-server: serves the Seaway API until SIGTERM or SIGINT.
#include <grpcpp/grpcpp.h>
#include <grpcpp/health_check_service_interface.h>
#include <grpcpp/resource_quota.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include "absl/strings/str_format.h"
#include "server/coefficient_calculator.h"
#include "server/calm_water_coordinator.h"
#include "server/calm_water_solver.h"
#include "server/core_run_executor.h"
#include "server/hull_service.h"
#include "server/hydrodynamics_service.h"
#include "server/call_auth.h"
#include "server/job_gate.h"
#include "server/server_credentials.h"
#include "server/metrics.h"
#include "server/metrics_http.h"
#include "server/metrics_interceptor.h"
#include "server/server_metrics.h"
#include "server/request_log.h"
#include "server/run_coordinator.h"
#include "server/run_service.h"
#include "server/server_options.h"
#include "server/table_registry.h"
#include "storage/database.h"
#include "storage/calm_water_store.h"
#include "storage/run_store.h"
#include "storage/table_store.h"

namespace {

// Threads of the gRPC server beyond the heavy jobs' (queries, health checks, refusals).
constexpr int kLightCallThreads = 64;

int Fail(const std::string& message) {
  std::fprintf(stderr, "seaway-server: error: %s\n", message.c_str());
  return 1;
}

// Deletes <data_dir>/tables/*.tmp-* and returns how many.
int RemoveInterruptedTableWrites(const std::string& data_dir) {
  std::error_code ec;
  int removed = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::filesystem::path(data_dir) / "tables", ec)) {
    if (entry.path().filename().string().find(".tmp-") != std::string::npos &&
        std::filesystem::remove(entry.path(), ec)) {
      ++removed;
    }
  }
  return removed;
}

absl::Status WritePortFile(const std::string& path, int port) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << port << "\n";
    if (!out) return absl::UnavailableError("cannot write --port-file " + tmp);
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) return absl::UnavailableError("cannot write --port-file " + path + ": " + ec.message());
  return absl::OkStatus();
}

}  // namespace

int main(int argc, char** argv) {
  using namespace seaway::server;
  absl::StatusOr<ServerOptions> options =
      ParseServerOptions(std::vector<std::string>(argv + 1, argv + argc));
  if (!options.ok()) return Fail(std::string(options.status().message()));
  if (options->help) {
    std::fputs(ServerUsage().c_str(), stdout);
    return 0;
  }

  // Block the stop signals in every thread; one thread waits for them with sigwait.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGTERM);
  sigaddset(&stop_signals, SIGINT);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);

  std::error_code ec;
  std::filesystem::create_directories(options->data_dir, ec);
  if (ec) return Fail("cannot create --data-dir " + options->data_dir + ": " + ec.message());
  // One server per data directory: an exclusive lock held for the life of the process (before
  // anything is checked or cleaned up, so a second server never touches the first one's files).
  const std::string lock_path = (std::filesystem::path(options->data_dir) / "seaway.lock").string();
  const int lock_fd = ::open(lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (lock_fd < 0 || ::flock(lock_fd, LOCK_EX | LOCK_NB) != 0) {
    return Fail("--data-dir " + options->data_dir + ": " +
                (lock_fd < 0 ? std::string("cannot create ") + lock_path
                             : std::string("another seaway-server is using it (") + lock_path + " is locked)"));
  }
  const std::string db_path = (std::filesystem::path(options->data_dir) / "seaway.sqlite").string();
  auto database = seaway::storage::Database::Open(db_path);
  if (!database.ok()) return Fail(std::string(database.status().message()));
  // A damaged database stops the start (nothing is written to it); the operator restores it.
  if (absl::Status s = (*database)->CheckIntegrity(); !s.ok()) {
    return Fail(std::string(s.message()) + " (the server does not start on a damaged database)");
  }
  // Temporary table files of a write that a crash interrupted (memory_table_file.h writes to
  // NAME.tmp-XXXXXX and renames): never loaded, removed here.
  if (const int removed = RemoveInterruptedTableWrites(options->data_dir); removed > 0) {
    LogLine(absl::StrFormat("removed %d temporary table file(s) of interrupted writes", removed));
  }
  seaway::storage::HullStore store(database->get());
  HullRegistry registry(&store, options->limits);
  absl::StatusOr<std::shared_ptr<grpc::ServerCredentials>> credentials = MakeServerCredentials(*options);
  if (!credentials.ok()) return Fail(std::string(credentials.status().message()));
  CallAuthorizer auth;
  if (!options->token_file.empty()) {
    absl::StatusOr<std::string> token = ReadTokenFile(options->token_file);
    if (!token.ok()) return Fail(std::string(token.status().message()));
    auth = CallAuthorizer(*std::move(token));
  }
  HullServiceImpl hull_service(&registry, &auth);
  // Influence tables under <data-dir>/tables/, recorded in the same database.
  seaway::storage::TableStore table_store(database->get());
  TableRegistryOptions table_options;
  table_options.memory_budget_bytes = options->table_memory_bytes;
  TableRegistry tables(&table_store, options->data_dir, table_options);
  CoefficientCalculator coefficients(&store, &tables);
  // Heavy work passes one bounded gate (job_gate.h).
  JobGate jobs(options->jobs);
  HydrodynamicsServiceImpl hydrodynamics_service(&store, &tables, &coefficients, &jobs, &auth);
  // Calm-water attitudes: converged results recorded in the same database.
  seaway::storage::CalmWaterStore calm_water_store(database->get());
  CoreCalmWaterSolver calm_water_solver;
  CalmWaterCoordinator calm_water(&store, &calm_water_store, &calm_water_solver);
  // Seakeeping runs: finished runs recorded in the same database; runs at the calm-water
  // attitude take it from (or compute it into) the calm-water store.
  seaway::storage::RunStore run_store(database->get());
  CoreRunExecutor run_executor(&tables);
  RunCoordinator runs(&store, &run_store, &run_executor, &calm_water, &jobs);
  runs.SetLimits(options->run_limits);
  RunServiceImpl run_service(&runs, &calm_water, &jobs, &auth);

  Metrics metrics;
  RegisterServerMetrics(&metrics, &jobs, &tables, &runs);

  grpc::EnableDefaultHealthCheckService(true);
  grpc::ServerBuilder builder;
  std::vector<std::unique_ptr<grpc::experimental::ServerInterceptorFactoryInterface>> interceptors;
  interceptors.push_back(MakeMetricsInterceptorFactory(&metrics));
  builder.experimental().SetInterceptorCreators(std::move(interceptors));
  int port = 0;
  // Without this gRPC sets SO_REUSEPORT, and a second server on the same port would silently
  // share its traffic (and its clients) with the first.
  builder.AddChannelArgument(GRPC_ARG_ALLOW_REUSEPORT, 0);
  builder.AddListeningPort(options->listen, *credentials, &port);
  // The synchronous server's threads: every worker and queued job holds one, plus room for the
  // light calls (queries, health); beyond that gRPC itself answers RESOURCE_EXHAUSTED.
  grpc::ResourceQuota quota("seaway-server");
  quota.SetMaxThreads(options->jobs.workers + options->jobs.queue + kLightCallThreads);
  builder.SetResourceQuota(quota);
  builder.SetMaxReceiveMessageSize(static_cast<int>(options->limits.max_mesh_bytes + (1 << 20)));
  builder.RegisterService(&hull_service);
  builder.RegisterService(&hydrodynamics_service);
  builder.RegisterService(&run_service);
  std::unique_ptr<grpc::Server> server = builder.BuildAndStart();
  if (server == nullptr || port == 0) {
    return Fail("cannot listen on " + options->listen + " (address in use or not local?)");
  }
  server->GetHealthCheckService()->SetServingStatus(true);
  if (!options->port_file.empty()) {
    if (absl::Status s = WritePortFile(options->port_file, port); !s.ok()) {
      server->Shutdown();
      return Fail(std::string(s.message()));
    }
  }
  std::unique_ptr<MetricsHttpServer> metrics_page;
  if (!options->metrics_listen.empty()) {
    absl::StatusOr<std::unique_ptr<MetricsHttpServer>> page =
        MetricsHttpServer::Start(options->metrics_listen, [&metrics] { return metrics.Render(); });
    if (!page.ok()) {
      server->Shutdown();
      return Fail(std::string(page.status().message()));
    }
    metrics_page = *std::move(page);
    const std::string mhost = options->metrics_listen.substr(0, options->metrics_listen.rfind(':'));
    LogLine(absl::StrFormat("metrics on http://%s:%d/metrics", mhost, metrics_page->port()));
    if (!options->metrics_port_file.empty()) {
      if (absl::Status s = WritePortFile(options->metrics_port_file, metrics_page->port()); !s.ok()) {
        server->Shutdown();
        return Fail(std::string(s.message()));
      }
    }
  }
  const std::string host = options->listen.substr(0, options->listen.rfind(':'));
  LogLine(absl::StrFormat("listening on %s:%d, data %s (schema v%d), workers %d, queue %d", host,
                          port, db_path, (*database)->schema_version(), options->jobs.workers,
                          options->jobs.queue));
  LogLine(SecuritySummary(*options));

  std::thread stopper([&server, &stop_signals] {
    int signal_number = 0;
    sigwait(&stop_signals, &signal_number);
    LogLine(absl::StrFormat("received %s, shutting down", strsignal(signal_number)));
    server->GetHealthCheckService()->SetServingStatus(false);
    server->Shutdown(std::chrono::system_clock::now() + std::chrono::seconds(10));
  });
  server->Wait();
  stopper.join();
  LogLine("stopped");
  return 0;
}
