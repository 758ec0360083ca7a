#include "core/mesh/io/mesh_format.h"

#include "absl/strings/ascii.h"
#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "core/mesh/io/gdf_reader.h"
#include "core/mesh/io/gdf_writer.h"
#include "core/mesh/io/nemoh_reader.h"
#include "core/mesh/io/nemoh_writer.h"
#include "core/mesh/io/stl_reader.h"
#include "core/mesh/io/text_scanner.h"
#include "core/mesh/io/vtk_writer.h"

namespace seaway::mesh {
namespace {

struct FormatInfo {
  MeshFileFormat format;
  std::string_view name;
  std::string_view extension;
};

constexpr FormatInfo kFormats[] = {
    {MeshFileFormat::kGdf, "gdf", ".gdf"}, {MeshFileFormat::kNemoh, "nemoh", ".dat"},
    {MeshFileFormat::kStl, "stl", ".stl"}, {MeshFileFormat::kVtkLegacy, "vtk", ".vtk"},
    {MeshFileFormat::kVtp, "vtp", ".vtp"},
};

}  // namespace

std::string_view MeshFileFormatName(MeshFileFormat format) {
  for (const FormatInfo& info : kFormats) {
    if (info.format == format) return info.name;
  }
  return "unknown";
}

absl::StatusOr<MeshFileFormat> ParseMeshFileFormat(std::string_view name) {
  for (const FormatInfo& info : kFormats) {
    if (absl::EqualsIgnoreCase(io_internal::AsAbsl(name), io_internal::AsAbsl(info.name)))
      return info.format;
  }
  return absl::InvalidArgumentError(absl::StrCat("unknown mesh format ", io_internal::Quote(name),
                                                 ": expected one of gdf, nemoh, stl, vtk, vtp"));
}

absl::StatusOr<MeshFileFormat> GuessMeshFileFormat(std::string_view path) {
  const std::size_t slash = path.find_last_of("/\\");
  const std::string_view file = slash == std::string_view::npos ? path : path.substr(slash + 1);
  const std::size_t dot = file.find_last_of('.');
  const std::string_view extension =
      dot == std::string_view::npos ? std::string_view() : file.substr(dot);
  for (const FormatInfo& info : kFormats) {
    if (absl::EqualsIgnoreCase(io_internal::AsAbsl(extension), io_internal::AsAbsl(info.extension)))
      return info.format;
  }
  return absl::InvalidArgumentError(absl::StrCat(
      "cannot tell the mesh format of ", io_internal::Quote(path), " from its extension ",
      extension.empty() ? "(none)" : io_internal::Quote(extension),
      ": expected .gdf, .dat (Nemoh), .stl, .vtk or .vtp, or name the format"));
}

absl::StatusOr<PanelMesh> ReadMesh(MeshFileFormat format, std::string_view bytes,
                                   std::string_view source_name, double length_scale) {
  switch (format) {
    case MeshFileFormat::kGdf:
      return ReadGdf(bytes, source_name, length_scale);
    case MeshFileFormat::kNemoh:
      return ReadNemoh(bytes, source_name, length_scale);
    case MeshFileFormat::kStl:
      return ReadStl(bytes, source_name, length_scale);
    case MeshFileFormat::kVtkLegacy:
    case MeshFileFormat::kVtp:
      break;
  }
  return absl::InvalidArgumentError(
      absl::StrFormat("%s: reading %s files is not supported: VTK is an export-only format for "
                      "viewing meshes; read gdf, nemoh or stl",
                      source_name, MeshFileFormatName(format)));
}

absl::StatusOr<std::string> WriteMesh(const PanelMesh& mesh, MeshFileFormat format,
                                      std::string_view title) {
  switch (format) {
    case MeshFileFormat::kGdf:
      return WriteGdf(mesh, title);
    case MeshFileFormat::kNemoh:
      return WriteNemoh(mesh);
    case MeshFileFormat::kVtkLegacy:
      return WriteVtkLegacy(mesh, title);
    case MeshFileFormat::kVtp:
      return WriteVtp(mesh, title);
    case MeshFileFormat::kStl:
      break;
  }
  return absl::InvalidArgumentError(
      "writing stl is not supported: STL cannot carry symmetry flags, and a half mesh must not "
      "silently become a full surface; write gdf, nemoh, vtk or vtp");
}

}  // namespace seaway::mesh
