#pragma once
// Hydrostatic and incident-wave (Froude-Krylov) pressure integrated over the ACTUAL submerged
// hull (formulation section 6, paper section 2.5): the hull displaced by the rigid-body motion x
// under the undisturbed wave, with the paper's rule at the surface:
//   below z = 0 and below the wave:   p = -rho g z + p_d(x, y, z)   (p_d = rho g a e^{kz} cos th)
//   between z = 0 and a crest zeta:   p = rho g (zeta - z)          (linear in the distance to
//                                                                    z = 0, zero at the crest)
//   above the wave (a trough below z = 0, or above a crest): p = 0.
// (earth-aligned frame moving with the ship, z up, z = 0 the calm surface.)
//
// Body to earth (metres): p_e = (x_1, x_2, x_3) + Rz(x_6) Ry(x_5) Rx(x_4) p_b, the mesh/attitude.h
// rotations with yaw last (positive pitch = bow down). Force on the hull F = -int p n dS
// (n out of the body), moment about the DISPLACED origin (x_1, x_2, x_3), earth-aligned axes:
// the six components of the rigid-body equations (seakeeping_run.h).
//
// Quadrature: panels wholly below -A (A = the largest possible wave elevation, sum of the
// amplitudes times the ramp) use the centroid rule (exact for the hydrostatic part on a flat
// panel); panels wholly above +A carry no pressure; the others are split into s x s bilinear
// sub-panels, each with its centroid rule, so the waterline is resolved to about 1/s of a panel.

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/mesh/panel_mesh.h"
#include "core/waves/wave_field.h"

namespace seaway::motion {

using Vector6d = Eigen::Matrix<double, 6, 1>;

class HullPressureIntegrator {
 public:
  // surface: the whole hull, no symmetry flags (mirror first), closed or open above the highest
  // wave. subdivisions s in [1, 32].
  HullPressureIntegrator(const mesh::PanelMesh& surface, double density_kg_m3, double gravity_m_s2,
                         int subdivisions = 8);

  // Force (N) and moment (N m) at displacement x (m, rad) and time t (s) under `wave` scaled by
  // wave_scale (the ramp, in [0, 1]; wave may be null = calm water).
  Vector6d Force(const Vector6d& x, const waves::WaveField* wave, double wave_scale, double t_s) const;

 private:
  struct Piece {
    Eigen::Vector3d point;  // body frame, m
    Eigen::Vector3d area;   // area vector n dA, body frame, m^2 (n out of the body)
  };
  double rho_ = 0.0, g_ = 0.0;
  std::vector<Piece> whole_;                   // one per panel: centroid and area vector
  std::vector<std::vector<Piece>> sub_;        // s x s pieces per panel
  std::vector<std::vector<Eigen::Vector3d>> corners_;  // body frame
};

}  // namespace seaway::motion
