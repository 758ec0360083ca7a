#pragma once
// The linear wave excitation of a run as a superposition over the sea's components:
//   F_k(t) = sum_m Re{ X_k(omega_m, beta_m) a_m exp(-i eps_m) exp(i omega_e,m t) }
// with X per metre of amplitude from bem/wave_excitation.h (phase relative to the crest at the
// ship-frame origin, exp(+i omega_e t); waves/wave_field.h's zeta(0, 0, t) = a cos(omega_e t - eps)
// is Re{a exp(-i eps) exp(i omega_e t)}). Diffraction always; the Froude-Krylov part only for the
// linear (mean-hull) pressure model, since the nonlinear one integrates the incident pressure
// itself (hull_pressure.h).
//
// X is computed exactly (one harmonic solve per component) for at most kExactComponents
// components, otherwise on a grid of kGridFrequencies wave frequencies per heading spanning the
// components and interpolated linearly in omega (complex).

#include <vector>

#include <Eigen/Core>

#include "absl/status/statusor.h"
#include "core/bem/influence_tables.h"
#include "core/motion/transom_hydrodynamics.h"
#include "core/waves/wave_component.h"

namespace seaway::motion {

using Vector6d = Eigen::Matrix<double, 6, 1>;

inline constexpr int kExactComponents = 16;

// Which parts of the linear excitation the series carries.
struct ExcitationParts {
  bool diffraction = true;
  bool froude_krylov = true;  // the incident pressure on the mean hull
};
inline constexpr int kGridFrequencies = 48;

class WaveExcitationSeries {
 public:
  // transom: when given (not owned), the diffraction of its modes comes from the transom flow
  // (transom_hydrodynamics.h), the other modes' from the tables.
  static absl::StatusOr<WaveExcitationSeries> Create(const bem::InfluenceTables& tables,
                                                     const std::vector<waves::WaveComponent>& components,
                                                     ExcitationParts parts,
                                                     const TransomHydrodynamics* transom = nullptr);
  // F(t) times `scale` (the ramp), N and N m about the mesh origin.
  Vector6d Force(double t_s, double scale) const;
  // X per unit amplitude of component m (diffraction [+ Froude-Krylov]).
  const Eigen::Matrix<std::complex<double>, 6, Eigen::Dynamic>& transfer() const { return x_; }

 private:
  Eigen::Matrix<std::complex<double>, 6, Eigen::Dynamic> x_;  // a_m e^{-i eps_m} X_m
  Eigen::Matrix<std::complex<double>, 6, Eigen::Dynamic> c_;  // the same with the amplitude
  Eigen::VectorXd omega_e_;
};

}  // namespace seaway::motion
