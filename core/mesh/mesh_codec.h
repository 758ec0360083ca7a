#pragma once
// A compact, canonical binary encoding of a PanelMesh, used to store hull surfaces and to
// compute their content hash. Equal meshes (same vertices, panels, tags, symmetry, transom
// edge, in the same order) encode to equal bytes on every machine.
//
// Layout (little-endian): "SWMESH\0\1" magic (8 bytes), uint8 symmetry bits (1 = about x = 0,
// 2 = about y = 0), uint32 vertex count V, uint32 panel count P, uint32 transom edge count E,
// V x 3 float64 coordinates (metres), P x (4 int32 vertex indices, kNoVertex = -1 for a
// triangle's fourth, 1 uint8 tag), E x 2 int32 vertex indices.

#include <string>
#include <string_view>

#include "absl/status/statusor.h"
#include "core/mesh/panel_mesh.h"

namespace seaway::mesh {

std::string EncodeMesh(const PanelMesh& mesh);

// Decodes bytes written by EncodeMesh. Errors (truncated input, bad magic, counts that do not
// fit the input, indices out of range, unknown tags, non-finite coordinates) name the part.
absl::StatusOr<PanelMesh> DecodeMesh(std::string_view bytes);

}  // namespace seaway::mesh
