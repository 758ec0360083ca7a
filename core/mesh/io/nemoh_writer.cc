#include "core/mesh/io/nemoh_writer.h"

#include "absl/strings/str_cat.h"
#include "core/mesh/io/writer_util.h"

namespace seaway::mesh {

absl::StatusOr<std::string> WriteNemoh(const PanelMesh& mesh) {
  if (absl::Status s = io_internal::CheckWritable(mesh, "Nemoh"); !s.ok()) return s;
  if (mesh.symmetry().about_x0) {
    return absl::InvalidArgumentError(
        "cannot write Nemoh: the mesh is symmetric about x = 0, which Nemoh's format cannot "
        "express (write GDF, or mirror the mesh explicitly first)");
  }
  std::string out;
  absl::StrAppend(&out, "2 ", mesh.symmetry().about_y0 ? 1 : 0, "\n");
  for (int v = 0; v < mesh.vertex_count(); ++v) {
    const Eigen::Vector3d& q = mesh.vertices()[static_cast<std::size_t>(v)];
    absl::StrAppend(&out, v + 1);
    for (int axis = 0; axis < 3; ++axis) {
      out.push_back(' ');
      io_internal::AppendDouble(q[axis], &out);
    }
    out.push_back('\n');
  }
  out += "0 0. 0. 0.\n";
  for (const Panel& panel : mesh.panels()) {
    const int corners = panel.corner_count();
    for (int c = 0; c < 4; ++c) {
      absl::StrAppend(&out, c == 0 ? "" : " ", panel.vertices[c < corners ? c : corners - 1] + 1);
    }
    out.push_back('\n');
  }
  out += "0 0 0 0\n";
  return out;
}

}  // namespace seaway::mesh
