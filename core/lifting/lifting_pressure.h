#pragma once
// Linear pressures of a source-doublet (Morino) solution on its body panels
// (unsteady_lifting.h): the steady dynamic pressure p = rho U dphi/dx (the linear Bernoulli
// term -rho (d/dt - U d/dx) phi with d/dt = 0), dphi/dx from the tangential gradient of mu
// (SurfaceGradient: phi = mu on the fluid side) plus the normal part n_x sigma.
//
// The last-row panels of the strips are where the closing condition fixed the pressure; the
// gradient through hull neighbours alone does not see the steep change into the wake there, so
// their pressure is taken from the condition instead when `last_row_pressure_pa` is given (one
// value per strip, Pa; for a dry transom rho g z of the last row, making the total pressure
// atmospheric; NaN for a strip whose last row keeps its computed pressure, e.g. a foil's
// trailing edge, where only the pressure jump is zero).

#include <Eigen/Core>
#include <vector>

#include "core/lifting/lifting_surface.h"
#include "core/lifting/surface_gradient.h"

namespace seaway::lifting {

// mu, sigma: per body panel (m^2/s, m/s). Returns Pa per body panel. With quadratic_term the
// quadratic Bernoulli term below is added (grad phi from mu and sigma) before the last rows take
// `last_row_pressure_pa`, so the closing condition's pressure stands there unchanged.
Eigen::VectorXd SteadyDynamicPressure(const LiftingSurface& surface, const SurfaceGradient& gradient,
                                      const Eigen::VectorXd& mu, const Eigen::VectorXd& sigma,
                                      double speed_m_s, double density_kg_m3,
                                      const std::vector<double>& last_row_pressure_pa = {},
                                      bool quadratic_term = false);

// The quadratic term of the steady Bernoulli equation, -(rho / 2) |grad phi|^2 (Pa per panel),
// for a perturbation potential phi about the uniform stream (the full steady dynamic pressure is
// rho U dphi/dx - (rho / 2) |grad phi|^2). grad phi on panel i = the tangential gradient of phi
// (SurfaceGradient; first order) + n_i dphi/dn. phi (m^2/s) and dphi_dn (m/s): per panel of
// `mesh`, the mesh `gradient` was built on. Sizes other than the mesh's panel count abort (a
// caller bug).
Eigen::VectorXd QuadraticBernoulliPressure(const mesh::PanelMesh& mesh, const SurfaceGradient& gradient,
                                           const Eigen::VectorXd& phi, const Eigen::VectorXd& dphi_dn,
                                           double density_kg_m3);

}  // namespace seaway::lifting
