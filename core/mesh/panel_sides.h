#pragma once
// The sides (edges between consecutive corners) of a mesh's panels, keyed by the undirected
// vertex pair: which panels share a side. Degenerate sides (one vertex twice) are left out.

#include <algorithm>
#include <map>
#include <utility>
#include <vector>

#include "core/mesh/panel_mesh.h"

namespace seaway::mesh {

// Side `corner` of `panel` runs from its corner `corner` to corner `corner + 1` (mod count).
struct PanelSide {
  int panel = 0;
  int corner = 0;
};

// (lower vertex index, higher vertex index) -> the panels having that side, in panel order.
inline std::map<std::pair<int, int>, std::vector<PanelSide>> PanelsBySide(const PanelMesh& mesh) {
  std::map<std::pair<int, int>, std::vector<PanelSide>> sides;
  for (int j = 0; j < mesh.panel_count(); ++j) {
    const Panel& p = mesh.panels()[static_cast<std::size_t>(j)];
    const int count = p.corner_count();
    for (int c = 0; c < count; ++c) {
      const int a = p.vertices[static_cast<std::size_t>(c)];
      const int b = p.vertices[static_cast<std::size_t>((c + 1) % count)];
      if (a == b) continue;
      sides[{std::min(a, b), std::max(a, b)}].push_back({j, c});
    }
  }
  return sides;
}

}  // namespace seaway::mesh
