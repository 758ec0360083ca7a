#include "core/mesh/particulars.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace seaway::mesh {

MainDimensions ComputeMainDimensions(const PanelMesh& wetted, double waterline_tolerance_m) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  double x_min = kInf, x_max = -kInf, y_min = kInf, y_max = -kInf, z_min = kInf;
  const MeshSymmetry& s = wetted.symmetry();
  for (const Eigen::Vector3d& v : wetted.vertices()) {
    z_min = std::min(z_min, v.z());
    if (std::abs(v.z()) > waterline_tolerance_m) continue;
    x_min = std::min(x_min, s.about_x0 ? -std::abs(v.x()) : v.x());
    x_max = std::max(x_max, s.about_x0 ? std::abs(v.x()) : v.x());
    y_min = std::min(y_min, s.about_y0 ? -std::abs(v.y()) : v.y());
    y_max = std::max(y_max, s.about_y0 ? std::abs(v.y()) : v.y());
  }
  MainDimensions d;
  if (x_max >= x_min) {
    d.length_wl_m = x_max - x_min;
    d.beam_wl_m = y_max - y_min;
    d.x_aft_wl_m = x_min;
    d.x_fore_wl_m = x_max;
  }
  if (std::isfinite(z_min)) d.draft_m = -z_min;
  return d;
}

}  // namespace seaway::mesh
