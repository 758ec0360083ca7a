#include "fuzz/entries/fuzz_entries.h"

#include <cstdlib>
#include <string>
#include <string_view>

#include "core/mesh/io/mesh_format.h"

namespace seaway::fuzz {
int FuzzMeshReader(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  constexpr mesh::MeshFileFormat kFormats[] = {mesh::MeshFileFormat::kGdf, mesh::MeshFileFormat::kNemoh,
                                               mesh::MeshFileFormat::kStl, mesh::MeshFileFormat::kVtkLegacy,
                                               mesh::MeshFileFormat::kVtp};
  const mesh::MeshFileFormat format = kFormats[data[0] % 5];
  const std::string_view bytes(reinterpret_cast<const char*>(data + 1), size - 1);
  absl::StatusOr<mesh::PanelMesh> m = mesh::ReadMesh(format, bytes, "fuzz.input");
  RequireMessage(m.status());
  if (!m.ok() && m.status().message().find("fuzz.input") == std::string_view::npos) std::abort();
  return 0;
}

}  // namespace seaway::fuzz
