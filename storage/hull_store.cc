#include "storage/hull_store.h"

#include <sqlite3.h>

#include "absl/strings/str_format.h"
#include "storage/id_prefix.h"
#include "storage/statement.h"

namespace seaway::storage {
namespace {

constexpr char kColumns[] = "id, name, source, created_unix_ms, surface, record";

HullRecord ReadRow(const Statement& s) {
  HullRecord r;
  r.id = s.ColumnText(0);
  r.name = s.ColumnText(1);
  r.source = s.ColumnText(2);
  r.created_unix_ms = s.ColumnInt64(3);
  r.surface = s.ColumnBlob(4);
  r.record = s.ColumnBlob(5);
  return r;
}

absl::Status ValidateIdText(std::string_view id) {
  return ValidateIdPrefix(id, "hull", kMinIdPrefix);
}

}  // namespace

absl::StatusOr<bool> HullStore::Insert(const HullRecord& hull) {
  return database_->WithConnection([&](sqlite3* db) -> absl::StatusOr<bool> {
    Statement s(db,
                "INSERT OR IGNORE INTO hulls (id, name, source, created_unix_ms, surface, record) "
                "VALUES (?1, ?2, ?3, ?4, ?5, ?6)");
    if (!s.status().ok()) return s.status();
    s.BindText(1, hull.id);
    s.BindText(2, hull.name);
    s.BindText(3, hull.source);
    s.BindInt64(4, hull.created_unix_ms);
    s.BindBlob(5, hull.surface);
    s.BindBlob(6, hull.record);
    absl::StatusOr<bool> row = s.Step();
    if (!row.ok()) return row.status();
    return s.changes() == 1;
  });
}

absl::StatusOr<std::string> HullStore::ResolveId(std::string_view id_or_prefix) {
  if (absl::Status st = ValidateIdText(id_or_prefix); !st.ok()) return st;
  return database_->WithConnection([&](sqlite3* db) {
    return ResolveIdPrefix(db,
                           "SELECT id FROM hulls WHERE id LIKE ?1 || '%' ORDER BY id LIMIT 2",
                           id_or_prefix, "hull");
  });
}

absl::StatusOr<HullRecord> HullStore::Get(std::string_view id_or_prefix) {
  absl::StatusOr<std::string> id = ResolveId(id_or_prefix);
  if (!id.ok()) return id.status();
  return database_->WithConnection([&](sqlite3* db) -> absl::StatusOr<HullRecord> {
    const std::string sql = absl::StrFormat("SELECT %s FROM hulls WHERE id = ?1", kColumns);
    Statement s(db, sql.c_str());
    if (!s.status().ok()) return s.status();
    s.BindText(1, *id);
    absl::StatusOr<bool> row = s.Step();
    if (!row.ok()) return row.status();
    if (!*row) return absl::NotFoundError(absl::StrFormat("hull '%s' not found", *id));
    return ReadRow(s);
  });
}

absl::StatusOr<std::vector<HullRecord>> HullStore::List() {
  return database_->WithConnection([&](sqlite3* db) -> absl::StatusOr<std::vector<HullRecord>> {
    const std::string sql =
        absl::StrFormat("SELECT %s FROM hulls ORDER BY created_unix_ms, id", kColumns);
    Statement s(db, sql.c_str());
    if (!s.status().ok()) return s.status();
    std::vector<HullRecord> hulls;
    while (true) {
      absl::StatusOr<bool> row = s.Step();
      if (!row.ok()) return row.status();
      if (!*row) break;
      hulls.push_back(ReadRow(s));
    }
    return hulls;
  });
}

absl::StatusOr<std::string> HullStore::Delete(std::string_view id_or_prefix) {
  absl::StatusOr<std::string> id = ResolveId(id_or_prefix);
  if (!id.ok()) return id.status();
  return database_->WithConnection([&](sqlite3* db) -> absl::StatusOr<std::string> {
    Statement s(db, "DELETE FROM hulls WHERE id = ?1");
    if (!s.status().ok()) return s.status();
    s.BindText(1, *id);
    absl::StatusOr<bool> row = s.Step();
    if (!row.ok()) return row.status();
    if (s.changes() != 1) return absl::NotFoundError(absl::StrFormat("hull '%s' not found", *id));
    return *id;
  });
}

}  // namespace seaway::storage
