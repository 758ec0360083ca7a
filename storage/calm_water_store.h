#pragma once
// Finished calm-water attitudes in the database (table calm_water, schema v4): one row per
// (hull, U, dt, K, g, rho, calm-water code version), keyed by the SHA-256 hex the server derives
// from that key text. The result is an opaque server-defined blob; the summary columns are for
// people reading the file. Only converged results are written, each by one INSERT.

#include <cstdint>
#include <optional>
#include <string>

#include "absl/status/statusor.h"
#include "storage/database.h"

namespace seaway::storage {

struct CalmWaterRow {
  std::string id;        // 64 lower-case hex characters
  std::string key_text;  // the canonical text the id hashes
  std::string hull_id;   // full hull id
  double speed_m_s = 0.0;
  double time_step_s = 0.0;
  std::int64_t memory_steps = 0;
  int code_version = 0;
  double trim_deg = 0.0;       // positive bow down
  double rise_of_cog_m = 0.0;  // positive up
  double seconds = 0.0;
  std::int64_t created_unix_ms = 0;
  std::string result;  // opaque
};

class CalmWaterStore {
 public:
  explicit CalmWaterStore(Database* database) : database_(database) {}

  // Inserts a finished result; false (changing nothing) when the id is already stored.
  // InvalidArgument for an id that is not 64 lower-case hex characters.
  absl::StatusOr<bool> Insert(const CalmWaterRow& row);
  // The row with exactly this id, or nullopt.
  absl::StatusOr<std::optional<CalmWaterRow>> Find(const std::string& id);

 private:
  Database* database_;
};

}  // namespace seaway::storage
