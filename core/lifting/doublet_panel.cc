#include "core/lifting/doublet_panel.h"

#include <cmath>

#include "core/green/rankine_image_panel.h"
#include "core/green/rankine_panel.h"

namespace seaway::lifting {
namespace {

constexpr double kInvFourPi = 0.25 / M_PI;

}  // namespace

double ImageCoefficient(bem::FreeSurfaceImage image) {
  switch (image) {
    case bem::FreeSurfaceImage::kInfiniteFrequency:
      return -1.0;
    case bem::FreeSurfaceImage::kRigidWall:
      return 1.0;
    case bem::FreeSurfaceImage::kNone:
      return 0.0;
  }
  return 0.0;
}

namespace {

// The direct integrals plus c times the image's, scaled to unit-strength potentials.
SourceDoubletPanelInfluence WithImage(const green::RankinePanelIntegrals& direct,
                                      const std::array<Eigen::Vector3d, 4>& corners,
                                      int corner_count, const Eigen::Vector3d& field_point,
                                      bem::FreeSurfaceImage image) {
  double s = direct.source, d = direct.dipole;
  Eigen::Vector3d ds = direct.source_gradient, dd = direct.dipole_gradient;
  const double c = ImageCoefficient(image);
  if (c != 0.0) {
    const green::RankinePanelIntegrals mirror =
        green::IntegrateRankineImagePanel(corners, corner_count, field_point);
    s += c * mirror.source;
    d += c * mirror.dipole;
    ds += c * mirror.source_gradient;
    dd += c * mirror.dipole_gradient;
  }
  SourceDoubletPanelInfluence out;
  out.source.potential = -kInvFourPi * s;
  out.source.velocity = -kInvFourPi * ds;
  out.doublet.potential = kInvFourPi * d;
  out.doublet.velocity = kInvFourPi * dd;
  return out;
}

}  // namespace

SourceDoubletPanelInfluence IntegrateSourceDoubletPanel(
    const std::array<Eigen::Vector3d, 4>& corners, int corner_count,
    const Eigen::Vector3d& field_point, bem::FreeSurfaceImage image) {
  return WithImage(green::IntegrateRankinePanel(corners, corner_count, field_point), corners,
                   corner_count, field_point, image);
}

SourceDoubletPanelInfluence IntegrateOwnSourceDoubletPanel(
    const std::array<Eigen::Vector3d, 4>& corners, int corner_count,
    const Eigen::Vector3d& centroid, bem::FreeSurfaceImage image) {
  green::RankinePanelIntegrals direct = green::IntegrateRankinePanel(corners, corner_count, centroid);
  direct.dipole = -2.0 * M_PI;  // the limit from behind: potential -1/2
  return WithImage(direct, corners, corner_count, centroid, image);
}

DoubletPanelInfluence IntegrateDoubletPanel(const std::array<Eigen::Vector3d, 4>& corners,
                                            int corner_count, const Eigen::Vector3d& field_point,
                                            bem::FreeSurfaceImage image) {
  return IntegrateSourceDoubletPanel(corners, corner_count, field_point, image).doublet;
}

SourcePanelInfluence IntegrateSourcePanel(const std::array<Eigen::Vector3d, 4>& corners,
                                          int corner_count, const Eigen::Vector3d& field_point,
                                          bem::FreeSurfaceImage image) {
  return IntegrateSourceDoubletPanel(corners, corner_count, field_point, image).source;
}

std::array<Eigen::Vector3d, 4> PanelCorners(const mesh::PanelMesh& mesh, int panel) {
  const int nc = mesh.panels()[static_cast<std::size_t>(panel)].corner_count();
  std::array<Eigen::Vector3d, 4> corners;
  for (int k = 0; k < nc; ++k) corners[k] = mesh.Corner(panel, k);
  if (nc == 3) corners[3] = corners[2];
  return corners;
}

SourceDoubletPanelInfluence IntegrateSourceDoubletPanel(const mesh::PanelMesh& mesh, int panel,
                                                        const Eigen::Vector3d& field_point,
                                                        bem::FreeSurfaceImage image) {
  const int nc = mesh.panels()[static_cast<std::size_t>(panel)].corner_count();
  return IntegrateSourceDoubletPanel(PanelCorners(mesh, panel), nc, field_point, image);
}

}  // namespace seaway::lifting
