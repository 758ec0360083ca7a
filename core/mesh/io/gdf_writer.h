#pragma once
// Writer of WAMIT low-order geometric data files (.gdf; format in gdf_reader.h):
//
//   <title>
//   1.0 9.81   ULEN GRAV
//   <ISX> <ISY>   ISX ISY
//   <NPAN>
//   x y z          one vertex per line, four lines per panel; a triangle repeats its last
//   ...            vertex
//
// Coordinates are written in metres with the shortest digits that read back exactly, so
// ReadGdf(WriteGdf(mesh)) reproduces every corner bit for bit. ULEN = 1 m and GRAV = 9.81 m/s^2
// are nominal values for WAMIT; they carry no geometry. The symmetry flags become ISX/ISY and
// a half mesh is written as stored. GDF has no panel tags and no transom edge: both are lost.

#include <string>
#include <string_view>

#include "absl/status/statusor.h"
#include "core/mesh/panel_mesh.h"

namespace seaway::mesh {

// title: the header line (control characters become spaces; an empty title gets a default).
// Error: a mesh without panels.
absl::StatusOr<std::string> WriteGdf(const PanelMesh& mesh, std::string_view title);

}  // namespace seaway::mesh
