#include "core/motion/calm_water.h"

#include <array>
#include <chrono>
#include <cmath>
#include <optional>

#include <Eigen/LU>

#include "absl/strings/str_format.h"
#include "core/bem/hydrodynamic_coefficients.h"
#include "core/bem/influence_tables.h"
#include "core/bem/radiation_impulse.h"
#include "core/bem/response_transform.h"
#include "core/lifting/lifting_pressure.h"
#include "core/lifting/surface_gradient.h"
#include "core/mesh/clip.h"
#include "core/mesh/transom_detection.h"
#include "core/motion/transom_steady_flow.h"

namespace seaway::motion {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMaxTrimStepRad = 0.02;        // about 1.1 deg per iteration
constexpr double kMaxHeaveStepFraction = 0.01;  // of the hull's length per iteration
constexpr double kMaxSteadyForceOverWeight = 3.0;  // |dynamic heave force| / weight

// Whether the steady flow at u on `wetted` is the source-doublet one (transom_steady_flow.h).
bool UsesSourceDoublet(const mesh::PanelMesh& wetted, double u, const CalmWaterOptions& o) {
  if (u == 0.0) return false;
  return o.source_doublet_for_every_hull || !o.appendages.foils.empty() ||
         (o.transom_model && mesh::DescribeTransom(wetted).has_transom());
}

struct Statics {
  Eigen::Vector2d imbalance;  // heave N, pitch N m about the body origin, without the dynamics
  Eigen::Matrix2d stiffness;  // d(-imbalance)/d(heave, trim)
};

absl::StatusOr<Statics> Hydrostatic(const mesh::PanelMesh& wetted, const mesh::Attitude& att,
                                    const mesh::MassProperties& mass, const CalmWaterOptions& o) {
  mesh::HydrostaticsOptions ho;
  ho.water_density_kg_m3 = o.density_kg_m3;
  ho.gravity_m_s2 = o.gravity_m_s2;
  mesh::MassProperties me = mass;
  me.centre_of_gravity_m = mesh::BodyToEarth(att, mass.centre_of_gravity_m);
  absl::StatusOr<mesh::Hydrostatics> h = mesh::ComputeHydrostatics(wetted, ho, me);
  if (!h.ok()) return h.status();
  const double rg = o.density_kg_m3 * o.gravity_m_s2;
  const double buoyancy = rg * h->volume_m3, weight = mass.mass_kg * o.gravity_m_s2;
  const Eigen::Vector3d b = h->centre_of_buoyancy_m;
  const Eigen::Vector3d g = me.centre_of_gravity_m;
  Statics s;
  s.imbalance(0) = buoyancy - weight;
  s.imbalance(1) = -b.x() * buoyancy + g.x() * weight;  // about (0, 0, heave): z arms carry no F_x
  s.stiffness << h->restoring(2, 2), h->restoring(2, 4), h->restoring(4, 2), h->restoring(4, 4);
  return s;
}

// The relaxation of the Newton step, from the full steps scaled by the tolerances (heave,
// trim), by the signs of successive steps (as resilient propagation does): the hydrostatic
// stiffness ignores how the steady force changes with the attitude, so the full step can
// overshoot and oscillate (the PHF with the transom model at 25 kn: dF/dheave about -2.7 MN/m
// on top of the hydrostatic one, each full step overshooting by 0.8 of the last,
// +103/-92/+78/-64 kN over four iterations) or, once relaxed, creep while the steady force's
// noise makes the step's size jump (the PHF at 50 kn: the trim moved 0.003-0.008 deg per
// iteration at 1/16 for 15 iterations, the pitch imbalance between 0.6 and 1.8 MN m but of
// one sign). The factor halves (down to 1/64) when the step reverses while still more than 0.3
// of the last, or more than doubles; it doubles (up to 1) when the step has kept its direction
// over the last three iterations. The floor is low so that where the steady force jumps
// between attitudes a few tolerances apart (the PHF's pitch moment with the waterline term at
// 35 kn: 5.5 MN m between trims 0.023 deg apart) the applied step still comes within the
// tolerances and the settled stop can say so.
class StepRelaxation {
 public:
  void Update(const Eigen::Vector2d& scaled) {
    const double size = scaled.cwiseAbs().sum(), previous_size = previous_.cwiseAbs().sum();
    if (count_++ > 0) {
      const double along = scaled.dot(previous_);
      if ((along < 0.0 && size > 0.3 * previous_size) || size > 2.0 * previous_size) {
        factor_ = std::max(factor_ * 0.5, 1.0 / 64.0);
        kept_ = 0;
      } else if (along > 0.0) {
        if (++kept_ >= 2) {
          factor_ = std::min(factor_ * 2.0, 1.0);
          kept_ = 0;
        }
      } else {
        kept_ = 0;
      }
    }
    previous_ = scaled;
  }
  double factor() const { return factor_; }

 private:
  double factor_ = 1.0;
  Eigen::Vector2d previous_ = Eigen::Vector2d::Zero();
  int kept_ = 0;  // consecutive steps that kept the direction of the one before
  int count_ = 0;
};

// Newton iteration on (heave, trim) with the hydrostatic stiffness; dynamic = false for rest.
absl::Status Iterate(const mesh::PanelMesh& surface, const mesh::MassProperties& mass, double u,
                     const CalmWaterOptions& o, double heave_tol, mesh::Attitude* att,
                     std::vector<CalmWaterIteration>* log, const CalmWaterProgress& progress,
                     bool* converged, Eigen::Vector2d* last_change, bool* settled,
                     Eigen::Vector2d* residual) {
  *converged = false;
  *settled = false;
  int still = 0;  // consecutive applied steps within the tolerances at relaxation <= 1/8
  std::array<Eigen::Vector2d, 3> recent{};  // the last three full steps over the tolerances
  *last_change = Eigen::Vector2d::Zero();
  const double length_m = surface.LengthX();
  StepRelaxation relaxation;
  for (int it = 0; it < o.max_iterations; ++it) {
    absl::StatusOr<mesh::PanelMesh> wetted = mesh::ClipAtWaterplane(surface, *att);
    if (!wetted.ok()) {
      // The iteration's own attitude ran the hull's edge under (e.g. the bow below its
      // freeboard): say so, with the clip's own reason (same code).
      return absl::Status(wetted.status().code(),
                          absl::StrFormat("calm water at U = %g m/s, iteration %d: the attitude reached "
                                          "(heave %g m, trim %g deg) cannot be meshed: %s",
                                          u, it + 1, att->heave_m, att->trim_rad * 180.0 / kPi,
                                          wetted.status().message()));
    }
    absl::StatusOr<Statics> st = Hydrostatic(*wetted, *att, mass, o);
    if (!st.ok()) return st.status();
    // With the transom model the flow is solved on a hydrodynamic mesh (CalmWaterOptions::
    // transom_waterline_snap); the hydrostatics above keep the exact clip.
    std::optional<mesh::PanelMesh> hydrodynamic;
    if (UsesSourceDoublet(*wetted, u, o)) {
      mesh::ClipOptions snapped;
      snapped.waterline_snap_fraction = o.transom_waterline_snap;
      absl::StatusOr<mesh::PanelMesh> h = mesh::ClipAtWaterplane(surface, *att, snapped);
      if (!h.ok()) return h.status();
      // CalmWaterSteadyForce decides the route again on the mesh it gets: it must be the same.
      if (!UsesSourceDoublet(*h, u, o)) {
        return absl::FailedPreconditionError(absl::StrFormat(
            "calm water at U = %g m/s: the hydrodynamic clip (waterline snap %g) at heave %g m, "
            "trim %g deg has lost the transom edge the exact clip has",
            u, o.transom_waterline_snap, att->heave_m, att->trim_rad * 180.0 / kPi));
      }
      hydrodynamic = std::move(*h);
    }
    CalmWaterIteration rec;
    absl::StatusOr<Eigen::Vector2d> dyn =
        CalmWaterSteadyForce(hydrodynamic ? *hydrodynamic : *wetted, *att, u, o, &rec.foil_force);
    if (!dyn.ok()) return dyn.status();
    rec.attitude = *att;
    rec.steady_force = *dyn;
    if (!o.appendages.empty()) {
      const Eigen::Vector3d a = appendages::TotalAppendageLoad(appendages::AppendageLoads(
          o.appendages, appendages::AppendageFlow{u, o.density_kg_m3, o.gravity_m_s2}, *att));
      rec.appendage_force = Eigen::Vector2d(a(1), a(2));
    }
    rec.imbalance = st->imbalance + *dyn + rec.appendage_force;
    if (log != nullptr) log->push_back(rec);
    if (progress) progress(it, rec);
    // A steady force of several times the weight is outside the linear steady flow's range (the
    // PHF at 50 kn with the waterline term: -15.2 MN at 2.29 deg of trim, then -57 MN, 11 times
    // the weight, at 2.2 deg): say so now rather than after max_iterations.
    const double weight = mass.mass_kg * o.gravity_m_s2;
    if (std::abs((*dyn)(0)) > kMaxSteadyForceOverWeight * weight) {
      return absl::FailedPreconditionError(absl::StrFormat(
          "calm water at U = %g m/s: the steady dynamic heave force %.4g N is %.3g times the weight "
          "at heave %g m, trim %g deg (iteration %d): outside the linear steady flow's range (limit "
          "%g times the weight); the attitude cannot be computed at this speed",
          u, (*dyn)(0), std::abs((*dyn)(0)) / weight, att->heave_m, att->trim_rad * 180.0 / kPi, it + 1,
          kMaxSteadyForceOverWeight));
    }
    const Eigen::Vector2d step = st->stiffness.partialPivLu().solve(rec.imbalance);
    if (!step.allFinite()) {
      return absl::FailedPreconditionError(absl::StrFormat(
          "calm water at U = %g m/s: singular hydrostatic stiffness at heave %g m, trim %g rad", u,
          att->heave_m, att->trim_rad));
    }
    *residual = step;
    if (std::abs(step(0)) < heave_tol && std::abs(step(1)) < o.trim_tolerance_rad) {
      att->heave_m += step(0);
      att->trim_rad += step(1);
      *converged = true;
      return absl::OkStatus();
    }
    const Eigen::Vector2d scaled(step(0) / heave_tol, step(1) / o.trim_tolerance_rad);
    relaxation.Update(scaled);
    Eigen::Vector2d applied = relaxation.factor() * step;
    const double scale = std::max({1.0, std::abs(applied(0)) / (kMaxHeaveStepFraction * length_m),
                                   std::abs(applied(1)) / kMaxTrimStepRad});
    applied /= scale;
    *last_change = applied;
    att->heave_m += applied(0);
    att->trim_rad += applied(1);
    recent[static_cast<std::size_t>(it % 3)] = scaled;
    // Per component: noise, not a drift, when its last three full steps are within the
    // tolerance or do not all point the same way (a slow drift keeps its sign).
    auto within = [&](int c) {
      bool all = true;
      for (const Eigen::Vector2d& r : recent) all = all && std::abs(r(c)) < 1.0;
      return all;
    };
    auto noise_only = [&](int c) {
      bool positive = true, negative = true;
      for (const Eigen::Vector2d& r : recent) {
        positive = positive && r(c) > 0.0;
        negative = negative && r(c) < 0.0;
      }
      return within(c) || !(positive || negative);
    };
    const bool small = std::abs(applied(0)) < heave_tol && std::abs(applied(1)) < o.trim_tolerance_rad;
    still = small && relaxation.factor() <= 0.125 ? still + 1 : 0;
    if (still >= 3 && noise_only(0) && noise_only(1)) {
      *converged = true;
      *settled = true;
      return absl::OkStatus();
    }
  }
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<Eigen::Vector2d> CalmWaterSteadyForce(const mesh::PanelMesh& wetted,
                                                     const mesh::Attitude& att, double u,
                                                     const CalmWaterOptions& o,
                                                     std::vector<Eigen::Vector2d>* foil_force) {
  if (absl::Status st = o.Validate(); !st.ok()) return st;
  if (!(u >= 0.0 && u <= 100.0)) {
    return absl::InvalidArgumentError(absl::StrFormat("steady force: speed %g m/s is outside [0, 100]", u));
  }
  if (u == 0.0) return Eigen::Vector2d::Zero();
  TransomSteadyOptions so;
  so.time_step_s = o.time_step_s;
  so.memory_steps = o.memory_steps;
  so.gravity_m_s2 = o.gravity_m_s2;
  so.density_kg_m3 = o.density_kg_m3;
  so.threads = o.threads;
  so.cancel = o.cancel;
  so.waterline_term = o.transom_waterline_term;
  so.quadratic_pressure = o.quadratic_pressure;
  so.transom_flow = o.transom_model || o.source_doublet_for_every_hull;
  if (UsesSourceDoublet(wetted, u, o)) {
    // The foils at this attitude (a fin pair's mirror fin implied on a half hull).
    absl::StatusOr<appendages::PlacedHydrofoils> placed =
        appendages::PlaceHydrofoils(o.appendages.foils, att, wetted.symmetry().about_y0);
    if (!placed.ok()) return placed.status();
    absl::StatusOr<TransomSteadyFlow> flow = SolveTransomSteadyFlow(wetted, att.heave_m, u, so, placed->wings);
    if (!flow.ok()) return flow.status();
    if (foil_force != nullptr) {
      foil_force->assign(o.appendages.foils.size(), Eigen::Vector2d::Zero());
      for (std::size_t k = 0; k < placed->wings.size(); ++k) {
        (*foil_force)[static_cast<std::size_t>(placed->owner[k])] += flow->foil_force[k];
      }
    }
    return Eigen::Vector2d(flow->heave_force_n, flow->pitch_moment_nm);
  }
  absl::StatusOr<bem::InfluenceTables> t = bem::InfluenceTables::Build(wetted, SteadyTableOptions(u, so));
  if (!t.ok()) return t.status();
  absl::StatusOr<bem::RadiationImpulseResponse> r = bem::ComputeRadiationImpulseResponse(*t);
  if (!r.ok()) return r.status();
  const bem::ResponseTransform record(r->steps, r->time_step_s, bem::kDefaultTaperFraction);
  // Surge (mode 0) is in the symmetric class.
  const Eigen::VectorXd vx_sigma = t->rankine().velocity_x(bem::SymmetryClass::kSymmetric) * r->sigma_inf.col(0);
  const Eigen::VectorXd memory = r->panel_b[0] * record.weights();
  Eigen::VectorXd pressure = -o.density_kg_m3 * u * (-u * vx_sigma + memory);  // Pa
  if (o.quadratic_pressure) {
    // The steady potential (a surge step of speed u at the record's end, tapered as the memory):
    // u (P sigma_inf + sum_n w_n chi^n), with dphi/dn = u n_x.
    const Eigen::VectorXd phi =
        u * (t->rankine().potential(bem::SymmetryClass::kSymmetric) * r->sigma_inf.col(0) +
             r->panel_chi[0] * record.weights());
    const Eigen::VectorXd dphi_dn = u * t->rankine().generalized_normals().col(0);
    pressure += lifting::QuadraticBernoulliPressure(wetted, lifting::SurfaceGradient(wetted), phi, dphi_dn,
                                                    o.density_kg_m3);
  }
  return HeaveForceAndPitchMoment(wetted, pressure, att.heave_m);
}

absl::Status CalmWaterOptions::Validate() const {
  if (!(time_step_s > 0.0 && time_step_s <= 100.0)) {
    return absl::InvalidArgumentError(absl::StrFormat("time_step_s = %g is outside (0, 100] s", time_step_s));
  }
  if (memory_steps < 1 || memory_steps > 100000) {
    return absl::InvalidArgumentError(absl::StrFormat("memory_steps = %d is outside [1, 100000]", memory_steps));
  }
  if (!(gravity_m_s2 > 0.0 && gravity_m_s2 <= 100.0)) {
    return absl::InvalidArgumentError(absl::StrFormat("gravity_m_s2 = %g is outside (0, 100]", gravity_m_s2));
  }
  if (!(density_kg_m3 > 0.0 && density_kg_m3 <= 1e5)) {
    return absl::InvalidArgumentError(absl::StrFormat("density_kg_m3 = %g is outside (0, 1e5]", density_kg_m3));
  }
  if (max_iterations < 1 || max_iterations > 100) {
    return absl::InvalidArgumentError(absl::StrFormat("max_iterations = %d is outside [1, 100]", max_iterations));
  }
  if (!(heave_tolerance_m >= 0.0 && std::isfinite(heave_tolerance_m))) {
    return absl::InvalidArgumentError(absl::StrFormat("heave_tolerance_m = %g must be finite and >= 0", heave_tolerance_m));
  }
  if (!(trim_tolerance_rad > 0.0 && trim_tolerance_rad <= 0.1)) {
    return absl::InvalidArgumentError(absl::StrFormat("trim_tolerance_rad = %g is outside (0, 0.1]", trim_tolerance_rad));
  }
  if (threads < 0) return absl::InvalidArgumentError(absl::StrFormat("threads = %d must be >= 0", threads));
  if (!(transom_waterline_snap >= 1e-6 && transom_waterline_snap <= 0.4)) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "transom_waterline_snap = %g is outside [1e-6, 0.4]", transom_waterline_snap));
  }
  return appendages.Validate();
}

absl::StatusOr<CalmWaterResult> SolveCalmWaterAttitude(const mesh::PanelMesh& surface,
                                                       const mesh::MassProperties& mass,
                                                       double speed_m_s, const CalmWaterOptions& options,
                                                       const CalmWaterProgress& progress) {
  if (absl::Status s = options.Validate(); !s.ok()) return s;
  if (!(speed_m_s >= 0.0 && speed_m_s <= 100.0)) {
    return absl::InvalidArgumentError(absl::StrFormat("speed_m_s = %g is outside [0, 100] m/s", speed_m_s));
  }
  if (absl::Status s = mass.Validate(); !s.ok()) return s;
  if (!(mass.mass_kg > 0.0)) return absl::InvalidArgumentError("mass_kg must be > 0 for a calm-water attitude");
  const auto start = std::chrono::steady_clock::now();
  const double heave_tol = options.heave_tolerance_m > 0.0 ? options.heave_tolerance_m : 1e-4 * surface.LengthX();
  CalmWaterResult out;
  out.speed_m_s = speed_m_s;
  bool converged = false;
  Eigen::Vector2d last_change = Eigen::Vector2d::Zero();  // heave m, trim rad
  bool settled = false;
  Eigen::Vector2d residual = Eigen::Vector2d::Zero();
  absl::Status s = Iterate(surface, mass, 0.0, options, heave_tol, &out.rest, nullptr, nullptr,
                           &converged, &last_change, &settled, &residual);
  if (!s.ok()) return s;
  if (!converged) {
    return absl::FailedPreconditionError(absl::StrFormat(
        "calm water: the equilibrium at rest did not converge in %d iterations (heave %g m, trim %g rad)",
        options.max_iterations, out.rest.heave_m, out.rest.trim_rad));
  }
  out.running = out.rest;
  if (speed_m_s > 0.0) {
    s = Iterate(surface, mass, speed_m_s, options, heave_tol, &out.running, &out.iterations,
                progress, &converged, &last_change, &settled, &residual);
    out.settled_within_noise = settled;
    out.residual_step = residual;
    if (!s.ok()) return s;
  }
  out.converged = converged;
  if (!converged) {
    const Eigen::Vector2d last = out.iterations.back().imbalance;
    return absl::FailedPreconditionError(absl::StrFormat(
        "calm water at U = %g m/s did not converge in %d iterations: heave %g m, trim %g rad, "
        "imbalance %g N, %g N m; last change heave %.3g m, trim %.3g deg (tolerances %.3g m, "
        "%.3g deg)",
        speed_m_s, options.max_iterations, out.running.heave_m, out.running.trim_rad, last(0),
        last(1), last_change(0), last_change(1) * 180.0 / kPi, heave_tol,
        options.trim_tolerance_rad * 180.0 / kPi));
  }
  out.trim_deg = (out.running.trim_rad - out.rest.trim_rad) * 180.0 / kPi;
  out.rise_of_cog_m = mesh::BodyToEarth(out.running, mass.centre_of_gravity_m).z() -
                      mesh::BodyToEarth(out.rest, mass.centre_of_gravity_m).z();
  if (!options.appendages.foils.empty() && !out.iterations.empty()) out.foil_loads = out.iterations.back().foil_force;
  if (!options.appendages.empty()) {
    out.appendage_loads = appendages::AppendageLoads(
        options.appendages,
        appendages::AppendageFlow{speed_m_s, options.density_kg_m3, options.gravity_m_s2},
        out.running);
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace seaway::motion
