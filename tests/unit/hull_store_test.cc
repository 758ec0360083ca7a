// The SQLite hull store: content-keyed inserts, prefix lookups, persistence, schema versions.
#include <sqlite3.h>

#include <filesystem>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "storage/content_hash.h"
#include "storage/database.h"
#include "storage/hull_store.h"

namespace seaway::storage {
namespace {

using ::testing::HasSubstr;

class TempDir {
 public:
  TempDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "seaway-test-XXXXXX").string();
    path_ = mkdtemp(pattern.data());
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  std::string File(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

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
  EXPECT_EQ(Sha256Hex("abc"),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

TEST(ContentHashTest, PartsAreLengthPrefixed) {
  ContentHasher a, b;
  a.AddPart("ab");
  a.AddPart("c");
  b.AddPart("a");
  b.AddPart("bc");
  EXPECT_NE(a.HexDigest(), b.HexDigest());
}

TEST(HullStoreTest, InsertIsIdempotentAndKeepsTheFirstRecord) {
  TempDir dir;
  auto db = Database::Open(dir.File("seaway.sqlite"));
  ASSERT_TRUE(db.ok()) << db.status();
  HullStore store(db->get());
  HullRecord first = MakeRecord("phf", 1);
  ASSERT_EQ(*store.Insert(first), true);
  HullRecord again = first;
  again.name = "another name";
  EXPECT_EQ(*store.Insert(again), false);
  auto got = store.Get(first.id);
  ASSERT_TRUE(got.ok()) << got.status();
  EXPECT_EQ(got->name, first.name);
  EXPECT_EQ(got->surface, first.surface);  // blobs with NUL bytes survive
}

TEST(HullStoreTest, FindsByUniquePrefixAndRejectsBadIds) {
  TempDir dir;
  auto db = Database::Open(dir.File("seaway.sqlite"));
  ASSERT_TRUE(db.ok()) << db.status();
  HullStore store(db->get());
  HullRecord r = MakeRecord("axe", 1);
  ASSERT_TRUE(store.Insert(r).ok());
  auto got = store.Get(r.id.substr(0, 8));
  ASSERT_TRUE(got.ok()) << got.status();
  EXPECT_EQ(got->id, r.id);
  EXPECT_EQ(store.Get("0123456789abcdef").status().code(), absl::StatusCode::kNotFound);
  EXPECT_THAT(std::string(store.Get("abc").status().message()), HasSubstr("prefix of 8"));
  EXPECT_THAT(std::string(store.Get("ZZZZZZZZ").status().message()), HasSubstr("hex"));
  // '%' or '_' must not act as LIKE wildcards.
  EXPECT_EQ(store.Get("%%%%%%%%").status().code(), absl::StatusCode::kInvalidArgument);
}

TEST(HullStoreTest, ListsOldestFirstAndDeletes) {
  TempDir dir;
  auto db = Database::Open(dir.File("seaway.sqlite"));
  ASSERT_TRUE(db.ok()) << db.status();
  HullStore store(db->get());
  ASSERT_TRUE(store.Insert(MakeRecord("b", 20)).ok());
  ASSERT_TRUE(store.Insert(MakeRecord("a", 10)).ok());
  auto list = store.List();
  ASSERT_TRUE(list.ok()) << list.status();
  ASSERT_EQ(list->size(), 2u);
  EXPECT_EQ((*list)[0].created_unix_ms, 10);
  auto deleted = store.Delete((*list)[0].id);
  ASSERT_TRUE(deleted.ok()) << deleted.status();
  EXPECT_EQ(store.Delete(*deleted).status().code(), absl::StatusCode::kNotFound);
  EXPECT_EQ(store.List()->size(), 1u);
}

TEST(HullStoreTest, PersistsAcrossReopen) {
  TempDir dir;
  const HullRecord r = MakeRecord("wigley", 5);
  {
    auto db = Database::Open(dir.File("seaway.sqlite"));
    ASSERT_TRUE(db.ok()) << db.status();
    HullStore store(db->get());
    ASSERT_TRUE(store.Insert(r).ok());
  }
  auto db = Database::Open(dir.File("seaway.sqlite"));
  ASSERT_TRUE(db.ok()) << db.status();
  EXPECT_EQ((*db)->schema_version(), Database::CurrentSchemaVersion());
  EXPECT_TRUE((*db)->CheckIntegrity().ok());
  HullStore store(db->get());
  auto got = store.Get(r.id);
  ASSERT_TRUE(got.ok()) << got.status();
  EXPECT_EQ(got->record, r.record);
}

TEST(DatabaseTest, RefusesANewerSchemaWithoutTouchingIt) {
  TempDir dir;
  const std::string path = dir.File("future.sqlite");
  {
    sqlite3* raw = nullptr;
    ASSERT_EQ(sqlite3_open(path.c_str(), &raw), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(raw, "PRAGMA user_version = 999", nullptr, nullptr, nullptr),
              SQLITE_OK);
    sqlite3_close(raw);
  }
  auto db = Database::Open(path);
  ASSERT_FALSE(db.ok());
  EXPECT_EQ(db.status().code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_THAT(std::string(db.status().message()), HasSubstr("schema version 999"));
}

TEST(DatabaseTest, ReportsAnUnopenablePath) {
  auto db = Database::Open("/nonexistent-dir-for-seaway/x.sqlite");
  ASSERT_FALSE(db.ok());
  EXPECT_THAT(std::string(db.status().message()), HasSubstr("/nonexistent-dir-for-seaway"));
}

}  // namespace
}  // namespace seaway::storage
