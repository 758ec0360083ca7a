#pragma once
// Main dimensions of a wetted mesh read off its geometry: the waterline is the set of vertices
// on z = 0 (within a tolerance), the keel its lowest vertex. Symmetry images are included.

#include "core/mesh/panel_mesh.h"

namespace seaway::mesh {

struct MainDimensions {
  double length_wl_m = 0.0;  // extent in x of the waterline vertices
  double beam_wl_m = 0.0;    // extent in y of the waterline vertices
  double draft_m = 0.0;      // -z of the lowest vertex
  double x_aft_wl_m = 0.0;   // x of the aft end of the waterline
  double x_fore_wl_m = 0.0;  // x of the fore end of the waterline
};

// waterline_tolerance_m: a vertex with |z| <= tolerance is on the waterline.
MainDimensions ComputeMainDimensions(const PanelMesh& wetted, double waterline_tolerance_m = 1e-9);

}  // namespace seaway::mesh
