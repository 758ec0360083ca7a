#pragma once
// Reader of WAMIT low-order geometric data files (.gdf, WAMIT manual ch. 6):
//
//   line 1  header text (ignored)
//   line 2  ULEN GRAV   characteristic length and gravity of the WAMIT run, in the file's
//                       length unit; read and checked (finite, > 0) but not used: the vertex
//                       coordinates are dimensional and only `length_scale` converts them
//   line 3  ISX ISY     1 = x = 0 (resp. y = 0) is a plane of symmetry and only the half
//                       x >= 0 (y >= 0) is described; 0 = not. Kept as MeshSymmetry flags.
//   line 4  NPAN        number of panels
//   then    NPAN x 12 numbers: x y z of the four vertices of each panel, counter-clockwise
//           seen from the fluid (our convention too, so no reordering); a triangle repeats a
//           vertex.
//
// Extra tokens after the numbers on lines 2-4 are comments ("1 9.81  ULEN GRAV"). The vertex
// numbers are free format, read as one stream: 12 per line, 3 per line or any other split.
// Numbers may use a Fortran exponent ("1.0D+00"). Data after the NPAN-th panel is an error
// (NPAN too small), as is a file that ends early.

#include <string_view>

#include "absl/status/statusor.h"
#include "core/mesh/panel_mesh.h"

namespace seaway::mesh {

// bytes: the whole file. source_name: file name for messages ("<source_name>:<line>: ...").
// length_scale: metres per file length unit (1 for files in metres, 0.001 for millimetres).
// The vertices are welded (tolerance 1e-9 x bounding-box diagonal, at least 1e-12 m).
absl::StatusOr<PanelMesh> ReadGdf(std::string_view bytes, std::string_view source_name,
                                  double length_scale = 1.0);

}  // namespace seaway::mesh
