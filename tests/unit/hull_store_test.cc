// The SQLite hull store: content-keyed inserts, prefix lookups, persistence, schema versions.
#include "storage/hull_store.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <memory>
#include <string>
#include <utility>

#include "storage/content_hash.h"
#include "storage/database.h"
#include "tests/support/status_matchers.h"
#include "tests/support/temp_dir.h"

namespace seaway::storage {
namespace {

using test_support::IsErrorWithMessage;
using test_support::TempDir;
using ::testing::HasSubstr;

HullRecord MakeRecord(const std::string& content, std::int64_t created) {
  HullRecord r;
  r.id = Sha256Hex(content);
  r.name = "hull " + content;
  r.source = "builtin:" + content;
  r.created_unix_ms = created;
  r.surface = std::string("\0surface", 8) + content;
  r.record = "record " + content;
  return r;
}

TEST(ContentHashTest, MatchesFips180TestVector) {
  // FIPS 180-2, appendix B.1: SHA-256("abc").
  EXPECT_EQ(Sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

TEST(ContentHashTest, PartsAreLengthPrefixed) {
  ContentHasher a, b;
  a.AddPart("ab");
  a.AddPart("c");
  b.AddPart("a");
  b.AddPart("bc");
  EXPECT_NE(a.HexDigest(), b.HexDigest());
}

// A fresh database file in its own temporary directory, with a store on it.
class HullStoreTest : public ::testing::Test {
 protected:
  void SetUp() override { Reopen(); }

  // Closes the store and the database, if open, and opens the database file again.
  void Reopen() {
    store_.reset();
    db_.reset();
    auto db = Database::Open(dir_.File("seaway.sqlite"));
    ASSERT_TRUE(db.ok()) << db.status();
    db_ = std::move(*db);
    store_ = std::make_unique<HullStore>(db_.get());
  }

  TempDir dir_;
  std::unique_ptr<Database> db_;
  std::unique_ptr<HullStore> store_;
};

TEST_F(HullStoreTest, InsertIsIdempotentAndKeepsTheFirstRecord) {
  HullRecord first = MakeRecord("phf", 1);
  ASSERT_EQ(*store_->Insert(first), true);
  HullRecord again = first;
  again.name = "another name";
  EXPECT_EQ(*store_->Insert(again), false);
  auto got = store_->Get(first.id);
  ASSERT_TRUE(got.ok()) << got.status();
  EXPECT_EQ(got->name, first.name);
  EXPECT_EQ(got->surface, first.surface);  // blobs with NUL bytes survive
}

TEST_F(HullStoreTest, FindsByUniquePrefixAndRejectsBadIds) {
  HullRecord r = MakeRecord("axe", 1);
  ASSERT_TRUE(store_->Insert(r).ok());
  auto got = store_->Get(r.id.substr(0, 8));
  ASSERT_TRUE(got.ok()) << got.status();
  EXPECT_EQ(got->id, r.id);
  EXPECT_EQ(store_->Get("0123456789abcdef").status().code(), absl::StatusCode::kNotFound);
  EXPECT_THAT(store_->Get("abc"), IsErrorWithMessage(HasSubstr("prefix of 8")));
  EXPECT_THAT(store_->Get("ZZZZZZZZ"), IsErrorWithMessage(HasSubstr("hex")));
  // '%' or '_' must not act as LIKE wildcards.
  EXPECT_EQ(store_->Get("%%%%%%%%").status().code(), absl::StatusCode::kInvalidArgument);
}

TEST_F(HullStoreTest, ListsOldestFirstAndDeletes) {
  ASSERT_TRUE(store_->Insert(MakeRecord("b", 20)).ok());
  ASSERT_TRUE(store_->Insert(MakeRecord("a", 10)).ok());
  auto list = store_->List();
  ASSERT_TRUE(list.ok()) << list.status();
  ASSERT_EQ(list->size(), 2u);
  EXPECT_EQ((*list)[0].created_unix_ms, 10);
  auto deleted = store_->Delete((*list)[0].id);
  ASSERT_TRUE(deleted.ok()) << deleted.status();
  EXPECT_EQ(store_->Delete(*deleted).status().code(), absl::StatusCode::kNotFound);
  EXPECT_EQ(store_->List()->size(), 1u);
}

TEST_F(HullStoreTest, PersistsAcrossReopen) {
  const HullRecord r = MakeRecord("wigley", 5);
  ASSERT_TRUE(store_->Insert(r).ok());
  ASSERT_NO_FATAL_FAILURE(Reopen());
  EXPECT_EQ(db_->schema_version(), Database::CurrentSchemaVersion());
  EXPECT_TRUE(db_->CheckIntegrity().ok());
  auto got = store_->Get(r.id);
  ASSERT_TRUE(got.ok()) << got.status();
  EXPECT_EQ(got->record, r.record);
}

TEST(DatabaseTest, RefusesANewerSchemaWithoutTouchingIt) {
  TempDir dir;
  const std::string path = dir.File("future.sqlite");
  {
    sqlite3* raw = nullptr;
    ASSERT_EQ(sqlite3_open(path.c_str(), &raw), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(raw, "PRAGMA user_version = 999", nullptr, nullptr, nullptr), SQLITE_OK);
    sqlite3_close(raw);
  }
  auto db = Database::Open(path);
  ASSERT_THAT(db, IsErrorWithMessage(HasSubstr("schema version 999")));
  EXPECT_EQ(db.status().code(), absl::StatusCode::kFailedPrecondition);
}

TEST(DatabaseTest, ReportsAnUnopenablePath) {
  ASSERT_THAT(Database::Open("/nonexistent-dir-for-seaway/x.sqlite"),
              IsErrorWithMessage(HasSubstr("/nonexistent-dir-for-seaway")));
}

}  // namespace
}  // namespace seaway::storage
