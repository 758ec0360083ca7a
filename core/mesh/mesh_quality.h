#pragma once
// Quality checks of a WETTED panel mesh (the hull below z = 0 as ClipAtWaterplane or a mesh
// reader returns it) before it goes to hydrostatics and the BEM solver.
//
// CheckMeshQuality returns InvalidArgument with the FIRST problem found, in this order:
//   1. the options are invalid (MeshQualityOptions::Validate);
//   2. the mesh has no panels;
//   3. it has more than max_panels panels (ResourceExhausted: a limit, not a malformed mesh);
//   4. a corner has non-finite coordinates;
//   5. a panel is degenerate: repeated corners (same vertex, or two vertices at the same
//      point) or an area below min_panel_area_fraction of the mean panel area;
//   6. a quadrilateral is warped by more than max_warp;
//   7. a corner lies above the waterline (z > waterline_tolerance_m);
//   8. two panels sharing an edge traverse it in the same direction (their normals are
//      opposite), or the whole mesh is inverted (int z n_z dS over the full surface, the
//      displaced volume, is not positive: the normals point into the body);
//   9. (require_closed) an edge is used by one panel only and is neither on the waterline
//      (both ends within waterline_tolerance_m of z = 0) nor on a symmetry plane of the mesh
//      (both ends within the same tolerance of y = 0 for about_y0, of x = 0 for about_x0);
//  10. an edge is used by three or more panels (non-manifold).
// Within one kind the problem with the lowest panel number is reported.
//
// Numbering in messages: panels and vertices are 1-based ("panel 7", "edge (v3, v9)"), as in
// mesh files (WAMIT GDF/PNL order); add 1 to the index into PanelMesh::panels()/vertices().
// Coordinates are metres in the mesh frame.
//
// Cost: O(P log P) for P panels (one sort of the 4 P half edges); about 0.1 s for 200k panels.

#include <string>
#include <vector>

#include "absl/status/status.h"
#include "core/mesh/panel_mesh.h"

namespace seaway::mesh {

struct MeshQualityOptions {
  int max_panels = 200000;
  // A panel with an area below this fraction of the mean panel area is degenerate.
  double min_panel_area_fraction = 1e-8;
  // Quad warp: largest distance of a corner from the panel's mean plane (through the corners'
  // mean, normal along (v2 - v0) x (v3 - v1)) divided by sqrt(panel area). Dimensionless.
  double max_warp = 0.05;
  // m. Vertices with z > this are above the waterline; |z| <= this is on the waterline (and
  // |y| <= this, |x| <= this, on the symmetry planes y = 0, x = 0).
  double waterline_tolerance_m = 1e-6;
  // Whether an edge used by one panel only (other than on the waterline or a symmetry plane)
  // is an error. Non-manifold edges are errors either way.
  bool require_closed = true;

  // InvalidArgument naming the field: max_panels >= 1, min_panel_area_fraction in [0, 1),
  // max_warp > 0, waterline_tolerance_m >= 0, all finite.
  absl::Status Validate() const;
};

absl::Status CheckMeshQuality(const PanelMesh& mesh, const MeshQualityOptions& options);

// Non-fatal observations, one line per kind with a count and the worst panel (1-based):
// panels with an aspect ratio above kWarnAspectRatio (longest side over the mean width across
// it: side^2 / area for a quad, side^2 / (2 area) for a triangle), and neighbours sharing an
// edge whose areas differ by more than kWarnAreaRatio. Empty for a good mesh. O(P log P).
inline constexpr double kWarnAspectRatio = 20.0;
inline constexpr double kWarnAreaRatio = 10.0;
std::vector<std::string> MeshQualityWarnings(const PanelMesh& mesh);

}  // namespace seaway::mesh
