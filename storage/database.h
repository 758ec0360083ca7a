#pragma once
// One SQLite database file with a versioned schema. Opening applies every pending migration
// (storage/schema.cc) in one transaction, so a file is always at a known version; a file
// written by a newer Seaway is refused rather than modified. WAL journal mode; one connection
// per process, serialised by a mutex (SQLite's own locking covers other processes).

#include <memory>
#include <string>

#include "absl/base/thread_annotations.h"
#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/synchronization/mutex.h"

struct sqlite3;

namespace seaway::storage {

class Database {
 public:
  // Opens (creating if needed) the database at `path` and migrates it to the current schema.
  static absl::StatusOr<std::unique_ptr<Database>> Open(const std::string& path);
  ~Database();
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  // The schema version this build writes (the number of migrations).
  static int CurrentSchemaVersion();
  int schema_version() const { return schema_version_; }
  const std::string& path() const { return path_; }

  // Runs `fn(sqlite3*)` with exclusive use of the connection.
  template <typename Fn>
  auto WithConnection(Fn&& fn) {
    absl::MutexLock lock(&mutex_);
    return fn(db_);
  }

  // Runs `PRAGMA integrity_check`; OK when SQLite answers "ok".
  absl::Status CheckIntegrity();

 private:
  Database(sqlite3* db, std::string path) : db_(db), path_(std::move(path)) {}
  absl::Status Migrate();

  absl::Mutex mutex_;
  sqlite3* db_ ABSL_GUARDED_BY(mutex_) ABSL_PT_GUARDED_BY(mutex_);
  std::string path_;
  int schema_version_ = 0;
};

// Executes SQL text without results (several statements allowed); the error names the SQL.
absl::Status ExecSql(sqlite3* db, const char* sql);

}  // namespace seaway::storage
