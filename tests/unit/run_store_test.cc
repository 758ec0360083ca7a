// The SQLite records of finished runs: insert once, look up by id or prefix, filters, a values
// blob of the wrong size refused, only 'finished' rows accepted by the schema, and the migration
// of a schema-2 file.
#include "storage/run_store.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <memory>
#include <string>

#include "storage/database.h"
#include "tests/support/temp_dir.h"

namespace seaway::storage {
namespace {

using ::testing::HasSubstr;
using test_support::TempDir;

RunRecordRow Row(char id, double u, double heading, double hs, double tp, std::int64_t created) {
  RunRecordRow r;
  r.summary.id = std::string(64, id);
  r.summary.key_text = std::string("key ") + id;
  r.summary.hull_id = std::string(64, 'e');
  r.summary.hull_name = "PHF";
  r.summary.speed_m_s = u;
  r.summary.heading_deg = heading;
  r.summary.sea_kind = "jonswap";
  r.summary.hs_m = hs;
  r.summary.tp_s = tp;
  r.summary.duration_s = 0.1;
  r.summary.time_step_s = 0.05;
  r.summary.steps = 2;
  r.summary.channel_count = 2;
  r.summary.code_version = 1;
  r.summary.seconds = 1.5;
  r.summary.created_unix_ms = created;
  r.request = std::string("req\0x", 5);
  r.channels = "ch";
  r.statistics = "st";
  r.values = std::string(3 * 2 * 8, '\x01');
  return r;
}

class RunStoreTest : public ::testing::Test {
 protected:
  void SetUp() override {
    auto db = Database::Open(dir_.File("seaway.sqlite"));
    ASSERT_TRUE(db.ok()) << db.status();
    db_ = std::move(*db);
    store_ = std::make_unique<RunStore>(db_.get());
  }
  TempDir dir_{"seaway-runstore"};
  std::unique_ptr<Database> db_;
  std::unique_ptr<RunStore> store_;
};

TEST_F(RunStoreTest, InsertsOnceAndReadsBackEveryColumn) {
  const RunRecordRow r = Row('a', 12.5, 180, 3.5, 7.8, 1000);
  ASSERT_EQ(store_->Insert(r).value(), true);
  EXPECT_EQ(store_->Insert(r).value(), false);  // already stored: unchanged
  absl::StatusOr<RunRecordRow> got = store_->Get("aaaaaaaa");
  ASSERT_TRUE(got.ok()) << got.status();
  EXPECT_EQ(got->summary.id, r.summary.id);
  EXPECT_EQ(got->summary.hull_name, "PHF");
  EXPECT_EQ(got->summary.speed_m_s, 12.5);
  EXPECT_EQ(got->summary.steps, 2);
  EXPECT_EQ(got->summary.created_unix_ms, 1000);
  EXPECT_EQ(got->request, r.request);  // blobs byte for byte, NULs included
  EXPECT_EQ(got->values, r.values);
  absl::StatusOr<std::optional<RunRecordRow>> missing = store_->Find(std::string(64, 'b'));
  ASSERT_TRUE(missing.ok());
  EXPECT_FALSE(missing->has_value());
  EXPECT_EQ(store_->Get("bbbbbbbb").status().code(), absl::StatusCode::kNotFound);
  EXPECT_EQ(store_->Get("xyz").status().code(), absl::StatusCode::kInvalidArgument);
}

TEST_F(RunStoreTest, RefusesValuesOfTheWrongSize) {
  RunRecordRow r = Row('a', 1, 180, 1, 1, 1);
  r.values.pop_back();
  EXPECT_THAT(std::string(store_->Insert(r).status().message()), HasSubstr("expected (2 + 1) x 2"));
  EXPECT_FALSE(store_->Find(r.summary.id)->has_value());
}

TEST_F(RunStoreTest, SchemaAcceptsOnlyFinishedRuns) {
  const int rc = db_->WithConnection([](sqlite3* db) {
    return sqlite3_exec(db,
                        "INSERT INTO runs VALUES ('x', 'k', 'running', 'h', 'n', 0, 0, 'regular', "
                        "0, 0, 0, 0, 0, 1, 1, 0, 0, x'', x'', x'', x'')",
                        nullptr, nullptr, nullptr);
  });
  EXPECT_NE(rc, SQLITE_OK);
}

TEST_F(RunStoreTest, AmbiguousPrefixIsRefused) {
  RunRecordRow a = Row('a', 1, 180, 1, 1, 1), b = Row('a', 1, 180, 1, 1, 2);
  b.summary.id = std::string(63, 'a') + "b";
  ASSERT_TRUE(store_->Insert(a).ok());
  ASSERT_TRUE(store_->Insert(b).ok());
  EXPECT_THAT(std::string(store_->Get("aaaaaaaa").status().message()), HasSubstr("ambiguous"));
  EXPECT_TRUE(store_->Get(b.summary.id).ok());
}

TEST_F(RunStoreTest, ListsNewestFirstWithInclusiveBounds) {
  ASSERT_TRUE(store_->Insert(Row('a', 10, 180, 2, 7, 100)).ok());
  ASSERT_TRUE(store_->Insert(Row('b', 20, 150, 3, 8, 200)).ok());
  ASSERT_TRUE(store_->Insert(Row('c', 30, 180, 4, 9, 300)).ok());
  auto ids = [&](const RunFilter& f) {
    std::string s;
    const absl::StatusOr<std::vector<RunSummaryRecord>> list = store_->List(f);
    EXPECT_TRUE(list.ok()) << list.status();
    for (const RunSummaryRecord& r : list.value()) s += r.id[0];
    return s;
  };
  EXPECT_EQ(ids({}), "cba");
  RunFilter f;
  f.speed_min_m_s = 20;
  EXPECT_EQ(ids(f), "cb");
  f = {};
  f.heading_min_deg = 180;
  f.heading_max_deg = 180;
  EXPECT_EQ(ids(f), "ca");
  f = {};
  f.hs_min_m = 2.5;
  f.hs_max_m = 3.5;
  EXPECT_EQ(ids(f), "b");
  f = {};
  f.tp_max_s = 8;
  EXPECT_EQ(ids(f), "ba");
  f = {};
  f.created_min_unix_ms = 200;
  f.created_max_unix_ms = 200;
  EXPECT_EQ(ids(f), "b");
  f = {};
  f.hull_id = std::string(64, 'e');
  f.limit = 2;
  EXPECT_EQ(ids(f), "cb");
  f.hull_id = std::string(64, 'f');
  EXPECT_EQ(ids(f), "");
}

TEST(RunStoreMigrationTest, SchemaTwoFileGainsTheRunsTable) {
  TempDir dir("seaway-runmig");
  const std::string path = dir.File("old.sqlite");
  {
    auto db = Database::Open(path);  // current schema, then wind it back to v2
    ASSERT_TRUE(db.ok());
    (*db)->WithConnection([](sqlite3* raw) {
      return sqlite3_exec(raw, "DROP TABLE calm_water; DROP TABLE runs; PRAGMA user_version = 2;", nullptr, nullptr,
                          nullptr);
    });
  }
  auto db = Database::Open(path);
  ASSERT_TRUE(db.ok()) << db.status();
  EXPECT_EQ((*db)->schema_version(), Database::CurrentSchemaVersion());
  RunStore store(db->get());
  EXPECT_TRUE(store.Insert(Row('a', 1, 180, 1, 1, 1)).ok());
}

}  // namespace
}  // namespace seaway::storage
