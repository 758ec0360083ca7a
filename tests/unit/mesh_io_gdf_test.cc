// WAMIT GDF reading and writing: the committed box-barge samples, layout variants, every
// malformed-input message (file:line and the problem), and exact round trips.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <string>
#include <vector>

#include "absl/strings/str_split.h"
#include "core/mesh/hydrostatics.h"
#include "core/mesh/io/gdf_reader.h"
#include "core/mesh/io/gdf_writer.h"
#include "core/mesh/parametric/primitives.h"
#include "tests/support/status_matchers.h"
#include "tests/support/test_data.h"

namespace seaway::mesh {
namespace {

using test_support::IsErrorWithMessage;
using test_support::ReadMeshSample;
using ::testing::HasSubstr;
using ::testing::StartsWith;

// The box barge is made of flat panels on plane faces: its hydrostatics are exact, only
// round-off remains.
constexpr double kExactTolerance = 1e-12;
// Box barge x in [-2, 2], y in [-1, 1], z in [-1, 0] (tests/data/meshes/make_samples.py).
constexpr double kBoxVolume = 8.0;
constexpr double kBoxHalfWettedArea = 10.0;  // half of bottom 8 + sides 8 + ends 4
// Written coordinates read back to the last bit; the weld may move nothing either.
constexpr double kRoundTripTolerance = 1e-12;

// Same panels, same corners in the same order, to `tolerance` relative to the mesh size.
void ExpectSameGeometry(const PanelMesh& a, const PanelMesh& b, double tolerance) {
  ASSERT_EQ(a.panel_count(), b.panel_count());
  EXPECT_EQ(a.symmetry(), b.symmetry());
  double scale = 1.0;
  for (const Eigen::Vector3d& v : a.vertices()) scale = std::max(scale, v.cwiseAbs().maxCoeff());
  for (int p = 0; p < a.panel_count(); ++p) {
    const int corners = a.panels()[static_cast<std::size_t>(p)].corner_count();
    ASSERT_EQ(corners, b.panels()[static_cast<std::size_t>(p)].corner_count()) << "panel " << p;
    for (int c = 0; c < corners; ++c) {
      EXPECT_LE((a.Corner(p, c) - b.Corner(p, c)).norm(), tolerance * scale)
          << "panel " << p << " corner " << c;
    }
  }
}

TEST(GdfReaderTest, ReadsBoxHalfWithExactVolume) {
  auto mesh = ReadGdf(ReadMeshSample("box_half.gdf"), "box_half.gdf");
  ASSERT_TRUE(mesh.ok()) << mesh.status();
  EXPECT_EQ(mesh->panel_count(), 7);
  EXPECT_EQ(mesh->vertex_count(), 11);  // welded: 28 written corners, 11 distinct points
  EXPECT_TRUE(mesh->symmetry().about_y0);
  EXPECT_FALSE(mesh->symmetry().about_x0);
  auto h = ComputeHydrostatics(*mesh, {}, std::nullopt);
  ASSERT_TRUE(h.ok()) << h.status();
  EXPECT_NEAR(h->volume_m3, kBoxVolume, kExactTolerance * kBoxVolume);
  EXPECT_NEAR(h->waterplane_area_m2, 8.0, kExactTolerance * 8.0);
  EXPECT_NEAR(h->wetted_area_m2, 2 * kBoxHalfWettedArea, kExactTolerance * kBoxHalfWettedArea);
  EXPECT_NEAR(h->centre_of_buoyancy_m.z(), -0.5, kExactTolerance);
}

TEST(GdfReaderTest, ThreeAndTwelveNumbersPerLineGiveTheSameMesh) {
  auto twelve = ReadGdf(ReadMeshSample("box_half.gdf"), "box_half.gdf");
  auto three = ReadGdf(ReadMeshSample("box_half_3perline.gdf"), "box_half_3perline.gdf");
  ASSERT_TRUE(twelve.ok()) << twelve.status();
  ASSERT_TRUE(three.ok()) << three.status();
  ExpectSameGeometry(*twelve, *three, 0.0);
  EXPECT_EQ(twelve->vertices(), three->vertices());
}

TEST(GdfReaderTest, RepeatedVertexMakesTriangle) {
  auto mesh = ReadGdf(ReadMeshSample("box_half.gdf"), "box_half.gdf");
  ASSERT_TRUE(mesh.ok()) << mesh.status();
  // Panels 5 and 6 (1-based) are the bow's two triangles, written with the last vertex twice.
  for (int p = 0; p < mesh->panel_count(); ++p) {
    EXPECT_EQ(mesh->panels()[static_cast<std::size_t>(p)].is_triangle(), p == 4 || p == 5)
        << "panel " << p;
  }
  const PanelGeometry& bow = mesh->geometry()[4];
  EXPECT_NEAR(bow.area, 0.5, kExactTolerance);
  EXPECT_NEAR(bow.normal.x(), 1.0, kExactTolerance);  // out of the body, into the fluid
}

TEST(GdfReaderTest, KeepsSymmetryFlags) {
  // A quarter mesh: one bottom panel in x >= 0, y >= 0 with ISX = ISY = 1.
  const std::string quarter =
      "quarter\n1 9.81\n1 1\n1\n"
      "0 0 -1  0 1 -1  1 1 -1  1 0 -1\n";
  auto mesh = ReadGdf(quarter, "quarter.gdf");
  ASSERT_TRUE(mesh.ok()) << mesh.status();
  EXPECT_TRUE(mesh->symmetry().about_x0);
  EXPECT_TRUE(mesh->symmetry().about_y0);
  EXPECT_NEAR(mesh->geometry()[0].normal.z(), -1.0, kExactTolerance);
  auto none = ReadGdf("full\n1 9.81\n0 0\n1\n0 0 -1 0 1 -1 1 1 -1 1 0 -1\n", "none.gdf");
  ASSERT_TRUE(none.ok()) << none.status();
  EXPECT_EQ(none->symmetry(), MeshSymmetry{});
}

TEST(GdfReaderTest, AcceptsFortranExponentsCommentsAndCrLf) {
  const std::string text =
      "title with words\r\n1.0D+00 9.80665D0 ULEN GRAV\r\n0 0  ISX ISY\r\n1  NPAN\r\n"
      "0.0D0 0 -1.0d+00\r\n0 1 -1\r\n1.0E0 1 -1\r\n1 0 -1\r\n";
  auto mesh = ReadGdf(text, "fortran.gdf");
  ASSERT_TRUE(mesh.ok()) << mesh.status();
  EXPECT_EQ(mesh->panel_count(), 1);
  EXPECT_NEAR(mesh->geometry()[0].area, 1.0, kExactTolerance);
}

TEST(GdfReaderTest, AppliesLengthScale) {
  constexpr double kMillimetre = 1e-3;
  auto mesh = ReadGdf(ReadMeshSample("box_half.gdf"), "box_half.gdf", kMillimetre);
  ASSERT_TRUE(mesh.ok()) << mesh.status();
  auto h = ComputeHydrostatics(*mesh, {}, std::nullopt);
  ASSERT_TRUE(h.ok()) << h.status();
  const double volume = kBoxVolume * kMillimetre * kMillimetre * kMillimetre;
  EXPECT_NEAR(h->volume_m3, volume, kExactTolerance * volume);
}

TEST(GdfReaderTest, RejectsTruncatedPanelList) {
  auto mesh = ReadGdf(ReadMeshSample("bad_truncated.gdf"), "bad_truncated.gdf");
  ASSERT_THAT(mesh,
              IsErrorWithMessage(
                  StartsWith("bad_truncated.gdf:11: "),
                  HasSubstr("panel count 12 declared on line 4 but file ends after 7 panels")));
  EXPECT_EQ(mesh.status().code(), absl::StatusCode::kInvalidArgument);
}

TEST(GdfReaderTest, RejectsPanelCutShort) {
  ASSERT_THAT(
      ReadGdf("t\n1 9.81\n0 0\n2\n0 0 -1 0 1 -1 1 1 -1 1 0 -1\n0 0 -2 1 1\n", "cut.gdf"),
      IsErrorWithMessage(StartsWith("cut.gdf:6: "),
                         HasSubstr("file ends after 1 panels (panel 2 has 5 of its 12 numbers)")));
}

TEST(GdfReaderTest, RejectsNonNumericToken) {
  ASSERT_THAT(
      ReadGdf(ReadMeshSample("bad_number.gdf"), "bad_number.gdf"),
      IsErrorWithMessage(StartsWith("bad_number.gdf:7: "),
                         HasSubstr("panel 3 vertex 1: expected a number for y, got 'abc'")));
}

TEST(GdfReaderTest, RejectsSymmetryFlagOtherThanZeroOrOne) {
  ASSERT_THAT(
      ReadGdf(ReadMeshSample("bad_isy.gdf"), "bad_isy.gdf"),
      IsErrorWithMessage(StartsWith("bad_isy.gdf:3: "), HasSubstr("ISY must be 0 or 1, got '2'")));
}

TEST(GdfReaderTest, RejectsNonFiniteCoordinate) {
  ASSERT_THAT(ReadGdf(ReadMeshSample("bad_nonfinite.gdf"), "bad_nonfinite.gdf"),
              IsErrorWithMessage(StartsWith("bad_nonfinite.gdf:10: "),
                                 HasSubstr("panel 2 vertex 2: non-finite x coordinate 'nan'")));
}

TEST(GdfReaderTest, RejectsEmptyFileAndMissingHeaderLines) {
  ASSERT_THAT(ReadGdf("", "empty.gdf"), IsErrorWithMessage(StartsWith("empty.gdf:1: empty file")));
  ASSERT_THAT(ReadGdf("title\n1 9.81\n", "short.gdf"),
              IsErrorWithMessage(StartsWith("short.gdf:3: file ends before line 3 (ISX ISY)")));
  ASSERT_THAT(ReadGdf("title\n1\n0 0\n1\n", "one.gdf"),
              IsErrorWithMessage(StartsWith("one.gdf:2: expected 2 numbers (ULEN GRAV), got 1")));
}

TEST(GdfReaderTest, RejectsBadUlenAndGrav) {
  ASSERT_THAT(ReadGdf("t\n-1 9.81\n0 0\n1\n", "ulen.gdf"),
              IsErrorWithMessage(StartsWith("ulen.gdf:2: ULEN = '-1': must be finite and > 0")));
  ASSERT_THAT(ReadGdf("t\n1 g\n0 0\n1\n", "grav.gdf"),
              IsErrorWithMessage(StartsWith("grav.gdf:2: expected a number for GRAV, got 'g'")));
}

TEST(GdfReaderTest, RejectsBadPanelCount) {
  for (const char* npan : {"0", "-5", "99999999999"}) {
    ASSERT_THAT(ReadGdf(std::string("t\n1 9.81\n0 0\n") + npan + "\n", "npan.gdf"),
                IsErrorWithMessage(StartsWith("npan.gdf:4: panel count NPAN = "),
                                   HasSubstr("must be in 1..536870911")))
        << npan;
  }
  ASSERT_THAT(ReadGdf("t\n1 9.81\n0 0\nseven\n", "npan.gdf"),
              IsErrorWithMessage(StartsWith(
                  "npan.gdf:4: expected the panel count NPAN (an integer), got 'seven'")));
}

TEST(GdfReaderTest, HugeDeclaredCountIsCappedBeforeAllocating) {
  // 536870911 declared panels would need 200 GB of vertices if trusted; the reader reserves
  // only what the 80-byte input can hold and reports the shortfall.
  ASSERT_THAT(ReadGdf("t\n1 9.81\n0 0\n536870911\n0 0 -1 0 1 -1 1 1 -1 1 0 -1\n", "huge.gdf"),
              IsErrorWithMessage(HasSubstr(
                  "panel count 536870911 declared on line 4 but file ends after 1 panels")));
}

TEST(GdfReaderTest, RejectsDataAfterDeclaredPanels) {
  std::string text = ReadMeshSample("box_half.gdf");
  text.replace(text.find("\n7\n"), 3, "\n6\n");
  ASSERT_THAT(ReadGdf(text, "extra.gdf"),
              IsErrorWithMessage(
                  StartsWith("extra.gdf:11: "),
                  HasSubstr("unexpected data '-2.0' after the 6 panels declared on line 4")));
}

TEST(GdfReaderTest, RejectsHalfMeshOnTheWrongSideOfItsPlane) {
  ASSERT_THAT(
      ReadGdf("t\n1 9.81\n0 1\n1\n0 0 -1\n1 0 -1\n1 -1 -1\n0 -1 -1\n", "side.gdf"),
      IsErrorWithMessage(StartsWith("side.gdf:7: "), HasSubstr("must hold only the half y >= 0")));
}

TEST(GdfReaderTest, RejectsCoordinatesBeyondSupportedRange) {
  ASSERT_THAT(ReadGdf("t\n1 9.81\n0 0\n1\n0 0 -1 0 1 -1 1 1 -1 1e7 0 -1\n", "far.gdf"),
              IsErrorWithMessage(StartsWith("far.gdf:5: panel 1 vertex 4: x coordinate"),
                                 HasSubstr("beyond the supported")));
}

TEST(GdfReaderTest, RejectsInvalidLengthScale) {
  for (double scale : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN()}) {
    ASSERT_THAT(ReadGdf(ReadMeshSample("box_half.gdf"), "box_half.gdf", scale),
                IsErrorWithMessage(StartsWith("box_half.gdf: length_scale = ")))
        << scale;
  }
}

TEST(GdfWriterTest, WritesHeaderFlagsAndRepeatedTriangleVertex) {
  auto mesh = ReadGdf(ReadMeshSample("box_half.gdf"), "box_half.gdf");
  ASSERT_TRUE(mesh.ok()) << mesh.status();
  auto text = WriteGdf(*mesh, "box\nbarge");
  ASSERT_TRUE(text.ok()) << text.status();
  const std::vector<std::string> lines = absl::StrSplit(*text, '\n');
  ASSERT_EQ(lines.size(), 4u + 4u * 7u + 1u);  // header, 4 lines per panel, final newline
  EXPECT_EQ(lines[0], "box barge");
  EXPECT_EQ(lines[1], "1.0 9.81   ULEN GRAV");
  EXPECT_EQ(lines[2], "0 1   ISX ISY");
  EXPECT_EQ(lines[3], "7");
  // Panel 5 is a triangle: its fourth vertex line repeats the third.
  EXPECT_EQ(lines[4 + 4 * 4 + 3], lines[4 + 4 * 4 + 2]);
  EXPECT_EQ(lines[4], "-2 1 -1");
}

TEST(GdfWriterTest, RoundTripIsExact) {
  auto hemisphere = MakeHemisphere({1.7, 600});
  ASSERT_TRUE(hemisphere.ok()) << hemisphere.status();
  auto box = MakeBoxBarge({12.0, 4.0, 1.5, 200});
  ASSERT_TRUE(box.ok()) << box.status();
  for (const PanelMesh* original : {&*hemisphere, &*box}) {
    auto text = WriteGdf(*original, "round trip");
    ASSERT_TRUE(text.ok()) << text.status();
    auto back = ReadGdf(*text, "round_trip.gdf");
    ASSERT_TRUE(back.ok()) << back.status();
    ExpectSameGeometry(*original, *back, kRoundTripTolerance);
    // A second generation is byte-identical: nothing drifts.
    auto again = WriteGdf(*back, "round trip");
    ASSERT_TRUE(again.ok()) << again.status();
    EXPECT_EQ(*again, *text);
    auto h0 = ComputeHydrostatics(*original, {}, std::nullopt);
    auto h1 = ComputeHydrostatics(*back, {}, std::nullopt);
    ASSERT_TRUE(h0.ok() && h1.ok());
    EXPECT_NEAR(h1->volume_m3, h0->volume_m3, kExactTolerance * h0->volume_m3);
  }
}

TEST(GdfWriterTest, RejectsEmptyMesh) {
  ASSERT_THAT(WriteGdf(PanelMesh(), "empty"), IsErrorWithMessage(HasSubstr("no panels")));
}

}  // namespace
}  // namespace seaway::mesh
