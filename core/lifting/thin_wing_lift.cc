#include "core/lifting/thin_wing_lift.h"

#include <cmath>
#include <cstdlib>

namespace seaway::lifting {

std::vector<PanelPair> FoilSidePairs(const RectangularFoil& foil) {
  std::vector<PanelPair> pairs;
  const auto& upper = foil.panel_of[0];
  const auto& lower = foil.panel_of[1];
  for (std::size_t i = 0; i < upper.size(); ++i) {
    for (std::size_t j = 0; j < upper[i].size(); ++j) pairs.push_back({upper[i][j], lower[i][j]});
  }
  return pairs;
}

std::complex<double> HarmonicThinWingLift(const LiftingSurface& surface, const std::vector<PanelPair>& pairs,
                                          const Eigen::VectorXcd& mu, const Eigen::VectorXcd& wake,
                                          double speed_m_s, double omega_rad_s, double density_kg_m3) {
  const mesh::PanelMesh& body = surface.body;
  if (mu.size() != body.panel_count() || wake.size() != static_cast<Eigen::Index>(surface.strips.size())) {
    std::abort();  // a caller bug (sizes per panel and per strip)
  }
  std::complex<double> circulation = 0.0;
  for (std::size_t k = 0; k < surface.strips.size(); ++k) {
    const TrailingEdgeStrip& s = surface.strips[k];
    circulation += wake[static_cast<Eigen::Index>(k)] * (s.edge[1].y() - s.edge[0].y());
  }
  std::complex<double> planform = 0.0;
  for (const PanelPair& p : pairs) {
    const mesh::PanelGeometry& g = body.geometry()[static_cast<std::size_t>(p.upper)];
    planform += (mu[p.upper] - mu[p.lower]) * g.area * std::abs(g.normal.z());
  }
  const double span_factor = body.symmetry().about_y0 ? 2.0 : 1.0;
  return span_factor * density_kg_m3 *
         (speed_m_s * circulation + std::complex<double>(0.0, omega_rad_s) * planform);
}

}  // namespace seaway::lifting
