#include "core/bem/hydrodynamic_coefficients.h"

#include <chrono>
#include <cmath>
#include <map>
#include <memory>

#include <Eigen/LU>

#include "absl/strings/str_format.h"
#include "core/bem/harmonic_response.h"
#include "core/bem/radiation_impulse.h"
#include "core/bem/rigid_body.h"
#include "core/bem/wave_excitation.h"

namespace seaway::bem {
namespace {

// A response whose last 10 % still holds more than this fraction of its peak has not decayed:
// the transform then depends on the taper (measured: the Wigley III at Fn 0.3, docs/theory.md).
constexpr double kTailWarning = 0.05;

Matrix6cd Impedance(const Matrix6d& a, const Matrix6d& b, double w) {
  return (-w * w * a).cast<std::complex<double>>() +
         std::complex<double>(0.0, w) * b.cast<std::complex<double>>();
}

}  // namespace

absl::Status CoefficientOptions::Validate() const {
  if (omega_rad_s.empty() || omega_rad_s.size() > 100000) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "omega_rad_s: 1 to 100000 frequencies required, got %d", omega_rad_s.size()));
  }
  for (std::size_t i = 0; i < omega_rad_s.size(); ++i) {
    if (!std::isfinite(omega_rad_s[i]) || omega_rad_s[i] <= 0.0 || omega_rad_s[i] > 1e4) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "omega_rad_s[%d] = %g: must be finite in (0, 1e4] rad/s", i, omega_rad_s[i]));
    }
  }
  if (headings_deg.size() > 10000) {
    return absl::InvalidArgumentError(
        absl::StrFormat("headings_deg: at most 10000 headings, got %d", headings_deg.size()));
  }
  for (std::size_t i = 0; i < headings_deg.size(); ++i) {
    if (!std::isfinite(headings_deg[i]) || std::abs(headings_deg[i]) > 360.0) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "headings_deg[%d] = %g: must be finite in [-360, 360] degrees", i, headings_deg[i]));
    }
  }
  if (!(taper_fraction >= 0.0 && taper_fraction <= 0.9)) {
    return absl::InvalidArgumentError(
        absl::StrFormat("taper_fraction = %g: must be in [0, 0.9]", taper_fraction));
  }
  if (radiation != nullptr && direct_force_form) {
    return absl::InvalidArgumentError(
        "radiation: a given radiation response is used in the Ogilvie-Tuck form; direct_force_form must be false");
  }
  for (const int q : diffraction_modes) {
    if (q < 0 || q > 5) {
      return absl::InvalidArgumentError(absl::StrFormat("diffraction_modes: mode %d is outside [0, 5]", q));
    }
  }
  if (!diffraction_modes.empty() && !diffraction) {
    return absl::InvalidArgumentError("diffraction_modes given without a diffraction function");
  }
  return absl::OkStatus();
}

absl::StatusOr<HydrodynamicCoefficients> ComputeHydrodynamicCoefficients(
    const InfluenceTables& tables, const CoefficientOptions& options) {
  if (absl::Status s = options.Validate(); !s.ok()) return s;
  const auto start = std::chrono::steady_clock::now();
  const double u = tables.options().speed_m_s;
  const double g = tables.options().gravity_m_s2;
  HydrodynamicCoefficients out;
  out.speed_m_s = u;
  out.time_step_s = tables.memory().layout.time_step_s;
  out.lags = tables.memory().layout.lags;

  absl::StatusOr<RadiationImpulseResponse> impulse =
      options.radiation != nullptr ? absl::StatusOr<RadiationImpulseResponse>(*options.radiation)
                                   : ComputeRadiationImpulseResponse(tables);
  if (!impulse.ok()) return impulse.status();
  if (impulse->speed_m_s != u || impulse->time_step_s != tables.options().time_step_s ||
      impulse->lags != tables.options().lags) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "radiation: the given response is for U %g m/s, dt %g s, K %d; the tables for %g, %g, %d",
        impulse->speed_m_s, impulse->time_step_s, impulse->lags, u, tables.options().time_step_s,
        tables.options().lags));
  }
  const double tail = impulse->WorstTailRatio();
  if (tail > kTailWarning) {
    out.warnings.push_back(absl::StrFormat(
        "radiation impulse responses have not decayed within the record of %g s (K = %d lags): "
        "the last 10%% still holds %.1f%% of the peak; A and B then depend on the taper; "
        "increase the memory steps",
        out.lags * out.time_step_s, out.lags, 100.0 * tail));
  }
  const ForceForm form = options.direct_force_form ? ForceForm::kDirect : ForceForm::kOgilvieTuck;
  out.radiation = RadiationCoefficientsFromImpulse(*impulse, options.omega_rad_s,
                                                   options.taper_fraction, form);

  std::optional<RigidBodyMatrices> body;
  if (options.hydrostatics.has_value()) {
    absl::StatusOr<RigidBodyMatrices> m =
        MakeRigidBodyMatrices(*options.hydrostatics, tables.options().reference_point_m);
    if (!m.ok()) return m.status();
    body = *m;
    if (!body->warning.empty()) out.warnings.push_back(body->warning);
  }

  // One harmonic solve per distinct encounter frequency (at U = 0 the headings share it).
  std::map<double, std::shared_ptr<const HarmonicSolver>> solvers;
  for (const double heading : options.headings_deg) {
    ExcitationCoefficients ex;
    ex.heading_deg = heading;
    MotionRaos rao;
    rao.heading_deg = heading;
    for (const double w : options.omega_rad_s) {
      const double we = EncounterFrequency(w, heading, u, g);
      if (!(std::abs(we) > 1e-6 * w)) {
        out.warnings.push_back(absl::StrFormat(
            "heading %g deg, omega %g rad/s: the encounter frequency is zero (the ship rides "
            "with the wave); no excitation or RAO at this point",
            heading, w));
        continue;
      }
      std::shared_ptr<const HarmonicSolver>& solver = solvers[we];
      if (!solver) {
        solver = std::make_shared<const HarmonicSolver>(tables, we, form == ForceForm::kDirect);
      }
      WaveExcitation x = ComputeWaveExcitation(tables, *solver, w, heading, form);
      if (options.diffraction) {
        absl::StatusOr<Vector6cd> d = options.diffraction(w, heading);
        if (!d.ok()) return d.status();
        for (const int q : options.diffraction_modes) x.diffraction(q) = (*d)(q);
      }
      ex.omega_rad_s.push_back(w);
      ex.omega_e_rad_s.push_back(we);
      ex.froude_krylov.push_back(x.froude_krylov);
      ex.diffraction.push_back(x.diffraction);
      ex.total.push_back(x.froude_krylov + x.diffraction);
      if (body.has_value()) {
        // A, B at |w_e| (they are even in w_e); the impedance at the signed w_e.
        const RadiationCoefficients r =
            RadiationCoefficientsFromImpulse(*impulse, {std::abs(we)}, options.taper_fraction, form);
        const Matrix6cd z = Impedance(body->mass + r.added_mass[0], r.damping[0], we) +
                            body->restoring.cast<std::complex<double>>();
        rao.omega_rad_s.push_back(w);
        rao.omega_e_rad_s.push_back(we);
        rao.rao.push_back(SolveFreeModes(z, ex.total.back(), body->free_modes));
      }
    }
    out.excitation.push_back(std::move(ex));
    if (body.has_value()) out.raos.push_back(std::move(rao));
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace seaway::bem
