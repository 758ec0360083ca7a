#include "core/lifting/foil_on_body.h"

#include <vector>

#include "absl/strings/str_format.h"

namespace seaway::lifting {

absl::Status AppendFoil(const RectangularFoil& foil, TransomLiftingSurface* body) {
  const mesh::PanelMesh& hull = body->surface.body;
  const mesh::PanelMesh& wing = foil.surface.body;
  const bool half = hull.symmetry().about_y0;
  if (wing.symmetry().about_x0 || (wing.symmetry().about_y0 && !half)) {
    return absl::InvalidArgumentError(
        "foil on body: a foil flagged symmetric on a body that is not a y-symmetric half");
  }
  for (int v = 0; v < wing.vertex_count(); ++v) {
    const Eigen::Vector3d& p = wing.vertices()[static_cast<std::size_t>(v)];
    if (half && p.y() < 0.0) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "foil on body: vertex at y = %g m on a y-symmetric half body (a centreline foil is "
          "given as its half y >= 0, a fin pair as its fin at y > 0)", p.y()));
    }
    if (p.z() > 0.0) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "foil on body: vertex at z = %g m above the calm waterplane (foils must be submerged)", p.z()));
    }
  }
  const int v0 = hull.vertex_count(), p0 = hull.panel_count();
  std::vector<Eigen::Vector3d> vertices = hull.vertices();
  vertices.insert(vertices.end(), wing.vertices().begin(), wing.vertices().end());
  std::vector<mesh::Panel> panels = hull.panels();
  for (mesh::Panel p : wing.panels()) {
    for (std::int32_t& v : p.vertices) {
      if (v != mesh::kNoVertex) v += v0;
    }
    p.tag = mesh::PanelTag::kHull;
    panels.push_back(p);
  }
  FoilRange range;
  range.first_panel = p0;
  range.panels = wing.panel_count();
  range.first_strip = static_cast<int>(body->surface.strips.size());
  range.strips = static_cast<int>(foil.surface.strips.size());
  for (TrailingEdgeStrip s : foil.surface.strips) {
    for (WeightedPanel& w : s.last_row) w.panel += p0;
    for (WeightedPanel& w : s.row_ahead) w.panel += p0;
    for (int& v : s.edge_vertices) {
      if (v >= 0) v += v0;
    }
    body->surface.strips.push_back(std::move(s));
  }
  for (SurfaceStencil st : foil.surface.stencil) {
    for (int* i : {&st.chord_prev, &st.chord_next, &st.span_prev, &st.span_next}) {
      if (*i >= 0) *i += p0;
    }
    body->surface.stencil.push_back(st);
  }
  body->surface.body = mesh::PanelMesh(std::move(vertices), std::move(panels), hull.symmetry(), hull.transom_edge());
  body->wetted_panel.insert(body->wetted_panel.end(), static_cast<std::size_t>(wing.panel_count()), -1);
  body->foils.push_back(range);
  return absl::OkStatus();
}

}  // namespace seaway::lifting
