#pragma once
// Admission of the server's heavy work (table builds, runs that compute, calm-water iterations,
// coefficients): at most `workers` jobs run at once, at most `queue` more wait for a worker in
// arrival order, and anything beyond that is refused at once with RESOURCE_EXHAUSTED and a retry
// hint, so a burst of requests costs a bounded number of threads and bounded memory instead of
// piling up. Cached answers (stored runs, hull and run queries) never pass through the gate.
//
// A waiting job polls its caller's cancellation (the client went away or its deadline passed)
// every 50 ms and leaves the queue with CANCELLED when it turns true. Thread-safe.

#include <cstdint>
#include <deque>
#include <functional>
#include <string>
#include <string_view>

#include "absl/base/thread_annotations.h"
#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/synchronization/mutex.h"

namespace seaway::server {

struct JobGateOptions {
  int workers = 2;          // jobs running at once, in [1, 1024]
  int queue = 16;           // jobs waiting for a worker, in [0, 100000]
  int retry_after_s = 10;   // the hint given with RESOURCE_EXHAUSTED, s, in [1, 3600]
  absl::Status Validate() const;
};

// Counters for the metrics page (job_gate.cc keeps them consistent under the gate's mutex).
struct JobGateCounts {
  int running = 0;
  int waiting = 0;
  std::int64_t admitted = 0;   // jobs that got a worker
  std::int64_t rejected = 0;   // refused with RESOURCE_EXHAUSTED
  std::int64_t abandoned = 0;  // left the queue cancelled
};

class JobGate {
 public:
  // A worker slot, released when the ticket is destroyed (or moved from and destroyed).
  class Ticket {
   public:
    Ticket() = default;
    Ticket(Ticket&& other) noexcept : gate_(other.gate_) { other.gate_ = nullptr; }
    Ticket& operator=(Ticket&& other) noexcept;
    Ticket(const Ticket&) = delete;
    Ticket& operator=(const Ticket&) = delete;
    ~Ticket();

   private:
    friend class JobGate;
    explicit Ticket(JobGate* gate) : gate_(gate) {}
    JobGate* gate_ = nullptr;
  };

  // options must be valid (Validate); the server checks them at start-up.
  explicit JobGate(JobGateOptions options) : options_(options) {}

  // Blocks until a worker is free. `what` names the job in the errors ("run", "table build").
  // RESOURCE_EXHAUSTED at once when `queue` jobs already wait (the message gives the counts,
  // the limits and "retry after N s"); CANCELLED when cancelled() turns true while waiting.
  // cancelled may be empty (never cancelled).
  absl::StatusOr<Ticket> Acquire(std::string_view what, const std::function<bool()>& cancelled);

  JobGateCounts counts() const;
  const JobGateOptions& options() const { return options_; }

 private:
  void Release();

  const JobGateOptions options_;
  mutable absl::Mutex mutex_;
  std::deque<std::int64_t> waiting_ ABSL_GUARDED_BY(mutex_);  // arrival numbers, oldest first
  std::int64_t next_arrival_ ABSL_GUARDED_BY(mutex_) = 0;
  JobGateCounts counts_ ABSL_GUARDED_BY(mutex_);
};

}  // namespace seaway::server
