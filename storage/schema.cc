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
      // 2: influence tables' metadata; the tables themselves are files under <data>/tables/.
      R"sql(
        CREATE TABLE influence_tables (
          key             TEXT PRIMARY KEY NOT NULL,  -- canonical key text (server-defined)
          hull_id         TEXT NOT NULL,              -- full hull id (hulls.id)
          speed_m_s       REAL NOT NULL,              -- U
          time_step_s     REAL NOT NULL,              -- dt
          memory_steps    INTEGER NOT NULL,           -- K
          gravity_m_s2    REAL NOT NULL,              -- g
          code_version    INTEGER NOT NULL,           -- the server's table code version
          file_name       TEXT NOT NULL,              -- relative to the data directory
          bytes           INTEGER NOT NULL,           -- file size
          build_seconds   REAL NOT NULL,              -- wall time of the build
          created_unix_ms INTEGER NOT NULL
        ) STRICT;
        CREATE INDEX influence_tables_by_hull ON influence_tables (hull_id);
      )sql",
      // 3: finished seakeeping runs, keyed by SHA-256 of the canonical request and code versions.
      // A row is written in one transaction when the run has finished; nothing else is stored.
      R"sql(
        CREATE TABLE runs (
          id              TEXT PRIMARY KEY NOT NULL,  -- SHA-256 hex of the key text
          key_text        TEXT NOT NULL,              -- canonical request + code versions
          status          TEXT NOT NULL CHECK (status = 'finished'),
          hull_id         TEXT NOT NULL,              -- full hull id (hulls.id)
          hull_name       TEXT NOT NULL,              -- the hull's name when the run was made
          speed_m_s       REAL NOT NULL,              -- U
          heading_deg     REAL NOT NULL,
          sea_kind        TEXT NOT NULL,              -- "regular", "jonswap", "table"
          hs_m            REAL NOT NULL,              -- 2a (regular) or 4 sqrt(m0)
          tp_s            REAL NOT NULL,              -- T (regular) or 2 pi / omega_p
          duration_s      REAL NOT NULL,
          time_step_s     REAL NOT NULL,              -- dt
          steps           INTEGER NOT NULL,           -- rows - 1
          channel_count   INTEGER NOT NULL,
          code_version    INTEGER NOT NULL,           -- the server's run code version
          seconds         REAL NOT NULL,              -- wall time of the integration
          created_unix_ms INTEGER NOT NULL,
          request         BLOB NOT NULL,              -- serialised canonical request
          channels        BLOB NOT NULL,              -- serialised channel list
          statistics      BLOB NOT NULL,              -- serialised statistics table
          vals            BLOB NOT NULL               -- (steps + 1) x channels float64, LE
        ) STRICT;
        CREATE INDEX runs_by_hull ON runs (hull_id, created_unix_ms);
        CREATE INDEX runs_by_created ON runs (created_unix_ms, id);
      )sql",
      // 4: finished calm-water attitudes, one row per (hull, U, dt, K, g, rho, code version),
      // keyed by SHA-256 of that key text; the result is a serialised wire message.
      R"sql(
        CREATE TABLE calm_water (
          id              TEXT PRIMARY KEY NOT NULL,  -- SHA-256 hex of the key text
          key_text        TEXT NOT NULL,
          hull_id         TEXT NOT NULL,              -- full hull id (hulls.id)
          speed_m_s       REAL NOT NULL,
          time_step_s     REAL NOT NULL,
          memory_steps    INTEGER NOT NULL,
          code_version    INTEGER NOT NULL,           -- the server's calm-water code version
          trim_deg        REAL NOT NULL,              -- positive bow down
          rise_of_cog_m   REAL NOT NULL,              -- positive up
          seconds         REAL NOT NULL,              -- wall time of the computation
          created_unix_ms INTEGER NOT NULL,
          result          BLOB NOT NULL               -- serialised result
        ) STRICT;
        CREATE INDEX calm_water_by_hull ON calm_water (hull_id, speed_m_s);
      )sql",
  };
  return kMigrations;
}

}  // namespace seaway::storage
