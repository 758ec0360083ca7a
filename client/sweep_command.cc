#include "client/sweep_command.h"

#include <grpcpp/grpcpp.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <future>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>
#include <vector>

#include "absl/strings/numbers.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "client/register_hull_args.h"
#include "client/rpc_status.h"
#include "client/sweep_args.h"
#include "seaway/v1/hull_service.grpc.pb.h"
#include "seaway/v1/run_service.grpc.pb.h"

namespace seaway::client {
namespace {

constexpr int kMaxAttempts = 30;
constexpr const char* kRouteMetadata = "seaway-route";
constexpr const char* kSettingsLine = "# sweep settings: ";

// The outcome of one run: its header and statistics.
struct CaseResult {
  std::string run_id;
  bool cached = false;
  bool stored = false;
  double seconds = 0.0;
  std::vector<v1::ChannelStatistics> channels;
};

std::string Header(const CaseResult& r) {
  std::vector<std::string> cols = {"speed_kn", "heading_deg", "hs_m", "tp_s", "run_id",
                                   "cached", "stored", "run_seconds"};
  for (const v1::ChannelStatistics& c : r.channels) {
    cols.push_back(c.name() + "_std");
    cols.push_back(c.name() + "_significant_amplitude");
    cols.push_back(c.name() + "_std_ratio_to_wave");
  }
  return absl::StrJoin(cols, ",");
}

std::string Row(const SweepCase& c, const CaseResult& r) {
  std::string row = absl::StrFormat("%s,%s,%d,%d,%.3f", SweepCaseKey(c), r.run_id, r.cached ? 1 : 0,
                                    r.stored ? 1 : 0, r.seconds);
  for (const v1::ChannelStatistics& ch : r.channels) {
    absl::StrAppendFormat(&row, ",%.10g,%.10g,%.10g", ch.std_dev(), ch.significant_amplitude(),
                          ch.std_ratio_to_wave());
  }
  return row;
}

// "... retry after 7 s" in a message -> 7 (else the fallback).
int RetryAfterSeconds(const std::string& message, int fallback) {
  const std::string marker = "retry after ";
  const std::size_t at = message.find(marker);
  if (at == std::string::npos) return fallback;
  int s = 0;
  const std::size_t start = at + marker.size();
  std::size_t end = start;
  while (end < message.size() && std::isdigit(static_cast<unsigned char>(message[end]))) ++end;
  if (!absl::SimpleAtoi(message.substr(start, end - start), &s) || s < 1) return fallback;
  return std::min(s, 60);
}

absl::StatusOr<CaseResult> RunOnce(const CommandContext& context, const v1::RunRequest& request,
                                   const std::string& route) {
  auto stub = v1::RunService::NewStub(context.channel);
  grpc::ClientContext rpc;
  rpc.AddMetadata(kRouteMetadata, route);
  if (context.timeout_given) {
    rpc.set_deadline(std::chrono::system_clock::now() +
                     std::chrono::milliseconds(static_cast<long long>(context.timeout_s * 1000)));
  }
  std::unique_ptr<grpc::ClientReader<v1::RunResponse>> reader = stub->Run(&rpc, request);
  v1::RunResponse response;
  CaseResult r;
  bool have_header = false, have_statistics = false;
  long long rows = 0, steps = -1;
  while (reader->Read(&response)) {
    if (response.has_header()) {
      r.run_id = response.header().run_id();
      r.cached = response.header().cached();
      steps = response.header().steps();
      have_header = true;
    } else if (response.has_batch()) {
      rows += response.batch().rows();
    } else if (response.has_statistics()) {
      r.stored = response.statistics().stored();
      r.seconds = response.statistics().seconds();
      r.channels.assign(response.statistics().channels().begin(), response.statistics().channels().end());
      have_statistics = true;
    }
  }
  if (absl::Status s = FromGrpc(reader->Finish(), context.server); !s.ok()) return s;
  if (!have_header || !have_statistics || rows != steps + 1) {
    return absl::InternalError("the server ended a run's stream before its statistics");
  }
  return r;
}

const absl::Status& StatusOf(const absl::Status& s) { return s; }
template <typename V>
const absl::Status& StatusOf(const absl::StatusOr<V>& s) { return s.status(); }

// UNAVAILABLE, and RESOURCE_EXHAUSTED when it is the server being busy (its job queue's
// "retry after", or gRPC's own thread quota), not a request over a limit.
bool Retryable(const absl::Status& s) {
  if (s.code() == absl::StatusCode::kUnavailable) return true;
  if (s.code() != absl::StatusCode::kResourceExhausted) return false;
  const std::string m(s.message());
  return m.find("retry after") != std::string::npos || m.find("quota") != std::string::npos;
}

// call() until it succeeds, fails for good (not Retryable) or kMaxAttempts are spent, sleeping
// the server's "retry after" (else 2 s) between attempts. T: absl::Status or absl::StatusOr<...>.
template <typename T>
T RetryWhileBusy(const std::function<T()>& call) {
  for (int attempt = 1;; ++attempt) {
    T result = call();
    const absl::Status& s = StatusOf(result);
    if (s.ok() || !Retryable(s) || attempt == kMaxAttempts) return result;
    std::this_thread::sleep_for(std::chrono::seconds(RetryAfterSeconds(std::string(s.message()), 2)));
  }
}

// Writes `text` to `path` atomically (temporary file, then rename).
absl::Status WriteAtomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << text;
    if (!out) return absl::UnavailableError(absl::StrFormat("cannot write %s", tmp));
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) return absl::UnavailableError(absl::StrFormat("cannot write %s: %s", path, ec.message()));
  return absl::OkStatus();
}

}  // namespace

absl::Status RunSweepCommand(const CommandContext& context, const ParsedArgs& args) {
  if (args.positional.size() != 1) {
    return absl::InvalidArgumentError(
        "usage: seaway sweep (HULL_ID | NAME --builtin SPEC | NAME --mesh FILE) --speed-kn LIST "
        "--heading LIST --jonswap-grid hs=LIST,tp=LIST --duration S --out FILE.csv [run flags]");
  }
  if (args.Has("--routing-key") || std::getenv("SEAWAY_ROUTE") != nullptr) {
    return absl::InvalidArgumentError(
        "sweep: --routing-key / SEAWAY_ROUTE is not allowed (each run carries its own route)");
  }
  absl::StatusOr<SweepPlan> plan = ParseSweepPlan(args);
  if (!plan.ok()) return plan.status();
  const bool define = args.Has("--builtin") || args.Has("--mesh");
  std::optional<v1::RegisterHullRequest> registration;
  std::string hull_id = args.positional[0];
  if (define) {
    absl::StatusOr<v1::RegisterHullRequest> r = ParseRegisterHullRequest(args.positional[0], args);
    if (!r.ok()) return r.status();
    registration = *std::move(r);
  }
  // Every case's request is checked before anything is sent (the id is filled in later).
  for (const SweepCase& c : plan->cases) {
    absl::StatusOr<v1::RunRequest> r = SweepRunRequest(define ? "0000000000" : hull_id, args, *plan, c);
    if (!r.ok()) return absl::InvalidArgumentError(absl::StrFormat("case %s: %s", SweepCaseKey(c), r.status().message()));
  }

  // Resume: rows already in the summary.
  std::string header, file_settings;
  std::map<std::size_t, std::string> rows;  // case index -> row
  if (std::ifstream in(plan->out); in) {
    std::string line;
    while (std::getline(in, line)) {
      if (line.rfind(kSettingsLine, 0) == 0) {
        file_settings = line.substr(std::strlen(kSettingsLine));
        continue;
      }
      if (line.empty() || line[0] == '#') continue;
      if (line.rfind("speed_kn,", 0) == 0) {
        header = line;
        continue;
      }
      for (std::size_t i = 0; i < plan->cases.size(); ++i) {
        if (!rows.count(i) && RowIsCase(line, plan->cases[i])) {
          rows[i] = line;
          break;
        }
      }
    }
  }
  std::mutex mutex;  // guards header, rows, append, registered, failures, stdout
  // Routes the hull is registered on (or being registered on): the registration's outcome.
  std::map<std::string, std::shared_future<absl::Status>> registered;
  auto register_on = [&](const std::string& route) -> absl::StatusOr<std::string> {
    auto stub = v1::HullService::NewStub(context.channel);
    grpc::ClientContext rpc;
    rpc.AddMetadata(kRouteMetadata, route);
    rpc.set_deadline(std::chrono::system_clock::now() +
                     std::chrono::milliseconds(static_cast<long long>(context.timeout_s * 1000)));
    v1::RegisterHullResponse response;
    if (absl::Status s = FromGrpc(stub->RegisterHull(&rpc, *registration, &response), context.server); !s.ok()) {
      return s;
    }
    return response.hull().id();
  };
  if (define) {
    // The id (a content hash, the same on every replica), from a first registration routed on
    // the hull's name; each run's route then registers it again on its own replica.
    absl::StatusOr<std::string> id = register_on(registration->name());
    if (!id.ok()) return id.status();
    hull_id = *id;
  }
  // What every case shares (hull, dt, K, duration, seed, modes, points, ...): a summary made
  // with other settings is not resumed.
  absl::StatusOr<v1::RunRequest> common = SweepRunRequest(hull_id, args, *plan, plan->cases[0]);
  if (!common.ok()) return common.status();
  common->mutable_tables()->clear_speed_m_s();
  common->clear_heading_deg();
  common->mutable_sea()->mutable_jonswap()->clear_hs_m();
  common->mutable_sea()->mutable_jonswap()->clear_tp_s();
  const std::string settings = common->ShortDebugString();
  if (!rows.empty() || !header.empty()) {
    if (file_settings != settings) {
      return absl::FailedPreconditionError(absl::StrFormat(
          "%s holds a sweep with other settings (%s); this sweep's are (%s): give another --out",
          plan->out, file_settings.empty() ? "none recorded" : file_settings, settings));
    }
  }
  const std::size_t resumed = rows.size();
  std::printf("sweep: %zu cases, %zu already in %s, concurrency %d\n", plan->cases.size(), resumed,
              plan->out.c_str(), plan->concurrency);
  std::fflush(stdout);
  std::ofstream append(plan->out, std::ios::app);
  if (!append) return absl::UnavailableError(absl::StrFormat("cannot write %s", plan->out));

  std::vector<std::string> failures;
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> done{resumed};
  auto work = [&] {
    for (std::size_t i = next++; i < plan->cases.size(); i = next++) {
      {
        std::lock_guard<std::mutex> lock(mutex);
        if (rows.count(i)) continue;
      }
      const SweepCase& c = plan->cases[i];
      absl::Status failed = absl::OkStatus();
      const std::string route = SweepRoutingKey(hull_id, c.speed_kn);
      if (define) {
        // Once per route, before its first run: the first worker on a route registers, the
        // others wait for its outcome; a failed registration is forgotten, so the next case on
        // that route tries again.
        std::shared_future<absl::Status> outcome;
        std::promise<absl::Status> mine;
        bool first = false;
        {
          std::lock_guard<std::mutex> lock(mutex);
          auto it = registered.find(route);
          first = it == registered.end();
          if (first) it = registered.emplace(route, mine.get_future().share()).first;
          outcome = it->second;
        }
        if (first) {
          const absl::Status s = RetryWhileBusy<absl::Status>([&] { return register_on(route).status(); });
          if (!s.ok()) {
            std::lock_guard<std::mutex> lock(mutex);
            registered.erase(route);
          }
          mine.set_value(s);
        }
        failed = outcome.get();
      }
      absl::StatusOr<CaseResult> result = absl::UnknownError("not run");
      absl::StatusOr<v1::RunRequest> request = SweepRunRequest(hull_id, args, *plan, c);
      if (!failed.ok()) {
        result = failed;
      } else if (!request.ok()) {
        result = request.status();
      } else {
        result = RetryWhileBusy<absl::StatusOr<CaseResult>>([&] { return RunOnce(context, *request, route); });
      }
      std::lock_guard<std::mutex> lock(mutex);
      const std::size_t k = ++done;
      if (!result.ok()) {
        failures.push_back(absl::StrFormat("%s: %s", SweepCaseKey(c), result.status().ToString()));
        std::printf("[%zu/%zu] %s FAILED: %s\n", k, plan->cases.size(), SweepCaseKey(c).c_str(),
                    result.status().ToString().c_str());
      } else {
        const std::string h = Header(*result);
        if (header.empty()) {
          header = h;
          append << kSettingsLine << settings << "\n" << header << "\n";
        }
        if (h != header) {
          failures.push_back(absl::StrFormat("%s: its channels differ from the summary's", SweepCaseKey(c)));
        } else {
          rows[i] = Row(c, *result);
          append << rows[i] << "\n" << std::flush;
          std::printf("[%zu/%zu] %s kn/deg/m/s: run %s %s\n", k, plan->cases.size(), SweepCaseKey(c).c_str(),
                      result->run_id.substr(0, 12).c_str(), result->cached ? "from the store" : "computed");
        }
      }
      std::fflush(stdout);
    }
  };
  std::vector<std::thread> workers;
  for (int t = 0; t < plan->concurrency; ++t) workers.emplace_back(work);
  for (std::thread& w : workers) w.join();
  append.close();

  // The summary in grid order.
  std::string text = absl::StrFormat(
      "# seaway sweep: hull %s; speeds kn, headings deg (180 = head seas), JONSWAP hs m, tp s%s\n"
      "# std / significant amplitude in each channel's unit (m, rad, m/s^2); std ratio per metre of wave std\n",
      hull_id,
      plan->gamma ? absl::StrFormat(", gamma %g", *plan->gamma) : std::string());
  text += kSettingsLine + settings + "\n";
  if (!header.empty()) text += header + "\n";
  for (const auto& [i, row] : rows) text += row + "\n";
  if (absl::Status s = WriteAtomically(plan->out, text); !s.ok()) return s;
  std::printf("sweep: %zu of %zu cases in %s\n", rows.size(), plan->cases.size(), plan->out.c_str());
  if (!failures.empty()) {
    return absl::UnknownError(absl::StrFormat("%d case(s) failed: %s", static_cast<int>(failures.size()),
                                              absl::StrJoin(failures, "; ")));
  }
  return absl::OkStatus();
}

}  // namespace seaway::client
