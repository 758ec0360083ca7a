// Format names, guessing from file extensions, and the ReadMesh / WriteMesh dispatch.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "core/mesh/io/mesh_format.h"
#include "tests/support/status_matchers.h"
#include "tests/support/test_data.h"

namespace seaway::mesh {
namespace {

using test_support::IsErrorWithMessage;
using test_support::ReadMeshSample;
using ::testing::HasSubstr;
using ::testing::StartsWith;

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
  ASSERT_THAT(ParseMeshFileFormat("obj"),
              IsErrorWithMessage(HasSubstr("unknown mesh format 'obj'"),
                                 HasSubstr("gdf, nemoh, stl, vtk, vtp")));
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
  ASSERT_THAT(GuessMeshFileFormat("hull.obj"), IsErrorWithMessage(HasSubstr("extension '.obj'")));
  ASSERT_THAT(GuessMeshFileFormat("dir.v2/hull"),
              IsErrorWithMessage(HasSubstr("extension (none)")));
}

TEST(MeshFormatTest, ReadMeshDispatchesToEachReader) {
  const std::pair<MeshFileFormat, const char*> cases[] = {
      {MeshFileFormat::kGdf, "box_half.gdf"},
      {MeshFileFormat::kNemoh, "box_half.dat"},
      {MeshFileFormat::kStl, "box_full_binary.stl"}};
  for (const auto& [format, name] : cases) {
    auto mesh = ReadMesh(format, ReadMeshSample(name), name);
    ASSERT_TRUE(mesh.ok()) << name << ": " << mesh.status();
    EXPECT_FALSE(mesh->empty());
  }
  ASSERT_THAT(ReadMesh(MeshFileFormat::kNemoh, ReadMeshSample("box_half.gdf"), "box_half.gdf"),
              IsErrorWithMessage(StartsWith("box_half.gdf:1: expected '2'")));
}

TEST(MeshFormatTest, ReadMeshRejectsVtkAsExportOnly) {
  for (MeshFileFormat format : {MeshFileFormat::kVtkLegacy, MeshFileFormat::kVtp}) {
    auto mesh = ReadMesh(format, "# vtk DataFile Version 3.0\n", "hull.vtk");
    ASSERT_THAT(mesh,
                IsErrorWithMessage(StartsWith("hull.vtk: reading "), HasSubstr("export-only")));
    EXPECT_EQ(mesh.status().code(), absl::StatusCode::kInvalidArgument);
  }
}

TEST(MeshFormatTest, WriteMeshDispatchesAndRefusesStl) {
  auto mesh = ReadMesh(MeshFileFormat::kGdf, ReadMeshSample("box_half.gdf"), "box_half.gdf");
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
  ASSERT_THAT(WriteMesh(*mesh, MeshFileFormat::kStl, "box"),
              IsErrorWithMessage(HasSubstr("writing stl is not supported")));
}

}  // namespace
}  // namespace seaway::mesh
