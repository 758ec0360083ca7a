#pragma once
// The run service's logic without gRPC (run_service.proto): validates a RunRequest, resolves the
// hull, derives the run id from the canonical request and the code versions, and either streams
// the stored run back (header.cached = true, nothing recomputed) or runs the executor, relaying
// its messages in the stream's order (tables progress, header, batches, statistics) and storing
// the run once it has finished, in one transaction. A cancelled, failed or inconsistent run is
// never stored. Identical requests in flight at the same time both compute; the first to finish
// stores, the second finds the row present (its result is the same computation).
//
// Streaming is synchronous: each batch is written (RunStream::Write blocks while the client's
// flow-control window is full) before the executor computes the next, so a slow reader slows the
// run instead of growing the server's memory. Thread-safe (the stores serialise database use).
//
// The attitude (runs.proto RunAttitude) is resolved before the executor: an explicit one is
// checked against the hull (|heave| <= 0.1 L_wl, INVALID_ARGUMENT); CALM_WATER takes the stored
// calm-water result of (hull, U, dt, K) or computes and stores it through
// CalmWaterCoordinator::Resolve, relaying each iteration as tables progress ("calm water ...");
// not converged: FAILED_PRECONDITION naming the speed, Froude number and the last change,
// and nothing runs. Roll or yaw free at a non-zero trim: INVALID_ARGUMENT (stored_hull.h). The
// header and the stored run carry the attitude used.

#include <atomic>
#include <cstdint>
#include <string>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "seaway/v1/run_analysis.pb.h"
#include "seaway/v1/runs.pb.h"
#include "server/calm_water_coordinator.h"
#include "server/job_gate.h"
#include "server/run_executor.h"
#include "server/run_record.h"
#include "storage/hull_store.h"
#include "storage/run_store.h"

namespace seaway::server {

// Rows per batch when a stored run is streamed back.
inline constexpr int kReplayBatchRows = 2000;

// The destination of one Run call.
class RunStream {
 public:
  virtual ~RunStream() = default;
  // Blocks until the message is accepted; false when the client has gone.
  virtual bool Write(const v1::RunResponse& response) = 0;
  // True once the client has cancelled (or its deadline passed).
  virtual bool Cancelled() const = 0;
};

class RunCoordinator {
 public:
  // All pointers must outlive the coordinator. Without `calm_water`, CALM_WATER runs are
  // FAILED_PRECONDITION. With `gate`, a run that computes (not a stored one) first takes a
  // worker from it (job_gate.h: RESOURCE_EXHAUSTED when the queue is full, CANCELLED when the
  // client leaves while queued); the calm-water attitude of a CALM_WATER run is resolved under
  // the same worker.
  RunCoordinator(storage::HullStore* hulls, storage::RunStore* runs, RunExecutor* executor,
                 CalmWaterCoordinator* calm_water = nullptr, JobGate* gate = nullptr)
      : hulls_(hulls), runs_(runs), executor_(executor), calm_water_(calm_water), gate_(gate) {}

  // OK once the statistics were written. Errors: INVALID_ARGUMENT (field, value, range),
  // NOT_FOUND (hull), CANCELLED (the client went away; nothing stored), the executor's errors,
  // DATA_LOSS for a damaged stored run.
  absl::Status Run(const v1::RunRequest& request, RunStream& stream);
  // NOT_FOUND for an unknown id; INVALID_ARGUMENT for a malformed or ambiguous one.
  absl::StatusOr<v1::RunRecord> Get(const v1::GetRunRequest& request);
  // INVALID_ARGUMENT for bad filters; NOT_FOUND for an unknown hull.
  absl::StatusOr<v1::ListRunsResponse> List(const v1::ListRunsRequest& request);
  // The analysis of a stored run (run_analysis.h: computed from its values, not stored).
  // NOT_FOUND for an unknown id; INVALID_ARGUMENT for a malformed or ambiguous one and as
  // AnalyseDecodedRun; DATA_LOSS for a damaged stored run.
  absl::StatusOr<v1::AnalyseRunResponse> Analyse(const v1::AnalyseRunRequest& request);

  // The server's limits on runs it computes (run_request.h; beyond them RESOURCE_EXHAUSTED; a
  // stored run is served whatever the limits). Call before serving.
  void SetLimits(const RunLimits& limits) { limits_ = limits; }

  // Runs answered from the store (cache hits) and runs computed to the end, since start.
  std::int64_t replayed() const { return replayed_.load(); }
  std::int64_t computed() const { return computed_.load(); }

 private:
  // The stored run `run_id` (full id or unique prefix) into *row, decoded. INVALID_ARGUMENT for
  // an empty id, the store's errors, DATA_LOSS for a damaged record.
  absl::StatusOr<DecodedRun> LoadRun(const std::string& run_id, storage::RunRecordRow* row);
  absl::Status Replay(const storage::RunRecordRow& row, RunStream& stream);
  // Sets spec->tables.attitude for CALM_WATER (and `used` for every kind).
  absl::Status ResolveAttitude(const StoredHull& hull, RunSpec* spec, RunStream& stream,
                               v1::RunAttitudeUsed* used);

  storage::HullStore* hulls_;
  storage::RunStore* runs_;
  RunExecutor* executor_;
  CalmWaterCoordinator* calm_water_;
  JobGate* gate_;
  RunLimits limits_;
  std::atomic<std::int64_t> replayed_{0};
  std::atomic<std::int64_t> computed_{0};
};

}  // namespace seaway::server
