#pragma once
// Writer of Nemoh mesh files (.dat; format in nemoh_reader.h): "2 ISYM", the nodes "id x y z",
// "0 0. 0. 0.", the panels "n1 n2 n3 n4" (a triangle repeats its last node), "0 0 0 0".
//
// Coordinates in metres with the shortest digits that read back exactly. Nemoh knows only the
// symmetry about y = 0 (ISYM); a mesh symmetric about x = 0 is refused rather than mirrored
// (mirror it explicitly with PanelMesh::Mirrored, or write GDF). No panel tags, no transom edge.
// The file has no title line: Nemoh's format has none.

#include <string>

#include "absl/status/statusor.h"
#include "core/mesh/panel_mesh.h"

namespace seaway::mesh {

// Errors: a mesh without panels, a mesh flagged symmetric about x = 0.
absl::StatusOr<std::string> WriteNemoh(const PanelMesh& mesh);

}  // namespace seaway::mesh
