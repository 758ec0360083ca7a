// The CalmWater RPC's logic with a fake solver (no physics): progress per iteration then the
// result per speed, the hull's resolved mass properties passed on, converged results stored and
// an identical request answered from the store without solving, a non-converging speed passed on
// as FAILED_PRECONDITION and never stored, bad input naming the field, an unknown hull NOT_FOUND.
#include "server/calm_water_coordinator.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "server/hull_registry.h"
#include "storage/database.h"
#include "storage/hull_store.h"
#include "tests/support/status_matchers.h"
#include "tests/support/temp_dir.h"

namespace seaway::server {
namespace {

using ::testing::HasSubstr;
using test_support::IsErrorWithMessage;

constexpr double kPi = 3.14159265358979323846;

// Two iterations per speed; trim 0.01 U deg worth of radians, heave -0.001 U m.
class FakeSolver final : public CalmWaterSolver {
 public:
  absl::StatusOr<motion::CalmWaterResult> Solve(
      const StoredHull&, const mesh::MassProperties& mass, double u,
      const motion::CalmWaterOptions& options,
      const motion::CalmWaterProgress& progress) override {
    ++calls;
    last_mass_kg = mass.mass_kg;
    last_options = options;
    if (u > fail_above_m_s) {
      return absl::FailedPreconditionError("calm water at U = 30 m/s did not converge");
    }
    motion::CalmWaterResult r;
    r.speed_m_s = u;
    r.running.heave_m = -0.001 * u;
    r.running.trim_rad = 0.01 * u * kPi / 180.0;
    for (int i = 0; i < 2; ++i) {
      motion::CalmWaterIteration it;
      it.attitude = r.running;
      it.imbalance = Eigen::Vector2d(10.0 - 5.0 * i, 1.0);
      r.iterations.push_back(it);
      if (progress) progress(i, it);
    }
    r.trim_deg = 0.01 * u;
    r.rise_of_cog_m = -0.001 * u;
    r.converged = true;
    r.seconds = 1.5;
    return r;
  }
  int calls = 0;
  double last_mass_kg = 0.0;
  double fail_above_m_s = 1e9;
  motion::CalmWaterOptions last_options;
};

class FakeStream final : public CalmWaterStream {
 public:
  bool Write(const v1::CalmWaterResponse& r) override {
    messages.push_back(r);
    return true;
  }
  bool Cancelled() const override { return false; }
  std::vector<v1::CalmWaterResult> Results() const {
    std::vector<v1::CalmWaterResult> out;
    for (const auto& m : messages) {
      if (m.has_result()) out.push_back(m.result());
    }
    return out;
  }
  std::vector<v1::CalmWaterResponse> messages;
};

class CalmWaterCoordinatorTest : public ::testing::Test {
 protected:
  void SetUp() override {
    auto db = storage::Database::Open(dir_.File("seaway.sqlite"));
    ASSERT_TRUE(db.ok()) << db.status();
    db_ = std::move(*db);
    hulls_ = std::make_unique<storage::HullStore>(db_.get());
    results_ = std::make_unique<storage::CalmWaterStore>(db_.get());
    HullRegistry registry(hulls_.get(), HullLimits{});
    v1::RegisterHullRequest r;
    r.set_name("box");
    r.set_builtin_spec("box:length=4,beam=1,draft=0.5,panels=60");  // registered without mass
    auto registered = registry.Register(r);
    ASSERT_TRUE(registered.ok()) << registered.status();
    hull_ = registered->hull();
    coordinator_ = std::make_unique<CalmWaterCoordinator>(hulls_.get(), results_.get(), &solver_);
  }

  v1::CalmWaterRequest Request(std::vector<double> speeds) const {
    v1::CalmWaterRequest q;
    q.set_hull_id(hull_.id().substr(0, 10));
    for (double u : speeds) q.add_speeds_m_s(u);
    return q;
  }

  test_support::TempDir dir_;
  std::unique_ptr<storage::Database> db_;
  std::unique_ptr<storage::HullStore> hulls_;
  std::unique_ptr<storage::CalmWaterStore> results_;
  FakeSolver solver_;
  std::unique_ptr<CalmWaterCoordinator> coordinator_;
  v1::Hull hull_;
};

TEST_F(CalmWaterCoordinatorTest, StreamsProgressThenResultPerSpeedAndStores) {
  FakeStream stream;
  ASSERT_TRUE(coordinator_->Run(Request({2.0, 4.0}), stream).ok());
  ASSERT_EQ(stream.messages.size(), 6u);  // 2 progress + 1 result, twice
  EXPECT_TRUE(stream.messages[0].has_progress());
  EXPECT_EQ(stream.messages[1].progress().iteration(), 1);
  EXPECT_DOUBLE_EQ(stream.messages[0].progress().imbalance_heave_n(), 10.0);
  ASSERT_TRUE(stream.messages[2].has_result());
  EXPECT_EQ(stream.messages[3].progress().speed_index(), 1);
  const std::vector<v1::CalmWaterResult> r = stream.Results();
  ASSERT_EQ(r.size(), 2u);
  EXPECT_DOUBLE_EQ(r[1].trim_deg(), 0.04);
  EXPECT_DOUBLE_EQ(r[1].rise_of_cog_m(), -0.004);
  EXPECT_NEAR(r[1].running().trim_deg(), 0.04, 1e-12);
  EXPECT_EQ(r[1].iterations(), 2);
  EXPECT_FALSE(r[1].cached());
  EXPECT_TRUE(r[1].stored());
  EXPECT_EQ(r[1].hull_id(), hull_.id());
  EXPECT_EQ(r[1].hull_name(), "box");
  const double length = hull_.particulars().length_wl_m();
  EXPECT_NEAR(r[1].froude_number(), 4.0 / std::sqrt(9.81 * length), 1e-12);
  EXPECT_EQ(r[0].result_id().size(), 64u);
  EXPECT_NE(r[0].result_id(), r[1].result_id());
  // Defaults and the hull's environment reach the solver; the mass is the displacement at rest.
  EXPECT_EQ(solver_.last_options.time_step_s, 0.05);
  EXPECT_EQ(solver_.last_options.memory_steps, 100);
  EXPECT_EQ(solver_.last_options.max_iterations, 20);
  EXPECT_EQ(solver_.last_options.gravity_m_s2, 9.81);
  EXPECT_NEAR(solver_.last_mass_kg, hull_.hydrostatics().displacement_kg(), 1e-9);
  EXPECT_FALSE(solver_.last_options.transom_model);  // a box has no transom
}

// The hull's transom-model switch reaches the solver: on by default for a hull with a transom,
// off when registered with TRANSOM_MODEL_OFF (a different hull id, so a different key).
TEST_F(CalmWaterCoordinatorTest, TransomModelSwitchOfTheHullReachesTheSolver) {
  HullRegistry registry(hulls_.get(), HullLimits{});
  std::vector<std::string> ids;
  for (v1::TransomModel model : {v1::TRANSOM_MODEL_DEFAULT, v1::TRANSOM_MODEL_OFF}) {
    v1::RegisterHullRequest r;
    r.set_name("phf");
    r.set_builtin_spec("phf:panels=200");
    r.set_transom_model(model);
    auto registered = registry.Register(r);
    ASSERT_TRUE(registered.ok()) << registered.status();
    ASSERT_GT(registered->hull().transom().edge_segments(), 0);
    v1::CalmWaterRequest q;
    q.set_hull_id(registered->hull().id());
    q.add_speeds_m_s(12.0);
    FakeStream stream;
    ASSERT_TRUE(coordinator_->Run(q, stream).ok());
    EXPECT_EQ(solver_.last_options.transom_model, model != v1::TRANSOM_MODEL_OFF);
    ASSERT_EQ(stream.Results().size(), 1u);
    ids.push_back(stream.Results()[0].result_id());
  }
  EXPECT_NE(ids[0], ids[1]);
}

TEST_F(CalmWaterCoordinatorTest, IdenticalRequestIsServedFromTheStore) {
  FakeStream first, second;
  ASSERT_TRUE(coordinator_->Run(Request({3.0}), first).ok());
  v1::CalmWaterRequest same = Request({3.0, 5.0});
  same.set_hull_id(hull_.id());
  same.set_time_step_s(0.05);
  same.set_memory_steps(100);
  ASSERT_TRUE(coordinator_->Run(same, second).ok());
  EXPECT_EQ(solver_.calls, 2);  // 3 m/s once, 5 m/s once
  const std::vector<v1::CalmWaterResult> r = second.Results();
  ASSERT_EQ(r.size(), 2u);
  EXPECT_TRUE(r[0].cached());
  EXPECT_EQ(r[0].speed_index(), 0);
  EXPECT_EQ(r[0].result_id(), first.Results()[0].result_id());
  EXPECT_DOUBLE_EQ(r[0].trim_deg(), first.Results()[0].trim_deg());
  EXPECT_FALSE(r[1].cached());
  EXPECT_TRUE(second.messages[0].has_result());  // no progress for a stored result
  // Another dt or K is another computation.
  FakeStream third;
  v1::CalmWaterRequest other = Request({3.0});
  other.set_memory_steps(50);
  ASSERT_TRUE(coordinator_->Run(other, third).ok());
  EXPECT_FALSE(third.Results()[0].cached());
  EXPECT_EQ(solver_.calls, 3);
}

TEST_F(CalmWaterCoordinatorTest, NonConvergenceIsFailedPreconditionAndNotStored) {
  solver_.fail_above_m_s = 20.0;
  FakeStream stream;
  const absl::Status s = coordinator_->Run(Request({10.0, 30.0}), stream);
  EXPECT_EQ(s.code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_THAT(s, IsErrorWithMessage(HasSubstr("speeds_m_s[1] = 30"), HasSubstr("converge")));
  EXPECT_EQ(stream.Results().size(), 1u);  // the first speed was answered
  solver_.fail_above_m_s = 1e9;
  FakeStream again;
  ASSERT_TRUE(coordinator_->Run(Request({10.0, 30.0}), again).ok());
  EXPECT_TRUE(again.Results()[0].cached());
  EXPECT_FALSE(again.Results()[1].cached());
}

TEST_F(CalmWaterCoordinatorTest, BadInputNamesTheFieldAndSolvesNothing) {
  struct Case {
    v1::CalmWaterRequest request;
    const char* message;
  };
  std::vector<Case> cases;
  cases.push_back({Request({}), "speeds_m_s: 0 speeds"});
  cases.push_back({Request({1.0, -2.0}), "speeds_m_s[1] = -2"});
  cases.push_back({Request({1.0, std::nan("")}), "speeds_m_s[1] = nan"});
  cases.push_back({Request({101.0}), "outside [0, 100]"});
  v1::CalmWaterRequest dt = Request({1.0});
  dt.set_time_step_s(0.0);
  cases.push_back({dt, "time_step_s = 0"});
  v1::CalmWaterRequest k = Request({1.0});
  k.set_memory_steps(0);
  cases.push_back({k, "memory_steps = 0"});
  v1::CalmWaterRequest no_hull = Request({1.0});
  no_hull.clear_hull_id();
  cases.push_back({no_hull, "hull_id: empty"});
  v1::CalmWaterRequest iterations = Request({1.0});
  iterations.set_max_iterations(101);
  cases.push_back({iterations, "max_iterations = 101 is outside [1, 100]"});
  for (const Case& c : cases) {
    FakeStream stream;
    const absl::Status s = coordinator_->Run(c.request, stream);
    EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument) << c.message;
    EXPECT_THAT(s, IsErrorWithMessage(HasSubstr(c.message)));
  }
  EXPECT_EQ(solver_.calls, 0);
}

TEST_F(CalmWaterCoordinatorTest, UnknownHullIsNotFound) {
  v1::CalmWaterRequest q = Request({1.0});
  q.set_hull_id(std::string(64, 'f'));
  FakeStream stream;
  EXPECT_EQ(coordinator_->Run(q, stream).code(), absl::StatusCode::kNotFound);
}

}  // namespace
}  // namespace seaway::server
