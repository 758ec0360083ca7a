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

ThinWingLoad HarmonicThinWingLoad(const LiftingSurface& surface, const std::vector<PanelPair>& pairs,
                                  int first_strip, int strip_count, const Eigen::VectorXcd& mu,
                                  const Eigen::VectorXcd& wake, double speed_m_s, double omega_rad_s,
                                  double density_kg_m3, double reference_x_m) {
  const mesh::PanelMesh& body = surface.body;
  if (mu.size() != body.panel_count() || wake.size() != static_cast<Eigen::Index>(surface.strips.size()) ||
      first_strip < 0 || strip_count < 0 || first_strip + strip_count > static_cast<int>(surface.strips.size())) {
    std::abort();  // a caller bug (sizes per panel and per strip)
  }
  using cd = std::complex<double>;
  cd circulation = 0.0, circulation_moment = 0.0;  // sum w dy, sum (x_TE - x_r) w dy
  for (int k = first_strip; k < first_strip + strip_count; ++k) {
    const TrailingEdgeStrip& s = surface.strips[static_cast<std::size_t>(k)];
    const cd wdy = wake[k] * (s.edge[1].y() - s.edge[0].y());
    circulation += wdy;
    circulation_moment += (0.5 * (s.edge[0].x() + s.edge[1].x()) - reference_x_m) * wdy;
  }
  cd planform = 0.0, planform_moment = 0.0;  // sum Delta A, sum (x - x_r) Delta A
  for (const PanelPair& p : pairs) {
    const mesh::PanelGeometry& g = body.geometry()[static_cast<std::size_t>(p.upper)];
    const cd da = (mu[p.upper] - mu[p.lower]) * g.area * std::abs(g.normal.z());
    planform += da;
    planform_moment += (g.centroid.x() - reference_x_m) * da;
  }
  const double factor = (body.symmetry().about_y0 ? 2.0 : 1.0) * density_kg_m3;
  const cd iw(0.0, omega_rad_s);
  ThinWingLoad out;
  out.lift_n = factor * (speed_m_s * circulation + iw * planform);
  out.pitch_moment_nm = -factor * (iw * planform_moment + speed_m_s * (circulation_moment + planform));
  return out;
}

std::complex<double> HarmonicThinWingLift(const LiftingSurface& surface, const std::vector<PanelPair>& pairs,
                                          const Eigen::VectorXcd& mu, const Eigen::VectorXcd& wake,
                                          double speed_m_s, double omega_rad_s, double density_kg_m3) {
  return HarmonicThinWingLoad(surface, pairs, 0, static_cast<int>(surface.strips.size()), mu, wake, speed_m_s,
                              omega_rad_s, density_kg_m3, 0.0)
      .lift_n;
}

}  // namespace seaway::lifting
