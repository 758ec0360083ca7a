#pragma once
// A closed body carrying lift: its panel mesh plus the edge where the flow leaves it (a
// trailing edge, later a transom edge) and the strips of the flat wake shed there.
//
// Frame: the mesh frame (metres, x forward, y to port, z up; core/mesh/panel_mesh.h); the
// uniform stream relative to the body is U in -x (the ship advances in +x), so the wake leaves
// the edge towards -x. Normals point out of the body into the fluid.
//
// Each TrailingEdgeStrip is one segment of the shedding edge between two mesh vertices, with
// the panels that meet there. A "station" is a weighted sum of panel doublet strengths that
// equals the potential jump across the sheet at that chordwise station:
//   foil trailing edge   jump = mu_upper - mu_lower   (weights +1 on the upper panel, -1 on the
//                        lower one; upper = the side the wake normal +z points to)
//   transom (issue 6)    jump = the single hull panel's mu (one weight)
// The closing condition (trailing_edge_condition.h) differentiates that jump in x across the
// edge, from the row ahead, the last row and the first wake panel.

#include <Eigen/Core>
#include <utility>
#include <vector>

#include "core/mesh/panel_mesh.h"

namespace seaway::lifting {

struct WeightedPanel {
  int panel = 0;       // 0-based index into the body mesh
  double weight = 0;   // dimensionless (+1 / -1)
};

struct TrailingEdgeStrip {
  // The edge segment, metres, mesh frame; edge[0].y < edge[1].y.
  std::array<Eigen::Vector3d, 2> edge;
  // The mesh vertex indices of edge[0], edge[1] (to exclude the edge from surface gradients).
  std::array<int, 2> edge_vertices{-1, -1};
  std::vector<WeightedPanel> last_row;   // the panels touching the edge
  std::vector<WeightedPanel> row_ahead;  // the panels just upstream of those (same sides)
};

// Neighbours of a panel on a structured surface, for the surface gradient of mu (the tangential
// perturbation velocity): the previous / next panel along the chordwise line (around the
// leading edge, never across the shedding edge) and along the span. -1 = none (a one-sided
// difference is then taken from the next-but-one panel). span_prev_mirrored: the previous
// spanwise neighbour is the y-mirror image of span_prev (the root strip of a half mesh).
struct SurfaceStencil {
  int chord_prev = -1, chord_next = -1;
  int span_prev = -1, span_next = -1;
  bool span_prev_mirrored = false;
  bool has_gradient() const { return chord_prev >= 0 || chord_next >= 0; }
};

struct LiftingSurface {
  mesh::PanelMesh body;  // closed; with about_y0 symmetry only the half y >= 0 is stored
  std::vector<TrailingEdgeStrip> strips;
  // One per body panel; a panel without chordwise neighbours (e.g. a flat tip cap) gets no
  // tangential gradient (its pressure then holds the normal-velocity part only; state it where
  // forces on such panels matter).
  std::vector<SurfaceStencil> stencil;
  double reference_area_m2 = 0.0;  // full-span planform area for coefficients
};

// A body that sheds no wake (no strips, no stencils): the non-lifting Morino problem.
inline LiftingSurface WithoutStrips(const mesh::PanelMesh& body) {
  LiftingSurface s;
  s.body = body;
  s.stencil.assign(static_cast<std::size_t>(body.panel_count()), SurfaceStencil{});
  return s;
}

}  // namespace seaway::lifting
