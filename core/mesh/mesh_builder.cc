#include "core/mesh/mesh_builder.h"

#include <set>
#include <utility>

namespace seaway::mesh {

void MeshBuilder::AddQuad(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                          const Eigen::Vector3d& c, const Eigen::Vector3d& d, PanelTag tag) {
  const auto base = static_cast<std::int32_t>(corners_.size());
  corners_.insert(corners_.end(), {a, b, c, d});
  Panel p;
  p.vertices = {base, base + 1, base + 2, base + 3};
  p.tag = tag;
  panels_.push_back(p);
}

void MeshBuilder::AddTriangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                              const Eigen::Vector3d& c, PanelTag tag) {
  const auto base = static_cast<std::int32_t>(corners_.size());
  corners_.insert(corners_.end(), {a, b, c});
  Panel p;
  p.vertices = {base, base + 1, base + 2, kNoVertex};
  p.tag = tag;
  panels_.push_back(p);
}

void MeshBuilder::AddGrid(const std::vector<std::vector<Eigen::Vector3d>>& points, bool flip,
                          PanelTag tag) {
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    for (std::size_t j = 0; j + 1 < points[i].size(); ++j) {
      const Eigen::Vector3d& p00 = points[i][j];
      const Eigen::Vector3d& p10 = points[i + 1][j];
      const Eigen::Vector3d& p11 = points[i + 1][j + 1];
      const Eigen::Vector3d& p01 = points[i][j + 1];
      if (flip) {
        AddQuad(p00, p01, p11, p10, tag);
      } else {
        AddQuad(p00, p10, p11, p01, tag);
      }
    }
  }
}

void MeshBuilder::AddTransomEdge(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const auto base = static_cast<std::int32_t>(corners_.size());
  corners_.insert(corners_.end(), {a, b});
  transom_.push_back({base, base + 1});
}

PanelMesh MeshBuilder::Build(MeshSymmetry symmetry) const {
  const PanelMesh welded = PanelMesh(corners_, panels_, symmetry, transom_).Welded(weld_tolerance_);
  // Drop panels that collapsed below three distinct corners, then unused vertices.
  std::vector<Panel> kept;
  for (const Panel& p : welded.panels()) {
    std::set<std::int32_t> distinct(p.vertices.begin(), p.vertices.begin() + p.corner_count());
    if (static_cast<int>(distinct.size()) == p.corner_count()) kept.push_back(p);
  }
  std::vector<std::int32_t> remap(welded.vertices().size(), kNoVertex);
  std::vector<Eigen::Vector3d> vertices;
  auto use = [&](std::int32_t v) {
    auto& r = remap[static_cast<std::size_t>(v)];
    if (r == kNoVertex) {
      r = static_cast<std::int32_t>(vertices.size());
      vertices.push_back(welded.vertices()[static_cast<std::size_t>(v)]);
    }
    return r;
  };
  for (Panel& p : kept) {
    for (int c = 0; c < p.corner_count(); ++c) p.vertices[c] = use(p.vertices[c]);
  }
  std::vector<Edge> transom;
  for (const Edge& e : welded.transom_edge()) {
    if (e[0] == e[1]) continue;
    transom.push_back({use(e[0]), use(e[1])});
  }
  return PanelMesh(std::move(vertices), std::move(kept), symmetry, std::move(transom));
}

}  // namespace seaway::mesh
