// The table registry on a real SQLite file and data directory: build, reuse in memory, reload
// after a "restart" (a new registry), rebuild of a damaged file, one shared build for
// concurrent requests, failed builds not cached. A small hemisphere keeps each build well
// under a second.
#include "server/table_registry.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "server/hull_registry.h"
#include "storage/database.h"
#include "storage/hull_store.h"
#include "tests/support/status_matchers.h"
#include "tests/support/temp_dir.h"

namespace seaway::server {
namespace {

using ::testing::HasSubstr;

class TableRegistryTest : public ::testing::Test {
 protected:
  void SetUp() override {
    auto db = storage::Database::Open(dir_.File("seaway.sqlite"));
    ASSERT_TRUE(db.ok()) << db.status();
    db_ = std::move(*db);
    hulls_ = std::make_unique<storage::HullStore>(db_.get());
    records_ = std::make_unique<storage::TableStore>(db_.get());
    HullRegistry registry(hulls_.get(), HullLimits{});
    v1::RegisterHullRequest r;
    r.set_name("hemi");
    r.set_builtin_spec("hemisphere:radius=1,panels=40");
    auto registered = registry.Register(r);
    ASSERT_TRUE(registered.ok()) << registered.status();
    auto hull = LoadStoredHull(*hulls_, registered->hull().id().substr(0, 10));
    ASSERT_TRUE(hull.ok()) << hull.status();
    hull_ = std::move(*hull);
    request_.hull_id = hull_.id;
    request_.speed_m_s = 0.5;
    request_.time_step_s = 0.5;
    request_.memory_steps = 3;
  }

  std::unique_ptr<TableRegistry> NewRegistry(TableRegistryOptions options = {}) {
    options.threads = 1;
    return std::make_unique<TableRegistry>(records_.get(), dir_.path().string(), options);
  }
  std::string TablePath(const PreparedTables& p) const { return dir_.File(p.file_name); }

  test_support::TempDir dir_{"seaway-treg"};
  std::unique_ptr<storage::Database> db_;
  std::unique_ptr<storage::HullStore> hulls_;
  std::unique_ptr<storage::TableStore> records_;
  StoredHull hull_;
  TableRequest request_;
};

TEST_F(TableRegistryTest, BuildsOnceThenServesFromMemory) {
  auto registry = NewRegistry();
  std::vector<ProgressSnapshot> seen;
  auto first = registry->Prepare(hull_, request_, [&](const ProgressSnapshot& s) {
    seen.push_back(s);
    return true;
  });
  ASSERT_TRUE(first.ok()) << first.status();
  EXPECT_EQ(first->origin, TableOrigin::kNewlyBuilt);
  EXPECT_EQ(first->tables->options().lags, 3);
  EXPECT_TRUE(first->tables->mapped());  // written, then mapped back
  ASSERT_FALSE(seen.empty());
  for (std::size_t i = 1; i < seen.size(); ++i) EXPECT_GE(seen[i].fraction, seen[i - 1].fraction);
  EXPECT_EQ(seen.back().fraction, 1.0);

  // The file lies under <data>/tables/ and its record says so.
  const std::filesystem::path file = TablePath(*first);
  EXPECT_EQ(file.parent_path(), dir_.path() / "tables");
  ASSERT_TRUE(std::filesystem::exists(file));
  auto record = records_->Find(first->key.Text());
  ASSERT_TRUE(record.ok() && record->has_value());
  EXPECT_EQ((*record)->file_name, first->file_name);
  EXPECT_EQ((*record)->bytes, static_cast<std::int64_t>(std::filesystem::file_size(file)));
  EXPECT_EQ((*record)->hull_id, hull_.id);
  EXPECT_EQ((*record)->memory_steps, 3);
  EXPECT_EQ((*record)->speed_m_s, 0.5);

  auto second = registry->Prepare(hull_, request_);
  ASSERT_TRUE(second.ok()) << second.status();
  EXPECT_EQ(second->origin, TableOrigin::kAlreadyBuilt);
  EXPECT_EQ(second->tables, first->tables);  // the same object, not a copy
  EXPECT_EQ(registry->size(), 1u);
}

TEST_F(TableRegistryTest, ANewRegistryLoadsTheRecordedFile) {
  auto built = NewRegistry()->Prepare(hull_, request_);
  ASSERT_TRUE(built.ok()) << built.status();
  auto loaded = NewRegistry()->Prepare(hull_, request_);
  ASSERT_TRUE(loaded.ok()) << loaded.status();
  EXPECT_EQ(loaded->origin, TableOrigin::kLoadedFromFile);
  EXPECT_TRUE(loaded->tables->mapped());
  EXPECT_EQ(loaded->build_seconds, built->build_seconds);  // from the record
  EXPECT_EQ(loaded->tables->memory_bytes(), built->tables->memory_bytes());
  EXPECT_TRUE(loaded->warnings.empty());
}

TEST_F(TableRegistryTest, DamagedFileIsRebuiltAndItsRecordReplaced) {
  auto built = NewRegistry()->Prepare(hull_, request_);
  ASSERT_TRUE(built.ok()) << built.status();
  built->tables.reset();  // unmap before damaging the file
  {
    std::fstream f(TablePath(*built), std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(200);  // inside the payload (the header is 192 bytes)
    const char junk[4] = {0x7f, 0x7f, 0x7f, 0x7f};
    f.write(junk, 4);
  }
  storage::TableRecord marked = **records_->Find(built->key.Text());
  marked.build_seconds = -123.0;  // to see the record replaced
  ASSERT_TRUE(records_->Put(marked).ok());

  auto rebuilt = NewRegistry()->Prepare(hull_, request_);
  ASSERT_TRUE(rebuilt.ok()) << rebuilt.status();
  EXPECT_EQ(rebuilt->origin, TableOrigin::kNewlyBuilt);
  ASSERT_FALSE(rebuilt->warnings.empty());
  EXPECT_THAT(rebuilt->warnings[0], HasSubstr("could not be loaded"));
  EXPECT_GE((**records_->Find(built->key.Text())).build_seconds, 0.0);

  auto again = NewRegistry()->Prepare(hull_, request_);
  ASSERT_TRUE(again.ok()) << again.status();
  EXPECT_EQ(again->origin, TableOrigin::kLoadedFromFile);
}

TEST_F(TableRegistryTest, MissingFileIsRebuilt) {
  auto built = NewRegistry()->Prepare(hull_, request_);
  ASSERT_TRUE(built.ok()) << built.status();
  const std::string path = TablePath(*built);
  built->tables.reset();
  std::filesystem::remove(path);
  auto rebuilt = NewRegistry()->Prepare(hull_, request_);
  ASSERT_TRUE(rebuilt.ok()) << rebuilt.status();
  EXPECT_EQ(rebuilt->origin, TableOrigin::kNewlyBuilt);
  EXPECT_TRUE(std::filesystem::exists(path));
}

TEST_F(TableRegistryTest, ConcurrentRequestsShareOneBuild) {
  auto registry = NewRegistry();
  absl::StatusOr<PreparedTables> second_result = absl::UnknownError("not run");
  int second_progress = 0;
  std::thread second;
  bool started = false;
  auto first = registry->Prepare(hull_, request_, [&](const ProgressSnapshot&) {
    if (!started) {  // start the second request while this one is building
      started = true;
      second = std::thread([&] {
        second_result = registry->Prepare(hull_, request_, [&](const ProgressSnapshot&) {
          ++second_progress;
          return true;
        });
      });
      std::this_thread::sleep_for(std::chrono::milliseconds(600));
    }
    return true;
  });
  second.join();
  ASSERT_TRUE(first.ok()) << first.status();
  ASSERT_TRUE(second_result.ok()) << second_result.status();
  EXPECT_EQ(second_result->tables, first->tables);
  EXPECT_EQ(second_result->origin, TableOrigin::kNewlyBuilt);  // it waited for the build
  EXPECT_GE(second_progress, 1);                               // and relayed its progress
  EXPECT_EQ(registry->counts().built, 1);  // one build, however many waited for it
  EXPECT_EQ(registry->counts().served_from_memory, 1);
}

TEST_F(TableRegistryTest, OverTheMemoryBudgetTheLeastRecentlyUsedLeaveAndComeBackFromTheirFiles) {
  TableRegistryOptions options;
  options.memory_budget_bytes = 1;  // every set is over it: only the latest one stays
  auto registry = NewRegistry(options);
  TableRequest other = request_;
  other.speed_m_s = 0.75;
  auto a = registry->Prepare(hull_, request_);
  ASSERT_TRUE(a.ok()) << a.status();
  EXPECT_EQ(registry->size(), 1u);  // alone over the budget, it stays
  auto b = registry->Prepare(hull_, other);
  ASSERT_TRUE(b.ok()) << b.status();
  EXPECT_EQ(registry->size(), 1u);  // a left
  EXPECT_EQ(b->origin, TableOrigin::kNewlyBuilt);
  EXPECT_TRUE(a->tables->mapped());  // the caller's copy is still alive and usable
  EXPECT_EQ(a->tables->options().lags, 3);
  auto a_again = registry->Prepare(hull_, request_);
  ASSERT_TRUE(a_again.ok()) << a_again.status();
  EXPECT_EQ(a_again->origin, TableOrigin::kLoadedFromFile);
  const TableRegistryCounts c = registry->counts();
  EXPECT_EQ(c.built, 2);
  EXPECT_EQ(c.loaded_from_file, 1);
  EXPECT_EQ(c.evicted, 2);
  EXPECT_EQ(c.in_memory, 1);
  EXPECT_EQ(c.bytes_in_memory, a_again->tables->memory_bytes());
  EXPECT_GT(c.bytes_in_memory, 0u);

  // Within a budget that holds both, both stay and a repeat is served from memory.
  TableRegistryOptions roomy;
  auto r2 = NewRegistry(roomy);
  ASSERT_TRUE(r2->Prepare(hull_, request_).ok());
  ASSERT_TRUE(r2->Prepare(hull_, other).ok());
  auto again = r2->Prepare(hull_, request_);
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(again->origin, TableOrigin::kAlreadyBuilt);
  EXPECT_EQ(r2->size(), 2u);
  EXPECT_EQ(r2->counts().served_from_memory, 1);
  EXPECT_EQ(r2->counts().evicted, 0);
}

TEST_F(TableRegistryTest, FailedBuildReturnsTheCoreStatusAndIsNotKept) {
  TableRegistryOptions tiny;
  tiny.max_table_bytes = 1;
  auto registry = NewRegistry(tiny);
  for (int attempt = 0; attempt < 2; ++attempt) {
    auto result = registry->Prepare(hull_, request_);
    EXPECT_EQ(result.status().code(), absl::StatusCode::kResourceExhausted) << result.status();
  }
  EXPECT_EQ(registry->size(), 0u);
  absl::StatusOr<TableKey> key =
      MakeTableKey(hull_.id, 0.5, 0.5, 3, hull_.environment.gravity_m_s2, 1);
  ASSERT_TRUE(key.ok());
  EXPECT_FALSE(records_->Find(key->Text())->has_value());
}

TEST_F(TableRegistryTest, StoredHullIsTheClippedMeshOfTheHydrostatics) {
  EXPECT_EQ(hull_.wetted.panel_count(), hull_.hull.panels());
  EXPECT_EQ(hull_.id.size(), 64u);
  auto h = StoredHydrostatics(hull_);
  ASSERT_TRUE(h.ok()) << h.status();
  EXPECT_DOUBLE_EQ(h->volume_m3, hull_.hull.hydrostatics().volume_m3());
  EXPECT_DOUBLE_EQ(h->restoring(2, 2), hull_.hull.hydrostatics().restoring(2 * 6 + 2));
  EXPECT_FALSE(HasRadiiOfGyration(hull_));
  EXPECT_EQ(LoadStoredHull(*hulls_, "0123456789abcdef").status().code(),
            absl::StatusCode::kNotFound);
}

}  // namespace
}  // namespace seaway::server
