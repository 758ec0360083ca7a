#include "storage/schema.h"

namespace seaway::storage {

const std::vector<const char*>& SchemaMigrations() {
  static const std::vector<const char*> kMigrations = {
      // 1: hulls, keyed by the content hash of their mesh and settings.
      R"sql(
        CREATE TABLE hulls (
          id              TEXT PRIMARY KEY NOT NULL,  -- SHA-256 hex of mesh + settings
          name            TEXT NOT NULL,
          source          TEXT NOT NULL,              -- "builtin:<spec>" or "mesh:<fmt>:<file>"
          created_unix_ms INTEGER NOT NULL,
          surface         BLOB NOT NULL,              -- encoded hull surface (core mesh codec)
          record          BLOB NOT NULL               -- serialised summary (server-defined)
        ) STRICT;
        CREATE INDEX hulls_by_created ON hulls (created_unix_ms, id);
      )sql",
  };
  return kMigrations;
}

}  // namespace seaway::storage
