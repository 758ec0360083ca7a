// `seaway sweep`'s grid: lists, the JONSWAP grid, the case order, the per-case run request
// (the common run flags kept, speed / heading / sea replaced), the summary keys and the
// routing key.
#include "client/sweep_args.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "client/table_args.h"

namespace seaway::client {
namespace {

using ::testing::HasSubstr;

ParsedArgs Parse(const std::vector<std::string>& words) {
  absl::StatusOr<ParsedArgs> a = ParseArgs(
      words, {"--speed-kn", "--jonswap-grid", "--concurrency", "--out", "--duration", "--seed", "--dt",
              "--memory-steps", "--regular", "--jonswap", "--modes"},
      {}, {"--heading", "--point"});
  EXPECT_TRUE(a.ok()) << a.status();
  return *a;
}

TEST(SweepArgsTest, GridInSpeedHeadingHsTpOrder) {
  const ParsedArgs args = Parse({"--speed-kn", "25,35", "--heading", "180,150", "--jonswap-grid",
                                 "hs=2,3.5,tp=7.8,gamma=3.3", "--out", "s.csv", "--concurrency", "4",
                                 "--duration", "600"});
  absl::StatusOr<SweepPlan> plan = ParseSweepPlan(args);
  ASSERT_TRUE(plan.ok()) << plan.status();
  ASSERT_EQ(plan->cases.size(), 8u);
  EXPECT_EQ(SweepCaseKey(plan->cases[0]), "25,180,2,7.8");
  EXPECT_EQ(SweepCaseKey(plan->cases[1]), "25,180,3.5,7.8");
  EXPECT_EQ(SweepCaseKey(plan->cases[2]), "25,150,2,7.8");
  EXPECT_EQ(SweepCaseKey(plan->cases[7]), "35,150,3.5,7.8");
  EXPECT_EQ(plan->concurrency, 4);
  ASSERT_TRUE(plan->gamma.has_value());
  EXPECT_EQ(*plan->gamma, 3.3);
  EXPECT_EQ(plan->out, "s.csv");

  absl::StatusOr<v1::RunRequest> r = SweepRunRequest("abcdef0123", args, *plan, plan->cases[7]);
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_DOUBLE_EQ(r->tables().speed_m_s(), 35 * kMetresPerSecondPerKnot);
  EXPECT_EQ(r->heading_deg(), 150);
  EXPECT_EQ(r->sea().jonswap().hs_m(), 3.5);
  EXPECT_EQ(r->sea().jonswap().tp_s(), 7.8);
  EXPECT_EQ(r->sea().jonswap().gamma(), 3.3);
  EXPECT_EQ(r->duration_s(), 600);  // the common flags are kept
  EXPECT_EQ(r->tables().hull_id(), "abcdef0123");
}

TEST(SweepArgsTest, SummaryRowsMatchTheirCase) {
  const SweepCase c{25, 180, 3.5, 7.8};
  EXPECT_TRUE(RowIsCase("25,180,3.5,7.8,runid,0,1,2.5", c));
  EXPECT_TRUE(RowIsCase("25.0,180,3.50,7.80,x", c));
  EXPECT_FALSE(RowIsCase("25,180,3.5,7.9,x", c));
  EXPECT_FALSE(RowIsCase("25,180,3.5", c));
  EXPECT_FALSE(RowIsCase("speed_kn,heading_deg,hs_m,tp_s", c));
  EXPECT_EQ(SweepRoutingKey("0123abcd", 25), "0123abcd@25kn");
  EXPECT_EQ(SweepRoutingKey("0123abcd", 27.5), "0123abcd@27.5kn");
}

TEST(SweepArgsTest, ErrorsNameTheFlagAndItem) {
  auto error = [](const std::vector<std::string>& words) {
    return std::string(ParseSweepPlan(Parse(words)).status().message());
  };
  const std::vector<std::string> base = {"--heading", "180", "--out", "s.csv"};
  auto with = [&](std::vector<std::string> extra) {
    extra.insert(extra.end(), base.begin(), base.end());
    return extra;
  };
  EXPECT_THAT(error(with({"--jonswap-grid", "hs=2,tp=8"})), HasSubstr("--speed-kn LIST is required"));
  EXPECT_THAT(error(with({"--speed-kn", "25,,35", "--jonswap-grid", "hs=2,tp=8"})), HasSubstr("an empty item"));
  EXPECT_THAT(error(with({"--speed-kn", "25,x", "--jonswap-grid", "hs=2,tp=8"})), HasSubstr("--speed-kn"));
  EXPECT_THAT(error(with({"--speed-kn", "25,25", "--jonswap-grid", "hs=2,tp=8"})), HasSubstr("25 is repeated"));
  EXPECT_THAT(error(with({"--speed-kn", "25"})), HasSubstr("--jonswap-grid hs=LIST,tp=LIST"));
  EXPECT_THAT(error(with({"--speed-kn", "25", "--jonswap-grid", "hs=2,t=8"})), HasSubstr("key 't' unknown"));
  EXPECT_THAT(error(with({"--speed-kn", "25", "--jonswap-grid", "hs=2,hs=3,tp=8"})), HasSubstr("key 'hs' repeated"));
  EXPECT_THAT(error(with({"--speed-kn", "25", "--jonswap-grid", "2,tp=8"})), HasSubstr("start with hs=LIST"));
  EXPECT_THAT(error(with({"--speed-kn", "25", "--jonswap-grid", "hs=2"})), HasSubstr("give hs=LIST and tp=LIST"));
  EXPECT_THAT(error(with({"--speed-kn", "25", "--jonswap-grid", "hs=2,tp=8", "--concurrency", "0"})),
              HasSubstr("--concurrency = 0: allowed 1..64"));
  EXPECT_THAT(error(with({"--speed-kn", "25", "--jonswap-grid", "hs=2,tp=8", "--regular", "a=1,T=8"})),
              HasSubstr("--regular is not allowed"));
  EXPECT_THAT(error({"--speed-kn", "25", "--heading", "180", "--jonswap-grid", "hs=2,tp=8"}),
              HasSubstr("--out FILE.csv is required"));
  // 101 x 10 x 10 speeds, headings, heights: over the 10000-case cap.
  std::string many;
  for (int i = 0; i <= 100; ++i) many += (i ? "," : "") + std::to_string(i + 1);
  EXPECT_THAT(error({"--speed-kn", many, "--heading", "1,2,3,4,5,6,7,8,9,10", "--jonswap-grid",
                     "hs=1,2,3,4,5,6,7,8,9,10,tp=8", "--out", "s.csv"}),
              HasSubstr("10100 cases; at most 10000"));
}

}  // namespace
}  // namespace seaway::client
