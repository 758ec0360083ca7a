// The CSV row parser and formatter of seaway-green (tools/green/green_csv.h): accepted forms,
// header and blank lines, and every error message with its line number and field.
#include "tools/green/green_csv.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "absl/strings/str_split.h"

namespace seaway::tools {
namespace {

using ::testing::HasSubstr;

GreenCsvLine ParseOk(std::string_view line, bool header_allowed = false) {
  absl::StatusOr<GreenCsvLine> parsed = ParseGreenCsvLine(line, 1, header_allowed);
  EXPECT_TRUE(parsed.ok()) << "'" << line << "': " << parsed.status();
  return parsed.ok() ? *parsed : GreenCsvLine{};
}

std::string ErrorOf(std::string_view line, std::int64_t line_number = 7,
                    bool header_allowed = false) {
  absl::StatusOr<GreenCsvLine> parsed = ParseGreenCsvLine(line, line_number, header_allowed);
  EXPECT_FALSE(parsed.ok()) << "'" << line << "' was accepted";
  if (parsed.ok()) return "";
  EXPECT_EQ(parsed.status().code(), absl::StatusCode::kInvalidArgument);
  return std::string(parsed.status().message());
}

TEST(GreenCsvTest, ParsesARow) {
  const GreenCsvLine line = ParseOk("1.5,-2,0.25");
  ASSERT_EQ(line.kind, GreenCsvLineKind::kRow);
  EXPECT_EQ(line.row.R_m, 1.5);
  EXPECT_EQ(line.row.Z_m, -2.0);
  EXPECT_EQ(line.row.t_s, 0.25);
}

TEST(GreenCsvTest, AcceptsWhitespaceSignsExponentsAndCarriageReturn) {
  const GreenCsvLine line = ParseOk(" \t+2.5e-3 ,  -.5\t, 1E1 \r");
  ASSERT_EQ(line.kind, GreenCsvLineKind::kRow);
  EXPECT_EQ(line.row.R_m, 2.5e-3);
  EXPECT_EQ(line.row.Z_m, -0.5);
  EXPECT_EQ(line.row.t_s, 10.0);
}

TEST(GreenCsvTest, ReadsSeventeenDigitValuesExactly) {
  const double R = 0.1 + 0.2, Z = -1.0 / 3.0, t = 2.0 / 7.0;
  char text[128];
  std::snprintf(text, sizeof(text), "%.17g,%.17g,%.17g", R, Z, t);
  const GreenCsvLine line = ParseOk(text);
  EXPECT_EQ(line.row.R_m, R);
  EXPECT_EQ(line.row.Z_m, Z);
  EXPECT_EQ(line.row.t_s, t);
}

TEST(GreenCsvTest, AcceptsBoundaryValues) {
  EXPECT_EQ(ParseOk("0,-1,0").kind, GreenCsvLineKind::kRow);    // R = 0, t = 0
  EXPECT_EQ(ParseOk("1,0,2").kind, GreenCsvLineKind::kRow);     // Z = 0 with R > 0
  EXPECT_EQ(ParseOk("-0,-1,-0").kind, GreenCsvLineKind::kRow);  // -0 counts as 0
  EXPECT_EQ(ParseOk("1,-0,1").kind, GreenCsvLineKind::kRow);
}

TEST(GreenCsvTest, BlankLinesAreBlank) {
  EXPECT_EQ(ParseOk("").kind, GreenCsvLineKind::kBlank);
  EXPECT_EQ(ParseOk(" \t \r").kind, GreenCsvLineKind::kBlank);
  EXPECT_EQ(ParseOk("", /*header_allowed=*/true).kind, GreenCsvLineKind::kBlank);
}

TEST(GreenCsvTest, NonNumericFirstLineIsAHeader) {
  EXPECT_EQ(ParseOk("R,Z,t", true).kind, GreenCsvLineKind::kHeader);
  EXPECT_EQ(ParseOk(" R [m] , Z [m] , t [s] \r", true).kind, GreenCsvLineKind::kHeader);
  EXPECT_EQ(ParseOk("distance;depth;time", true).kind, GreenCsvLineKind::kHeader);
}

TEST(GreenCsvTest, HeaderOnlyWhereAllowed) {
  EXPECT_EQ(ErrorOf("R,Z,t", 3), "stdin:3: field 1 (R): 'R' is not a number");
}

TEST(GreenCsvTest, FirstLineWithANumberIsARowNotAHeader) {
  // A mistyped first row must not vanish as a "header".
  EXPECT_EQ(ErrorOf("1,Z,t", 1, true), "stdin:1: field 2 (Z): 'Z' is not a number");
  EXPECT_EQ(ErrorOf("x1,-2,3", 1, true), "stdin:1: field 1 (R): 'x1' is not a number");
  EXPECT_EQ(ErrorOf("inf,Z,t", 1, true), "stdin:1: field 1 (R): inf is not finite");
}

TEST(GreenCsvTest, RejectsWrongColumnCount) {
  EXPECT_EQ(ErrorOf("1,-2"), "stdin:7: expected 3 fields R,Z,t, found 2");
  EXPECT_EQ(ErrorOf("1,-2,3,4"), "stdin:7: expected 3 fields R,Z,t, found 4");
  EXPECT_EQ(ErrorOf("1 -2 3"), "stdin:7: expected 3 fields R,Z,t, found 1");
  EXPECT_EQ(ErrorOf("1,-2,3,"), "stdin:7: expected 3 fields R,Z,t, found 4");
}

TEST(GreenCsvTest, RejectsEmptyFields) {
  EXPECT_EQ(ErrorOf(",-2,3"), "stdin:7: field 1 (R) is empty");
  EXPECT_EQ(ErrorOf("1, ,3"), "stdin:7: field 2 (Z) is empty");
  EXPECT_EQ(ErrorOf("1,-2,"), "stdin:7: field 3 (t) is empty");
}

TEST(GreenCsvTest, RejectsNonNumbers) {
  EXPECT_EQ(ErrorOf("abc,-2,3"), "stdin:7: field 1 (R): 'abc' is not a number");
  EXPECT_EQ(ErrorOf("1,-2x,3"), "stdin:7: field 2 (Z): '-2x' is not a number");
  EXPECT_EQ(ErrorOf("1,-2,1.5.2"), "stdin:7: field 3 (t): '1.5.2' is not a number");
  EXPECT_EQ(ErrorOf("0x10,-2,3"), "stdin:7: field 1 (R): '0x10' is not a number");
  EXPECT_EQ(ErrorOf("1,-2,++3"), "stdin:7: field 3 (t): '++3' is not a number");
  EXPECT_EQ(ErrorOf("1,-2,1 000"), "stdin:7: field 3 (t): '1 000' is not a number");
}

TEST(GreenCsvTest, CutsLongValuesInMessages) {
  const std::string long_value(100, 'x');
  EXPECT_EQ(ErrorOf("1,-2," + long_value),
            "stdin:7: field 3 (t): '" + std::string(40, 'x') + "...' is not a number");
}

TEST(GreenCsvTest, RejectsNonFiniteAndOutOfRange) {
  EXPECT_EQ(ErrorOf("inf,-2,3"), "stdin:7: field 1 (R): inf is not finite");
  EXPECT_EQ(ErrorOf("1,-Infinity,3"), "stdin:7: field 2 (Z): -Infinity is not finite");
  EXPECT_EQ(ErrorOf("1,-2,nan"), "stdin:7: field 3 (t): nan is not finite");
  EXPECT_EQ(ErrorOf("1e999,-2,3"), "stdin:7: field 1 (R): 1e999 is outside the range of a double");
}

TEST(GreenCsvTest, RejectsOutOfDomain) {
  EXPECT_EQ(ErrorOf("-1,-2,3"),
            "stdin:7: field 1 (R): -1 is negative (R is a horizontal distance, R must be >= 0)");
  EXPECT_EQ(ErrorOf("1,0.5,3"),
            "stdin:7: field 2 (Z): 0.5 is above the free surface (Z must be <= 0)");
  EXPECT_EQ(ErrorOf("1,-2,-0.1"),
            "stdin:7: field 3 (t): -0.1 is negative (t is the time since the impulse, t must be "
            ">= 0)");
}

TEST(GreenCsvTest, RejectsCoincidentPointsOnTheFreeSurface) {
  EXPECT_EQ(ErrorOf("0,0,1", 12),
            "stdin:12: R = 0 and Z = 0: r' = sqrt(R^2 + Z^2) = 0, where G^F has no limit (both "
            "points on the free surface at the same horizontal position)");
  EXPECT_THAT(ErrorOf("-0, -0, 0"), HasSubstr("r' = sqrt(R^2 + Z^2) = 0"));
}

TEST(GreenCsvTest, ReportsTheFirstBadFieldAndTheSource) {
  EXPECT_EQ(ErrorOf("-1,abc,3"),
            "stdin:7: field 1 (R): -1 is negative (R is a horizontal distance, R must be >= 0)");
  absl::StatusOr<GreenCsvLine> parsed = ParseGreenCsvLine("1,1,1", 123456789012, false, "in.csv");
  ASSERT_FALSE(parsed.ok());
  EXPECT_THAT(std::string(parsed.status().message()), HasSubstr("in.csv:123456789012: field 2"));
}

TEST(GreenCsvTest, FormatsSeventeenSignificantDigits) {
  const GreenCsvRow row{0.1, -1.0 / 3.0, 2.0};
  green::TransientGreen value;
  value.G = 1.0 / 7.0;
  value.G_R = -2.5e-300;
  value.G_Z = 0.0;
  value.G_t = 123456789.0;
  value.G_tt = 99.0;  // not printed
  std::string out = "x";
  AppendGreenCsvRow(row, value, &out);
  EXPECT_EQ(out,
            "x0.10000000000000001,-0.33333333333333331,2,0.14285714285714285,-2.5e-300,0,"
            "123456789\n");
  // Every printed value reads back to the same double.
  const std::vector<std::string> fields = absl::StrSplit(out.substr(1, out.size() - 2), ',');
  ASSERT_EQ(fields.size(), 7u);
  const double expected[7] = {row.R_m, row.Z_m, row.t_s, value.G, value.G_R, value.G_Z, value.G_t};
  for (int k = 0; k < 7; ++k) EXPECT_EQ(std::strtod(fields[k].c_str(), nullptr), expected[k]);
  EXPECT_STREQ(kGreenCsvOutputHeader, "R,Z,t,G,dG_dR,dG_dZ,dG_dt");
}

}  // namespace
}  // namespace seaway::tools
