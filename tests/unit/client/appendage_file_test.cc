// The appendage file of `seaway hull add --appendage FILE` (client/appendage_file.h): both
// kinds with every field, comments and blank lines, and errors that name the file, line and
// field.
#include "client/appendage_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace seaway::client {
namespace {

using ::testing::HasSubstr;

TEST(AppendageFileTest, ReadsBothKinds) {
  google::protobuf::RepeatedPtrField<v1::Appendage> out;
  const std::string text =
      "# PHF trim flaps\n"
      "\n"
      "flaps trim_flap chord_m=0.3 span_m=2.4 deflection_deg=4   # both tabs\n"
      "  blade\tinterceptor height_m=0.02 span_m=2.0 equivalent_chord_m=0.25 fit=villa-brizzolara\n"
      "blade2 interceptor equivalent_chord_m=0.2 span_m=1 height_m=0.01\n";
  ASSERT_TRUE(ParseAppendageText("a.txt", text, &out).ok());
  ASSERT_EQ(out.size(), 3);
  EXPECT_EQ(out[0].name(), "flaps");
  EXPECT_DOUBLE_EQ(out[0].trim_flap().chord_m(), 0.3);
  EXPECT_DOUBLE_EQ(out[0].trim_flap().span_m(), 2.4);
  EXPECT_DOUBLE_EQ(out[0].trim_flap().deflection_deg(), 4.0);
  EXPECT_EQ(out[1].name(), "blade");
  EXPECT_DOUBLE_EQ(out[1].interceptor().height_m(), 0.02);
  EXPECT_DOUBLE_EQ(out[1].interceptor().equivalent_chord_m(), 0.25);
  EXPECT_EQ(out[1].interceptor().fit(), v1::INTERCEPTOR_FIT_VILLA_BRIZZOLARA_2009);
  EXPECT_EQ(out[2].interceptor().fit(), v1::INTERCEPTOR_FIT_UNSPECIFIED);  // = Dawson-Blount
  EXPECT_DOUBLE_EQ(out[2].interceptor().span_m(), 1.0);
}

TEST(AppendageFileTest, ReadsAHydrofoil) {
  google::protobuf::RepeatedPtrField<v1::Appendage> out;
  const std::string text =
      "fins hydrofoil span_m=0.8 chord_m=0.25 x_m=10 y_m=3.2 z_m=-2 setting_deg=-1.5 "
      "thickness_ratio=0.09 chordwise_panels=10 spanwise_panels=5\n"
      "tfoil hydrofoil span_m=2 chord_m=0.4 x_m=-20 z_m=-2.5\n";
  ASSERT_TRUE(ParseAppendageText("a.txt", text, &out).ok());
  ASSERT_EQ(out.size(), 2);
  const v1::Hydrofoil& f = out[0].hydrofoil();
  EXPECT_EQ(out[0].name(), "fins");
  EXPECT_DOUBLE_EQ(f.span_m(), 0.8);
  EXPECT_DOUBLE_EQ(f.chord_m(), 0.25);
  EXPECT_DOUBLE_EQ(f.x_m(), 10.0);
  EXPECT_DOUBLE_EQ(f.y_m(), 3.2);
  EXPECT_DOUBLE_EQ(f.z_m(), -2.0);
  EXPECT_DOUBLE_EQ(f.setting_deg(), -1.5);
  EXPECT_DOUBLE_EQ(f.thickness_ratio(), 0.09);
  EXPECT_EQ(f.chordwise_panels(), 10);
  EXPECT_EQ(f.spanwise_panels(), 5);
  const v1::Hydrofoil& t = out[1].hydrofoil();  // optional keys unset: the server's defaults
  EXPECT_EQ(t.y_m(), 0.0);
  EXPECT_EQ(t.thickness_ratio(), 0.0);
  EXPECT_EQ(t.chordwise_panels(), 0);
}

TEST(AppendageFileTest, ErrorsNameFileLineAndField) {
  struct Case {
    std::string text;
    std::string error;
  };
  const Case cases[] = {
      {"f trim_flap chord_m=0.3 span_m=2\n", "a.txt:1: trim_flap: deflection_deg is missing"},
      {"\n# c\nf foil chord_m=1\n", "a.txt:3: kind 'foil': allowed trim_flap, interceptor, hydrofoil"},
      {"h hydrofoil span_m=1 chord_m=0.2 x_m=0\n", "a.txt:1: hydrofoil: z_m is missing"},
      {"h hydrofoil span_m=1 chord_m=0.2 x_m=0 z_m=-1 chordwise_panels=6.5\n",
       "chordwise_panels = '6.5' is not an integer"},
      {"f trim_flap chord_m=x span_m=2 deflection_deg=3\n", "a.txt:1: chord_m = 'x' is not a number"},
      {"f trim_flap chord_m=0.3 span_m=2 deflection_deg=3 fit=a\n",
       "a.txt:1: trim_flap: unknown key 'fit' (allowed chord_m, span_m, deflection_deg)"},
      {"f trim_flap chord_m=0.3 chord_m=0.2 span_m=2 deflection_deg=3\n", "key 'chord_m' given twice"},
      {"f trim_flap chord_m\n", "'chord_m' is not key=value"},
      {"lonely\n", "a.txt:1: expected NAME KIND key=value"},
      {"b interceptor height_m=0.01 span_m=1 equivalent_chord_m=0.2 fit=other\n",
       "fit = 'other': allowed dawson-blount, villa-brizzolara"},
      {"f trim_flap chord_m=nan span_m=2 deflection_deg=3\n", "chord_m = 'nan' is not a number"},
  };
  for (const Case& c : cases) {
    google::protobuf::RepeatedPtrField<v1::Appendage> out;
    const absl::Status s = ParseAppendageText("a.txt", c.text, &out);
    EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument) << c.text;
    EXPECT_THAT(s.message(), HasSubstr(c.error)) << c.text;
  }
  google::protobuf::RepeatedPtrField<v1::Appendage> out;
  EXPECT_EQ(ReadAppendageFile("/nonexistent/appendages.txt", &out).code(), absl::StatusCode::kNotFound);
}

}  // namespace
}  // namespace seaway::client
