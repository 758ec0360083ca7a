#include "core/motion/transom_radiation.h"

#include <algorithm>
#include <array>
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

absl::StatusOr<bem::RadiationImpulseResponse> ComputeTransomRadiationImpulse(
    const TransomHydrodynamics& flow, const bem::RadiationImpulseResponse& source_route, int steps_option) {
  const auto start = std::chrono::steady_clock::now();
  const bem::InfluenceTableOptions& to = flow.options();
  const double u = to.speed_m_s, dt = to.time_step_s, rho = to.water_density_kg_m3;
  const int lags = to.lags;
  if (steps_option < 0 || steps_option > 100000) {
    return absl::InvalidArgumentError(
        absl::StrFormat("transom radiation: steps = %d is outside [0, 100000]", steps_option));
  }
  const int steps = steps_option > 0 ? steps_option : lags;
  if (steps < 2) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "transom radiation: a record of %d steps is too short (at least 2: the impulsive part is "
        "extrapolated from the first three)", steps));
  }
  if (source_route.steps != steps || source_route.f.rows() != steps + 1 ||
      source_route.time_step_s != dt) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "transom radiation: the source-route response has %d steps of %g s, expected %d of %g s",
        source_route.steps, source_route.time_step_s, steps, dt));
  }
  const lifting::LiftingSurface& surface = flow.lifting_body().surface;
  const Eigen::MatrixXd& normals = flow.normals();
  const Eigen::MatrixXd& weights = flow.weights();
  const Eigen::MatrixXd& line = flow.line();
  const std::vector<int>& modes = flow.modes();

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
    lifting::UnsteadyLiftingStepper stepper = flow.Stepper();
    const Eigen::VectorXd sigma = normals.col(j);
    // A window of mu^(m-1), mu^m, mu^(m+1) (the march's first three steps give phi_inf).
    std::array<Eigen::VectorXd, 3> first;
    for (Eigen::VectorXd& v : first) {
      if (absl::Status s = stepper.Step(sigma, no_extra); !s.ok()) return s;
      v = stepper.mu();
    }
    const Eigen::VectorXd phi_inf = 3.0 * first[0] - 3.0 * first[1] + first[2];
    const Eigen::VectorXd a_inf = -rho * weights.transpose() * phi_inf;
    const Eigen::VectorXd b_line = rho * u * line.transpose() * phi_inf;
    for (const int k : modes) {
      out.added_mass_inf(k, j) = a_inf(k);
      out.line_damping_inf(k, j) = b_line(k);
    }
    Eigen::VectorXd previous = phi_inf, current = first[0], next = first[1];  // mu^(m-1), mu^m, mu^(m+1)
    for (int m = 0; m <= steps; ++m) {
      Eigen::VectorXd chi;
      if (m == 0) {
        chi = (-2.5 * first[0] + 4.0 * first[1] - 1.5 * first[2]) / dt;
      } else {
        if (m >= 2) {  // advance the window: next = mu^(m+1)
          previous = std::move(current);
          current = std::move(next);
          if (m + 1 <= 3) {
            next = first[static_cast<std::size_t>(m)];
          } else {
            if (absl::Status s = stepper.Step(sigma, no_extra); !s.ok()) return s;
            next = stepper.mu();
          }
        }
        chi = (next - previous) / (2.0 * dt);
      }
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
  // omega -> infinity limit of the m-terms (the line part is line_damping_inf).
  out.damping_inf = bem::SpeedTermDampingInf(out.added_mass_inf, u);
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

absl::StatusOr<std::optional<TransomModel>> TransomModelIfAny(
    const bem::InfluenceTables& tables, const mesh::PanelMesh& hull_surface,
    const bem::RadiationImpulseResponse& source_route, double waterline_snap, int steps,
    const bem::CancelFlag* cancel, const std::vector<lifting::RectangularFoil>& foils, bool transom_flow) {
  const bool transom = transom_flow && mesh::DescribeTransom(tables.wetted()).has_transom();
  if (!(tables.options().speed_m_s > 0.0) || (!transom && foils.empty())) return std::nullopt;
  mesh::ClipOptions snapped;
  snapped.waterline_snap_fraction = waterline_snap;
  absl::StatusOr<mesh::PanelMesh> hydrodynamic =
      mesh::ClipAtWaterplane(hull_surface, mesh::Attitude{}, snapped);
  if (!hydrodynamic.ok()) return hydrodynamic.status();
  if (hydrodynamic->symmetry().about_y0 != tables.y_symmetric()) {
    return absl::InvalidArgumentError("transom model: the hull surface and the tables differ in y symmetry");
  }
  TransomModel m;
  bem::InfluenceTableOptions flow_options = tables.options();
  flow_options.cancel = cancel;
  absl::StatusOr<std::shared_ptr<const TransomHydrodynamics>> flow =
      TransomHydrodynamics::Create(*hydrodynamic, flow_options, transom, foils);
  if (!flow.ok()) return flow.status();
  m.flow = *std::move(flow);
  if (transom && !m.flow->has_transom()) {
    return absl::FailedPreconditionError(absl::StrFormat(
        "transom model: the wetted hull has a transom but its hydrodynamic clip (waterline snap "
        "%g) has no transom edge left; register the hull with --transom-model off",
        waterline_snap));
  }
  absl::StatusOr<bem::RadiationImpulseResponse> r = ComputeTransomRadiationImpulse(*m.flow, source_route, steps);
  if (!r.ok()) return r.status();
  m.radiation = *std::move(r);
  return std::optional<TransomModel>(std::move(m));
}

}  // namespace seaway::motion
