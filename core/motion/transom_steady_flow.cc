#include "core/motion/transom_steady_flow.h"

#include <limits>
#include <vector>

#include "absl/strings/str_format.h"
#include "core/bem/hydrodynamic_coefficients.h"
#include "core/bem/influence_tables.h"
#include "core/lifting/lifting_pressure.h"
#include "core/lifting/morino_waterline_term.h"
#include "core/lifting/surface_gradient.h"
#include "core/lifting/thin_wing_lift.h"
#include "core/lifting/transom_lifting_surface.h"
#include "core/lifting/unsteady_lifting.h"
#include "core/motion/transom_hydrodynamics.h"

namespace seaway::motion {

bem::InfluenceTableOptions SteadyTableOptions(double u, const TransomSteadyOptions& o) {
  bem::InfluenceTableOptions to;
  to.speed_m_s = u;
  to.time_step_s = o.time_step_s;
  to.lags = o.memory_steps;
  to.gravity_m_s2 = o.gravity_m_s2;
  to.water_density_kg_m3 = o.density_kg_m3;
  to.threads = o.threads;
  to.cancel = o.cancel;
  return to;
}

absl::StatusOr<TransomSteadyFlow> SolveTransomSteadyFlow(const mesh::PanelMesh& wetted,
                                                         double heave_m, double u,
                                                         const TransomSteadyOptions& o,
                                                         const std::vector<lifting::RectangularFoil>& foils) {
  if (!(u > 0.0 && u <= 100.0)) {
    return absl::InvalidArgumentError(
        absl::StrFormat("transom steady flow: speed %g m/s: must be in (0, 100]", u));
  }
  absl::StatusOr<std::shared_ptr<const TransomHydrodynamics>> problem =
      TransomHydrodynamics::Create(wetted, SteadyTableOptions(u, o), o.transom_flow, foils);
  if (!problem.ok()) return problem.status();
  const lifting::TransomLiftingSurface& tl = (*problem)->lifting_body();
  const lifting::LiftingSurface& surface = tl.surface;
  const int n = surface.body.panel_count();
  Eigen::VectorXd sigma(n);
  for (int j = 0; j < n; ++j) sigma[j] = u * surface.body.geometry()[static_cast<std::size_t>(j)].normal.x();
  Eigen::MatrixXd line_matrix;
  Eigen::VectorXd line_sigma;
  int segments = 0;
  if (o.waterline_term) {
    lifting::MorinoWaterlineOptions wo;
    wo.speed_m_s = u;
    wo.time_step_s = o.time_step_s;
    wo.lags = o.memory_steps;
    wo.gravity_m_s2 = o.gravity_m_s2;
    wo.threads = o.threads;
    absl::StatusOr<lifting::MorinoWaterlineTerm> term = lifting::MorinoWaterlineTerm::Build(surface.body, wo);
    if (!term.ok()) return term.status();
    const std::vector<double> c = lifting::SteadyLagWeights(o.memory_steps, o.time_step_s, bem::kDefaultTaperFraction);
    absl::StatusOr<Eigen::MatrixXd> matrix = term->SteadyDoubletMatrix(c);
    if (!matrix.ok()) return matrix.status();
    absl::StatusOr<Eigen::VectorXd> source_part = term->SteadySourceTerm(c, sigma);
    if (!source_part.ok()) return source_part.status();
    line_matrix = *std::move(matrix);
    line_sigma = *std::move(source_part);
    segments = term->segments();
  }
  absl::StatusOr<Eigen::VectorXd> x = (*problem)->stepper().SolveSteady(
      sigma, tl.HydrostaticClosingTerm(u, o.gravity_m_s2), bem::kDefaultTaperFraction,
      o.waterline_term ? &line_matrix : nullptr, o.waterline_term ? &line_sigma : nullptr);
  if (!x.ok()) return x.status();
  // Atmospheric total pressure at the transom's last rows; the foils' keep theirs (NaN).
  std::vector<double> last_row_pressure(surface.strips.size(), std::numeric_limits<double>::quiet_NaN());
  for (std::size_t k = 0; k < tl.last_row_z_m.size(); ++k) {
    last_row_pressure[k] = o.density_kg_m3 * o.gravity_m_s2 * tl.last_row_z_m[k];
  }
  const lifting::SurfaceGradient gradient(surface.body);
  TransomSteadyFlow flow;
  flow.pressure_pa = lifting::SteadyDynamicPressure(surface, gradient, x->head(n), sigma, u,
                                                    o.density_kg_m3, last_row_pressure,
                                                    o.quadratic_pressure);
  flow.wake_strength = x->tail(static_cast<int>(surface.strips.size()));
  flow.body_panels = n;
  flow.strips = static_cast<int>(surface.strips.size());
  flow.waterline_segments = segments;
  // The hull panels' pressure force, then each foil's Kutta-Joukowski load (header).
  Eigen::VectorXd hull_pressure = flow.pressure_pa;
  for (const lifting::FoilRange& r : tl.foils) hull_pressure.segment(r.first_panel, r.panels).setZero();
  Eigen::Vector2d f = HeaveForceAndPitchMoment(surface.body, hull_pressure, heave_m);
  const Eigen::VectorXcd mu = x->head(n).cast<std::complex<double>>();
  const Eigen::VectorXcd wake = flow.wake_strength.cast<std::complex<double>>();
  for (std::size_t i = 0; i < tl.foils.size(); ++i) {
    const lifting::FoilRange& r = tl.foils[i];
    std::vector<lifting::PanelPair> pairs = lifting::FoilSidePairs(foils[i]);
    for (lifting::PanelPair& p : pairs) {
      p.upper += r.first_panel;
      p.lower += r.first_panel;
    }
    const lifting::ThinWingLoad load = lifting::HarmonicThinWingLoad(
        surface, pairs, r.first_strip, r.strips, mu, wake, u, 0.0, o.density_kg_m3, 0.0);
    const Eigen::Vector2d foil(load.lift_n.real(), load.pitch_moment_nm.real());
    flow.foil_force.push_back(foil);
    f += foil;
  }
  flow.heave_force_n = f(0);
  flow.pitch_moment_nm = f(1);
  return flow;
}

}  // namespace seaway::motion

namespace seaway::motion {

Eigen::Vector2d HeaveForceAndPitchMoment(const mesh::PanelMesh& wetted,
                                         const Eigen::VectorXd& pressure_pa, double heave_m) {
  const double halves = wetted.symmetry().about_y0 ? 2.0 : 1.0;
  Eigen::Vector2d f = Eigen::Vector2d::Zero();
  for (int i = 0; i < wetted.panel_count(); ++i) {
    const mesh::PanelGeometry& g = wetted.geometry()[static_cast<std::size_t>(i)];
    const Eigen::Vector3d df = -pressure_pa(i) * g.area * g.normal;
    const Eigen::Vector3d arm = g.centroid - Eigen::Vector3d(0.0, 0.0, heave_m);
    f(0) += halves * df.z();
    f(1) += halves * (arm.z() * df.x() - arm.x() * df.z());
  }
  return f;
}

}  // namespace seaway::motion
