#include "core/mesh/io/gdf_writer.h"

#include "absl/strings/str_cat.h"
#include "core/mesh/io/writer_util.h"

namespace seaway::mesh {
namespace {

// WAMIT reads the header line as text; keep it to a conventional card width.
constexpr std::size_t kMaxTitleBytes = 72;
// Bytes per vertex line, for the reservation: three numbers of up to 24 characters.
constexpr std::size_t kVertexLineBytes = 3 * 25;

}  // namespace

absl::StatusOr<std::string> WriteGdf(const PanelMesh& mesh, std::string_view title) {
  if (absl::Status s = io_internal::CheckWritable(mesh, "GDF"); !s.ok()) return s;
  const MeshSymmetry& symmetry = mesh.symmetry();
  std::string out;
  out.reserve(128 + 4 * kVertexLineBytes * static_cast<std::size_t>(mesh.panel_count()));
  absl::StrAppend(&out, io_internal::OneLineTitle(title, kMaxTitleBytes), "\n");
  absl::StrAppend(&out, "1.0 9.81   ULEN GRAV\n");
  absl::StrAppend(&out, symmetry.about_x0 ? 1 : 0, " ", symmetry.about_y0 ? 1 : 0, "   ISX ISY\n");
  absl::StrAppend(&out, mesh.panel_count(), "\n");
  for (int p = 0; p < mesh.panel_count(); ++p) {
    const int corners = mesh.panels()[static_cast<std::size_t>(p)].corner_count();
    for (int c = 0; c < 4; ++c) {
      const Eigen::Vector3d& v = mesh.Corner(p, c < corners ? c : corners - 1);
      io_internal::AppendDouble(v.x(), &out);
      out.push_back(' ');
      io_internal::AppendDouble(v.y(), &out);
      out.push_back(' ');
      io_internal::AppendDouble(v.z(), &out);
      out.push_back('\n');
    }
  }
  return out;
}

}  // namespace seaway::mesh
