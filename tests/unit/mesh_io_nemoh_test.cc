// Nemoh mesh reading and writing: the committed box-barge sample, Nemoh's orientation
// convention, malformed-input messages (file:line and the problem), exact round trips.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "core/mesh/hydrostatics.h"
#include "core/mesh/io/gdf_reader.h"
#include "core/mesh/io/nemoh_reader.h"
#include "core/mesh/io/nemoh_writer.h"
#include "core/mesh/parametric/primitives.h"
#include "tests/support/status_matchers.h"
#include "tests/support/test_data.h"

namespace seaway::mesh {
namespace {

using test_support::IsErrorWithMessage;
using test_support::ReadMeshSample;
using ::testing::HasSubstr;
using ::testing::StartsWith;

// Flat panels on the box's plane faces: exact up to round-off.
constexpr double kExactTolerance = 1e-12;
constexpr double kBoxVolume = 8.0;  // x in [-2, 2], y in [-1, 1], z in [-1, 0]
// Nemoh's sample coordinates have 7 significant digits; the normal of its panel is radial to
// that precision.
constexpr double kSevenDigitTolerance = 1e-5;

TEST(NemohReaderTest, ReadsBoxHalfWithExactVolume) {
  auto mesh = ReadNemoh(ReadMeshSample("box_half.dat"), "box_half.dat");
  ASSERT_TRUE(mesh.ok()) << mesh.status();
  EXPECT_EQ(mesh->panel_count(), 7);
  EXPECT_EQ(mesh->vertex_count(), 11);
  EXPECT_TRUE(mesh->symmetry().about_y0);
  EXPECT_FALSE(mesh->symmetry().about_x0);
  auto h = ComputeHydrostatics(*mesh, {}, std::nullopt);
  ASSERT_TRUE(h.ok()) << h.status();
  EXPECT_NEAR(h->volume_m3, kBoxVolume, kExactTolerance * kBoxVolume);
}

TEST(NemohReaderTest, MatchesTheGdfOfTheSameBox) {
  auto nemoh = ReadNemoh(ReadMeshSample("box_half.dat"), "box_half.dat");
  auto gdf = ReadGdf(ReadMeshSample("box_half.gdf"), "box_half.gdf");
  ASSERT_TRUE(nemoh.ok()) << nemoh.status();
  ASSERT_TRUE(gdf.ok()) << gdf.status();
  ASSERT_EQ(nemoh->panel_count(), gdf->panel_count());
  for (int p = 0; p < nemoh->panel_count(); ++p) {
    const auto& a = nemoh->panels()[static_cast<std::size_t>(p)];
    ASSERT_EQ(a.corner_count(), gdf->panels()[static_cast<std::size_t>(p)].corner_count());
    for (int c = 0; c < a.corner_count(); ++c) EXPECT_EQ(nemoh->Corner(p, c), gdf->Corner(p, c));
  }
}

TEST(NemohReaderTest, RepeatedNodeMakesTriangle) {
  auto mesh = ReadNemoh(ReadMeshSample("box_half.dat"), "box_half.dat");
  ASSERT_TRUE(mesh.ok()) << mesh.status();
  EXPECT_TRUE(mesh->panels()[4].is_triangle());  // "8 7 9 9"
  EXPECT_TRUE(mesh->panels()[5].is_triangle());  // "8 9 10 10"
  EXPECT_FALSE(mesh->panels()[0].is_triangle());
}

TEST(NemohReaderTest, MatchesNemohOrientationConvention) {
  // Panel 1 of Nemoh's own Tests/Cylinder_test/mesh/L12.dat (a vertical cylinder of radius 5):
  // Nemoh's normal (P3 - P1) x (P4 - P2) points out of the body, radially outwards. Ours must
  // agree without reordering. Its bottom panel "1039 1040 1042 1041" repeats the centre node.
  const std::string text =
      "  2   1\n"
      "     1  0.4989727E+01  0.3203511E+00 -0.1000000E+02\n"
      "     2  0.4989727E+01  0.3203511E+00 -0.8333333E+01\n"
      "     3  0.5000000E+01  0.0000000E+00 -0.8333333E+01\n"
      "     4  0.5000000E+01  0.0000000E+00 -0.1000000E+02\n"
      "     5  0.0000000E+00  0.0000000E+00 -0.1000000E+02\n"
      "     6  0.0000000E+00  0.0000000E+00 -0.1000000E+02\n"
      "     7 -0.1581760E+01  0.5251803E+00 -0.1000000E+02\n"
      "     8 -0.1612158E+01  0.4227577E+00 -0.1000000E+02\n"
      "     0  0.0000000E+00  0.0000000E+00  0.0000000E+00\n"
      "      1      2      3      4\n"
      "      5      6      8      7\n"
      "      0      0      0      0\n";
  auto mesh = ReadNemoh(text, "L12.dat");
  ASSERT_TRUE(mesh.ok()) << mesh.status();
  const PanelGeometry& side = mesh->geometry()[0];
  const Eigen::Vector3d radial =
      Eigen::Vector3d(side.centroid.x(), side.centroid.y(), 0).normalized();
  EXPECT_NEAR(side.normal.dot(radial), 1.0, kSevenDigitTolerance);
  EXPECT_TRUE(mesh->panels()[1].is_triangle());  // nodes 5 and 6 coincide and are welded
  EXPECT_LT(mesh->geometry()[1].normal.z(), -1.0 + kSevenDigitTolerance);
}

TEST(NemohReaderTest, IsymZeroMeansNoSymmetry) {
  auto mesh =
      ReadNemoh("2 0\n1 0 0 -1\n2 0 1 -1\n3 1 1 -1\n0 0. 0. 0.\n1 2 3 3\n0 0 0 0\n", "isym0.dat");
  ASSERT_TRUE(mesh.ok()) << mesh.status();
  EXPECT_EQ(mesh->symmetry(), MeshSymmetry{});
}

TEST(NemohReaderTest, RejectsVertexIndexOutOfRange) {
  auto mesh = ReadNemoh(ReadMeshSample("bad_index.dat"), "bad_index.dat");
  ASSERT_THAT(mesh, IsErrorWithMessage(StartsWith("bad_index.dat:15: "),
                                       HasSubstr("panel 2: vertex index 99 out of range 1..11")));
  EXPECT_EQ(mesh.status().code(), absl::StatusCode::kInvalidArgument);
}

TEST(NemohReaderTest, RejectsMissingPanelTerminator) {
  ASSERT_THAT(ReadNemoh(ReadMeshSample("bad_no_terminator.dat"), "bad_no_terminator.dat"),
              IsErrorWithMessage(
                  StartsWith("bad_no_terminator.dat:20: "),
                  HasSubstr("file ends after 7 panels, before the end-of-panels line '0 0 0 0'")));
}

TEST(NemohReaderTest, RejectsMissingNodeTerminator) {
  ASSERT_THAT(ReadNemoh("2 1\n1 0 0 -1\n2 0 1 -1\n", "nodes.dat"),
              IsErrorWithMessage(StartsWith(
                  "nodes.dat:3: file ends after 2 nodes, before the end-of-nodes line")));
}

TEST(NemohReaderTest, RejectsBadHeader) {
  ASSERT_THAT(ReadNemoh("3 1\n", "marker.dat"),
              IsErrorWithMessage(StartsWith("marker.dat:1: expected '2'")));
  ASSERT_THAT(ReadNemoh("2 5\n", "isym.dat"),
              IsErrorWithMessage(StartsWith("isym.dat:1: ISYM must be 0 or 1, got '5'")));
  ASSERT_THAT(ReadNemoh("\n\n", "empty.dat"),
              IsErrorWithMessage(StartsWith("empty.dat:1: empty file")));
}

TEST(NemohReaderTest, RejectsMalformedNodeLines) {
  ASSERT_THAT(ReadNemoh("2 0\n1 0 0 -1\n3 0 1 -1\n", "seq.dat"),
              IsErrorWithMessage(StartsWith("seq.dat:3: node id 3 out of sequence: expected 2")));
  ASSERT_THAT(
      ReadNemoh("2 0\n1 0 0\n", "short.dat"),
      IsErrorWithMessage(StartsWith("short.dat:2: node 1: expected 4 numbers 'id x y z', got 3")));
  ASSERT_THAT(
      ReadNemoh("2 0\n1 0 zero -1\n", "text.dat"),
      IsErrorWithMessage(StartsWith("text.dat:2: node 1: expected a number for y, got 'zero'")));
  ASSERT_THAT(ReadNemoh("2 0\n1 0 0 -inf\n", "inf.dat"),
              IsErrorWithMessage(StartsWith("inf.dat:2: node 1: non-finite z coordinate '-inf'")));
}

TEST(NemohReaderTest, RejectsMalformedPanelLines) {
  const std::string nodes = "2 0\n1 0 0 -1\n2 0 1 -1\n3 1 1 -1\n0 0. 0. 0.\n";
  ASSERT_THAT(ReadNemoh(nodes + "1 2 3\n0 0 0 0\n", "three.dat"),
              IsErrorWithMessage(
                  StartsWith("three.dat:6: panel 1: expected 4 node ids 'n1 n2 n3 n4', got 3")));
  ASSERT_THAT(ReadNemoh(nodes + "1 2 3 3.5\n0 0 0 0\n", "real.dat"),
              IsErrorWithMessage(
                  StartsWith("real.dat:6: panel 1: expected an integer node id, got '3.5'")));
  ASSERT_THAT(ReadNemoh(nodes + "0 1 2 3\n0 0 0 0\n", "zero.dat"),
              IsErrorWithMessage(HasSubstr("vertex index 0 out of range 1..3")));
  ASSERT_THAT(ReadNemoh(nodes + "0 0 0 0\n", "none.dat"),
              IsErrorWithMessage(HasSubstr("the mesh has no panels")));
}

TEST(NemohWriterTest, RoundTripIsExact) {
  auto hemisphere = MakeHemisphere({2.5, 400});
  ASSERT_TRUE(hemisphere.ok()) << hemisphere.status();
  auto text = WriteNemoh(*hemisphere);
  ASSERT_TRUE(text.ok()) << text.status();
  auto back = ReadNemoh(*text, "hemisphere.dat");
  ASSERT_TRUE(back.ok()) << back.status();
  EXPECT_EQ(back->symmetry(), hemisphere->symmetry());
  ASSERT_EQ(back->panel_count(), hemisphere->panel_count());
  for (int p = 0; p < back->panel_count(); ++p) {
    const int corners = back->panels()[static_cast<std::size_t>(p)].corner_count();
    ASSERT_EQ(corners, hemisphere->panels()[static_cast<std::size_t>(p)].corner_count());
    for (int c = 0; c < corners; ++c) EXPECT_EQ(back->Corner(p, c), hemisphere->Corner(p, c));
  }
  auto again = WriteNemoh(*back);
  ASSERT_TRUE(again.ok());
  auto back_again = ReadNemoh(*again, "again.dat");
  ASSERT_TRUE(back_again.ok());
  EXPECT_EQ(back_again->vertices(), back->vertices());
}

TEST(NemohWriterTest, RefusesSymmetryAboutXZero) {
  const std::vector<Eigen::Vector3d> v = {{0, 0, -1}, {0, 1, -1}, {1, 1, -1}};
  Panel p;
  p.vertices = {0, 1, 2, kNoVertex};
  ASSERT_THAT(WriteNemoh(PanelMesh(v, {p}, MeshSymmetry{true, false})),
              IsErrorWithMessage(HasSubstr("symmetric about x = 0")));
}

}  // namespace
}  // namespace seaway::mesh
