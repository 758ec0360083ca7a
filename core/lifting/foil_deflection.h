#pragma once
// The body condition of a foil whose deflection changes in time (issue 8: a controlled fin or
// foil): the foil turns by delta(t) (rad, nose UP positive) about a spanwise axis (parallel to
// y) through `pivot`, the rest of the body fixed. With r = c - pivot (c the panel centroid) and
// the stream -U x of the body-linear problem (lifting_surface.h), on the foil's panels
//   d phi/dn = delta' n_delta + delta m_delta,   n_delta = r_x n_z - r_z n_x,   m_delta = -U n_z
// (n_delta: the normal velocity of the turning panel per unit rate; delta m_delta: the first-order
// change of the body condition U n'_x when the normal turns, n' = n + delta (-e_y x n), so that
// U n'_x = U n_x - U delta n_z); zero on every other panel. The same form as a rigid body's pitch (mode 5, nose DOWN positive, m_5 = U n_3)
// restricted to the foil, with the sign of the rotation reversed.
//
// For a harmonic deflection delta = Re{D exp(i w t)} the body condition's amplitude is
// D (i w n_delta + m_delta) (DeflectionConditionAmplitude).

#include <complex>

#include <Eigen/Core>

#include "core/mesh/panel_mesh.h"

namespace seaway::lifting {

struct FoilDeflectionCondition {
  Eigen::VectorXd rate_normal;         // n_delta per body panel, m (zero off the foil)
  Eigen::VectorXd displacement_term;   // m_delta per body panel, m/s (zero off the foil)
};

// The foil's panels are body.panels [first_panel, first_panel + panels). Out-of-range panels
// abort (a caller bug).
FoilDeflectionCondition MakeFoilDeflectionCondition(const mesh::PanelMesh& body, int first_panel, int panels,
                                                    const Eigen::Vector3d& pivot_m, double speed_m_s);

// i w n_delta + m_delta: the body condition per radian of deflection amplitude (m/s per rad).
Eigen::VectorXcd DeflectionConditionAmplitude(const FoilDeflectionCondition& c, double omega_rad_s);

}  // namespace seaway::lifting
