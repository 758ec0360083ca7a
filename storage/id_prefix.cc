#include "storage/id_prefix.h"

#include <vector>

#include "absl/strings/ascii.h"
#include "absl/strings/str_format.h"
#include "storage/statement.h"

namespace seaway::storage {

absl::Status ValidateIdPrefix(std::string_view id, std::string_view kind, std::size_t min_prefix) {
  if (id.size() < min_prefix || id.size() > 64) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "%s id '%s': give the full id or a prefix of %d to 64 hex characters", kind, id, min_prefix));
  }
  for (char c : id) {
    if (!absl::ascii_isxdigit(static_cast<unsigned char>(c)) || absl::ascii_isupper(c)) {
      return absl::InvalidArgumentError(
          absl::StrFormat("%s id '%s': only lower-case hex characters 0-9a-f allowed", kind, id));
    }
  }
  return absl::OkStatus();
}

absl::StatusOr<std::string> ResolveIdPrefix(sqlite3* db, const char* select_sql,
                                            std::string_view id_or_prefix, std::string_view kind) {
  Statement s(db, select_sql);
  if (!s.status().ok()) return s.status();
  s.BindText(1, id_or_prefix);
  std::vector<std::string> matches;
  while (true) {
    absl::StatusOr<bool> row = s.Step();
    if (!row.ok()) return row.status();
    if (!*row) break;
    matches.push_back(s.ColumnText(0));
  }
  if (matches.empty()) {
    return absl::NotFoundError(absl::StrFormat("%s '%s' not found", kind, id_or_prefix));
  }
  if (matches.size() > 1) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "%s id prefix '%s' is ambiguous (several %ss match); give more characters", kind,
        id_or_prefix, kind));
  }
  return matches.front();
}

}  // namespace seaway::storage
