#include "core/lifting/lifting_pressure.h"

#include <cmath>
#include <cstdlib>

namespace seaway::lifting {

Eigen::VectorXd SteadyDynamicPressure(const LiftingSurface& surface, const SurfaceGradient& gradient,
                                      const Eigen::VectorXd& mu, const Eigen::VectorXd& sigma,
                                      double speed_m_s, double density_kg_m3,
                                      const std::vector<double>& last_row_pressure_pa,
                                      bool quadratic_term) {
  const mesh::PanelMesh& body = surface.body;
  const int n = body.panel_count();
  Eigen::VectorXd p(n);
  for (int i = 0; i < n; ++i) {
    const double dphidx = gradient.Apply(i, mu).x() +
                          body.geometry()[static_cast<std::size_t>(i)].normal.x() * sigma[i];
    p[i] = density_kg_m3 * speed_m_s * dphidx;
  }
  if (quadratic_term) p += QuadraticBernoulliPressure(body, gradient, mu, sigma, density_kg_m3);
  if (last_row_pressure_pa.size() == surface.strips.size()) {
    for (std::size_t k = 0; k < surface.strips.size(); ++k) {
      if (std::isnan(last_row_pressure_pa[k])) continue;
      for (const WeightedPanel& w : surface.strips[k].last_row) p[w.panel] = last_row_pressure_pa[k];
    }
  }
  return p;
}

Eigen::VectorXd QuadraticBernoulliPressure(const mesh::PanelMesh& mesh, const SurfaceGradient& gradient,
                                           const Eigen::VectorXd& phi, const Eigen::VectorXd& dphi_dn,
                                           double density_kg_m3) {
  const int n = mesh.panel_count();
  if (phi.size() != n || dphi_dn.size() != n) std::abort();  // a caller bug (sizes per panel)
  Eigen::VectorXd p(n);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d v = gradient.Apply(i, phi) + mesh.geometry()[static_cast<std::size_t>(i)].normal * dphi_dn[i];
    p[i] = -0.5 * density_kg_m3 * v.squaredNorm();
  }
  return p;
}

}  // namespace seaway::lifting
