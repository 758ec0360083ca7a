#include "core/motion/seakeeping_run.h"

#include <chrono>
#include <cmath>
#include <memory>
#include <optional>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include "absl/strings/str_format.h"
#include "core/analysis/channel_name.h"
#include "core/bem/wave_excitation.h"
#include "core/motion/appendage_forces.h"
#include "core/motion/direct_disturbance.h"
#include "core/motion/hull_pressure.h"
#include "core/motion/radiation_memory.h"
#include "core/motion/rigid_motion.h"
#include "core/motion/wave_excitation_series.h"
#include "core/motion/wave_ramp.h"
#include "core/waves/wave_field.h"

namespace seaway::motion {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr const char* kModeNames[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
// Largest rotation of a run, rad; translations are limited to half the hull's length.
constexpr double kRotationLimitRad = 0.5;

Vector6d SpeedTerm(const Vector6d& y) {  // e(y) = (0, -y_6, y_5, 0, 0, 0)
  Vector6d e = Vector6d::Zero();
  e(1) = -y(5);
  e(2) = y(4);
  return e;
}

// Everything the right-hand side needs, fixed for the run.
struct Dynamics {
  const SeakeepingModel* model = nullptr;
  const RunSettings* settings = nullptr;
  double u = 0.0, rho = 0.0, g = 0.0;
  bem::Matrix6d a_inf;
  // The transom line term (transom_radiation.h): B_line plus the trapezoid's lag-0 share of the
  // line kernel, (dt/2) K_line(0) (the memory sums start at lag 1); zero without the transom flow.
  bem::Matrix6d line_damping = bem::Matrix6d::Zero();
  std::array<bool, 6> free{};
  std::vector<int> free_index;
  Eigen::PartialPivLU<Eigen::MatrixXd> lhs;  // (M + A_inf)_ff
  std::optional<waves::WaveField> wave;
  std::optional<WaveExcitationSeries> excitation;
  std::unique_ptr<HullPressureIntegrator> pressure;  // nonlinear model only
  std::optional<AppendageForces> appendages;         // with RunSettings::appendages
  std::optional<PropulsionForces> propulsion;        // with RunSettings::propulsion
  Eigen::MatrixXcd appendage_wave_phasors;           // the wave's w at their points
  Eigen::MatrixXcd strip_wave_phasors;  // strips x components: vertical wave velocity at (x_s, 0, 0)
  Vector6d static_residual = Vector6d::Zero();
  Eigen::Vector3d cog = Eigen::Vector3d::Zero();
  double mass = 0.0;
  double length_limit = 0.0;  // m, half the hull's length

  // The linear wave excitation of the series (response route: diffraction [+ Froude-Krylov];
  // direct route: the Froude-Krylov part of the linear model only) at t, ramped.
  Vector6d SeriesExcitation(double t) const {
    return excitation ? excitation->Force(t, WaveRamp(t, settings->ramp_s)) : Vector6d::Zero();
  }

  // Total external force (everything but -A_inf x'' on the left) at state (x, x') and time t,
  // with the memory sums ca, cv, the transom line memory cl and the linear wave excitation
  // f_exc at that time.
  Vector6d Force(const Vector6d& x, const Vector6d& xd, double t, const Vector6d& ca,
                 const Vector6d& cv, const Vector6d& cl, const Vector6d& f_exc) const {
    const double ramp = WaveRamp(t, settings->ramp_s);
    const Vector6d v = xd + u * SpeedTerm(x);
    Vector6d f = -a_inf * (u * SpeedTerm(xd)) - ca - line_damping * v - cl;
    const Vector6d h = -a_inf * v - cv;
    f(4) -= u * h(2);
    f(5) += u * h(1);
    f += f_exc;
    if (pressure) {
      f += pressure->Force(x, wave ? &*wave : nullptr, ramp, t);
      f += Weight(x);
      f -= static_residual;
    } else {
      f -= model->restoring() * x;
    }
    if (settings->cross_flow_cd.value_or(1.0) > 0.0) f += CrossFlow(x, xd, t, ramp);
    if (appendages) f += appendages->Force(xd, AppendageWaterVelocity(t, ramp), nullptr, nullptr);
    if (propulsion) f += propulsion->Force(x, xd, nullptr);
    for (int j : free_index) {
      const std::size_t k = static_cast<std::size_t>(j);
      f(j) -= settings->linear_damping[k] * xd(j) + settings->quadratic_damping[k] * std::abs(xd(j)) * xd(j);
    }
    return f;
  }

  Vector6d Weight(const Vector6d& x) const {
    const Eigen::Vector3d rg = BodyToEarthRotation(x) * cog;
    const Eigen::Vector3d w(0.0, 0.0, -mass * g);
    Vector6d f;
    f.head<3>() = w;
    f.tail<3>() = rg.cross(w);
    return f;
  }

  // Vertical cross flow per strip: V_r = x_3' + y 0 - x_s x_5' - w_wave(x_s, 0, z = 0), the wave's
  // from the strips' phasors (WaveField::VerticalVelocityPhasors, built with the wave).
  Vector6d CrossFlow(const Vector6d& /*x*/, const Vector6d& xd, double t, double ramp) const {
    Vector6d f = Vector6d::Zero();
    Eigen::VectorXd w;
    if (wave) w = ramp * (strip_wave_phasors * wave->TimePhasors(t)).imag();
    for (std::size_t i = 0; i < model->strips().size(); ++i) {
      const CrossFlowStrip& s = model->strips()[i];
      const double w_wave = wave ? w(static_cast<Eigen::Index>(i)) : 0.0;
      const double vr = xd(2) - s.x_m * xd(4) - w_wave;
      const double cd = settings->cross_flow_cd.value_or(s.drag_coefficient);
      const double fz = -0.5 * rho * cd * s.area_m2 * std::abs(vr) * vr;
      f(2) += fz;
      f(4) -= s.x_m * fz;
    }
    return f;
  }

  // The wave's vertical velocity at the appendages' points (empty in still water).
  Eigen::VectorXd AppendageWaterVelocity(double t, double ramp) const {
    if (!wave || !appendages) return Eigen::VectorXd();
    return ramp * (appendage_wave_phasors * wave->TimePhasors(t)).imag();
  }

  // x'' over the free modes (others 0).
  Vector6d Acceleration(const Vector6d& x, const Vector6d& xd, double t, const Vector6d& ca,
                        const Vector6d& cv, const Vector6d& cl, const Vector6d& f_exc) const {
    const Vector6d f = Force(x, xd, t, ca, cv, cl, f_exc);
    Eigen::VectorXd rhs(static_cast<Eigen::Index>(free_index.size()));
    for (std::size_t i = 0; i < free_index.size(); ++i) rhs(static_cast<Eigen::Index>(i)) = f(free_index[i]);
    const Eigen::VectorXd a = lhs.solve(rhs);
    Vector6d out = Vector6d::Zero();
    for (std::size_t i = 0; i < free_index.size(); ++i) out(free_index[i]) = a(static_cast<Eigen::Index>(i));
    return out;
  }
};

}  // namespace

absl::Status RunSettings::Validate() const {
  if (!(duration_s > 0.0 && duration_s <= 86400.0)) {
    return absl::InvalidArgumentError(absl::StrFormat("duration_s = %g is outside (0, 86400] s", duration_s));
  }
  bool any = false;
  for (bool b : free_modes) any |= b;
  if (!any) return absl::InvalidArgumentError("free_modes: at least one mode must be free");
  if (points.size() > 32) {
    return absl::InvalidArgumentError(absl::StrFormat("points: %d given, at most 32", points.size()));
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!analysis::IsValidChannelName(points[i].name)) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "points[%d].name = '%s': 1-32 characters of [A-Za-z0-9_]", i, points[i].name));
    }
    if (!points[i].position_m.allFinite()) {
      return absl::InvalidArgumentError(absl::StrFormat("points[%d] '%s': position is not finite", i,
                                                        points[i].name));
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (points[j].name == points[i].name) {
        return absl::InvalidArgumentError(absl::StrFormat("points: name '%s' given twice", points[i].name));
      }
    }
  }
  if (!(ramp_s >= 0.0 && ramp_s <= duration_s)) {
    return absl::InvalidArgumentError(absl::StrFormat("ramp_s = %g is outside [0, duration_s = %g]", ramp_s, duration_s));
  }
  if (!(transient_s >= 0.0 && transient_s < duration_s)) {
    return absl::InvalidArgumentError(absl::StrFormat("transient_s = %g is outside [0, duration_s = %g)", transient_s, duration_s));
  }
  if (cross_flow_cd && !(*cross_flow_cd >= 0.0 && *cross_flow_cd <= 2.0)) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "cross_flow_cd = %g is outside [0, 2] (unset = from section shape)", *cross_flow_cd));
  }
  for (int j = 0; j < 6; ++j) {
    const double x0 = initial_displacement[static_cast<std::size_t>(j)];
    const double limit = j < 3 ? 100.0 : 0.5;
    if (!(std::abs(x0) <= limit)) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "initial_displacement[%d] (%s) = %g is outside [-%g, %g] %s", j, kModeNames[j], x0, limit,
          limit, j < 3 ? "m" : "rad"));
    }
    if (x0 != 0.0 && !free_modes[static_cast<std::size_t>(j)]) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "initial_displacement[%d] (%s) = %g but the mode is not free", j, kModeNames[j], x0));
    }
  }
  for (int j = 0; j < 6; ++j) {
    for (int kind = 0; kind < 2; ++kind) {
      const double b = (kind == 0 ? linear_damping : quadratic_damping)[static_cast<std::size_t>(j)];
      const char* name = kind == 0 ? "linear_damping" : "quadratic_damping";
      if (!(b >= 0.0 && b <= kMaxUserDamping)) {
        return absl::InvalidArgumentError(absl::StrFormat(
            "%s[%d] (%s) = %g is outside [0, %g]", name, j, kModeNames[j], b, kMaxUserDamping));
      }
      if (b != 0.0 && !free_modes[static_cast<std::size_t>(j)]) {
        return absl::InvalidArgumentError(absl::StrFormat(
            "%s[%d] (%s) = %g but the mode is not free", name, j, kModeNames[j], b));
      }
    }
  }
  if (batch_steps < 1 || batch_steps > 100000) {
    return absl::InvalidArgumentError(absl::StrFormat("batch_steps = %d is outside [1, 100000]", batch_steps));
  }
  if (absl::Status s = appendages.Validate(); !s.ok()) return s;
  return propulsion.Validate();
}

absl::StatusOr<std::vector<ChannelInfo>> RunChannels(const SeakeepingModel& model,
                                                     const RunSettings& settings) {
  if (absl::Status s = settings.Validate(); !s.ok()) return s;
  const Eigen::Vector3d& r = model.hydrostatics().mass.radii_of_gyration_m;
  for (int j = 3; j < 6; ++j) {
    if (settings.free_modes[static_cast<std::size_t>(j)] && !(r(j - 3) > 0.0)) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "free_modes: %s is free but the hull has no radius of gyration about %c", kModeNames[j],
          "xyz"[j - 3]));
    }
  }
  std::vector<ChannelInfo> c;
  c.push_back({"wave", "m"});
  for (int j = 0; j < 6; ++j) {
    if (!settings.free_modes[static_cast<std::size_t>(j)]) continue;
    const bool rot = j >= 3;
    c.push_back({kModeNames[j], rot ? "rad" : "m"});
    c.push_back({std::string(kModeNames[j]) + "_velocity", rot ? "rad/s" : "m/s"});
    c.push_back({std::string(kModeNames[j]) + "_acceleration", rot ? "rad/s^2" : "m/s^2"});
  }
  c.push_back({"heave_cog", "m"});
  c.push_back({"accel_z_cog", "m/s^2"});
  for (const OutputPoint& p : settings.points) {
    c.push_back({"z_" + p.name, "m"});
    c.push_back({"accel_z_" + p.name, "m/s^2"});
    c.push_back({"rel_wave_" + p.name, "m"});
  }
  for (int j = 0; j < 6; ++j) {
    if (settings.free_modes[static_cast<std::size_t>(j)]) {
      c.push_back({std::string("force_") + kModeNames[j], j >= 3 ? "N m" : "N"});
    }
  }
  for (const appendages::Appendage& a : settings.appendages.items) {
    c.push_back({"lift_" + a.name, "N"});
    c.push_back({"drag_" + a.name, "N"});
  }
  if (settings.propulsion.enabled) {
    if (!settings.free_modes[0]) {
      return absl::InvalidArgumentError("propulsion: surge must be free (free_modes) for a thrust model");
    }
    if (!(model.speed_m_s() > 0.0)) {
      return absl::InvalidArgumentError("propulsion: the speed must be > 0 for a thrust model");
    }
    c.push_back({"thrust", "N"});
  }
  return c;
}

absl::StatusOr<RunResult> RunSeakeeping(const SeakeepingModel& model,
                                        const std::vector<waves::WaveComponent>& components,
                                        const RunSettings& settings, const BatchSink& sink) {
  absl::StatusOr<std::vector<ChannelInfo>> channels = RunChannels(model, settings);
  if (!channels.ok()) return channels.status();
  const auto start = std::chrono::steady_clock::now();
  const double dt = model.time_step_s();
  const int steps = static_cast<int>(std::lround(settings.duration_s / dt));
  if (steps < 2) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "duration_s = %g gives %d steps of dt = %g s; at least 2", settings.duration_s, steps, dt));
  }
  // Every component must be resolved by the time step: |omega_e| < pi / dt (Nyquist), else it
  // aliases into the record and the tables' memory.
  for (std::size_t m = 0; m < components.size(); ++m) {
    const waves::WaveComponent& w = components[m];
    const double we = bem::EncounterFrequency(w.omega_rad_s, w.heading_deg, model.speed_m_s(), model.gravity_m_s2());
    if (!(std::abs(we) < kPi / dt)) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "component %d: omega = %g rad/s meets the ship at omega_e = %g rad/s, beyond the Nyquist "
          "frequency pi / dt = %g rad/s of dt = %g s; lower the spectrum's omega_max or dt",
          m + 1, w.omega_rad_s, we, kPi / dt, dt));
    }
  }
  Dynamics d;
  d.model = &model;
  d.settings = &settings;
  d.u = model.speed_m_s();
  d.rho = model.density_kg_m3();
  d.g = model.gravity_m_s2();
  d.a_inf = model.radiation().added_mass_inf;
  // The trapezoid's lag-0 share of the rate memory, (dt/2) f(0) v'(t) (RadiationMemory starts at
  // lag 1): zero for the source route (f(0) = 0); the transom route's f(0) is not.
  for (int k = 0; k < 6; ++k) {
    for (int j = 0; j < 6; ++j) d.a_inf(k, j) += 0.5 * model.time_step_s() * model.tapered_response()(0, 6 * k + j);
  }
  if (model.transom_flow()) {
    if (settings.route == DisturbanceRoute::kDirect) {
      return absl::InvalidArgumentError(
          "route: the direct disturbance route does not carry the source-doublet flow of this "
          "model (transom model on, or hydrofoils); use the response route (or, on a hull without "
          "hydrofoils, switch its transom model off)");
    }
    d.line_damping = model.radiation().line_damping_inf;
    for (int k = 0; k < 6; ++k) {
      for (int j = 0; j < 6; ++j) {
        d.line_damping(k, j) += 0.5 * model.time_step_s() * model.tapered_line_kernel()(0, 6 * k + j);
      }
    }
  }
  d.free = settings.free_modes;
  d.mass = model.hydrostatics().mass.mass_kg;
  d.length_limit = 0.5 * model.hull_surface().LengthX();
  d.cog = model.hydrostatics().mass.centre_of_gravity_m;
  for (int j = 0; j < 6; ++j) {
    if (d.free[static_cast<std::size_t>(j)]) d.free_index.push_back(j);
  }
  const Eigen::Index nf = static_cast<Eigen::Index>(d.free_index.size());
  Eigen::MatrixXd lhs(nf, nf);
  const bem::Matrix6d ma = model.mass_matrix() + d.a_inf;
  for (Eigen::Index i = 0; i < nf; ++i) {
    for (Eigen::Index j = 0; j < nf; ++j) lhs(i, j) = ma(d.free_index[i], d.free_index[j]);
  }
  d.lhs.compute(lhs);
  const bool nonlinear = settings.froude_krylov == FroudeKrylovModel::kNonlinear;
  if (!components.empty()) {
    waves::WaveFieldOptions wo;
    wo.gravity_m_s2 = d.g;
    wo.density_kg_m3 = d.rho;
    wo.speed_m_s = d.u;
    absl::StatusOr<waves::WaveField> wf = waves::WaveField::Create(components, wo);
    if (!wf.ok()) return wf.status();
    d.wave = *std::move(wf);
    Eigen::MatrixX3d stations = Eigen::MatrixX3d::Zero(static_cast<Eigen::Index>(model.strips().size()), 3);
    for (std::size_t i = 0; i < model.strips().size(); ++i) stations(static_cast<Eigen::Index>(i), 0) = model.strips()[i].x_m;
    d.strip_wave_phasors = d.wave->VerticalVelocityPhasors(stations);
    ExcitationParts parts;
    parts.diffraction = settings.route == DisturbanceRoute::kResponse;
    parts.froude_krylov = !nonlinear;
    if (parts.diffraction || parts.froude_krylov) {
      absl::StatusOr<WaveExcitationSeries> ex = WaveExcitationSeries::Create(
          model.tables(), components, parts, parts.diffraction ? model.transom_hydrodynamics() : nullptr);
      if (!ex.ok()) return ex.status();
      d.excitation = *std::move(ex);
    }
  }
  if (settings.propulsion.enabled) {
    d.propulsion.emplace(settings.propulsion, d.u, model.mass_matrix()(0, 0) + d.a_inf(0, 0));
  }
  if (!settings.appendages.empty()) {
    d.appendages.emplace(settings.appendages,
                         appendages::AppendageFlow{d.u, d.rho, d.g}, settings.attitude);
    if (d.wave) d.appendage_wave_phasors = d.wave->VerticalVelocityPhasors(d.appendages->points());
  }
  std::unique_ptr<DirectDisturbance> direct;
  if (settings.route == DisturbanceRoute::kDirect) {
    absl::StatusOr<std::unique_ptr<DirectDisturbance>> dd =
        DirectDisturbance::Create(model, components, settings.free_modes, settings.ramp_s);
    if (!dd.ok()) return dd.status();
    direct = *std::move(dd);
  }
  RunResult out;
  if (nonlinear) {
    d.pressure = std::make_unique<HullPressureIntegrator>(model.pressure_surface(), d.rho, d.g);
    if (d.wave) {  // the fast wave sampler (hull_pressure.h): the field's own components
      if (absl::Status s = d.pressure->AttachWave(components, d.wave->options()); !s.ok()) return s;
    }
    d.static_residual = d.pressure->Force(Vector6d::Zero(), nullptr, 0.0, 0.0) + d.Weight(Vector6d::Zero());
    out.static_residual = d.static_residual;
  }

  out.time_step_s = dt;
  out.steps = steps;
  out.channels = *channels;
  const Eigen::Index nc = static_cast<Eigen::Index>(out.channels.size());
  out.values.resize(steps + 1, nc);

  RadiationMemory memory(direct ? Eigen::MatrixXd::Zero(1, 36) : model.tapered_response(), dt);
  // The transom line kernel, convolved with v (its C_v sum; its C_a sum is not used).
  const bool line = model.transom_flow();
  RadiationMemory line_memory(line ? model.tapered_line_kernel() : Eigen::MatrixXd::Zero(1, 36), dt);
  Vector6d cl = Vector6d::Zero(), cl_prev = Vector6d::Zero(), unused;
  Vector6d x = Eigen::Map<const Vector6d>(settings.initial_displacement.data()), xd = Vector6d::Zero();
  Vector6d ca, cv, ca_prev = Vector6d::Zero(), cv_prev = Vector6d::Zero();
  // The linear wave excitation at t_n: the series', plus the direct route's diffraction.
  const auto excitation_now = [&](double t) {
    Vector6d f = d.SeriesExcitation(t);
    if (direct) f += direct->Diffraction();
    return f;
  };
  if (direct) {
    direct->Memory(&ca, &cv);
  } else {
    memory.Convolve(&ca, &cv);  // t_0: nothing yet
  }
  if (line) line_memory.Convolve(&unused, &cl);
  Vector6d f_exc = excitation_now(0.0);
  const Eigen::Vector3d& g = d.cog;
  int batch_start = 0;
  for (int n = 0; n <= steps; ++n) {
    const double t = n * dt;
    const Vector6d xdd = d.Acceleration(x, xd, t, ca, cv, cl, f_exc);
    if (!x.allFinite() || !xd.allFinite() || !xdd.allFinite()) {
      for (int j = 0; j < 6; ++j) {
        if (!std::isfinite(x(j)) || !std::isfinite(xd(j)) || !std::isfinite(xdd(j))) {
          return absl::InternalError(absl::StrFormat(
              "the integration diverged at step %d (t = %g s): %s is not finite", n, t, kModeNames[j]));
        }
      }
    }
    // Outputs of step n.
    const double ramp = WaveRamp(t, settings.ramp_s);
    Eigen::Index c = 0;
    auto row = out.values.row(n);
    row(c++) = d.wave ? ramp * d.wave->Elevation(0.0, 0.0, t) : 0.0;
    for (int j : d.free_index) {
      row(c++) = x(j);
      row(c++) = xd(j);
      row(c++) = xdd(j);
    }
    const auto vertical = [&](const Vector6d& y, const Eigen::Vector3d& p) {
      return y(2) + p.y() * y(3) - p.x() * y(4);
    };
    row(c++) = vertical(x, g);
    row(c++) = vertical(xdd, g);
    for (const OutputPoint& p : settings.points) {
      const double z = vertical(x, p.position_m);
      row(c++) = z;
      row(c++) = vertical(xdd, p.position_m);
      const double zeta = d.wave ? ramp * d.wave->Elevation(p.position_m.x(), p.position_m.y(), t) : 0.0;
      row(c++) = zeta - z;
    }
    const Vector6d mf = model.mass_matrix() * xdd;
    for (int j : d.free_index) row(c++) = mf(j);
    if (d.appendages) {
      Eigen::VectorXd lift(d.appendages->size()), drag(d.appendages->size());
      d.appendages->Force(xd, d.AppendageWaterVelocity(t, ramp), &lift, &drag);
      for (int i = 0; i < d.appendages->size(); ++i) {
        row(c++) = lift(i);
        row(c++) = drag(i);
      }
    }
    if (d.propulsion) {
      double dthrust = 0.0;
      d.propulsion->Force(x, xd, &dthrust);
      row(c++) = settings.propulsion.calm_water_thrust_n + dthrust;
    }

    if (n + 1 - batch_start == settings.batch_steps || n == steps) {
      RunBatch b;
      b.first_step = batch_start;
      b.values = out.values.middleRows(batch_start, n + 1 - batch_start);
      b.fraction_done = static_cast<double>(n + 1) / (steps + 1);
      if (sink && !sink(b)) return absl::CancelledError(absl::StrFormat("run cancelled at step %d of %d", n, steps));
      batch_start = n + 1;
    }
    if (n == steps) break;
    // The body-linear model holds for motions small against the hull: beyond these limits the
    // record is meaningless (e.g. the linear forward-speed pitch instability at high Froude
    // number, or a hull thrown out of the water), so the run stops with the reason.
    // With propulsion, surge is the distance along the track (a constant thrust loses speed
    // for good): its limit is on the speed change, half the mean speed.
    if (d.propulsion && std::abs(xd(0)) > 0.5 * d.u) {
      return absl::FailedPreconditionError(absl::StrFormat(
          "the speed change left the range of the propulsion model at step %d (t = %g s): "
          "surge velocity %g m/s (limit half the speed, %g m/s); the added resistance is far "
          "beyond the thrust",
          n, t, xd(0), 0.5 * d.u));
    }
    for (int j = 0; j < 6; ++j) {
      if (j == 0 && d.propulsion) continue;
      const double limit = j < 3 ? d.length_limit : kRotationLimitRad;
      if (std::abs(x(j)) > limit) {
        return absl::FailedPreconditionError(absl::StrFormat(
            "the motion left the range of the body-linear model at step %d (t = %g s): %s = %g %s "
            "(limit %g); the case is unstable or far too severe for this model",
            n, t, kModeNames[j], x(j), j < 3 ? "m" : "rad", limit));
      }
    }

    // Memory samples of step n, then the sums (and the direct route's diffraction) at t_{n+1}.
    const Vector6d v_sample = xd + d.u * SpeedTerm(x), v_rate_sample = xdd + d.u * SpeedTerm(xd);
    Vector6d ca1, cv1, cl1 = Vector6d::Zero(), f_exc_mid, f_exc1;
    if (line) {
      line_memory.Push(v_sample, v_rate_sample);
      line_memory.Convolve(&unused, &cl1);
    }
    if (direct) {
      direct->Commit(v_sample, v_rate_sample);
      direct->Advance();
      direct->Memory(&ca1, &cv1);
      f_exc_mid = d.SeriesExcitation(t + 0.5 * dt) + direct->DiffractionHalfStepBefore();
    } else {
      memory.Push(v_sample, v_rate_sample);
      memory.Convolve(&ca1, &cv1);
      f_exc_mid = d.SeriesExcitation(t + 0.5 * dt);
    }
    // t_{n+1} exactly as the next step computes it (n + 1) dt, so that time-keyed work (the wave
    // tables of the actual-hull pressure, wave_point_sampler.h) is shared with its stage 1.
    const double t1 = (n + 1) * dt;
    f_exc1 = excitation_now(t1);
    // Mid-step values: the parabola through t_{n-1}, t_n, t_{n+1} (linear on the first step).
    const auto mid = [&](const Vector6d& prev, const Vector6d& now, const Vector6d& next) {
      return n == 0 ? Vector6d(0.5 * (now + next)) : Vector6d((-prev + 6.0 * now + 3.0 * next) / 8.0);
    };
    const Vector6d ca_mid = mid(ca_prev, ca, ca1), cv_mid = mid(cv_prev, cv, cv1);
    const Vector6d cl_mid = mid(cl_prev, cl, cl1);
    // RK4 on (x, x').
    const Vector6d k1x = xd, k1v = xdd;
    const Vector6d x2 = x + 0.5 * dt * k1x, v2 = xd + 0.5 * dt * k1v;
    const Vector6d k2x = v2, k2v = d.Acceleration(x2, v2, t + 0.5 * dt, ca_mid, cv_mid, cl_mid, f_exc_mid);
    const Vector6d x3 = x + 0.5 * dt * k2x, v3 = xd + 0.5 * dt * k2v;
    const Vector6d k3x = v3, k3v = d.Acceleration(x3, v3, t + 0.5 * dt, ca_mid, cv_mid, cl_mid, f_exc_mid);
    const Vector6d x4 = x + dt * k3x, v4 = xd + dt * k3v;
    const Vector6d k4x = v4, k4v = d.Acceleration(x4, v4, t1, ca1, cv1, cl1, f_exc1);
    x += dt / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
    xd += dt / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
    ca_prev = ca;
    cv_prev = cv;
    cl_prev = cl;
    ca = ca1;
    cv = cv1;
    cl = cl1;
    f_exc = f_exc1;
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!settings.cross_flow_cd) out.notes = model.cross_flow_notes();

  analysis::SeriesOptions so;
  so.transient_s = settings.transient_s;
  double wave_std = 0.0;
  for (Eigen::Index c = 0; c < nc; ++c) {
    const ChannelInfo& ch = out.channels[static_cast<std::size_t>(c)];
    absl::StatusOr<analysis::ChannelStatistics> st =
        analysis::ComputeChannelStatistics(ch.name, ch.unit, dt, out.values.col(c), so);
    if (!st.ok()) return st.status();
    if (c == 0) wave_std = st->std_dev;
    out.statistics.push_back(*st);
    out.std_ratio_to_wave.push_back(wave_std > 0.0 ? st->std_dev / wave_std
                                                   : std::numeric_limits<double>::quiet_NaN());
  }
  if (d.propulsion) {
    double thrust = 0.0, surge_velocity = 0.0;
    for (const analysis::ChannelStatistics& st : out.statistics) {
      if (st.name == "thrust") thrust = st.mean;
      if (st.name == "surge_velocity") surge_velocity = st.mean;
    }
    out.propulsion = d.propulsion->Summary(thrust - settings.propulsion.calm_water_thrust_n, surge_velocity);
  }
  return out;
}

}  // namespace seaway::motion
