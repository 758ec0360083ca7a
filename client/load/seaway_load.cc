// seaway-load: a bounded load generator for seaway-server over its wire API (bench/load_test.sh
// drives it). Phase 1 computes `--distinct` runs of one hull (seeds 1..N) and keeps each one's
// id, row count and statistics; phase 2 runs for `--seconds`: `--clients` threads each stream
// those runs back in turn (the server answers from its store), and `--query-threads` threads
// alternate GetRun and ListRuns (cached queries). Every streamed run is checked: the same id,
// cached, rows in order with none lost or repeated, statistics identical to phase 1's; every
// GetRun has all its values. Prints request counts, errors by code, mismatches, and the
// latency percentiles; exits 1 on any error or mismatch.
//
//   seaway-load --server HOST:PORT --hull ID [--clients 32] [--query-threads 4] [--seconds 30]
//               [--distinct 8] [--duration 20]
#include <grpcpp/grpcpp.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdint>
#include <cstdlib>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "seaway/v1/run_service.grpc.pb.h"

namespace {

using Clock = std::chrono::steady_clock;

struct Options {
  std::string server = "127.0.0.1:50051";
  std::string hull;
  int clients = 32, query_threads = 4, distinct = 8;
  double seconds = 30.0, duration_s = 20.0;
};

struct Reference {
  std::string run_id;
  long long rows = 0;
  std::vector<double> std_devs;
};

struct Tally {
  std::mutex mutex;
  std::map<std::string, long long> errors;  // gRPC code name -> count
  std::vector<double> stream_ms, query_ms;
  long long streams = 0, queries = 0, mismatches = 0;
  std::vector<std::string> first_mismatches;
  void Mismatch(const std::string& what) {
    std::lock_guard<std::mutex> lock(mutex);
    ++mismatches;
    if (first_mismatches.size() < 5) first_mismatches.push_back(what);
  }
  void Error(const grpc::Status& s) {
    std::lock_guard<std::mutex> lock(mutex);
    ++errors[std::to_string(s.error_code()) + " " + s.error_message().substr(0, 80)];
  }
};

seaway::v1::RunRequest Request(const Options& o, int seed) {
  seaway::v1::RunRequest r;
  r.mutable_tables()->set_hull_id(o.hull);
  r.mutable_tables()->set_speed_m_s(2.0 * 1852.0 / 3600.0);
  r.mutable_tables()->set_time_step_s(0.05);
  r.mutable_tables()->set_memory_steps(40);
  r.set_heading_deg(180.0);
  r.mutable_sea()->mutable_jonswap()->set_hs_m(0.04);
  r.mutable_sea()->mutable_jonswap()->set_tp_s(1.5);
  r.mutable_sea()->set_seed(static_cast<std::uint64_t>(seed));
  r.set_duration_s(o.duration_s);
  return r;
}

// Streams one run; fills *ref (phase 1) or checks against it (phase 2).
grpc::Status StreamRun(seaway::v1::RunService::Stub& stub, const seaway::v1::RunRequest& request,
                       Reference* ref, bool check, Tally* tally) {
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(300));
  auto reader = stub.Run(&context, request);
  seaway::v1::RunResponse response;
  std::string id;
  bool cached = false;
  long long rows = 0, steps = -1;
  bool order_ok = true;
  std::vector<double> stds;
  while (reader->Read(&response)) {
    if (response.has_header()) {
      id = response.header().run_id();
      cached = response.header().cached();
      steps = response.header().steps();
    } else if (response.has_batch()) {
      if (response.batch().first_step() != rows) order_ok = false;
      rows += response.batch().rows();
    } else if (response.has_statistics()) {
      for (const auto& c : response.statistics().channels()) stds.push_back(c.std_dev());
    }
  }
  grpc::Status status = reader->Finish();
  if (!status.ok()) return status;
  if (!check) {
    ref->run_id = id;
    ref->rows = rows;
    ref->std_devs = stds;
    if (rows != steps + 1 || !order_ok) tally->Mismatch("phase 1: rows of " + id);
    return status;
  }
  if (id != ref->run_id) tally->Mismatch("run id " + id + " instead of " + ref->run_id);
  else if (!cached) tally->Mismatch("run " + id + " recomputed instead of answered from the store");
  else if (!order_ok || rows != ref->rows) tally->Mismatch("run " + id + ": rows lost, repeated or out of order");
  else if (stds != ref->std_devs) tally->Mismatch("run " + id + ": statistics differ");
  return status;
}

double Percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t i = std::min(v.size() - 1, static_cast<std::size_t>(p * (v.size() - 1) + 0.5));
  return v[i];
}

int Usage(const char* why) {
  std::fprintf(stderr, "seaway-load: %s\nusage: seaway-load --server HOST:PORT --hull ID [--clients N] "
               "[--query-threads N] [--seconds S] [--distinct N] [--duration S]\n", why);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (i + 1 >= argc) return Usage(("missing value of " + flag).c_str());
    const std::string v = argv[++i];
    char* end = nullptr;
    const double x = std::strtod(v.c_str(), &end);
    const bool number = end != v.c_str() && *end == '\0';
    if (flag == "--server") o.server = v;
    else if (flag == "--hull") o.hull = v;
    else if (flag == "--clients" && number && x >= 1 && x <= 1024) o.clients = static_cast<int>(x);
    else if (flag == "--query-threads" && number && x >= 0 && x <= 256) o.query_threads = static_cast<int>(x);
    else if (flag == "--distinct" && number && x >= 1 && x <= 1000) o.distinct = static_cast<int>(x);
    else if (flag == "--seconds" && number && x > 0 && x <= 86400) o.seconds = x;
    else if (flag == "--duration" && number && x > 0 && x <= 3600) o.duration_s = x;
    else return Usage(("bad flag or value: " + flag + " " + v).c_str());
  }
  if (o.hull.empty()) return Usage("--hull ID is required");
  grpc::ChannelArguments args;
  args.SetMaxReceiveMessageSize(512 << 20);
  auto channel = grpc::CreateCustomChannel(o.server, grpc::InsecureChannelCredentials(), args);
  auto stub = seaway::v1::RunService::NewStub(channel);
  Tally tally;

  // Phase 1: the runs, computed (or found stored) once.
  std::vector<Reference> refs(static_cast<std::size_t>(o.distinct));
  const auto t1 = Clock::now();
  for (int s = 0; s < o.distinct; ++s) {
    grpc::Status st = StreamRun(*stub, Request(o, s + 1), &refs[static_cast<std::size_t>(s)], false, &tally);
    if (!st.ok()) {
      std::fprintf(stderr, "seaway-load: phase 1 run %d: %s\n", s + 1, st.error_message().c_str());
      return 1;
    }
  }
  std::printf("phase 1: %d runs of %lld rows computed or found in %.1f s\n", o.distinct, refs[0].rows,
              std::chrono::duration<double>(Clock::now() - t1).count());
  std::fflush(stdout);

  // Phase 2: streaming clients and cached queries for a fixed time.
  const auto stop_at = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o.seconds));
  std::vector<std::thread> threads;
  for (int c = 0; c < o.clients; ++c) {
    threads.emplace_back([&, c] {
      auto my_stub = seaway::v1::RunService::NewStub(channel);
      for (int k = c; Clock::now() < stop_at; ++k) {
        const int s = k % o.distinct;
        const auto t0 = Clock::now();
        grpc::Status st = StreamRun(*my_stub, Request(o, s + 1), &refs[static_cast<std::size_t>(s)], true, &tally);
        const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
        if (!st.ok()) { tally.Error(st); continue; }
        std::lock_guard<std::mutex> lock(tally.mutex);
        ++tally.streams;
        tally.stream_ms.push_back(ms);
      }
    });
  }
  for (int q = 0; q < o.query_threads; ++q) {
    threads.emplace_back([&, q] {
      auto my_stub = seaway::v1::RunService::NewStub(channel);
      for (int k = q; Clock::now() < stop_at; ++k) {
        grpc::ClientContext context;
        context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(60));
        const auto t0 = Clock::now();
        grpc::Status st;
        if (k % 2 == 0) {
          seaway::v1::GetRunRequest r;
          const Reference& ref = refs[static_cast<std::size_t>(k / 2 % o.distinct)];
          r.set_run_id(ref.run_id);
          seaway::v1::RunRecord record;
          st = my_stub->GetRun(&context, r, &record);
          if (st.ok() && (record.channels_size() == 0 ||
                          record.values_size() != ref.rows * record.channels_size())) {
            tally.Mismatch("GetRun " + ref.run_id + ": values lost");
          }
        } else {
          seaway::v1::ListRunsRequest r;
          r.set_hull_id(o.hull);
          seaway::v1::ListRunsResponse list;
          st = my_stub->ListRuns(&context, r, &list);
          if (st.ok() && list.runs_size() < o.distinct) tally.Mismatch("ListRuns: runs missing");
        }
        const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
        if (!st.ok()) { tally.Error(st); continue; }
        std::lock_guard<std::mutex> lock(tally.mutex);
        ++tally.queries;
        tally.query_ms.push_back(ms);
      }
    });
  }
  for (std::thread& t : threads) t.join();

  long long errors = 0;
  for (const auto& [what, n] : tally.errors) errors += n;
  std::printf("phase 2: %.0f s, %d streaming clients, %d query threads\n", o.seconds, o.clients, o.query_threads);
  std::printf("  streamed runs  %lld (%.1f /s), latency p50 %.1f ms, p99 %.1f ms, max %.1f ms\n",
              tally.streams, tally.streams / o.seconds, Percentile(tally.stream_ms, 0.5),
              Percentile(tally.stream_ms, 0.99), Percentile(tally.stream_ms, 1.0));
  std::printf("  cached queries %lld (%.1f /s), latency p50 %.2f ms, p99 %.2f ms, max %.2f ms\n",
              tally.queries, tally.queries / o.seconds, Percentile(tally.query_ms, 0.5),
              Percentile(tally.query_ms, 0.99), Percentile(tally.query_ms, 1.0));
  std::printf("  errors %lld, mismatches (lost, repeated or changed results) %lld\n", errors, tally.mismatches);
  for (const auto& [what, n] : tally.errors) std::printf("    error x%lld: code %s\n", n, what.c_str());
  for (const std::string& m : tally.first_mismatches) std::printf("    mismatch: %s\n", m.c_str());
  return errors == 0 && tally.mismatches == 0 ? 0 : 1;
}
