// The hull service's logic without gRPC: validation, content ids, defaults, persistence.
#include "server/hull_registry.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "storage/database.h"
#include "tests/support/status_matchers.h"
#include "tests/support/temp_dir.h"
#include "tests/support/test_data.h"

namespace seaway::server {
namespace {

using test_support::IsErrorWithMessage;
using test_support::ReadTestDataFile;
using ::testing::HasSubstr;

class HullRegistryTest : public ::testing::Test {
 protected:
  void SetUp() override {
    auto db = storage::Database::Open(dir_.File("seaway.sqlite"));
    ASSERT_TRUE(db.ok()) << db.status();
    db_ = std::move(*db);
    store_ = std::make_unique<storage::HullStore>(db_.get());
    registry_ = std::make_unique<HullRegistry>(store_.get(), HullLimits{});
  }

  static v1::RegisterHullRequest Builtin(const std::string& name, const std::string& spec) {
    v1::RegisterHullRequest r;
    r.set_name(name);
    r.set_builtin_spec(spec);
    return r;
  }
  std::size_t StoredCount() { return registry_->List()->size(); }

  test_support::TempDir dir_{"seaway-reg"};  // outlives the database it holds
  std::unique_ptr<storage::Database> db_;
  std::unique_ptr<storage::HullStore> store_;
  std::unique_ptr<HullRegistry> registry_;
};

TEST_F(HullRegistryTest, SameHullUnderAnotherNameHasTheSameId) {
  auto first = registry_->Register(Builtin("a", "hemisphere:radius=1,panels=200"));
  ASSERT_TRUE(first.ok()) << first.status();
  EXPECT_TRUE(first->created());
  auto second = registry_->Register(Builtin("b", "HEMISPHERE: panels=200 , radius=1"));
  ASSERT_TRUE(second.ok()) << second.status();
  EXPECT_FALSE(second->created());
  EXPECT_EQ(second->hull().id(), first->hull().id());
  EXPECT_EQ(second->hull().name(), "a");  // the stored record is unchanged
  EXPECT_EQ(StoredCount(), 1u);
}

TEST_F(HullRegistryTest, SettingsChangeTheId) {
  auto plain = registry_->Register(Builtin("h", "hemisphere:panels=200"));
  v1::RegisterHullRequest fresh = Builtin("h", "hemisphere:panels=200");
  fresh.mutable_environment()->set_water_density_kg_m3(1000.0);
  auto fresh_water = registry_->Register(fresh);
  ASSERT_TRUE(plain.ok() && fresh_water.ok());
  EXPECT_NE(plain->hull().id(), fresh_water->hull().id());
  // Displacement scales with density; the volume does not.
  EXPECT_DOUBLE_EQ(plain->hull().hydrostatics().volume_m3(),
                   fresh_water->hull().hydrostatics().volume_m3());
  EXPECT_NEAR(fresh_water->hull().hydrostatics().displacement_kg() /
                  plain->hull().hydrostatics().displacement_kg(),
              1000.0 / 1025.0, 1e-12);
}

TEST_F(HullRegistryTest, RejectedRequestsNameTheFieldAndStoreNothing) {
  struct Case {
    v1::RegisterHullRequest request;
    const char* expected;
  };
  std::vector<Case> cases;
  cases.push_back({Builtin("", "phf"), "name"});
  cases.push_back({Builtin("x", "zeppelin"), "zeppelin"});
  v1::RegisterHullRequest mass = Builtin("x", "phf");
  mass.mutable_mass()->set_mass_kg(std::nan(""));
  cases.push_back({mass, "mass.mass_kg"});
  v1::RegisterHullRequest both = Builtin("x", "phf");
  both.mutable_mass()->set_vcg_m(-1.0);
  both.mutable_mass()->set_kg_m(1.0);
  cases.push_back({both, "vcg_m or kg_m"});
  v1::RegisterHullRequest rho = Builtin("x", "phf");
  rho.mutable_environment()->set_water_density_kg_m3(-3.0);
  cases.push_back({rho, "water_density_kg_m3"});
  v1::RegisterHullRequest no_source;
  no_source.set_name("x");
  cases.push_back({no_source, "source"});
  v1::RegisterHullRequest empty_mesh;
  empty_mesh.set_name("x");
  empty_mesh.mutable_mesh()->set_format(v1::MESH_FORMAT_GDF);
  cases.push_back({empty_mesh, "mesh.data"});
  v1::RegisterHullRequest bad_format;
  bad_format.set_name("x");
  bad_format.mutable_mesh()->set_data("solid x\nendsolid x\n");
  bad_format.mutable_mesh()->set_format(v1::MESH_FORMAT_VTK);
  cases.push_back({bad_format, "format"});
  for (const Case& c : cases) {
    auto result = registry_->Register(c.request);
    ASSERT_THAT(result, IsErrorWithMessage(HasSubstr(c.expected))) << c.expected;
    EXPECT_EQ(result.status().code(), absl::StatusCode::kInvalidArgument) << result.status();
  }
  EXPECT_EQ(StoredCount(), 0u);
}

TEST_F(HullRegistryTest, OversizedUploadIsResourceExhausted) {
  HullLimits small;
  small.max_mesh_bytes = 16;
  HullRegistry registry(store_.get(), small);
  v1::RegisterHullRequest r;
  r.set_name("big");
  r.mutable_mesh()->set_format(v1::MESH_FORMAT_GDF);
  r.mutable_mesh()->set_data(std::string(17, ' '));
  EXPECT_EQ(registry.Register(r).status().code(), absl::StatusCode::kResourceExhausted);
}

TEST_F(HullRegistryTest, MeshUploadErrorsCarryFileAndLine) {
  v1::RegisterHullRequest r;
  r.set_name("t");
  r.mutable_mesh()->set_data(ReadTestDataFile("integration/truncated.gdf"));
  r.mutable_mesh()->set_format(v1::MESH_FORMAT_GDF);
  r.mutable_mesh()->set_file_name("/home/user/ships/truncated.gdf");
  // Only the base name is echoed; no client path leaks into messages.
  ASSERT_THAT(registry_->Register(r),
              IsErrorWithMessage(HasSubstr("truncated.gdf:"), ::testing::Not(HasSubstr("/home"))));
}

TEST_F(HullRegistryTest, BuiltinPhfTakesKgFromItsPublishedGm) {
  auto phf = registry_->Register(Builtin("phf", "phf"));
  ASSERT_TRUE(phf.ok()) << phf.status();
  const v1::Hydrostatics& h = phf->hull().hydrostatics();
  EXPECT_NEAR(h.gm_t_m(), 1.52, 1e-9);  // the definition of the default KG
  EXPECT_FALSE(h.mass_assumed() && h.centre_of_gravity_m().z() == 0.0);
  EXPECT_GT(phf->hull().transom_edge_segments(), 0);
  // An explicit KG overrides it.
  v1::RegisterHullRequest r = Builtin("phf kg", "phf");
  r.mutable_mass()->set_kg_m(3.0);
  auto with_kg = registry_->Register(r);
  ASSERT_TRUE(with_kg.ok()) << with_kg.status();
  EXPECT_NEAR(with_kg->hull().hydrostatics().kg_m(), 3.0, 1e-12);
}

TEST_F(HullRegistryTest, ExportsGdfThatReadsBackToTheSameHydrostatics) {
  auto hull = registry_->Register(Builtin("w", "wigley:model=III,panels=400"));
  ASSERT_TRUE(hull.ok()) << hull.status();
  v1::ExportHullRequest e;
  e.set_id(hull->hull().id());
  e.set_format(v1::MESH_FORMAT_GDF);
  auto exported = registry_->Export(e);
  ASSERT_TRUE(exported.ok()) << exported.status();
  v1::RegisterHullRequest back;
  back.set_name("w back");
  back.mutable_mesh()->set_data(exported->data());
  back.mutable_mesh()->set_format(v1::MESH_FORMAT_GDF);
  auto again = registry_->Register(back);
  ASSERT_TRUE(again.ok()) << again.status();
  // 17 significant digits in the file: equal to round-off.
  EXPECT_NEAR(again->hull().hydrostatics().volume_m3(), hull->hull().hydrostatics().volume_m3(),
              1e-12 * hull->hull().hydrostatics().volume_m3());
  EXPECT_EQ(again->hull().panels(), hull->hull().panels());
  e.set_format(v1::MESH_FORMAT_STL);
  EXPECT_EQ(registry_->Export(e).status().code(), absl::StatusCode::kInvalidArgument);
}

TEST_F(HullRegistryTest, DeleteRemovesAndUnknownIdIsNotFound) {
  auto hull = registry_->Register(Builtin("b", "box:length=10,beam=4,draft=2,panels=100"));
  ASSERT_TRUE(hull.ok()) << hull.status();
  ASSERT_TRUE(registry_->Delete(hull->hull().id().substr(0, 8)).ok());
  EXPECT_EQ(registry_->Get(hull->hull().id()).status().code(), absl::StatusCode::kNotFound);
}

}  // namespace
}  // namespace seaway::server
