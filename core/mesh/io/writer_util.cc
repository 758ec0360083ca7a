#include "core/mesh/io/writer_util.h"

#include <charconv>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"

namespace seaway::mesh::io_internal {

void AppendDouble(double value, std::string* out) {
  char buffer[32];  // the shortest round-trip form of a double takes at most 24 characters
  const std::to_chars_result result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  out->append(buffer, result.ptr);
}

std::string OneLineTitle(std::string_view title, std::size_t max_bytes, std::string_view fallback) {
  std::string line;
  for (char c : title) {
    const auto u = static_cast<unsigned char>(c);
    line.push_back(u < 0x20 || u == 0x7f ? ' ' : u > 0x7f ? '?' : c);
  }
  const std::size_t first = line.find_first_not_of(' ');
  if (first == std::string::npos) return std::string(fallback.substr(0, max_bytes));
  line = line.substr(first, line.find_last_not_of(' ') - first + 1);
  if (line.size() > max_bytes) line.resize(max_bytes);
  return line;
}

std::string DescribeSymmetry(const MeshSymmetry& symmetry) {
  if (!symmetry.about_x0 && !symmetry.about_y0) return "symmetry: none (full surface)";
  std::string planes;
  if (symmetry.about_x0) planes = "about x = 0 (ISX = 1)";
  if (symmetry.about_y0) {
    absl::StrAppend(&planes, planes.empty() ? "" : " and ", "about y = 0 (ISY = 1)");
  }
  return absl::StrCat("symmetry: ", planes, "; ", symmetry.image_count() == 2 ? "half" : "quarter",
                      " mesh as stored, not mirrored");
}

absl::Status CheckWritable(const PanelMesh& mesh, std::string_view format_name) {
  if (mesh.empty()) {
    return absl::InvalidArgumentError(
        absl::StrFormat("cannot write %s: the mesh has no panels", format_name));
  }
  return absl::OkStatus();
}

}  // namespace seaway::mesh::io_internal
