#pragma once
// Hull records in the database. A record is keyed by its content id; inserting an id that is
// already stored changes nothing and reports that it existed. Lookups accept a unique id
// prefix of at least kMinIdPrefix characters, as `git` does.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "storage/database.h"

namespace seaway::storage {

inline constexpr std::size_t kMinIdPrefix = 8;

struct HullRecord {
  std::string id;  // content hash, 64 hex characters
  std::string name;
  std::string source;  // "builtin:<spec>" or "mesh:<format>:<file name>"
  std::int64_t created_unix_ms = 0;
  std::string surface;  // opaque encoded hull surface
  std::string record;   // opaque serialised summary
};

class HullStore {
 public:
  explicit HullStore(Database* database) : database_(database) {}

  // Inserts `hull`; returns true if it was new, false if the id was already stored (the stored
  // record is left untouched).
  absl::StatusOr<bool> Insert(const HullRecord& hull);
  // By full id or unique prefix. NOT_FOUND names the id; an ambiguous prefix is
  // INVALID_ARGUMENT listing the count of matches.
  absl::StatusOr<HullRecord> Get(std::string_view id_or_prefix);
  // All hulls, oldest first.
  absl::StatusOr<std::vector<HullRecord>> List();
  // Deletes by id or unique prefix; NOT_FOUND when absent. Returns the deleted full id.
  absl::StatusOr<std::string> Delete(std::string_view id_or_prefix);

 private:
  absl::StatusOr<std::string> ResolveId(std::string_view id_or_prefix);
  Database* database_;
};

}  // namespace seaway::storage
