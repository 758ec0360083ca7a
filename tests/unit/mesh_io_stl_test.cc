// STL reading, ASCII and binary: the committed full box barge, binary detection when the
// header starts with "solid", and malformed-input messages.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <limits>
#include <string>

#include "core/mesh/hydrostatics.h"
#include "core/mesh/io/stl_reader.h"
#include "tests/support/status_matchers.h"
#include "tests/support/test_data.h"

namespace seaway::mesh {
namespace {

using test_support::IsErrorWithMessage;
using test_support::ReadMeshSample;
using ::testing::HasSubstr;
using ::testing::StartsWith;

// Flat triangles on the box's plane faces: exact up to round-off.
constexpr double kExactTolerance = 1e-12;
constexpr double kBoxVolume = 8.0;  // x in [-2, 2], y in [-1, 1], z in [-1, 0]

void PutFloat(std::string& bytes, std::size_t offset, float value) {
  std::uint32_t bits = 0;
  std::memcpy(&bits, &value, sizeof(bits));
  for (int i = 0; i < 4; ++i) bytes[offset + i] = static_cast<char>((bits >> (8 * i)) & 0xff);
}

TEST(StlReaderTest, ReadsAsciiBoxWithExactVolume) {
  auto mesh = ReadStl(ReadMeshSample("box_full_ascii.stl"), "box_full_ascii.stl");
  ASSERT_TRUE(mesh.ok()) << mesh.status();
  EXPECT_EQ(mesh->panel_count(), 10);
  EXPECT_EQ(mesh->vertex_count(), 8);  // welded: 30 written corners, 8 box corners
  EXPECT_EQ(mesh->symmetry(), MeshSymmetry{});
  for (const Panel& p : mesh->panels()) EXPECT_TRUE(p.is_triangle());
  // The sample's facet normals are all "0 0 0": orientation must come from the vertex order.
  auto h = ComputeHydrostatics(*mesh, {}, std::nullopt);
  ASSERT_TRUE(h.ok()) << h.status();
  EXPECT_NEAR(h->volume_m3, kBoxVolume, kExactTolerance * kBoxVolume);
  EXPECT_NEAR(h->waterplane_area_m2, 8.0, kExactTolerance * 8.0);
}

TEST(StlReaderTest, BinaryAndAsciiGiveTheSameMesh) {
  const std::string binary = ReadMeshSample("box_full_binary.stl");
  // The sample's header begins with "solid", as some exporters write: the size decides.
  ASSERT_EQ(binary.compare(0, 5, "solid"), 0);
  auto from_binary = ReadStl(binary, "box_full_binary.stl");
  auto from_ascii = ReadStl(ReadMeshSample("box_full_ascii.stl"), "box_full_ascii.stl");
  ASSERT_TRUE(from_binary.ok()) << from_binary.status();
  ASSERT_TRUE(from_ascii.ok()) << from_ascii.status();
  EXPECT_EQ(from_binary->vertices(), from_ascii->vertices());
  ASSERT_EQ(from_binary->panel_count(), from_ascii->panel_count());
  for (int p = 0; p < from_binary->panel_count(); ++p) {
    EXPECT_EQ(from_binary->panels()[static_cast<std::size_t>(p)].vertices,
              from_ascii->panels()[static_cast<std::size_t>(p)].vertices);
  }
}

TEST(StlReaderTest, OrientationFollowsVertexOrderNotFacetNormal) {
  // Counter-clockwise seen from below (the fluid), with a facet normal claiming +z.
  const std::string text =
      "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 -1\nvertex 0 1 -1\nvertex 1 0 -1\n"
      "endloop\nendfacet\nendsolid t\n";
  auto mesh = ReadStl(text, "t.stl");
  ASSERT_TRUE(mesh.ok()) << mesh.status();
  EXPECT_NEAR(mesh->geometry()[0].normal.z(), -1.0, kExactTolerance);
}

TEST(StlReaderTest, AcceptsUppercaseKeywordsAndSeveralSolids) {
  const std::string facet =
      "FACET NORMAL 0 0 0\n OUTER LOOP\n VERTEX 0 0 -1\n VERTEX 0 1 -1\n VERTEX 1 0 -1\n"
      " ENDLOOP\nENDFACET\n";
  auto mesh =
      ReadStl("SOLID a\n" + facet + "ENDSOLID a\nsolid b\n" + facet + "endsolid\n\n", "upper.stl");
  ASSERT_TRUE(mesh.ok()) << mesh.status();
  EXPECT_EQ(mesh->panel_count(), 2);
}

TEST(StlReaderTest, AppliesLengthScale) {
  constexpr double kMillimetre = 1e-3;
  auto mesh = ReadStl(ReadMeshSample("box_full_binary.stl"), "box.stl", kMillimetre);
  ASSERT_TRUE(mesh.ok()) << mesh.status();
  auto h = ComputeHydrostatics(*mesh, {}, std::nullopt);
  ASSERT_TRUE(h.ok()) << h.status();
  const double volume = kBoxVolume * kMillimetre * kMillimetre * kMillimetre;
  EXPECT_NEAR(h->volume_m3, volume, kExactTolerance * volume);
}

TEST(StlReaderTest, RejectsMisspelledKeyword) {
  auto mesh = ReadStl(ReadMeshSample("bad_keyword.stl"), "bad_keyword.stl");
  ASSERT_THAT(mesh, IsErrorWithMessage(StartsWith("bad_keyword.stl:11: "),
                                       HasSubstr("facet 2: expected 'vertex', got 'vertx'")));
  EXPECT_EQ(mesh.status().code(), absl::StatusCode::kInvalidArgument);
}

TEST(StlReaderTest, RejectsTruncatedBinary) {
  ASSERT_THAT(ReadStl(ReadMeshSample("bad_truncated_binary.stl"), "bad_truncated_binary.stl"),
              IsErrorWithMessage(
                  StartsWith("bad_truncated_binary.stl: "),
                  HasSubstr("declares 10 triangles, which take 84 + 50 x 10 = 584 bytes, but the "
                            "file has 404 bytes")));
}

TEST(StlReaderTest, RejectsTruncatedAscii) {
  const std::string text = ReadMeshSample("box_full_ascii.stl");
  ASSERT_THAT(
      ReadStl(text.substr(0, text.find("endsolid")), "cut.stl"),
      IsErrorWithMessage(
          StartsWith("cut.stl:71: "),
          HasSubstr("file ends after 10 facets, where 'facet' or 'endsolid' was expected")));
  ASSERT_THAT(ReadStl(text.substr(0, text.find("endloop")), "mid.stl"),
              IsErrorWithMessage(StartsWith("mid.stl:7: "),
                                 HasSubstr("file ends after 0 facets, where 'endloop'")));
}

TEST(StlReaderTest, RejectsNonFiniteBinaryCoordinate) {
  std::string binary = ReadMeshSample("box_full_binary.stl");
  const std::size_t record = 84 + 50 * 2;                                     // triangle 3
  PutFloat(binary, record + 12 + 4, std::numeric_limits<float>::infinity());  // vertex 1, y
  ASSERT_THAT(
      ReadStl(binary, "inf.stl"),
      IsErrorWithMessage(StartsWith("inf.stl: triangle 3 (byte offset 184): vertex 1: non-finite y "
                                    "coordinate 'inf'")));
}

TEST(StlReaderTest, RejectsNonFiniteAsciiCoordinate) {
  std::string text = ReadMeshSample("box_full_ascii.stl");
  text.replace(text.find("vertex 2.0"), 10, "vertex nan");
  ASSERT_THAT(
      ReadStl(text, "nan.stl"),
      IsErrorWithMessage(StartsWith("nan.stl:4: facet 1 vertex 1: non-finite x coordinate 'nan'")));
}

TEST(StlReaderTest, RejectsEmptyTinyAndTriangleFreeInputs) {
  ASSERT_THAT(ReadStl("", "empty.stl"),
              IsErrorWithMessage(StartsWith("empty.stl: not a readable STL file: 0 bytes")));
  ASSERT_THAT(ReadStl("hello world", "hello.stl"),
              IsErrorWithMessage(HasSubstr("does not begin with 'solid'")));
  std::string zero(84, '\0');  // a binary header declaring 0 triangles
  ASSERT_THAT(ReadStl(zero, "zero.stl"), IsErrorWithMessage(HasSubstr("triangle count of 0")));
  ASSERT_THAT(ReadStl("solid x\nendsolid x\n", "solid.stl"),
              IsErrorWithMessage(StartsWith("solid.stl:2: the STL solid holds no")));
}

TEST(StlReaderTest, HugeDeclaredBinaryCountIsRejectedBySize) {
  std::string bytes(84 + 50, '\0');
  for (int i = 0; i < 4; ++i) bytes[80 + i] = static_cast<char>(0xff);  // 4294967295 triangles
  ASSERT_THAT(ReadStl(bytes, "huge.stl"),
              IsErrorWithMessage(HasSubstr("declares 4294967295 triangles")));
}

}  // namespace
}  // namespace seaway::mesh
