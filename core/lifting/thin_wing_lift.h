#pragma once
// The lift of a thin lifting surface from its source-doublet (Morino) solution
// (unsteady_lifting.h), by the unsteady Kutta-Joukowski form of the pressure jump: across a thin
// surface the linear Bernoulli equation gives Delta p = -rho (dDelta/dt - U dDelta/dx), Delta =
// phi_upper - phi_lower, and integrating over the planform from the leading edge (Delta = 0) to
// the trailing edge (Delta = the wake strength w) gives, for the lift L (N, +z),
//   L = rho U sum_k w_k dy_k + rho d/dt sum_pairs (mu_upper - mu_lower) A_xy
// (Katz & Plotkin, Low-Speed Aerodynamics, 2nd ed. 2001, chapter 13: the unsteady lift as the
// circulatory Kutta-Joukowski term plus the time derivative of the planform doublet integral).
// and for the pitch moment about a point x_r (positive bow down, as -(x - x_r) times the lift),
// integrating by parts in the same way,
//   M = -rho d/dt sum_pairs (x - x_r) Delta A_xy - rho U sum_k (x_TE,k - x_r) w_k dy_k
//       - rho U sum_pairs Delta A_xy
// (steady: the lift acts at x_r = x_TE + (sum Delta A) / (sum w dy), the quarter chord of a
// flat plate).
// A_xy: the upper panel's area projected on the plane z = const. Exact within linear thin-wing
// theory; on a section of thickness t/c it carries an O(t/c) error of the pressure difference
// taken between the panel pair instead of across a mean surface.
// Frame as lifting_surface.h (stream -U x relative to the body); full span (a half mesh with
// about_y0 symmetry counts twice).

#include <complex>
#include <vector>

#include <Eigen/Core>

#include "core/lifting/lifting_surface.h"
#include "core/lifting/rectangular_foil.h"

namespace seaway::lifting {

struct PanelPair {
  int upper = 0, lower = 0;  // body panel indices facing each other across the mean surface
};

// The upper / lower pairs of the structured wing: panel_of[0][i][j] with panel_of[1][i][j].
std::vector<PanelPair> FoilSidePairs(const RectangularFoil& foil);

struct ThinWingLoad {
  std::complex<double> lift_n = 0.0;           // up
  std::complex<double> pitch_moment_nm = 0.0;  // about y through the reference point, bow down
};

// L and M (complex amplitudes under exp(i w t); w = 0: steady) of one wing that may be part of
// a larger body: `pairs` index surface.body, its strips are surface.strips[first_strip ..
// first_strip + strip_count - 1], mu has one value per body panel and wake one per strip of
// the surface. reference_x_m: x_r. Full span as above. Out-of-range sizes abort (a caller bug).
ThinWingLoad HarmonicThinWingLoad(const LiftingSurface& surface, const std::vector<PanelPair>& pairs,
                                  int first_strip, int strip_count, const Eigen::VectorXcd& mu,
                                  const Eigen::VectorXcd& wake, double speed_m_s, double omega_rad_s,
                                  double density_kg_m3, double reference_x_m);

// The complex amplitude of L under exp(i w t) (w = omega, rad/s; w = 0: the steady lift),
// from the complex amplitudes mu (per body panel, m^2/s) and wake (the newest row per strip,
// m^2/s) of UnsteadyLiftingStepper::SolveHarmonic. Returns N (complex). Sizes must match
// the surface (a caller bug otherwise: aborts).
std::complex<double> HarmonicThinWingLift(const LiftingSurface& surface, const std::vector<PanelPair>& pairs,
                                          const Eigen::VectorXcd& mu, const Eigen::VectorXcd& wake,
                                          double speed_m_s, double omega_rad_s, double density_kg_m3);

}  // namespace seaway::lifting
