#include "core/motion/transom_hydrodynamics.h"

#include <chrono>
#include <cmath>
#include <complex>

#include <Eigen/Geometry>

#include "absl/strings/str_format.h"
#include "core/bem/wave_excitation.h"
#include "core/lifting/foil_deflection.h"
#include "core/lifting/foil_on_body.h"

namespace seaway::motion {
namespace {

using cd = std::complex<double>;

// The incident wave of wave_excitation.h at a point with a normal (per metre of amplitude):
// p_W / rho and d phi_W / dn.
struct IncidentAt {
  cd pressure_over_rho, normal_velocity;
};
IncidentAt Incident(const Eigen::Vector3d& c, const Eigen::Vector3d& n, double omega, double k,
                    double cb, double sb, double g) {
  const cd e = std::exp(cd(k * c.z(), -k * (c.x() * cb + c.y() * sb)));
  IncidentAt w;
  w.pressure_over_rho = g * e;
  w.normal_velocity = cd(0.0, g * k / omega) * e * cd(n.z(), -(n.x() * cb + n.y() * sb));
  return w;
}

}  // namespace

absl::StatusOr<std::shared_ptr<const TransomHydrodynamics>> TransomHydrodynamics::Create(
    const mesh::PanelMesh& wetted, const bem::InfluenceTableOptions& options, bool transom_flow,
    const std::vector<lifting::RectangularFoil>& foils) {
  const auto start = std::chrono::steady_clock::now();
  if (!(options.speed_m_s > 0.0)) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "transom flow: speed %g m/s: must be > 0 (a dry transom needs way on)", options.speed_m_s));
  }
  if (wetted.symmetry().about_x0) {
    return absl::InvalidArgumentError("transom flow: x-symmetric (about_x0) meshes are not supported");
  }
  std::shared_ptr<TransomHydrodynamics> h(new TransomHydrodynamics());
  h->options_ = options;
  h->options_.cancel = nullptr;  // used by this Create only
  if (transom_flow) {
    absl::StatusOr<lifting::TransomLiftingSurface> tl = lifting::MakeTransomOrWholeBody(wetted);
    if (!tl.ok()) return tl.status();
    h->body_ = *std::move(tl);
  } else {
    h->body_ = lifting::WholeBodyWithoutStrips(wetted);
  }
  for (const lifting::RectangularFoil& foil : foils) {
    if (absl::Status s = lifting::AppendFoil(foil, &h->body_); !s.ok()) return s;
  }
  const lifting::LiftingSurface& surface = h->body_.surface;
  const mesh::PanelMesh& body = surface.body;
  const int n = body.panel_count();

  bem::MemoryTableOptions mo = options.memory_options();
  mo.time_derivatives = false;
  absl::StatusOr<bem::MemoryTables> sources = bem::BuildMemoryTables(body, mo, {}, &h->doublets_);
  if (!sources.ok()) return sources.status();
  h->sources_ = *std::move(sources);
  h->source_view_ = h->sources_.view();
  h->doublet_view_ = h->doublets_.view();
  lifting::UnsteadyLiftingOptions lo;
  lo.speed_m_s = options.speed_m_s;
  lo.time_step_s = options.time_step_s;
  lo.wake_rows = options.lags;
  lo.source_memory = &h->source_view_;
  lo.doublet_memory = &h->doublet_view_;
  lo.gravity_m_s2 = options.gravity_m_s2;
  lo.threads = options.threads;
  lo.cancel = options.cancel;
  absl::StatusOr<lifting::UnsteadyLiftingStepper> stepper = lifting::UnsteadyLiftingStepper::Create(surface, lo);
  if (!stepper.ok()) return stepper.status();
  h->stepper_ = *std::move(stepper);

  const double hull_factor = body.symmetry().about_y0 ? 2.0 : 1.0;
  h->normals_.resize(n, 6);
  h->weights_.resize(n, 6);
  for (int i = 0; i < n; ++i) {
    const mesh::PanelGeometry& g = body.geometry()[static_cast<std::size_t>(i)];
    h->normals_.block<1, 3>(i, 0) = g.normal.transpose();
    h->normals_.block<1, 3>(i, 3) = (g.centroid - options.reference_point_m).cross(g.normal).transpose();
    h->weights_.row(i) = hull_factor * g.area * h->normals_.row(i);
  }
  // Line weights: L_3 = int phi dy, L_5 = -int (x - x_r) phi dy over the edge, phi from the
  // segment's last-row panels.
  h->line_ = Eigen::MatrixXd::Zero(n, 6);
  h->last_row_ = Eigen::VectorXi::Zero(n);
  for (int k = 0; k < static_cast<int>(surface.strips.size()); ++k) {
    const lifting::TrailingEdgeStrip& s = surface.strips[static_cast<std::size_t>(k)];
    const double dy = hull_factor * (s.edge[1].y() - s.edge[0].y());
    const double x = 0.5 * (s.edge[0].x() + s.edge[1].x()) - options.reference_point_m.x();
    if (!h->body_.IsTransomStrip(k)) {  // a foil's trailing edge (header)
      for (const lifting::WeightedPanel& w : s.last_row) {
        h->line_(w.panel, 2) -= w.weight * dy;
        h->line_(w.panel, 4) += w.weight * x * dy;
      }
      continue;
    }
    const double share = 1.0 / static_cast<double>(s.last_row.size());
    for (const lifting::WeightedPanel& w : s.last_row) {
      h->weights_.row(w.panel).setZero();
      h->last_row_(w.panel) = 1;
      h->line_(w.panel, 2) += share * dy;
      h->line_(w.panel, 4) -= share * x * dy;
    }
  }
  if (h->body_.transom_strips > 0) {
    for (int i = 0; i < wetted.panel_count(); ++i) {
      if (wetted.panels()[static_cast<std::size_t>(i)].tag == mesh::PanelTag::kTransom) {
        h->face_.push_back(wetted.geometry()[static_cast<std::size_t>(i)]);
      }
    }
  }
  h->modes_ = {0, 2, 4};  // the line weights exist for heave and pitch only (header)
  h->build_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return std::shared_ptr<const TransomHydrodynamics>(std::move(h));
}

absl::StatusOr<bem::Vector6cd> TransomHydrodynamics::DeflectionForce(int foil, const Eigen::Vector3d& pivot_m,
                                                                    double omega_e) const {
  if (foil < 0 || foil >= static_cast<int>(body_.foils.size())) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "foil deflection: foil %d is outside [0, %d) (the foils of this problem)", foil, body_.foils.size()));
  }
  if (!(omega_e >= 0.0) || !std::isfinite(omega_e) || !pivot_m.allFinite()) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "foil deflection: omega_e = %g rad/s: must be finite and >= 0 (and the pivot finite)", omega_e));
  }
  const lifting::FoilRange& r = body_.foils[static_cast<std::size_t>(foil)];
  const lifting::FoilDeflectionCondition c = lifting::MakeFoilDeflectionCondition(
      body_.surface.body, r.first_panel, r.panels, pivot_m, options_.speed_m_s);
  const Eigen::VectorXcd none = Eigen::VectorXcd::Zero(static_cast<Eigen::Index>(body_.surface.strips.size()));
  absl::StatusOr<Eigen::VectorXcd> x =
      stepper_->SolveHarmonic(lifting::DeflectionConditionAmplitude(c, omega_e), none, omega_e);
  if (!x.ok()) return x.status();
  return ForceOfPotential(x->head(body_.surface.body.panel_count()), omega_e);
}

bem::Vector6cd TransomHydrodynamics::ForceOfPotential(const Eigen::VectorXcd& phi, double omega_e) const {
  const double rho = options_.water_density_kg_m3, u = options_.speed_m_s;
  const Eigen::VectorXcd surface_part = weights_.transpose().cast<cd>() * phi;  // int phi n_k dS
  const Eigen::VectorXcd line_part = line_.transpose().cast<cd>() * phi;
  bem::Vector6cd out = bem::Vector6cd::Zero();
  for (const int q : modes_) {
    // rho int (i w_e phi n_k - m_k phi) dS - rho U L_k; m_5 = U n_3, m_6 = -U n_2.
    cd f = rho * cd(0.0, omega_e) * surface_part(q) - rho * u * line_part(q);
    if (q == 4) f -= rho * u * surface_part(2);
    if (q == 5) f += rho * u * surface_part(1);
    out(q) = f;
  }
  return out;
}

absl::StatusOr<bem::Vector6cd> TransomHydrodynamics::Diffraction(double omega, double heading_deg) const {
  if (!(omega > 0.0) || !std::isfinite(omega) || !std::isfinite(heading_deg)) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "transom diffraction: omega = %g rad/s, heading %g deg: omega must be finite and > 0",
        omega, heading_deg));
  }
  const double g = options_.gravity_m_s2, u = options_.speed_m_s, rho = options_.water_density_kg_m3;
  const double k = omega * omega / g;
  const double b = heading_deg * 3.14159265358979323846 / 180.0, cb = std::cos(b), sb = std::sin(b);
  const double we = bem::EncounterFrequency(omega, heading_deg, u, g);
  const mesh::PanelMesh& body = body_.surface.body;
  const int n = body.panel_count();
  const bool half = body.symmetry().about_y0;
  // The wave at each body panel (the symmetric part on a half mesh: the mean with the image).
  Eigen::VectorXcd sigma(n), p_over_rho(n);
  for (int i = 0; i < n; ++i) {
    const mesh::PanelGeometry& pg = body.geometry()[static_cast<std::size_t>(i)];
    IncidentAt w = Incident(pg.centroid, pg.normal, omega, k, cb, sb, g);
    if (half) {
      const Eigen::Vector3d m(1.0, -1.0, 1.0);
      const IncidentAt wi = Incident(pg.centroid.cwiseProduct(m), pg.normal.cwiseProduct(m), omega, k, cb, sb, g);
      w.pressure_over_rho = 0.5 * (w.pressure_over_rho + wi.pressure_over_rho);
      w.normal_velocity = 0.5 * (w.normal_velocity + wi.normal_velocity);
    }
    sigma(i) = -w.normal_velocity;
    p_over_rho(i) = w.pressure_over_rho;
  }
  // Transom condition: extra_k = weight p_W / (rho U) at the strip's last-row panel.
  const std::vector<lifting::TrailingEdgeStrip>& strips = body_.surface.strips;
  Eigen::VectorXcd extra = Eigen::VectorXcd::Zero(static_cast<Eigen::Index>(strips.size()));
  for (std::size_t s = 0; s < static_cast<std::size_t>(body_.transom_strips); ++s) {
    const double share = 1.0 / static_cast<double>(strips[s].last_row.size());
    for (const lifting::WeightedPanel& w : strips[s].last_row) {
      extra(static_cast<Eigen::Index>(s)) += share * w.weight * p_over_rho(w.panel) / u;
    }
  }
  absl::StatusOr<Eigen::VectorXcd> x = stepper_->SolveHarmonic(sigma, extra, we);
  if (!x.ok()) return x.status();
  const Eigen::VectorXcd phi = x->head(n);
  bem::Vector6cd out = ForceOfPotential(phi, we);
  const double hull_factor = half ? 2.0 : 1.0;
  cd last_fk[6] = {};
  for (int i = 0; i < n; ++i) {
    if (last_row_(i) == 0) continue;
    const double a = hull_factor * body.geometry()[static_cast<std::size_t>(i)].area;
    for (int q = 0; q < 6; ++q) last_fk[q] += rho * p_over_rho(i) * normals_(i, q) * a;
  }
  cd face_fk[6] = {};
  for (const mesh::PanelGeometry& f : face_) {
    IncidentAt w = Incident(f.centroid, f.normal, omega, k, cb, sb, g);
    Eigen::Matrix<double, 6, 1> nk;
    nk.head<3>() = f.normal;
    nk.tail<3>() = (f.centroid - options_.reference_point_m).cross(f.normal);
    if (half) {
      const Eigen::Vector3d m(1.0, -1.0, 1.0);
      const IncidentAt wi = Incident(f.centroid.cwiseProduct(m), f.normal.cwiseProduct(m), omega, k, cb, sb, g);
      w.pressure_over_rho = 0.5 * (w.pressure_over_rho + wi.pressure_over_rho);
    }
    for (int q = 0; q < 6; ++q) face_fk[q] += rho * w.pressure_over_rho * nk(q) * (hull_factor * f.area);
  }
  for (const int q : modes_) out(q) += last_fk[q] + face_fk[q];
  return out;
}

}  // namespace seaway::motion
