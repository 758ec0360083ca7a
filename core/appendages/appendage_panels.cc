#include "core/appendages/appendage_panels.h"

#include <cmath>
#include <vector>

namespace seaway::appendages {
namespace {
constexpr double kRadPerDeg = 3.14159265358979323846 / 180.0;
}  // namespace

mesh::PanelMesh WithAppendagePanels(const mesh::PanelMesh& hull, const AppendageSet& set) {
  std::vector<Eigen::Vector3d> vertices = hull.vertices();
  std::vector<mesh::Panel> panels = hull.panels();
  const bool half = hull.symmetry().about_y0;
  const TransomReference& t = set.transom;
  for (const Appendage& a : set.items) {
    const double span = a.kind == AppendageKind::kTrimFlap ? a.flap.span_m : a.interceptor.span_m;
    const double y_lo = half ? 0.0 : -0.5 * span, y_hi = 0.5 * span;
    // Hinge line at the edge, then the far edge: aft and down (flap) or straight down (blade).
    Eigen::Vector3d far_offset;
    if (a.kind == AppendageKind::kTrimFlap) {
      const double d = a.flap.deflection_deg * kRadPerDeg;
      far_offset = Eigen::Vector3d(-a.flap.chord_m * std::cos(d), 0.0, -a.flap.chord_m * std::sin(d));
    } else {
      far_offset = Eigen::Vector3d(0.0, 0.0, -a.interceptor.height_m);
    }
    const Eigen::Vector3d h0(t.x_m, y_lo, t.z_m), h1(t.x_m, y_hi, t.z_m);
    const std::int32_t base = static_cast<std::int32_t>(vertices.size());
    vertices.push_back(h0);
    vertices.push_back(h1);
    vertices.push_back(h1 + far_offset);
    vertices.push_back(h0 + far_offset);
    mesh::Panel p;
    p.vertices = {base, base + 1, base + 2, base + 3};
    p.tag = mesh::PanelTag::kAppendage;
    panels.push_back(p);
  }
  // Hydrofoils: their panelled surfaces as placed at attitude zero (valid by construction: the
  // set is validated; a placement error draws nothing).
  for (const Hydrofoil& f : set.foils) {
    absl::StatusOr<std::vector<lifting::RectangularFoil>> placed = PlaceHydrofoil(f, mesh::Attitude{}, half);
    if (!placed.ok()) continue;
    for (const lifting::RectangularFoil& w : *placed) {
      const std::int32_t base = static_cast<std::int32_t>(vertices.size());
      vertices.insert(vertices.end(), w.surface.body.vertices().begin(), w.surface.body.vertices().end());
      for (mesh::Panel p : w.surface.body.panels()) {
        for (std::int32_t& v : p.vertices) {
          if (v != mesh::kNoVertex) v += base;
        }
        p.tag = mesh::PanelTag::kAppendage;
        panels.push_back(p);
      }
    }
  }
  return mesh::PanelMesh(std::move(vertices), std::move(panels), hull.symmetry(), hull.transom_edge());
}

}  // namespace seaway::appendages
