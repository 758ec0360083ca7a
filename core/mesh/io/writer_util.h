#pragma once
// Internal to the mesh writers: number formatting and the title and symmetry text that the
// writers put into their files.

#include <string>
#include <string_view>

#include "absl/status/status.h"
#include "core/mesh/panel_mesh.h"

namespace seaway::mesh::io_internal {

// Appends the shortest decimal text that reads back as exactly `value` (round trip exact).
void AppendDouble(double value, std::string* out);

// `title` on one line of ASCII: line ends and other control bytes become spaces, non-ASCII bytes
// '?', surrounding spaces are trimmed, at most `max_bytes` bytes are kept; `fallback` if nothing
// remains.
std::string OneLineTitle(std::string_view title, std::size_t max_bytes,
                         std::string_view fallback = "seaway panel mesh");

// "symmetry: none (full surface)" or, e.g., "symmetry: about y = 0 (ISY = 1); half mesh as
// stored, not mirrored".
std::string DescribeSymmetry(const MeshSymmetry& symmetry);

// InvalidArgument if the mesh has no panels (no writer produces a file no reader accepts).
absl::Status CheckWritable(const PanelMesh& mesh, std::string_view format_name);

}  // namespace seaway::mesh::io_internal
