#pragma once
// Zero-speed time-domain radiation: the impulse response of the Rankine source formulation with
// the transient free-surface memory (core/bem/rankine_influence.h for the impulsive part,
// core/bem/memory_table.h for the memory tables), and its Fourier transform to the frequency-
// domain added mass A(omega) and damping B(omega).
//
// Frame, mesh, modes and signs: those of rankine_influence.h (mesh frame, normals into the
// fluid, modes 0..5 = surge..yaw about options.reference_point_m, phi = -(1/4 pi) int sigma G).
//
// Impulse response of mode j (body velocity x_j'(t) = delta(t)), total Green function
// G = (1/r - 1/r') delta(t - tau) + G^F(t - tau):
//   sigma_j(t) = sigma_inf delta(t) + s(t),   phi_j(t) = phi_inf delta(t) + chi(t),
// with K sigma_inf = n_j (K, P: the class's normal-velocity and potential matrices of
// rankine_influence.h, which include the 1/2 and the -1/(4 pi)), and for t > 0 the body
// condition d phi / dn = 0 and the potential:
//   K s(t)  = (1/4 pi) [ N(t) sigma_inf + int_0^t N(t - tau) s(tau) dtau ]
//   chi(t)  = P s(t) - (1/4 pi) [ Pm(t) sigma_inf + int_0^t Pm(t - tau) s(tau) dtau ]
// N, Pm the memory blocks (kNormalVelocity, kPotential; no 1/(4 pi)) of the class: direct +
// image (symmetric class) or direct - image (antisymmetric). Discretised at t_n = n dt,
// n = 1..K with the trapezoid rule; both end terms vanish (G^F(0) = 0, s(0) = 0), so
//   K s^n = (1/4 pi) [ N^n sigma_inf + dt sum_{m=1}^{n-1} N^m s^(n-m) ]   (explicit in n).
// Force: p = -rho d phi / dt, F_k = -int p n_k dS gives Cummins' form
//   F_k = -A_inf,kj x_j'' - int_0^t K_kj(t - tau) x_j'(tau) dtau,   K_kj = d f_kj / dt,
//   f_kj(t) = -rho int_S chi_j n_k dS   (one-point rule, full hull: 2 x stored half with y
//                                        symmetry; zero between classes), f_kj(0) = 0.
// Frequency domain (Ogilvie: A = A_inf - (1/w) int K sin(w t), B = int K cos(w t)), integrated
// by parts with f(0) = 0 and f(inf) = 0, so no numerical differentiation:
//   A(w) = A_inf + int_0^T f(t) cos(w t) dt,   B(w) = w int_0^T f(t) sin(w t) dt,
// the record tapered by a raised cosine over its last taper_fraction (default 20 %) and
// integrated with the trapezoid rule on t_0..t_K.

#include <Eigen/Core>
#include <vector>

#include "absl/status/statusor.h"
#include "core/bem/memory_table.h"
#include "core/bem/rankine_influence.h"

namespace seaway::bem {

struct RadiationHistory {
  double time_step_s = 0.0;  // dt
  int lags = 0;              // K; samples t_0 .. t_K
  std::vector<int> modes;    // the requested modes (0..5), in order; index a = position here
  // A_inf restricted to the modes: added_mass_inf(a, b) = A_inf,modes[a] modes[b].
  Eigen::MatrixXd added_mass_inf;
  // f(n, a * M + b) = f_{modes[a] modes[b]}(t_n), n = 0..K, M = modes.size(); N s (kg/s for
  // translations). Zero between modes of different symmetry classes.
  Eigen::MatrixXd f;
  double seconds = 0.0;  // wall time of the time stepping
  double F(int n, int a, int b) const { return f(n, a * static_cast<int>(modes.size()) + b); }
  // max(|f(t_K)|, over the last 10 % of the record) / max_t |f| of the pair: the truncation
  // indicator (small = f has decayed).
  double TailRatio(int a, int b) const;
};

// InvalidArgument: modes not distinct in 0..5 or empty; system not built with
// FreeSurfaceImage::kInfiniteFrequency; tables with U != 0, a panel count or image count not
// matching the system.
absl::StatusOr<RadiationHistory> ComputeRadiationHistory(const RankineSourceSystem& system,
                                                         const MemoryTables& tables,
                                                         const std::vector<int>& modes);

struct RadiationFrequencyResponse {
  std::vector<double> omega_rad_s;
  std::vector<Eigen::MatrixXd> added_mass;  // per omega, M x M (modes of the history)
  std::vector<Eigen::MatrixXd> damping;     // per omega, M x M
};

// taper_fraction in [0, 1): raised-cosine taper w(t) = (1 + cos(pi (t - t0) / (T - t0))) / 2
// for t > t0 = (1 - taper_fraction) T, T = K dt.
RadiationFrequencyResponse RadiationToFrequencyDomain(const RadiationHistory& history,
                                                      const std::vector<double>& omega_rad_s,
                                                      double taper_fraction = 0.2);

}  // namespace seaway::bem
