#pragma once
// Frequency-domain coefficients from the time-domain impulse responses at forward speed U:
// radiation A(omega_e), B(omega_e) of all 36 pairs, wave excitation X(omega, heading) (Froude-
// Krylov + diffraction) and, with mass properties, the linear motion RAOs.
//
// Conventions (docs/conventions.md): mesh frame, ship advancing in +x at U; modes 1..6 = surge,
// sway, heave, roll, pitch, yaw about the tables' reference point; heading 180 deg = head seas;
// incident elevation zeta = a cos(k (x0 cos beta + y0 sin beta) - omega t) in the earth frame,
// so at the ship-frame point x the wave is Re{a exp(i (omega_e t - k (x cos beta + y sin beta)))}
// conjugated: complex amplitudes use exp(+i omega_e t), i.e. q(t) = Re{Q exp(i omega_e t)}, with
// the phase relative to the wave crest at the ship-frame origin (zeta(0, t) = a cos(omega_e t)).
// Units: A in kg, kg m, kg m^2; B in kg/s, kg m/s, kg m^2/s; X per metre of wave amplitude
// (N/m, N m/m); RAOs m/m (modes 1-3) and rad/m (4-6).
//
// Radiation force on the body in the frequency domain F_k = -(-omega_e^2 A_kj + i omega_e B_kj) X_j,
// the m-terms included (the displacements x_5, x_6 enter the body condition as U x_5 n_3 and
// -U x_6 n_2, and the force as -rho int m_k phi dS: the Ogilvie-Tuck form, radiation_impulse.h,
// which also states the time-domain form for the runs).

#include <complex>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "absl/status/statusor.h"
#include "core/bem/influence_tables.h"
#include "core/mesh/hydrostatics.h"

namespace seaway::bem {

using Matrix6d = Eigen::Matrix<double, 6, 6>;
struct RadiationImpulseResponse;  // radiation_impulse.h

// The raised-cosine taper fraction of the response records (CoefficientOptions).
inline constexpr double kDefaultTaperFraction = 0.5;
using Vector6cd = Eigen::Matrix<std::complex<double>, 6, 1>;

struct CoefficientOptions {
  // Frequencies, rad/s, finite, > 0, at most 100000 values. The radiation coefficients are
  // given at omega_e = these values; excitation and RAOs at wave frequencies omega = these
  // values (their omega_e = omega - omega^2 U cos(beta) / g, computed from the same responses).
  std::vector<double> omega_rad_s;
  // Headings, degrees, finite in [-360, 360]; may be empty (radiation only).
  std::vector<double> headings_deg;
  // Raised-cosine taper over the last fraction of each response record, in [0, 0.9]. Default
  // from the memory-length study (docs/theory.md section 6: Wigley III at Fn 0.3, K = 100 at
  // dt 0.05 s: truncation error of A33 / B33 0.7% / 1.2% with 0.5, against 1.7% / 2.8% with
  // 0.2 and 3.5% / 3.5% with a hard cut).
  double taper_fraction = kDefaultTaperFraction;
  // For RAOs: the rigid-body mass properties and hydrostatics of the hull (the restoring matrix
  // and the mass matrix about the tables' reference point). Without them no RAOs.
  std::optional<mesh::Hydrostatics> hydrostatics;
  // How -rho U dphi/dx enters the forces: false = Ogilvie-Tuck (Tuck's theorem, m-terms in the
  // force rows; the Timman-Newman-consistent form), true = the direct panel integral
  // (radiation_impulse.h ForceForm).
  bool direct_force_form = false;
  // A radiation response to use instead of the tables' source route (not owned; e.g. the
  // transom route of core/motion/transom_radiation.h, with the tables' U, dt and K). The
  // excitation keeps the tables' source route.
  const RadiationImpulseResponse* radiation = nullptr;
  // A diffraction to use instead of the tables' for the modes `diffraction_modes` (0-based),
  // per metre of amplitude as WaveExcitation::diffraction (e.g. the transom flow's,
  // core/motion/transom_hydrodynamics.h); its errors are returned.
  std::function<absl::StatusOr<Vector6cd>(double omega_rad_s, double heading_deg)> diffraction;
  std::vector<int> diffraction_modes;
  absl::Status Validate() const;
};

struct RadiationCoefficients {
  std::vector<double> omega_e_rad_s;
  std::vector<Matrix6d> added_mass;  // per omega_e
  std::vector<Matrix6d> damping;     // per omega_e
  Matrix6d added_mass_inf = Matrix6d::Zero();
  Matrix6d damping_inf = Matrix6d::Zero();  // B_inf, zero at U = 0
};

struct ExcitationCoefficients {
  double heading_deg = 0.0;
  std::vector<double> omega_rad_s;
  std::vector<double> omega_e_rad_s;
  std::vector<Vector6cd> total;          // Froude-Krylov + diffraction, per omega
  std::vector<Vector6cd> froude_krylov;  // per omega
  std::vector<Vector6cd> diffraction;    // per omega
};

struct MotionRaos {
  double heading_deg = 0.0;
  std::vector<double> omega_rad_s;
  std::vector<double> omega_e_rad_s;
  std::vector<Vector6cd> rao;  // per omega: complex amplitude per metre of wave amplitude
};

struct HydrodynamicCoefficients {
  double speed_m_s = 0.0;
  double time_step_s = 0.0;
  int lags = 0;
  RadiationCoefficients radiation;
  std::vector<ExcitationCoefficients> excitation;  // per heading, in the order asked
  std::vector<MotionRaos> raos;                    // per heading, when hydrostatics were given
  // Health of the responses (memory truncation, undecayed records), human-readable; empty when
  // all is well.
  std::vector<std::string> warnings;
  double seconds = 0.0;  // wall time
};

// InvalidArgument for invalid options (field, value, range named).
absl::StatusOr<HydrodynamicCoefficients> ComputeHydrodynamicCoefficients(
    const InfluenceTables& tables, const CoefficientOptions& options);

}  // namespace seaway::bem
