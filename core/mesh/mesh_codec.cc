#include "core/mesh/mesh_codec.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "absl/strings/str_format.h"

namespace seaway::mesh {
namespace {

constexpr char kMagic[8] = {'S', 'W', 'M', 'E', 'S', 'H', '\0', '\1'};
constexpr std::size_t kHeaderBytes = 8 + 1 + 3 * 4;
constexpr std::size_t kVertexBytes = 3 * 8;
constexpr std::size_t kPanelBytes = 4 * 4 + 1;
constexpr std::size_t kEdgeBytes = 2 * 4;

static_assert(sizeof(double) == 8, "IEEE-754 double required");

// Byte order is fixed little-endian independent of the host.
template <typename T>
void Put(std::string& out, T value) {
  using U = std::conditional_t<sizeof(T) == 8, std::uint64_t,
                               std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint8_t>>;
  U bits;
  std::memcpy(&bits, &value, sizeof(T));
  for (std::size_t i = 0; i < sizeof(T); ++i) {
    out.push_back(static_cast<char>((bits >> (8 * i)) & 0xFF));
  }
}

template <typename T>
T Get(std::string_view in, std::size_t& offset) {
  using U = std::conditional_t<sizeof(T) == 8, std::uint64_t,
                               std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint8_t>>;
  U bits = 0;
  for (std::size_t i = 0; i < sizeof(T); ++i) {
    bits |= static_cast<U>(static_cast<unsigned char>(in[offset + i])) << (8 * i);
  }
  offset += sizeof(T);
  T value;
  std::memcpy(&value, &bits, sizeof(T));
  return value;
}

}  // namespace

std::string EncodeMesh(const PanelMesh& mesh) {
  std::string out(kMagic, sizeof(kMagic));
  const MeshSymmetry& s = mesh.symmetry();
  Put<std::uint8_t>(out, static_cast<std::uint8_t>((s.about_x0 ? 1 : 0) | (s.about_y0 ? 2 : 0)));
  Put<std::uint32_t>(out, static_cast<std::uint32_t>(mesh.vertex_count()));
  Put<std::uint32_t>(out, static_cast<std::uint32_t>(mesh.panel_count()));
  Put<std::uint32_t>(out, static_cast<std::uint32_t>(mesh.transom_edge().size()));
  for (const Eigen::Vector3d& v : mesh.vertices()) {
    for (int i = 0; i < 3; ++i) Put<double>(out, v[i]);
  }
  for (const Panel& p : mesh.panels()) {
    for (std::int32_t v : p.vertices) Put<std::int32_t>(out, v);
    Put<std::uint8_t>(out, static_cast<std::uint8_t>(p.tag));
  }
  for (const Edge& e : mesh.transom_edge()) {
    Put<std::int32_t>(out, e[0]);
    Put<std::int32_t>(out, e[1]);
  }
  return out;
}

absl::StatusOr<PanelMesh> DecodeMesh(std::string_view bytes) {
  if (bytes.size() < kHeaderBytes || std::memcmp(bytes.data(), kMagic, sizeof(kMagic)) != 0) {
    return absl::DataLossError("stored mesh: missing or bad header (not a Seaway mesh blob)");
  }
  std::size_t offset = sizeof(kMagic);
  const auto bits = Get<std::uint8_t>(bytes, offset);
  if (bits > 3) return absl::DataLossError("stored mesh: unknown symmetry bits");
  const auto n_vertices = Get<std::uint32_t>(bytes, offset);
  const auto n_panels = Get<std::uint32_t>(bytes, offset);
  const auto n_edges = Get<std::uint32_t>(bytes, offset);
  const std::uint64_t expected = kHeaderBytes + std::uint64_t{n_vertices} * kVertexBytes +
                                 std::uint64_t{n_panels} * kPanelBytes +
                                 std::uint64_t{n_edges} * kEdgeBytes;
  if (expected != bytes.size()) {
    return absl::DataLossError(
        absl::StrFormat("stored mesh: %u vertices, %u panels, %u edges need %u bytes, blob has %u",
                        n_vertices, n_panels, n_edges, expected, bytes.size()));
  }
  std::vector<Eigen::Vector3d> vertices(n_vertices);
  for (std::uint32_t v = 0; v < n_vertices; ++v) {
    for (int i = 0; i < 3; ++i) vertices[v][i] = Get<double>(bytes, offset);
    if (!vertices[v].allFinite()) {
      return absl::DataLossError(absl::StrFormat("stored mesh: vertex %u is not finite", v));
    }
  }
  auto in_range = [n_vertices](std::int32_t v) {
    return v >= 0 && static_cast<std::uint32_t>(v) < n_vertices;
  };
  std::vector<Panel> panels(n_panels);
  for (std::uint32_t p = 0; p < n_panels; ++p) {
    for (std::int32_t& v : panels[p].vertices) v = Get<std::int32_t>(bytes, offset);
    const auto tag = Get<std::uint8_t>(bytes, offset);
    if (tag > static_cast<std::uint8_t>(PanelTag::kTransom)) {
      return absl::DataLossError(absl::StrFormat("stored mesh: panel %u has unknown tag", p));
    }
    panels[p].tag = static_cast<PanelTag>(tag);
    const auto& c = panels[p].vertices;
    if (!in_range(c[0]) || !in_range(c[1]) || !in_range(c[2]) ||
        !(c[3] == kNoVertex || in_range(c[3]))) {
      return absl::DataLossError(
          absl::StrFormat("stored mesh: panel %u has a vertex index out of range", p));
    }
  }
  std::vector<Edge> edges(n_edges);
  for (std::uint32_t e = 0; e < n_edges; ++e) {
    edges[e] = {Get<std::int32_t>(bytes, offset), Get<std::int32_t>(bytes, offset)};
    if (!in_range(edges[e][0]) || !in_range(edges[e][1])) {
      return absl::DataLossError(
          absl::StrFormat("stored mesh: transom edge %u has a vertex index out of range", e));
    }
  }
  return PanelMesh(std::move(vertices), std::move(panels),
                   MeshSymmetry{(bits & 1) != 0, (bits & 2) != 0}, std::move(edges));
}

}  // namespace seaway::mesh
