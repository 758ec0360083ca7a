// The hull's appendages between the wire and the core (server/appendage_conversions.h): every
// field carried over, refusals naming the appendage and field, and a key text that is empty
// without appendages (hull ids of hulls without them unchanged) and blind to the sign of zero.
#include "server/appendage_conversions.h"

#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace seaway::server {
namespace {

using ::testing::HasSubstr;

const appendages::TransomReference kMount{-27.5, -2.15, 8.46, 55.0};

google::protobuf::RepeatedPtrField<v1::Appendage> FlapAndBlade() {
  google::protobuf::RepeatedPtrField<v1::Appendage> list;
  v1::Appendage* f = list.Add();
  f->set_name("flaps");
  f->mutable_trim_flap()->set_chord_m(0.6);
  f->mutable_trim_flap()->set_span_m(6.0);
  f->mutable_trim_flap()->set_deflection_deg(8.0);
  v1::Appendage* b = list.Add();
  b->set_name("blade");
  b->mutable_interceptor()->set_height_m(0.02);
  b->mutable_interceptor()->set_span_m(4.0);
  b->mutable_interceptor()->set_equivalent_chord_m(0.3);
  b->mutable_interceptor()->set_fit(v1::INTERCEPTOR_FIT_VILLA_BRIZZOLARA_2009);
  return list;
}

TEST(AppendageConversionsTest, CarriesEveryField) {
  absl::StatusOr<appendages::AppendageSet> set = AppendagesFromProto(FlapAndBlade(), kMount);
  ASSERT_TRUE(set.ok()) << set.status();
  ASSERT_EQ(set->items.size(), 2u);
  EXPECT_EQ(set->items[0].kind, appendages::AppendageKind::kTrimFlap);
  EXPECT_EQ(set->items[0].flap.chord_m, 0.6);
  EXPECT_EQ(set->items[0].flap.deflection_deg, 8.0);
  EXPECT_EQ(set->items[1].kind, appendages::AppendageKind::kInterceptor);
  EXPECT_EQ(set->items[1].interceptor.fit, appendages::InterceptorFit::kVillaBrizzolara2009);
  EXPECT_EQ(set->items[1].interceptor.equivalent_chord_m, 0.3);
  EXPECT_EQ(set->transom.beam_m, 8.46);
  v1::Hull hull;
  *hull.mutable_appendages() = FlapAndBlade();
  ToProto(kMount, hull.mutable_appendage_mount());
  absl::StatusOr<appendages::AppendageSet> stored = StoredAppendages(hull);
  ASSERT_TRUE(stored.ok()) << stored.status();
  EXPECT_EQ(AppendageKeyText(*stored), AppendageKeyText(*set));
}

TEST(AppendageConversionsTest, RefusalsNameTheAppendageAndField) {
  google::protobuf::RepeatedPtrField<v1::Appendage> list = FlapAndBlade();
  list[1].mutable_interceptor()->set_fit(static_cast<v1::InterceptorFit>(7));
  EXPECT_THAT(AppendagesFromProto(list, kMount).status().message(),
              HasSubstr("appendages[1].interceptor.fit = 7: allowed"));
  list = FlapAndBlade();
  list[0].clear_trim_flap();
  EXPECT_THAT(AppendagesFromProto(list, kMount).status().message(),
              HasSubstr("appendages[0] (\"flaps\"): none of trim_flap, interceptor, hydrofoil is set"));
  list = FlapAndBlade();
  list[0].mutable_trim_flap()->set_chord_m(std::nan(""));
  EXPECT_THAT(AppendagesFromProto(list, kMount).status().message(),
              HasSubstr("appendage flaps.chord_m = nan is outside"));
}

TEST(AppendageConversionsTest, KeyTextIsEmptyWithoutAppendagesAndBlindToNegativeZero) {
  EXPECT_EQ(AppendageKeyText(appendages::AppendageSet{}), "");
  google::protobuf::RepeatedPtrField<v1::Appendage> plus = FlapAndBlade(), minus = FlapAndBlade();
  plus[0].mutable_trim_flap()->set_deflection_deg(0.0);
  minus[0].mutable_trim_flap()->set_deflection_deg(-0.0);
  absl::StatusOr<appendages::AppendageSet> a = AppendagesFromProto(plus, kMount);
  absl::StatusOr<appendages::AppendageSet> b = AppendagesFromProto(minus, kMount);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(AppendageKeyText(*a), AppendageKeyText(*b));
  EXPECT_THAT(AppendageKeyText(*a), HasSubstr(" flap:flaps:0.59999999999999998,6,0 "));
}

// A hydrofoil: every field, the defaults of unset thickness and panel counts, no mount needed
// (a hull without a transom), its part of the key, and names shared with the flaps.
TEST(AppendageConversionsTest, HydrofoilsCarryEveryFieldAndTheirDefaults) {
  google::protobuf::RepeatedPtrField<v1::Appendage> list;
  v1::Appendage* a = list.Add();
  a->set_name("tfoil");
  v1::Hydrofoil* h = a->mutable_hydrofoil();
  h->set_span_m(1.2);
  h->set_chord_m(0.3);
  h->set_x_m(-1.2);
  h->set_y_m(-0.0);
  h->set_z_m(-0.8);
  h->set_setting_deg(3.0);
  absl::StatusOr<appendages::AppendageSet> set = AppendagesFromProto(list, appendages::TransomReference{});
  ASSERT_TRUE(set.ok()) << set.status();
  ASSERT_EQ(set->foils.size(), 1u);
  EXPECT_TRUE(set->items.empty());
  const appendages::HydrofoilGeometry& g = set->foils[0].geometry;
  EXPECT_EQ(g.span_m, 1.2);
  EXPECT_EQ(g.chord_m, 0.3);
  EXPECT_EQ(g.thickness_ratio, 0.12);
  EXPECT_EQ(g.x_m, -1.2);
  EXPECT_FALSE(std::signbit(g.y_m));
  EXPECT_EQ(g.z_m, -0.8);
  EXPECT_EQ(g.setting_deg, 3.0);
  EXPECT_EQ(g.chordwise_panels, 8);
  EXPECT_EQ(g.spanwise_panels, 6);
  EXPECT_THAT(AppendageKeyText(*set), HasSubstr(" hydrofoil:tfoil:1.2,0.29999999999999999,0.12,-1.2,0,-0.80000000000000004,3,8,6"));
  h->set_z_m(0.5);
  EXPECT_THAT(AppendagesFromProto(list, appendages::TransomReference{}).status().message(),
              HasSubstr("hydrofoil tfoil: z_m = 0.5 is outside"));
  h->set_z_m(-0.8);
  *list.Add() = FlapAndBlade()[0];
  list[1].set_name("tfoil");
  EXPECT_THAT(AppendagesFromProto(list, kMount).status().message(), HasSubstr("\"tfoil\" is used twice"));
}

}  // namespace
}  // namespace seaway::server
