#pragma once
// The lift of a thin lifting surface from its source-doublet (Morino) solution
// (unsteady_lifting.h), by the unsteady Kutta-Joukowski form of the pressure jump: across a thin
// surface the linear Bernoulli equation gives Delta p = -rho (dDelta/dt - U dDelta/dx), Delta =
// phi_upper - phi_lower, and integrating over the planform from the leading edge (Delta = 0) to
// the trailing edge (Delta = the wake strength w) gives, for the lift L (N, +z),
//   L = rho U sum_k w_k dy_k + rho d/dt sum_pairs (mu_upper - mu_lower) A_xy
// (Katz & Plotkin, Low-Speed Aerodynamics, 2nd ed. 2001, chapter 13: the unsteady lift as the
// circulatory Kutta-Joukowski term plus the time derivative of the planform doublet integral).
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

// The complex amplitude of L under exp(i w t) (w = omega, rad/s; w = 0: the steady lift),
// from the complex amplitudes mu (per body panel, m^2/s) and wake (the newest row per strip,
// m^2/s) of UnsteadyLiftingStepper::SolveHarmonic. Returns N (complex). Sizes must match
// the surface (a caller bug otherwise: aborts).
std::complex<double> HarmonicThinWingLift(const LiftingSurface& surface, const std::vector<PanelPair>& pairs,
                                          const Eigen::VectorXcd& mu, const Eigen::VectorXcd& wake,
                                          double speed_m_s, double omega_rad_s, double density_kg_m3);

}  // namespace seaway::lifting
