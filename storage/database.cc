#include "storage/database.h"

#include <sqlite3.h>

#include <utility>

#include "absl/strings/str_format.h"
#include "storage/schema.h"

namespace seaway::storage {
namespace {

absl::Status SqliteError(sqlite3* db, const std::string& what) {
  return absl::InternalError(
      absl::StrFormat("sqlite: %s: %s", what, db != nullptr ? sqlite3_errmsg(db) : "no handle"));
}

absl::StatusOr<int> UserVersion(sqlite3* db) {
  sqlite3_stmt* stmt = nullptr;
  if (sqlite3_prepare_v2(db, "PRAGMA user_version", -1, &stmt, nullptr) != SQLITE_OK) {
    return SqliteError(db, "reading the schema version");
  }
  int version = -1;
  if (sqlite3_step(stmt) == SQLITE_ROW) version = sqlite3_column_int(stmt, 0);
  sqlite3_finalize(stmt);
  if (version < 0) return SqliteError(db, "reading the schema version");
  return version;
}

}  // namespace

absl::Status ExecSql(sqlite3* db, const char* sql) {
  char* message = nullptr;
  if (sqlite3_exec(db, sql, nullptr, nullptr, &message) != SQLITE_OK) {
    std::string text = message != nullptr ? message : "unknown error";
    sqlite3_free(message);
    return absl::InternalError(absl::StrFormat("sqlite: %s (in: %.60s)", text, sql));
  }
  return absl::OkStatus();
}

int Database::CurrentSchemaVersion() { return static_cast<int>(SchemaMigrations().size()); }

absl::StatusOr<std::unique_ptr<Database>> Database::Open(const std::string& path) {
  sqlite3* db = nullptr;
  const int flags = SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_FULLMUTEX;
  if (sqlite3_open_v2(path.c_str(), &db, flags, nullptr) != SQLITE_OK) {
    absl::Status s = absl::UnavailableError(absl::StrFormat(
        "cannot open database '%s': %s", path, db != nullptr ? sqlite3_errmsg(db) : "no memory"));
    sqlite3_close(db);
    return s;
  }
  std::unique_ptr<Database> database(new Database(db, path));
  sqlite3_busy_timeout(db, 5000);
  if (absl::Status s = ExecSql(db,
                               "PRAGMA journal_mode=WAL; PRAGMA synchronous=FULL;"
                               "PRAGMA foreign_keys=ON;");
      !s.ok()) {
    return absl::UnavailableError(
        absl::StrFormat("database '%s' is not usable: %s", path, s.message()));
  }
  if (absl::Status s = database->Migrate(); !s.ok()) return s;
  return database;
}

Database::~Database() {
  absl::MutexLock lock(&mutex_);
  sqlite3_close(db_);
}

absl::Status Database::Migrate() {
  absl::MutexLock lock(&mutex_);
  absl::StatusOr<int> version = UserVersion(db_);
  if (!version.ok()) return version.status();
  const int target = CurrentSchemaVersion();
  if (*version > target) {
    return absl::FailedPreconditionError(absl::StrFormat(
        "database '%s' has schema version %d, newer than this Seaway understands (%d); "
        "refusing to touch it",
        path_, *version, target));
  }
  if (*version < target) {
    if (absl::Status s = ExecSql(db_, "BEGIN IMMEDIATE"); !s.ok()) return s;
    for (int v = *version; v < target; ++v) {
      absl::Status s = ExecSql(db_, SchemaMigrations()[static_cast<std::size_t>(v)]);
      if (!s.ok()) {
        ExecSql(db_, "ROLLBACK").IgnoreError();
        return absl::InternalError(
            absl::StrFormat("migration to schema version %d failed: %s", v + 1, s.message()));
      }
    }
    const std::string set_version = absl::StrFormat("PRAGMA user_version = %d", target);
    if (absl::Status s = ExecSql(db_, set_version.c_str()); !s.ok()) {
      ExecSql(db_, "ROLLBACK").IgnoreError();
      return s;
    }
    if (absl::Status s = ExecSql(db_, "COMMIT"); !s.ok()) return s;
  }
  schema_version_ = target;
  return absl::OkStatus();
}

absl::Status Database::CheckIntegrity() {
  return WithConnection([&](sqlite3* db) -> absl::Status {
    sqlite3_stmt* stmt = nullptr;
    if (sqlite3_prepare_v2(db, "PRAGMA integrity_check", -1, &stmt, nullptr) != SQLITE_OK) {
      return SqliteError(db, "integrity check");
    }
    std::string answer;
    if (sqlite3_step(stmt) == SQLITE_ROW) {
      answer = reinterpret_cast<const char*>(sqlite3_column_text(stmt, 0));
    }
    sqlite3_finalize(stmt);
    if (answer != "ok") {
      return absl::DataLossError(absl::StrFormat("database '%s' integrity: %s", path_, answer));
    }
    return absl::OkStatus();
  });
}

}  // namespace seaway::storage
