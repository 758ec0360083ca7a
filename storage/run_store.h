#pragma once
// Finished seakeeping runs in the database (table runs, schema v3). A run is keyed by an id the
// server derives from the canonical request and its code versions (64 lower-case hex
// characters); the summary columns serve the list filters; request, channels and statistics are
// opaque server-defined blobs and the values a little-endian float64 blob. Only finished runs
// are ever written (status 'finished', enforced by the schema), each by one INSERT, i.e. in one
// transaction: a reader sees a whole run or none.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "storage/database.h"
#include "storage/hull_store.h"  // kMinIdPrefix

namespace seaway::storage {

// Everything but the blobs: what lists show and filter on.
struct RunSummaryRecord {
  std::string id;        // 64 lower-case hex characters
  std::string key_text;  // the canonical text the id hashes
  std::string hull_id;   // full hull id
  std::string hull_name;
  double speed_m_s = 0.0;
  double heading_deg = 0.0;
  std::string sea_kind;  // "regular", "jonswap", "table"
  double hs_m = 0.0;     // wave height 2a (regular) or significant height (spectra), m
  double tp_s = 0.0;     // period T (regular) or peak period (spectra), s
  double duration_s = 0.0;
  double time_step_s = 0.0;
  std::int64_t steps = 0;
  std::int64_t channel_count = 0;
  int code_version = 0;
  double seconds = 0.0;  // wall time of the integration
  std::int64_t created_unix_ms = 0;
};

struct RunRecordRow {
  RunSummaryRecord summary;
  std::string request;     // opaque
  std::string channels;    // opaque
  std::string statistics;  // opaque
  std::string values;      // (steps + 1) x channel_count float64, little-endian
};

// Inclusive bounds; an absent bound does not filter.
struct RunFilter {
  std::optional<std::string> hull_id;  // full id
  std::optional<double> speed_min_m_s, speed_max_m_s;
  std::optional<double> heading_min_deg, heading_max_deg;
  std::optional<double> hs_min_m, hs_max_m;
  std::optional<double> tp_min_s, tp_max_s;
  std::optional<std::int64_t> created_min_unix_ms, created_max_unix_ms;
  int limit = 1000;  // at most this many rows, newest first
};

class RunStore {
 public:
  explicit RunStore(Database* database) : database_(database) {}

  // Inserts a finished run; returns false (changing nothing) when the id is already stored.
  // InvalidArgument when the values blob is not (steps + 1) x channel_count doubles.
  absl::StatusOr<bool> Insert(const RunRecordRow& run);
  // By full id or unique prefix (>= kMinIdPrefix hex characters): NOT_FOUND names the id, an
  // ambiguous prefix is INVALID_ARGUMENT.
  absl::StatusOr<RunRecordRow> Get(std::string_view id_or_prefix);
  // The run with exactly this id, or nullopt.
  absl::StatusOr<std::optional<RunRecordRow>> Find(const std::string& id);
  // Summaries matching every bound of `filter`, newest first.
  absl::StatusOr<std::vector<RunSummaryRecord>> List(const RunFilter& filter);

 private:
  absl::StatusOr<std::string> ResolveId(std::string_view id_or_prefix);
  Database* database_;
};

}  // namespace seaway::storage
