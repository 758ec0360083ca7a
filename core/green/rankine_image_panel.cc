#include "core/green/rankine_image_panel.h"

namespace seaway::green {

RankinePanelIntegrals IntegrateRankineImagePanel(const std::array<Eigen::Vector3d, 4>& corners,
                                                 int corner_count,
                                                 const Eigen::Vector3d& field_point) {
  const int nc = corner_count == 3 ? 3 : 4;
  auto mirror = [](const Eigen::Vector3d& c) { return Eigen::Vector3d(c.x(), c.y(), -c.z()); };
  // Reflected and reversed: (c0, c3, c2, c1) or (c0, c2, c1), so the image normal is M n.
  std::array<Eigen::Vector3d, 4> image;
  image[0] = mirror(corners[0]);
  for (int k = 1; k < nc; ++k) image[k] = mirror(corners[nc - k]);
  if (nc == 3) image[3] = image[2];
  return IntegrateRankinePanel(image, nc, field_point);
}

RankinePanelIntegrals IntegrateRankineImagePanel(const mesh::PanelMesh& mesh, int panel,
                                                 const Eigen::Vector3d& field_point) {
  const int nc = mesh.panels()[static_cast<std::size_t>(panel)].corner_count();
  std::array<Eigen::Vector3d, 4> corners;
  for (int k = 0; k < nc; ++k) corners[k] = mesh.Corner(panel, k);
  if (nc == 3) corners[3] = corners[2];
  return IntegrateRankineImagePanel(corners, nc, field_point);
}

}  // namespace seaway::green
