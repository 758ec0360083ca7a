#include "storage/run_store.h"

#include <sqlite3.h>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "storage/id_prefix.h"
#include "storage/statement.h"

namespace seaway::storage {
namespace {

constexpr char kSummaryColumns[] =
    "id, key_text, hull_id, hull_name, speed_m_s, heading_deg, sea_kind, hs_m, tp_s, duration_s, "
    "time_step_s, steps, channel_count, code_version, seconds, created_unix_ms";
constexpr char kBlobColumns[] = "request, channels, statistics, vals";
constexpr int kSummaryColumnCount = 16;

RunSummaryRecord ReadSummary(const Statement& s) {
  RunSummaryRecord r;
  r.id = s.ColumnText(0);
  r.key_text = s.ColumnText(1);
  r.hull_id = s.ColumnText(2);
  r.hull_name = s.ColumnText(3);
  r.speed_m_s = s.ColumnDouble(4);
  r.heading_deg = s.ColumnDouble(5);
  r.sea_kind = s.ColumnText(6);
  r.hs_m = s.ColumnDouble(7);
  r.tp_s = s.ColumnDouble(8);
  r.duration_s = s.ColumnDouble(9);
  r.time_step_s = s.ColumnDouble(10);
  r.steps = s.ColumnInt64(11);
  r.channel_count = s.ColumnInt64(12);
  r.code_version = static_cast<int>(s.ColumnInt64(13));
  r.seconds = s.ColumnDouble(14);
  r.created_unix_ms = s.ColumnInt64(15);
  return r;
}

RunRecordRow ReadRow(const Statement& s) {
  RunRecordRow r;
  r.summary = ReadSummary(s);
  r.request = s.ColumnBlob(kSummaryColumnCount);
  r.channels = s.ColumnBlob(kSummaryColumnCount + 1);
  r.statistics = s.ColumnBlob(kSummaryColumnCount + 2);
  r.values = s.ColumnBlob(kSummaryColumnCount + 3);
  return r;
}

absl::Status ValidateIdText(std::string_view id) {
  return ValidateIdPrefix(id, "run", kMinIdPrefix);
}

}  // namespace

absl::StatusOr<bool> RunStore::Insert(const RunRecordRow& run) {
  const RunSummaryRecord& m = run.summary;
  if (absl::Status s = ValidateIdText(m.id); !s.ok() || m.id.size() != 64) {
    return absl::InvalidArgumentError(absl::StrFormat("run id '%s' is not 64 hex characters", m.id));
  }
  if (m.steps < 0 || m.channel_count < 1 ||
      run.values.size() != static_cast<std::size_t>(m.steps + 1) *
                               static_cast<std::size_t>(m.channel_count) * sizeof(double)) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "run %s: %d bytes of values, expected (%d + 1) x %d doubles", m.id, run.values.size(),
        m.steps, m.channel_count));
  }
  return database_->WithConnection([&](sqlite3* db) -> absl::StatusOr<bool> {
    const std::string sql = absl::StrFormat(
        "INSERT OR IGNORE INTO runs (%s, status, %s) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, "
        "?9, ?10, ?11, ?12, ?13, ?14, ?15, ?16, 'finished', ?17, ?18, ?19, ?20)",
        kSummaryColumns, kBlobColumns);
    Statement s(db, sql.c_str());
    if (!s.status().ok()) return s.status();
    s.BindText(1, m.id);
    s.BindText(2, m.key_text);
    s.BindText(3, m.hull_id);
    s.BindText(4, m.hull_name);
    s.BindDouble(5, m.speed_m_s);
    s.BindDouble(6, m.heading_deg);
    s.BindText(7, m.sea_kind);
    s.BindDouble(8, m.hs_m);
    s.BindDouble(9, m.tp_s);
    s.BindDouble(10, m.duration_s);
    s.BindDouble(11, m.time_step_s);
    s.BindInt64(12, m.steps);
    s.BindInt64(13, m.channel_count);
    s.BindInt64(14, m.code_version);
    s.BindDouble(15, m.seconds);
    s.BindInt64(16, m.created_unix_ms);
    s.BindBlob(17, run.request);
    s.BindBlob(18, run.channels);
    s.BindBlob(19, run.statistics);
    s.BindBlob(20, run.values);
    absl::StatusOr<bool> row = s.Step();
    if (!row.ok()) return row.status();
    return s.changes() == 1;
  });
}

absl::StatusOr<std::string> RunStore::ResolveId(std::string_view id_or_prefix) {
  if (absl::Status st = ValidateIdText(id_or_prefix); !st.ok()) return st;
  return database_->WithConnection([&](sqlite3* db) {
    return ResolveIdPrefix(db,
                           "SELECT id FROM runs WHERE id LIKE ?1 || '%' AND status = 'finished' "
                           "ORDER BY id LIMIT 2",
                           id_or_prefix, "run");
  });
}

absl::StatusOr<RunRecordRow> RunStore::Get(std::string_view id_or_prefix) {
  absl::StatusOr<std::string> id = ResolveId(id_or_prefix);
  if (!id.ok()) return id.status();
  absl::StatusOr<std::optional<RunRecordRow>> row = Find(*id);
  if (!row.ok()) return row.status();
  if (!row->has_value()) return absl::NotFoundError(absl::StrFormat("run '%s' not found", *id));
  return std::move(**row);
}

absl::StatusOr<std::optional<RunRecordRow>> RunStore::Find(const std::string& id) {
  return database_->WithConnection([&](sqlite3* db) -> absl::StatusOr<std::optional<RunRecordRow>> {
    const std::string sql = absl::StrFormat(
        "SELECT %s, %s FROM runs WHERE id = ?1 AND status = 'finished'", kSummaryColumns,
        kBlobColumns);
    Statement s(db, sql.c_str());
    if (!s.status().ok()) return s.status();
    s.BindText(1, id);
    absl::StatusOr<bool> row = s.Step();
    if (!row.ok()) return row.status();
    if (!*row) return std::optional<RunRecordRow>();
    return std::optional<RunRecordRow>(ReadRow(s));
  });
}

absl::StatusOr<std::vector<RunSummaryRecord>> RunStore::List(const RunFilter& f) {
  // Column bounds in a fixed order; the values are bound by position, never spliced into SQL.
  struct Bound {
    const char* column;
    const char* op;
    std::optional<double> real;
    std::optional<std::int64_t> integer;
  };
  const std::vector<Bound> bounds = {
      {"speed_m_s", ">=", f.speed_min_m_s, std::nullopt},
      {"speed_m_s", "<=", f.speed_max_m_s, std::nullopt},
      {"heading_deg", ">=", f.heading_min_deg, std::nullopt},
      {"heading_deg", "<=", f.heading_max_deg, std::nullopt},
      {"hs_m", ">=", f.hs_min_m, std::nullopt},
      {"hs_m", "<=", f.hs_max_m, std::nullopt},
      {"tp_s", ">=", f.tp_min_s, std::nullopt},
      {"tp_s", "<=", f.tp_max_s, std::nullopt},
      {"created_unix_ms", ">=", std::nullopt, f.created_min_unix_ms},
      {"created_unix_ms", "<=", std::nullopt, f.created_max_unix_ms},
  };
  std::string sql =
      absl::StrFormat("SELECT %s FROM runs WHERE status = 'finished'", kSummaryColumns);
  int index = 1;
  if (f.hull_id) absl::StrAppend(&sql, " AND hull_id = ?", index++);
  for (const Bound& b : bounds) {
    if (b.real || b.integer) absl::StrAppend(&sql, " AND ", b.column, " ", b.op, " ?", index++);
  }
  absl::StrAppend(&sql, " ORDER BY created_unix_ms DESC, id LIMIT ?", index);
  return database_->WithConnection(
      [&](sqlite3* db) -> absl::StatusOr<std::vector<RunSummaryRecord>> {
        Statement s(db, sql.c_str());
        if (!s.status().ok()) return s.status();
        int i = 1;
        if (f.hull_id) s.BindText(i++, *f.hull_id);
        for (const Bound& b : bounds) {
          if (b.real) s.BindDouble(i++, *b.real);
          if (b.integer) s.BindInt64(i++, *b.integer);
        }
        s.BindInt64(i, f.limit);
        std::vector<RunSummaryRecord> runs;
        while (true) {
          absl::StatusOr<bool> row = s.Step();
          if (!row.ok()) return row.status();
          if (!*row) break;
          runs.push_back(ReadSummary(s));
        }
        return runs;
      });
}

}  // namespace seaway::storage
