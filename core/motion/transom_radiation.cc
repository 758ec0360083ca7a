#include "core/motion/transom_radiation.h"

#include <algorithm>
#include <chrono>
#include <vector>

#include <Eigen/Geometry>

#include "absl/strings/str_format.h"
#include "core/bem/memory_table.h"
#include "core/lifting/transom_lifting_surface.h"
#include "core/mesh/clip.h"
#include "core/lifting/unsteady_lifting.h"
#include "core/mesh/transom_detection.h"

namespace seaway::motion {
namespace {

// The transom lifting surface of `wetted`, or the whole hull without strips.
absl::StatusOr<lifting::TransomLiftingSurface> LiftingBody(const mesh::PanelMesh& wetted,
                                                            bool transom_flow) {
  if (transom_flow && mesh::DescribeTransom(wetted).has_transom()) return lifting::MakeTransomLiftingSurface(wetted);
  lifting::TransomLiftingSurface tl;
  tl.surface = lifting::WithoutStrips(wetted);
  for (int j = 0; j < wetted.panel_count(); ++j) tl.wetted_panel.push_back(j);
  return tl;
}

// Generalised normals (n, (c - r) x n) of the body panels, N x 6.
Eigen::MatrixXd ModeNormals(const mesh::PanelMesh& body, const Eigen::Vector3d& reference) {
  Eigen::MatrixXd n(body.panel_count(), 6);
  for (int i = 0; i < body.panel_count(); ++i) {
    const mesh::PanelGeometry& g = body.geometry()[static_cast<std::size_t>(i)];
    n.block<1, 3>(i, 0) = g.normal.transpose();
    n.block<1, 3>(i, 3) = (g.centroid - reference).cross(g.normal).transpose();
  }
  return n;
}

}  // namespace

absl::StatusOr<bem::RadiationImpulseResponse> ComputeTransomRadiationImpulse(
    const mesh::PanelMesh& wetted, const bem::InfluenceTables& tables,
    const bem::RadiationImpulseResponse& source_route, const TransomRadiationOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const bem::InfluenceTableOptions& to = tables.options();
  const double u = to.speed_m_s, dt = to.time_step_s, rho = to.water_density_kg_m3;
  const int lags = to.lags;
  if (!(u > 0.0)) {
    return absl::InvalidArgumentError("transom radiation: the tables' speed must be > 0 (a dry transom needs way on)");
  }
  if (options.steps < 0 || options.steps > 100000) {
    return absl::InvalidArgumentError(
        absl::StrFormat("transom radiation: steps = %d is outside [0, 100000]", options.steps));
  }
  const int steps = options.steps > 0 ? options.steps : lags;
  if (source_route.steps != steps || source_route.f.rows() != steps + 1 ||
      source_route.time_step_s != dt) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "transom radiation: the source-route response has %d steps of %g s, expected %d of %g s",
        source_route.steps, source_route.time_step_s, steps, dt));
  }
  if (wetted.symmetry().about_y0 != tables.y_symmetric()) {
    return absl::InvalidArgumentError("transom radiation: the wetted mesh and the tables differ in y symmetry");
  }
  absl::StatusOr<lifting::TransomLiftingSurface> tl = LiftingBody(wetted, options.transom_flow);
  if (!tl.ok()) return tl.status();
  const lifting::LiftingSurface& surface = tl->surface;
  const mesh::PanelMesh& body = surface.body;
  const int n = body.panel_count();

  bem::MemoryTableOptions mo = to.memory_options();
  mo.time_derivatives = false;
  mo.threads = options.threads;
  bem::MemoryTables doublets;
  absl::StatusOr<bem::MemoryTables> sources = bem::BuildMemoryTables(body, mo, {}, &doublets);
  if (!sources.ok()) return sources.status();
  const bem::MemoryTableView source_view = sources->view(), doublet_view = doublets.view();
  lifting::UnsteadyLiftingOptions lo;
  lo.speed_m_s = u;
  lo.time_step_s = dt;
  lo.wake_rows = lags;
  lo.source_memory = &source_view;
  lo.doublet_memory = &doublet_view;
  lo.gravity_m_s2 = to.gravity_m_s2;
  lo.threads = options.threads;
  absl::StatusOr<lifting::UnsteadyLiftingStepper> prototype =
      lifting::UnsteadyLiftingStepper::Create(surface, lo);
  if (!prototype.ok()) return prototype.status();

  // Force weights: hf n_k dS per panel, zero on the last rows (zero pressure there).
  const double hull_factor = body.symmetry().about_y0 ? 2.0 : 1.0;
  const Eigen::MatrixXd normals = ModeNormals(body, to.reference_point_m);
  Eigen::MatrixXd weights(n, 6);
  for (int i = 0; i < n; ++i) {
    weights.row(i) = hull_factor * body.geometry()[static_cast<std::size_t>(i)].area * normals.row(i);
  }
  // Line weights: L_k(phi) = line.col(k) . phi, the transom edge's int phi dy (heave) and
  // -int (x - x_r) phi dy (pitch), phi at the edge from its last-row panels.
  Eigen::MatrixXd line = Eigen::MatrixXd::Zero(n, 6);
  for (const lifting::TrailingEdgeStrip& s : surface.strips) {
    const double dy = hull_factor * (s.edge[1].y() - s.edge[0].y());
    const double x = 0.5 * (s.edge[0].x() + s.edge[1].x()) - to.reference_point_m.x();
    const double share = 1.0 / static_cast<double>(s.last_row.size());
    for (const lifting::WeightedPanel& w : s.last_row) {
      weights.row(w.panel).setZero();
      line(w.panel, 2) += share * dy;
      line(w.panel, 4) -= share * x * dy;
    }
  }

  std::vector<int> modes;
  for (int k = 0; k < 6; ++k) {
    if (!body.symmetry().about_y0 || k == 0 || k == 2 || k == 4) modes.push_back(k);
  }

  // Start from the source route (its antisymmetric pairs stay).
  bem::RadiationImpulseResponse out;
  out.speed_m_s = u;
  out.time_step_s = dt;
  out.lags = lags;
  out.steps = steps;
  out.added_mass_inf = source_route.added_mass_inf;
  out.f = source_route.f;
  out.line_kernel = Eigen::MatrixXd::Zero(steps + 1, 36);

  const Eigen::VectorXd no_extra = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(surface.strips.size()));
  for (const int j : modes) {
    lifting::UnsteadyLiftingStepper stepper = *prototype;
    const Eigen::VectorXd sigma = normals.col(j);
    Eigen::MatrixXd mu(n, steps + 2);  // column m = mu^m, m = 1 .. steps + 1 (0: phi_inf)
    for (int m = 1; m <= steps + 1; ++m) {
      if (absl::Status s = stepper.Step(sigma, no_extra); !s.ok()) return s;
      mu.col(m) = stepper.mu();
    }
    const Eigen::VectorXd phi_inf = 3.0 * mu.col(1) - 3.0 * mu.col(2) + mu.col(3);
    mu.col(0) = phi_inf;
    const Eigen::VectorXd a_inf = -rho * weights.transpose() * phi_inf;
    const Eigen::VectorXd b_line = rho * u * line.transpose() * phi_inf;
    for (const int k : modes) {
      out.added_mass_inf(k, j) = a_inf(k);
      out.line_damping_inf(k, j) = b_line(k);
    }
    for (int m = 0; m <= steps; ++m) {
      const Eigen::VectorXd chi =
          m == 0 ? Eigen::VectorXd((-2.5 * mu.col(1) + 4.0 * mu.col(2) - 1.5 * mu.col(3)) / dt)
                 : Eigen::VectorXd((mu.col(m + 1) - mu.col(m - 1)) / (2.0 * dt));
      const Eigen::VectorXd f = -rho * weights.transpose() * chi;
      const Eigen::VectorXd kl = rho * u * line.transpose() * chi;
      for (const int k : modes) {
        out.f(m, 6 * k + j) = f(k);
        out.line_kernel(m, 6 * k + j) = kl(k);
      }
    }
  }
  out.kernel.resize(steps + 1, 36);
  for (int m = 0; m <= steps; ++m) {
    const int lo_m = std::max(0, m - 1), hi_m = std::min(steps, m + 1);
    out.kernel.row(m) = (out.f.row(hi_m) - out.f.row(lo_m)) / ((hi_m - lo_m) * dt) + out.line_kernel.row(m);
  }
  // omega -> infinity limit of the m-terms (as the source route; the line part is
  // line_damping_inf).
  const bem::Matrix6d& a = out.added_mass_inf;
  out.damping_inf.setZero();
  out.damping_inf.col(4) += u * a.col(2);
  out.damping_inf.col(5) -= u * a.col(1);
  out.damping_inf.row(4) -= u * a.row(2);
  out.damping_inf.row(5) += u * a.row(1);
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

absl::StatusOr<std::optional<bem::RadiationImpulseResponse>> TransomRadiationIfAny(
    const bem::InfluenceTables& tables, const mesh::PanelMesh& hull_surface,
    const bem::RadiationImpulseResponse& source_route, double waterline_snap, int steps) {
  if (!(tables.options().speed_m_s > 0.0) || !mesh::DescribeTransom(tables.wetted()).has_transom()) {
    return std::nullopt;
  }
  mesh::ClipOptions snapped;
  snapped.waterline_snap_fraction = waterline_snap;
  absl::StatusOr<mesh::PanelMesh> hydrodynamic =
      mesh::ClipAtWaterplane(hull_surface, mesh::Attitude{}, snapped);
  if (!hydrodynamic.ok()) return hydrodynamic.status();
  TransomRadiationOptions o;
  o.steps = steps;
  o.threads = tables.options().threads;
  absl::StatusOr<bem::RadiationImpulseResponse> r =
      ComputeTransomRadiationImpulse(*hydrodynamic, tables, source_route, o);
  if (!r.ok()) return r.status();
  return std::optional<bem::RadiationImpulseResponse>(*std::move(r));
}

}  // namespace seaway::motion
