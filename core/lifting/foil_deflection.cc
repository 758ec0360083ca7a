#include "core/lifting/foil_deflection.h"

#include <cstdlib>

namespace seaway::lifting {

FoilDeflectionCondition MakeFoilDeflectionCondition(const mesh::PanelMesh& body, int first_panel, int panels,
                                                    const Eigen::Vector3d& pivot_m, double speed_m_s) {
  if (first_panel < 0 || panels < 0 || first_panel + panels > body.panel_count()) std::abort();
  FoilDeflectionCondition c;
  c.rate_normal = Eigen::VectorXd::Zero(body.panel_count());
  c.displacement_term = Eigen::VectorXd::Zero(body.panel_count());
  for (int i = first_panel; i < first_panel + panels; ++i) {
    const mesh::PanelGeometry& g = body.geometry()[static_cast<std::size_t>(i)];
    const Eigen::Vector3d r = g.centroid - pivot_m;
    c.rate_normal[i] = r.x() * g.normal.z() - r.z() * g.normal.x();
    c.displacement_term[i] = -speed_m_s * g.normal.z();
  }
  return c;
}

Eigen::VectorXcd DeflectionConditionAmplitude(const FoilDeflectionCondition& c, double omega_rad_s) {
  return std::complex<double>(0.0, omega_rad_s) * c.rate_normal.cast<std::complex<double>>() +
         c.displacement_term.cast<std::complex<double>>();
}

}  // namespace seaway::lifting
