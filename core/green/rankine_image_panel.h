#pragma once
// Rankine integrals over the image of a panel in the calm free surface z = 0 (mesh frame, z up,
// see core/mesh/panel_mesh.h): the image term of a Green function 1/r -+ 1/r' with
// r' = |p - q'| and q' = (qx, qy, -qz) the mirror image of the source point q.
//
// For a field point p (metres, mesh frame) and a panel P with corners and unit normal n as in
// rankine_panel.h (n into the fluid), with M = diag(1, 1, -1), q' = M q, n' = M n:
//   source           S'  = int_P 1/|p - q'| dS_q                                      [m]
//   source_gradient  dS' = grad_p S'                                                  [1]
//   dipole           D'  = int_P d/dn_q (1/|p - q'|) dS_q = int_P n'.(p - q')/|p - q'|^3 dS_q
//                    (the derivative is at the SOURCE point q of the real panel along its own
//                    normal n; through the reflection that is the image normal n' = M n) [1]
//   dipole_gradient  dD' = grad_p D'                                                  [1/m]
// All gradients are with respect to the FIELD point p. No sign is built in: S', D' are
// integrals of the positive kernel 1/r'. The caller applies -1 for the image of 1/r - 1/r'
// (phi = 0 on z = 0, the infinite-frequency limit) and +1 for 1/r + 1/r' (rigid wall at z = 0,
// the zero-frequency / double-body limit), and the -1/(4 pi) of a unit density.
//
// Identity: S'(p) = S(M p), D'(p) = D(M p), dS'(p) = M dS(M p), dD'(p) = M dD(M p), where
// S, D are the direct integrals of rankine_panel.h over P (|p - M q| = |M p - q| and
// n'.(p - M q) = n.(M p - q)).
//
// Computed as IntegrateRankinePanel over the reflected panel with its corners in reverse order
// (reflection reverses orientation; reversing restores it, so the image panel's own normal is
// n'), hence the same far-field switch and accuracy (relative 1e-10 off the image panel). On the
// image panel itself (possible only for p on z = 0 where the panel touches the free surface) the
// limits of rankine_panel.h hold for the image panel with normal n'. Allocation-free.

#include <Eigen/Core>
#include <array>

#include "core/green/rankine_panel.h"
#include "core/mesh/panel_mesh.h"

namespace seaway::green {

// corners: the real panel, as for IntegrateRankinePanel (corner_count 3 or 4, metres).
RankinePanelIntegrals IntegrateRankineImagePanel(const std::array<Eigen::Vector3d, 4>& corners,
                                                 int corner_count,
                                                 const Eigen::Vector3d& field_point);

// The image of panel `panel` of `mesh` in z = 0 (its stored corners; no symmetry images).
RankinePanelIntegrals IntegrateRankineImagePanel(const mesh::PanelMesh& mesh, int panel,
                                                 const Eigen::Vector3d& field_point);

}  // namespace seaway::green
