#pragma once
// The mesh file formats Seaway reads and writes, and one entry point for each direction.
//
//   format       name     extension  read  write
//   kGdf         "gdf"    .gdf       yes   yes    WAMIT low-order GDF (gdf_reader.h)
//   kNemoh       "nemoh"  .dat       yes   yes    Nemoh mesh (nemoh_reader.h)
//   kStl         "stl"    .stl       yes   no     STL, ASCII or binary (stl_reader.h)
//   kVtkLegacy   "vtk"    .vtk       no    yes    VTK legacy ASCII POLYDATA (vtk_writer.h)
//   kVtp         "vtp"    .vtp       no    yes    VTK XML PolyData, ASCII (vtk_writer.h)
//
// VTK files are for viewing only. STL is not written: it cannot carry the symmetry flags, and
// a half mesh must never turn into a full surface silently.

#include <string>
#include <string_view>

#include "absl/status/statusor.h"
#include "core/mesh/panel_mesh.h"

namespace seaway::mesh {

enum class MeshFileFormat { kGdf, kNemoh, kStl, kVtkLegacy, kVtp };

// "gdf", "nemoh", "stl", "vtk", "vtp".
std::string_view MeshFileFormatName(MeshFileFormat format);

// Inverse of MeshFileFormatName, case-insensitive; the error lists the known names.
absl::StatusOr<MeshFileFormat> ParseMeshFileFormat(std::string_view name);

// From the extension of `path` (case-insensitive): .gdf, .dat (Nemoh), .stl, .vtk, .vtp.
absl::StatusOr<MeshFileFormat> GuessMeshFileFormat(std::string_view path);

// Reads a mesh from the whole file `bytes`, dispatching to ReadGdf, ReadNemoh or ReadStl.
// source_name names the file in messages; length_scale is metres per file length unit.
// kVtkLegacy and kVtp: InvalidArgument (export-only formats).
absl::StatusOr<PanelMesh> ReadMesh(MeshFileFormat format, std::string_view bytes,
                                   std::string_view source_name, double length_scale = 1.0);

// Writes `mesh` as a whole file, dispatching to WriteGdf, WriteNemoh, WriteVtkLegacy or
// WriteVtp; `title` goes into the file's header or comment where the format has one.
// kStl: InvalidArgument (not written, see above).
absl::StatusOr<std::string> WriteMesh(const PanelMesh& mesh, MeshFileFormat format,
                                      std::string_view title);

}  // namespace seaway::mesh
