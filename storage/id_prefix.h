#pragma once
// Content ids (64 lower-case hex characters) given in full or by a unique prefix of at least
// kMinIdPrefix characters, as `git` does; shared by the hull and run stores.

#include <cstddef>
#include <string>
#include <string_view>

#include "absl/status/status.h"
#include "absl/status/statusor.h"

struct sqlite3;

namespace seaway::storage {

// InvalidArgument naming `kind` ("hull", "run") and the id unless it is kMinIdPrefix..64
// lower-case hex characters (min_prefix: kMinIdPrefix of hull_store.h).
absl::Status ValidateIdPrefix(std::string_view id, std::string_view kind, std::size_t min_prefix);

// The one id matching `id_or_prefix` by `select_sql`, a statement with ?1 the prefix that returns
// the matching ids, e.g. "SELECT id FROM hulls WHERE id LIKE ?1 || '%' ORDER BY id LIMIT 2"
// (hex ids contain no LIKE wildcards, so the match is exact). NotFound "<kind> '<id>' not found";
// InvalidArgument when several match ("<kind> id prefix ... is ambiguous (several <kind>s match)").
absl::StatusOr<std::string> ResolveIdPrefix(sqlite3* db, const char* select_sql,
                                            std::string_view id_or_prefix, std::string_view kind);

}  // namespace seaway::storage
