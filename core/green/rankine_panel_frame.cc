#include "core/green/rankine_panel_frame.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace seaway::green {

bool MakeRankinePanelFrame(const std::array<Eigen::Vector3d, 4>& corners, int corner_count,
                           RankinePanelFrame* frame) {
  const int nc = corner_count == 3 ? 3 : 4;
  frame->corner_count = nc;
  Eigen::Vector3d normal = nc == 3 ? (corners[1] - corners[0]).cross(corners[2] - corners[0])
                                   : (corners[2] - corners[0]).cross(corners[3] - corners[1]);
  frame->twice_area = normal.norm();
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (int k = 0; k < nc; ++k) centre += corners[k];
  centre /= nc;
  double diameter2 = 0.0;  // m^2
  for (int i = 0; i < nc; ++i) {
    for (int j = i + 1; j < nc; ++j)
      diameter2 = std::max(diameter2, (corners[i] - corners[j]).squaredNorm());
  }
  const double diameter = std::sqrt(diameter2);
  frame->centre = centre;
  frame->diameter = diameter;
  if (!(frame->twice_area > 0.0) || !(diameter > 0.0)) return false;
  normal /= frame->twice_area;
  frame->normal = normal;
  for (int k = 0; k < nc; ++k) {
    const Eigen::Vector3d c = corners[k] - centre;
    frame->plane[k] = c - normal.dot(c) * normal;
  }
  if (nc == 3) frame->plane[3] = frame->plane[2];
  return true;
}

}  // namespace seaway::green
