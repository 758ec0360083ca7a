// `seaway calm-water` options: a comma list of knots to m/s in order, defaults left to the
// server, syntax errors naming the flag.
#include "client/calm_water_args.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace seaway::client {
namespace {

using ::testing::HasSubstr;

constexpr double kKnot = 1852.0 / 3600.0;

ParsedArgs Parse(const std::vector<std::string>& words) {
  absl::StatusOr<ParsedArgs> a = ParseArgs(words, {"--speed-kn", "--dt", "--memory-steps"}, {});
  EXPECT_TRUE(a.ok()) << a.status();
  return *a;
}

TEST(CalmWaterArgsTest, SpeedListInKnotsBecomesMetresPerSecondInOrder) {
  absl::StatusOr<v1::CalmWaterRequest> q =
      ParseCalmWaterRequest("abcdef01", Parse({"--speed-kn", "25,35,50"}));
  ASSERT_TRUE(q.ok()) << q.status();
  ASSERT_EQ(q->speeds_m_s_size(), 3);
  EXPECT_DOUBLE_EQ(q->speeds_m_s(0), 25.0 * kKnot);
  EXPECT_DOUBLE_EQ(q->speeds_m_s(2), 50.0 * kKnot);
  EXPECT_EQ(q->hull_id(), "abcdef01");
  EXPECT_FALSE(q->has_time_step_s());
  EXPECT_FALSE(q->has_memory_steps());
}

TEST(CalmWaterArgsTest, StepAndMemoryAreSent) {
  absl::StatusOr<v1::CalmWaterRequest> q = ParseCalmWaterRequest(
      "abcdef01", Parse({"--speed-kn=10", "--dt", "0.1", "--memory-steps", "60"}));
  ASSERT_TRUE(q.ok()) << q.status();
  EXPECT_EQ(q->time_step_s(), 0.1);
  EXPECT_EQ(q->memory_steps(), 60);
}

TEST(CalmWaterArgsTest, ErrorsNameTheFlag) {
  EXPECT_THAT(std::string(ParseCalmWaterRequest("a", Parse({})).status().message()),
              HasSubstr("--speed-kn"));
  EXPECT_THAT(
      std::string(ParseCalmWaterRequest("a", Parse({"--speed-kn", "25,,50"})).status().message()),
      HasSubstr("--speed-kn"));
  EXPECT_THAT(std::string(
                  ParseCalmWaterRequest("a", Parse({"--speed-kn", "25", "--memory-steps", "1.5"}))
                      .status()
                      .message()),
              HasSubstr("--memory-steps"));
}

}  // namespace
}  // namespace seaway::client
