// Sea-state inputs (core/waves/spectrum.h, spectrum_csv.h, wave_component.h): every bad value is
// refused with InvalidArgument naming the field, its value and the allowed range; a user table
// is read from CSV with errors naming the file and line; the table's interpolant and integral.

#include <cmath>
#include <fstream>
#include <limits>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/waves/spectrum.h"
#include "core/waves/spectrum_csv.h"
#include "core/waves/wave_component.h"
#include "tests/support/status_matchers.h"
#include "tests/support/temp_dir.h"

namespace seaway::waves {
namespace {

using ::seaway::test_support::IsErrorWithMessage;
using ::testing::HasSubstr;
using ::testing::StartsWith;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(WaveSpectrumInputTest, JonswapRejectsOutOfRangeValuesNamingFieldValueAndRange) {
  EXPECT_TRUE(Spectrum::Jonswap(3.5, 7.8, 3.3).ok());
  EXPECT_THAT(Spectrum::Jonswap(0.0, 7.8, 3.3),
              IsErrorWithMessage(HasSubstr("hs_m = 0"), HasSubstr("(0, 50] m")));
  EXPECT_THAT(Spectrum::Jonswap(-1.0, 7.8, 3.3), IsErrorWithMessage(HasSubstr("hs_m = -1")));
  EXPECT_THAT(Spectrum::Jonswap(kNaN, 7.8, 3.3), IsErrorWithMessage(HasSubstr("hs_m = nan")));
  EXPECT_THAT(Spectrum::Jonswap(3.5, 0.0, 3.3),
              IsErrorWithMessage(HasSubstr("tp_s = 0"), HasSubstr("(0, 1000] s")));
  EXPECT_THAT(Spectrum::Jonswap(3.5, -7.8, 3.3), IsErrorWithMessage(HasSubstr("tp_s = -7.8")));
  EXPECT_THAT(Spectrum::Jonswap(3.5, kNaN, 3.3), IsErrorWithMessage(HasSubstr("tp_s = nan")));
  EXPECT_THAT(Spectrum::Jonswap(3.5, 7.8, 0.9),
              IsErrorWithMessage(HasSubstr("gamma = 0.9"), HasSubstr("[1, 10]")));
  EXPECT_THAT(Spectrum::Jonswap(3.5, 7.8, 10.5), IsErrorWithMessage(HasSubstr("gamma = 10.5")));
  EXPECT_THAT(Spectrum::Jonswap(3.5, 7.8, kNaN), IsErrorWithMessage(HasSubstr("gamma = nan")));
  EXPECT_TRUE(Spectrum::Jonswap(3.5, 7.8, 1.0).ok());
  EXPECT_TRUE(Spectrum::Jonswap(3.5, 7.8, 10.0).ok());
}

TEST(WaveSpectrumInputTest, PiersonMoskowitzAndBretschneiderRejectBadValues) {
  EXPECT_THAT(Spectrum::PiersonMoskowitz(0.0, 8.0),
              IsErrorWithMessage(StartsWith("Pierson-Moskowitz"), HasSubstr("hs_m = 0")));
  EXPECT_THAT(Spectrum::PiersonMoskowitz(2.0, 1e4), IsErrorWithMessage(HasSubstr("tp_s = 10000")));
  EXPECT_THAT(Spectrum::Bretschneider(2.0, 0.0, SpectrumPeriod::kMean),
              IsErrorWithMessage(StartsWith("Bretschneider"), HasSubstr("period_s = 0")));
  EXPECT_THAT(Spectrum::Bretschneider(kNaN, 6.0, SpectrumPeriod::kZeroCrossing),
              IsErrorWithMessage(HasSubstr("hs_m = nan")));
}

TEST(WaveSpectrumInputTest, RegularWaveRejectsBadValues) {
  absl::StatusOr<WaveComponent> w = RegularWaveFromPeriod(1.5, 8.0, 180.0, 0.25);
  ASSERT_TRUE(w.ok()) << w.status();
  EXPECT_DOUBLE_EQ(w->omega_rad_s, 2.0 * 3.14159265358979323846 / 8.0);
  EXPECT_EQ(w->heading_deg, 180.0);
  EXPECT_EQ(w->phase_rad, 0.25);
  EXPECT_THAT(RegularWaveFromPeriod(1.0, 0.0, 180.0),
              IsErrorWithMessage(HasSubstr("period_s = 0")));
  EXPECT_THAT(RegularWaveFromPeriod(1.0, kNaN, 180.0),
              IsErrorWithMessage(HasSubstr("period_s = nan")));
  EXPECT_THAT(RegularWaveFromOmega(-0.5, 1.0, 180.0),
              IsErrorWithMessage(HasSubstr("amplitude_m = -0.5"), HasSubstr("[0, 50] m")));
  EXPECT_THAT(RegularWaveFromOmega(1.0, 0.0, 180.0),
              IsErrorWithMessage(HasSubstr("omega_rad_s = 0")));
  EXPECT_THAT(RegularWaveFromOmega(1.0, 1.0, 400.0),
              IsErrorWithMessage(HasSubstr("heading_deg = 400"), HasSubstr("[-360, 360]")));
  EXPECT_THAT(RegularWaveFromOmega(1.0, 1.0, 180.0, kNaN),
              IsErrorWithMessage(HasSubstr("phase_rad = nan")));
}

TEST(WaveSpectrumInputTest, TableInterpolatesLinearlyAndIntegratesExactly) {
  absl::StatusOr<Spectrum> s =
      ParseSpectrumCsv("omega_rad_s,S_m2_s_rad\n0.5, 0\n1.0, 2.0  # peak\n\n2.0,1.0\r\n", "t.csv");
  ASSERT_TRUE(s.ok()) << s.status();
  EXPECT_EQ(s->kind(), SpectrumKind::kTable);
  EXPECT_EQ(s->Density(0.4), 0.0);
  EXPECT_DOUBLE_EQ(s->Density(0.75), 1.0);
  EXPECT_DOUBLE_EQ(s->Density(1.5), 1.5);
  EXPECT_EQ(s->Density(2.0), 1.0);
  EXPECT_EQ(s->Density(2.1), 0.0);
  // Trapezoids: 0.5 * 2 * 0.5 + 0.5 * (2 + 1) * 1 = 2.
  EXPECT_DOUBLE_EQ(s->Variance(), 2.0);
  EXPECT_DOUBLE_EQ(s->SignificantWaveHeight(), 4.0 * std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(s->Integral(0.0, 1e9), 2.0);
  EXPECT_DOUBLE_EQ(s->Integral(0.75, 1.5), 0.5 * (1.0 + 2.0) * 0.25 + 0.5 * (2.0 + 1.5) * 0.5);
  EXPECT_EQ(s->PeakFrequency(), 1.0);
  // Whitespace-separated rows are accepted too.
  EXPECT_TRUE(ParseSpectrumCsv("0.5 0.1\n1.0\t0.2\n", "w.txt").ok());
}

TEST(WaveSpectrumInputTest, CsvErrorsNameFileAndLine) {
  EXPECT_THAT(ParseSpectrumCsv("omega,S\n0.5,1\n0.4,1\n", "sea.csv"),
              IsErrorWithMessage(StartsWith("sea.csv:3: "), HasSubstr("omega = 0.4"),
                                 HasSubstr("increase strictly")));
  EXPECT_THAT(ParseSpectrumCsv("0.5,1\n0.5,1\n", "sea.csv"),
              IsErrorWithMessage(StartsWith("sea.csv:2: "), HasSubstr("not greater")));
  EXPECT_THAT(
      ParseSpectrumCsv("# comment\n0.5,1\n0.6,-0.1\n", "sea.csv"),
      IsErrorWithMessage(StartsWith("sea.csv:3: "), HasSubstr("S = -0.1"), HasSubstr(">= 0")));
  EXPECT_THAT(ParseSpectrumCsv("0.5,1\n0.6,nan\n", "sea.csv"),
              IsErrorWithMessage(StartsWith("sea.csv:2: "), HasSubstr("NaN")));
  EXPECT_THAT(ParseSpectrumCsv("0.5,1\ninf,1\n", "sea.csv"),
              IsErrorWithMessage(StartsWith("sea.csv:2: "), HasSubstr("omega = inf")));
  EXPECT_THAT(ParseSpectrumCsv("-0.5,1\n0.6,1\n", "sea.csv"),
              IsErrorWithMessage(StartsWith("sea.csv:1: "), HasSubstr("omega = -0.5")));
  EXPECT_THAT(ParseSpectrumCsv("0.5,1\n0.6,1,3\n", "sea.csv"),
              IsErrorWithMessage(StartsWith("sea.csv:2: "), HasSubstr("expected 2 fields")));
  EXPECT_THAT(ParseSpectrumCsv("0.5,1\n0.6,1,5\n", "sea.csv"),
              IsErrorWithMessage(HasSubstr("got 3")));
  EXPECT_THAT(ParseSpectrumCsv("0.5,1\n0,6;1\n", "sea.csv"),
              IsErrorWithMessage(StartsWith("sea.csv:2: "), HasSubstr("\"6;1\" is not a number")));
  EXPECT_THAT(ParseSpectrumCsv("omega,S\n0.5,1\n", "sea.csv"),
              IsErrorWithMessage(StartsWith("sea.csv: 1 data rows"), HasSubstr("at least 2")));
  EXPECT_THAT(ParseSpectrumCsv("", "empty.csv"),
              IsErrorWithMessage(StartsWith("empty.csv: 0 data rows")));
  EXPECT_THAT(ParseSpectrumCsv("0.5,0\n0.6,0\n", "flat.csv"),
              IsErrorWithMessage(StartsWith("flat.csv: "), HasSubstr("no energy")));
}

TEST(WaveSpectrumInputTest, ReadsAFileAndNamesAMissingOne) {
  test_support::TempDir dir;
  const std::string path = dir.File("spectrum.csv");
  {
    std::ofstream out(path);
    out << "omega_rad_s,S_m2_s_rad\n0.4,0.0\n0.8,1.5\n1.6,0.0\n";
  }
  absl::StatusOr<Spectrum> s = ReadSpectrumCsv(path);
  ASSERT_TRUE(s.ok()) << s.status();
  EXPECT_DOUBLE_EQ(s->Variance(), 0.5 * 1.5 * 1.2);
  {
    std::ofstream out(path);
    out << "0.4,0.0\n0.3,1.5\n";
  }
  EXPECT_THAT(ReadSpectrumCsv(path), IsErrorWithMessage(StartsWith(path + ":2: ")));
  EXPECT_THAT(ReadSpectrumCsv(dir.File("missing.csv")),
              IsErrorWithMessage(HasSubstr("missing.csv"), HasSubstr("cannot open")));
}

TEST(WaveSpectrumInputTest, FromTableNamesTheRow) {
  EXPECT_THAT(Spectrum::FromTable({0.5, 0.4}, {1.0, 1.0}, "api"),
              IsErrorWithMessage(StartsWith("api: row 2: ")));
  EXPECT_THAT(Spectrum::FromTable({0.5, 0.6}, {1.0}, "api"),
              IsErrorWithMessage(HasSubstr("2 omega values but 1 densities")));
}

}  // namespace
}  // namespace seaway::waves
