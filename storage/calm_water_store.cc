#include "storage/calm_water_store.h"

#include <sqlite3.h>

#include "absl/strings/ascii.h"
#include "absl/strings/str_format.h"
#include "storage/statement.h"

namespace seaway::storage {
namespace {

constexpr char kColumns[] =
    "id, key_text, hull_id, speed_m_s, time_step_s, memory_steps, code_version, trim_deg, "
    "rise_of_cog_m, seconds, created_unix_ms, result";

bool IsFullId(const std::string& id) {
  if (id.size() != 64) return false;
  for (char c : id) {
    if (!absl::ascii_isxdigit(static_cast<unsigned char>(c)) || absl::ascii_isupper(c)) {
      return false;
    }
  }
  return true;
}

}  // namespace

absl::StatusOr<bool> CalmWaterStore::Insert(const CalmWaterRow& r) {
  if (!IsFullId(r.id)) {
    return absl::InvalidArgumentError(
        absl::StrFormat("calm-water id '%s' is not 64 lower-case hex characters", r.id));
  }
  return database_->WithConnection([&](sqlite3* db) -> absl::StatusOr<bool> {
    const std::string sql = absl::StrFormat(
        "INSERT OR IGNORE INTO calm_water (%s) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, "
        "?11, ?12)",
        kColumns);
    Statement s(db, sql.c_str());
    if (!s.status().ok()) return s.status();
    s.BindText(1, r.id);
    s.BindText(2, r.key_text);
    s.BindText(3, r.hull_id);
    s.BindDouble(4, r.speed_m_s);
    s.BindDouble(5, r.time_step_s);
    s.BindInt64(6, r.memory_steps);
    s.BindInt64(7, r.code_version);
    s.BindDouble(8, r.trim_deg);
    s.BindDouble(9, r.rise_of_cog_m);
    s.BindDouble(10, r.seconds);
    s.BindInt64(11, r.created_unix_ms);
    s.BindBlob(12, r.result);
    absl::StatusOr<bool> row = s.Step();
    if (!row.ok()) return row.status();
    return s.changes() == 1;
  });
}

absl::StatusOr<std::optional<CalmWaterRow>> CalmWaterStore::Find(const std::string& id) {
  return database_->WithConnection(
      [&](sqlite3* db) -> absl::StatusOr<std::optional<CalmWaterRow>> {
        const std::string sql =
            absl::StrFormat("SELECT %s FROM calm_water WHERE id = ?1", kColumns);
        Statement s(db, sql.c_str());
        if (!s.status().ok()) return s.status();
        s.BindText(1, id);
        absl::StatusOr<bool> row = s.Step();
        if (!row.ok()) return row.status();
        if (!*row) return std::optional<CalmWaterRow>();
        CalmWaterRow r;
        r.id = s.ColumnText(0);
        r.key_text = s.ColumnText(1);
        r.hull_id = s.ColumnText(2);
        r.speed_m_s = s.ColumnDouble(3);
        r.time_step_s = s.ColumnDouble(4);
        r.memory_steps = s.ColumnInt64(5);
        r.code_version = static_cast<int>(s.ColumnInt64(6));
        r.trim_deg = s.ColumnDouble(7);
        r.rise_of_cog_m = s.ColumnDouble(8);
        r.seconds = s.ColumnDouble(9);
        r.created_unix_ms = s.ColumnInt64(10);
        r.result = s.ColumnBlob(11);
        return std::optional<CalmWaterRow>(std::move(r));
      });
}

}  // namespace seaway::storage
