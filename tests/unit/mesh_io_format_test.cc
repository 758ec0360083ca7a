// Format names, guessing from file extensions, and the ReadMesh / WriteMesh dispatch.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "core/mesh/io/mesh_format.h"

namespace seaway::mesh {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

std::string ReadTestFile(const std::string& name) {
  std::ifstream in(std::string(SEAWAY_TEST_DATA_DIR) + "/meshes/" + name, std::ios::binary);
  EXPECT_TRUE(in.good()) << name;
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

constexpr MeshFileFormat kAll[] = {MeshFileFormat::kGdf, MeshFileFormat::kNemoh,
                                   MeshFileFormat::kStl, MeshFileFormat::kVtkLegacy,
                                   MeshFileFormat::kVtp};

TEST(MeshFormatTest, NamesRoundTrip) {
  for (MeshFileFormat format : kAll) {
    auto parsed = ParseMeshFileFormat(MeshFileFormatName(format));
    ASSERT_TRUE(parsed.ok()) << parsed.status();
    EXPECT_EQ(*parsed, format);
  }
  EXPECT_EQ(MeshFileFormatName(MeshFileFormat::kVtkLegacy), "vtk");
  auto upper = ParseMeshFileFormat("GDF");
  ASSERT_TRUE(upper.ok());
  EXPECT_EQ(*upper, MeshFileFormat::kGdf);
}

TEST(MeshFormatTest, ParseRejectsUnknownName) {
  auto parsed = ParseMeshFileFormat("obj");
  ASSERT_FALSE(parsed.ok());
  EXPECT_THAT(std::string(parsed.status().message()), HasSubstr("unknown mesh format 'obj'"));
  EXPECT_THAT(std::string(parsed.status().message()), HasSubstr("gdf, nemoh, stl, vtk, vtp"));
}

TEST(MeshFormatTest, GuessesFromExtension) {
  const std::pair<const char*, MeshFileFormat> cases[] = {
      {"hull.gdf", MeshFileFormat::kGdf},
      {"/runs/v1.2/HULL.GDF", MeshFileFormat::kGdf},
      {"mesh/L12.dat", MeshFileFormat::kNemoh},
      {"a.b.stl", MeshFileFormat::kStl},
      {"C:\\out\\hull.vtk", MeshFileFormat::kVtkLegacy},
      {"hull.VTP", MeshFileFormat::kVtp}};
  for (const auto& [path, format] : cases) {
    auto guessed = GuessMeshFileFormat(path);
    ASSERT_TRUE(guessed.ok()) << path << ": " << guessed.status();
    EXPECT_EQ(*guessed, format) << path;
  }
}

TEST(MeshFormatTest, GuessRejectsUnknownOrMissingExtension) {
  auto obj = GuessMeshFileFormat("hull.obj");
  ASSERT_FALSE(obj.ok());
  EXPECT_THAT(std::string(obj.status().message()), HasSubstr("extension '.obj'"));
  auto none = GuessMeshFileFormat("dir.v2/hull");
  ASSERT_FALSE(none.ok());
  EXPECT_THAT(std::string(none.status().message()), HasSubstr("extension (none)"));
}

TEST(MeshFormatTest, ReadMeshDispatchesToEachReader) {
  const std::pair<MeshFileFormat, const char*> cases[] = {
      {MeshFileFormat::kGdf, "box_half.gdf"},
      {MeshFileFormat::kNemoh, "box_half.dat"},
      {MeshFileFormat::kStl, "box_full_binary.stl"}};
  for (const auto& [format, name] : cases) {
    auto mesh = ReadMesh(format, ReadTestFile(name), name);
    ASSERT_TRUE(mesh.ok()) << name << ": " << mesh.status();
    EXPECT_FALSE(mesh->empty());
  }
  auto wrong = ReadMesh(MeshFileFormat::kNemoh, ReadTestFile("box_half.gdf"), "box_half.gdf");
  ASSERT_FALSE(wrong.ok());
  EXPECT_THAT(std::string(wrong.status().message()), StartsWith("box_half.gdf:1: expected '2'"));
}

TEST(MeshFormatTest, ReadMeshRejectsVtkAsExportOnly) {
  for (MeshFileFormat format : {MeshFileFormat::kVtkLegacy, MeshFileFormat::kVtp}) {
    auto mesh = ReadMesh(format, "# vtk DataFile Version 3.0\n", "hull.vtk");
    ASSERT_FALSE(mesh.ok());
    EXPECT_EQ(mesh.status().code(), absl::StatusCode::kInvalidArgument);
    EXPECT_THAT(std::string(mesh.status().message()), StartsWith("hull.vtk: reading "));
    EXPECT_THAT(std::string(mesh.status().message()), HasSubstr("export-only"));
  }
}

TEST(MeshFormatTest, WriteMeshDispatchesAndRefusesStl) {
  auto mesh = ReadMesh(MeshFileFormat::kGdf, ReadTestFile("box_half.gdf"), "box_half.gdf");
  ASSERT_TRUE(mesh.ok()) << mesh.status();
  for (MeshFileFormat format : {MeshFileFormat::kGdf, MeshFileFormat::kNemoh,
                                MeshFileFormat::kVtkLegacy, MeshFileFormat::kVtp}) {
    auto text = WriteMesh(*mesh, format, "box");
    ASSERT_TRUE(text.ok()) << MeshFileFormatName(format) << ": " << text.status();
    EXPECT_FALSE(text->empty());
  }
  // Readable formats read back to the same panel count and symmetry.
  for (MeshFileFormat format : {MeshFileFormat::kGdf, MeshFileFormat::kNemoh}) {
    auto text = WriteMesh(*mesh, format, "box");
    ASSERT_TRUE(text.ok());
    auto back = ReadMesh(format, *text, "back");
    ASSERT_TRUE(back.ok()) << back.status();
    EXPECT_EQ(back->panel_count(), mesh->panel_count());
    EXPECT_EQ(back->symmetry(), mesh->symmetry());
  }
  auto stl = WriteMesh(*mesh, MeshFileFormat::kStl, "box");
  ASSERT_FALSE(stl.ok());
  EXPECT_THAT(std::string(stl.status().message()), HasSubstr("writing stl is not supported"));
}

}  // namespace
}  // namespace seaway::mesh
