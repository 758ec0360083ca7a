// The calm_water table: a result round-trips, a second insert of the same id changes nothing,
// an unknown id is absent, a malformed id is refused, and a schema-3 file gains the table.
#include "storage/calm_water_store.h"

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <string>

#include "storage/database.h"
#include "tests/support/temp_dir.h"

namespace seaway::storage {
namespace {

using test_support::TempDir;

CalmWaterRow Row(char id, double trim_deg) {
  CalmWaterRow r;
  r.id = std::string(64, id);
  r.key_text = "seaway.calm_water code=1 hull=...";
  r.hull_id = std::string(64, 'e');
  r.speed_m_s = 12.86;
  r.time_step_s = 0.05;
  r.memory_steps = 100;
  r.code_version = 1;
  r.trim_deg = trim_deg;
  r.rise_of_cog_m = -0.1;
  r.seconds = 3.5;
  r.created_unix_ms = 1700000000000;
  r.result = std::string("\x01\x00\x02", 3);
  return r;
}

TEST(CalmWaterStoreTest, RoundTripsAndKeepsTheFirstInsert) {
  TempDir dir("seaway-calm");
  auto db = Database::Open(dir.File("seaway.sqlite"));
  ASSERT_TRUE(db.ok()) << db.status();
  CalmWaterStore store(db->get());
  absl::StatusOr<bool> first = store.Insert(Row('a', 1.5));
  ASSERT_TRUE(first.ok()) << first.status();
  EXPECT_TRUE(*first);
  absl::StatusOr<bool> again = store.Insert(Row('a', 9.0));
  ASSERT_TRUE(again.ok());
  EXPECT_FALSE(*again);
  auto found = store.Find(std::string(64, 'a'));
  ASSERT_TRUE(found.ok() && found->has_value());
  EXPECT_EQ((*found)->trim_deg, 1.5);
  EXPECT_EQ((*found)->memory_steps, 100);
  EXPECT_EQ((*found)->result, std::string("\x01\x00\x02", 3));
  auto missing = store.Find(std::string(64, 'b'));
  ASSERT_TRUE(missing.ok());
  EXPECT_FALSE(missing->has_value());
  EXPECT_EQ(store.Insert(Row('A', 1.0)).status().code(), absl::StatusCode::kInvalidArgument);
}

TEST(CalmWaterStoreTest, SchemaThreeFileGainsTheTable) {
  TempDir dir("seaway-calmmig");
  const std::string path = dir.File("old.sqlite");
  {
    auto db = Database::Open(path);  // current schema, then wind it back to v3
    ASSERT_TRUE(db.ok());
    (*db)->WithConnection([](sqlite3* raw) {
      return sqlite3_exec(raw, "DROP TABLE calm_water; PRAGMA user_version = 3;", nullptr,
                          nullptr, nullptr);
    });
  }
  auto db = Database::Open(path);
  ASSERT_TRUE(db.ok()) << db.status();
  EXPECT_EQ((*db)->schema_version(), Database::CurrentSchemaVersion());
  CalmWaterStore store(db->get());
  EXPECT_TRUE(store.Insert(Row('c', 0.5)).ok());
}

}  // namespace
}  // namespace seaway::storage
