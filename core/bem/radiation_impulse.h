#pragma once
// Radiation impulse responses at forward speed U (docs/theory.md, "Radiation at forward
// speed"): the time-domain radiation problem of every mode marched over the influence tables,
// with the impulsive (Rankine) part, the memory (transient free-surface) part and the -U d/dx
// of the pressure; and their Fourier transform to A(omega_e), B(omega_e) with the m-terms.
//
// Frame, modes, signs: those of rankine_influence.h and memory_table.h (mesh frame, ship
// advancing in +x at U, normals into the fluid, modes 0..5 = surge..yaw about the tables'
// reference point, phi = -(1/4 pi) int sigma G).
//
// Velocity problem of mode j, body velocity x_j'(t) = delta(t), d phi / dn = n_j delta(t):
//   sigma_j(t) = sigma_inf delta(t) + s(t),   phi_j(t) = phi_inf delta(t) + chi(t),
//   K sigma_inf = n_j,
//   K s^n = (1/4 pi) [ N^n sigma_inf + dt sum_{m=1}^{min(n-1, K)} N^m s^(n-m) ],
//   chi^n = P s^n - (1/4 pi) [ Pm^n sigma_inf + dt sum_{m=1}^{min(n-1, K)} Pm^m s^(n-m) ]
// (the sigma_inf terms only for n <= K; trapezoid, both end terms vanish: G^F(t = 0) = 0 and
// s^0 = 0; N^m, Pm^m the class's memory blocks, direct + s image, evaluated at the lag's
// forward-speed offset U t_m).
//
// Forces: Ogilvie-Tuck form. The linear pressure in the ship frame is p = -rho (d/dt - U d/dx)
// phi, and F_k = -int p n_k dS. Tuck's theorem turns int n_k U dphi/dx dS into
// -int m_k phi dS (the waterline term dropped, as in strip theory and the Neumann-Kelvin codes),
// with the m-terms m_5 = U n_3, m_6 = -U n_2 (others 0):
//   F_k = rho int (dphi/dt n_k - m_k phi) dS.
// (The direct panel form -rho U int n_k dphi/dx differs for a 3D hull by terms in n_1 and by the
// waterline term; measured on the Wigley III it breaks the Timman-Newman symmetry by a factor
// of 4, docs/theory.md.) The same m-terms enter the body condition, d phi/dn = n_j x_j' + m_j x_j,
// so x_5 acts as a heave velocity U x_5 and x_6 as a sway velocity -U x_6. Hence everything
// follows from the velocity problems:
//   A_inf,kj = -rho int (P sigma_inf,j) n_k dS,   f_kj(t) = -rho int chi_j n_k dS,
//   K_kj(t) = d f_kj / dt       (velocity problems: F_k = -A_inf x'' - int K x' dtau),
// and, with Z_kj(w) = -w^2 A_kj + i w B_kj (exp(+i w t)) of the velocity problems,
//   Z_k5 += (U / (i w)) Z_k3, Z_k6 -= (U / (i w)) Z_k2     (body condition, columns)
//   Z_5j -= (U / (i w)) Z_3j, Z_6j += (U / (i w)) Z_2j     (force, rows; after the columns)
// i.e. the Salvesen-Tuck-Faltinsen forms A_35 = A_35^v - U B_33 / w^2, A_53 = A_53^v + U B_33 / w^2,
// B_35 = B_35^v + U A_33, B_53 = B_53^v - U A_33, and similarly for yaw. In the time domain the
// same reads: the velocity problems driven by v = x' + U (0, -x_6, x_5, 0, 0, 0) (the effective
// velocities), and F_5 -= U H_3, F_6 += U H_2 with H_k(t) = -A_inf,kj v_j - int f_kj(t - tau)
// v_j(tau) dtau (the force's time integral).
//
// Frequency domain (Ogilvie): A(w) = A_inf - (1/w) int K sin(w t) dt, B(w) = int K cos(w t) dt;
// integrated by parts with f(0) = 0 and the record tapered to 0:
//   A^v(w) = A_inf + int taper f cos(w t) dt,   B^v(w) = w int taper f sin(w t) dt
// (trapezoid on t_0..t_steps, no numerical derivative).
//
// The direct-form pressure is kept at panel level for the response route (formulation
// section 7): (d/dt - U d/dx) phi_j = phi_inf delta' - U (V sigma_inf) delta + d(P s)/dt + b,
//   b^n = -U V s^n - (1/4 pi) [ Pt^n sigma_inf + dt ((1/2) Pt^0 s^n + sum_m Pt^m s^(n-m)) ],
// because (d/dt - U d/dx) of the memory potential is its convolution with dG^F/dt at the lag's
// fixed offset (the field point's motion cancels the offset's); Pt^0 = 2 g I (the lag-0 limit,
// rankine_influence.h image_source_dz).

#include <complex>
#include <vector>

#include <Eigen/Core>

#include "absl/status/statusor.h"
#include "core/bem/hydrodynamic_coefficients.h"
#include "core/bem/influence_tables.h"

namespace seaway::bem {

struct RadiationImpulseOptions {
  // Steps of the record, t_0 .. t_steps; 0 = the tables' K. Beyond K the memory is truncated
  // at K lags. In [0, 100000].
  int steps = 0;
};

struct RadiationImpulseResponse {
  double speed_m_s = 0.0;
  double time_step_s = 0.0;
  int lags = 0;   // K of the tables
  int steps = 0;  // record length; samples t_0 .. t_steps
  Matrix6d added_mass_inf = Matrix6d::Zero();  // A_inf (speed independent), kg, kg m, kg m^2
  // The w -> infinity limit of B with the m-terms: B_k5 = U A_k3, B_5j = -U A_3j, ... (kg/s..).
  Matrix6d damping_inf = Matrix6d::Zero();
  // f(n, 6 k + j) = f_kj(t_n), n = 0..steps, velocity problems (no m-terms); kg/s for
  // translations (force per unit velocity impulse... N s / (m/s) / s).
  Eigen::MatrixXd f;
  // The direct panel form (ForceForm::kDirect): B_inf,kj = rho U int (V sigma_inf,j) n_k dS and
  // g1 = -rho int (P s) n_k dS, g2 = -rho int b n_k dS, K = g1' + g2 (velocity problems).
  Matrix6d direct_damping_inf = Matrix6d::Zero();
  Eigen::MatrixXd direct_g1;
  Eigen::MatrixXd direct_g2;
  // The transom-edge line term of Tuck's theorem (core/motion/transom_radiation.h; zero and
  // empty for the source route): F_k -= B_line,kj v_j + int K_line,kj(t - tau) v_j(tau) dtau
  // with the effective velocities v, added to the Ogilvie-Tuck force without the m-term rows.
  Matrix6d line_damping_inf = Matrix6d::Zero();  // kg/s.., of the velocity problems
  Eigen::MatrixXd line_kernel;                   // (steps + 1) x 36 or empty, kg/s^2..
  // K_kj(t_n) = f_kj' by central differences (one-sided at the ends), plus line_kernel;
  // output and health only.
  Eigen::MatrixXd kernel;
  // Panel-level responses for the response route, per stored panel i and mode j:
  // sigma_inf(i, j) (m/s per unit velocity impulse... per m), and for n = 0..steps the potential
  // chi (column n of panel_chi[j], m^2/s^2 per m/s) and b (panel_b[j], m^2/s^3 per m/s). Column 0
  // of both is the regular part at t = 0+ only (chi 0, b = -(1/4 pi) Pt^0 sigma_inf): the
  // impulsive parts are A_inf's phi_inf and direct_damping_inf's -U V sigma_inf.
  Eigen::Matrix<double, Eigen::Dynamic, 6> sigma_inf;
  std::vector<Eigen::MatrixXd> panel_chi;  // [j] N x (steps + 1)
  std::vector<Eigen::MatrixXd> panel_b;    // [j] N x (steps + 1)
  double seconds = 0.0;
  // max |K_kj| over the last 10 % of the record / max |K_kj| (0 when K_kj = 0).
  double TailRatio(int k, int j) const;
  // The largest TailRatio over the pairs whose peak |K| is at least 1e-3 of the largest peak.
  double WorstTailRatio() const;
};

using Matrix6cd = Eigen::Matrix<std::complex<double>, 6, 6>;

// The omega -> infinity limit of the m-term rows and columns for an added mass A_inf (the
// velocity problems' B vanishes there): B_k5 = U A_k3, B_5j = -U A_3j, ... (damping_inf above).
Matrix6d SpeedTermDampingInf(const Matrix6d& added_mass_inf, double speed_m_s);

// The m-term rows and columns above applied to the velocity problems' Z (speed U, w > 0).
Matrix6cd ApplySpeedTerms(const Matrix6cd& z, double speed_m_s, double omega);
// Only the body-condition columns (the direct force form has no row terms).
Matrix6cd ApplyBodyConditionSpeedTerms(const Matrix6cd& z, double speed_m_s, double omega);

// How the -rho U dphi/dx part of the pressure enters the force.
enum class ForceForm {
  kOgilvieTuck,  // Tuck's theorem: -rho int m_k phi dS (rows of ApplySpeedTerms); default
  kDirect,       // the panel integral of -rho U dphi/dx with the Rankine x-velocity V
};

// InvalidArgument: the tables lack the P_t kinds, options out of range.
absl::StatusOr<RadiationImpulseResponse> ComputeRadiationImpulseResponse(
    const InfluenceTables& tables, const RadiationImpulseOptions& options = {});

// A(omega_e), B(omega_e) of all 36 pairs at the given encounter frequencies (> 0), with the
// m-terms (ApplySpeedTerms). taper_fraction in [0, 0.9]: raised cosine over the last fraction of the record.
RadiationCoefficients RadiationCoefficientsFromImpulse(const RadiationImpulseResponse& response,
                                                       const std::vector<double>& omega_e_rad_s,
                                                       double taper_fraction,
                                                       ForceForm form = ForceForm::kOgilvieTuck);

}  // namespace seaway::bem
