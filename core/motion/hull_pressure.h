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
// Quadrature (docs in the .cc): each panel is classified by the LOCAL wave at its corners.
// With f = z - zeta at the displaced corners and the margin
//   m_p = s sum_m a_m k_m^2 * (max(|c1-c0|^2, |c2-c3|^2) + max(|c3-c0|^2, |c2-c1|^2)) / 8
// (s the ramp, |.| the horizontal length of the displaced edge; a bound on |zeta - its bilinear
// interpolant| over the bilinear panel, since zeta depends on the horizontal position only):
//   wet   (every corner z <= 0 and f <= -m_p: the whole panel is below z = 0 and the wave):
//         the hydrostatic part by the same s x s sub-panel rule as a cut panel (in closed form:
//         it is linear in the attitude's z row, so a panel that turns from wet to cut does not
//         change its hydrostatic force; this is what makes dF/dx = -C hold), the dynamic part
//         p_d by the centroid rule with the exact p_d at the centroid;
//   dry   (every corner f > m_p: the whole panel is above the wave): no pressure;
//   cut   (the others): s x s bilinear sub-panels, each with its centroid rule, where z is exact
//         and zeta and p_d are the bilinear interpolants of their exact corner values (errors
//         <= m_p in zeta and <= rho g m3_p e^{k_max max(z, 0)} in p_d, m3_p = m_p with the 3-D
//         edge lengths), so the waterline is resolved to about 1/s of a panel.
// Panels wholly below -(A + m_p) or above A (A = s sum a, the largest possible elevation) are
// wet or dry without looking at the wave. Calm water: zeta = p_d = 0, m_p = 0.
//
// Speed: the wave is evaluated only at the corners of the panels near the surface (zeta) and at
// the wet centroids and cut corners (p_d), by wave_point_sampler.h (a vectorised exact kernel,
// or for long-crested seas a per-call table in s = x cos b + y sin b and Chebyshev in z, whose
// small error bound is added to m_p) once AttachWave has been given the components of the
// WaveField that Force receives; without it (or for another field) WaveField::Evaluate gives
// the same values slowly. Results are bit-identical run to run and for any thread count.

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>

#include "absl/status/status.h"
#include "core/mesh/panel_mesh.h"
#include "core/motion/wave_point_sampler.h"
#include "core/waves/wave_component.h"
#include "core/waves/wave_field.h"

namespace seaway::motion {

using Vector6d = Eigen::Matrix<double, 6, 1>;

// What one Force call did (for tests and benchmarks).
struct HullPressureSummary {
  int wet_panels = 0;        // centroid rule
  int cut_panels = 0;        // sub-panels
  int dry_panels = 0;
  int zeta_points = 0;       // corners where zeta was evaluated
  int pressure_points = 0;   // centroids and corners where p_d was evaluated
  bool fast_sampler = false; // the attached sampler was used (else WaveField::Evaluate)
};

class HullPressureIntegrator {
 public:
  // surface: the whole hull, no symmetry flags (mirror first), closed or open above the highest
  // wave. subdivisions s in [1, 32].
  HullPressureIntegrator(const mesh::PanelMesh& surface, double density_kg_m3, double gravity_m_s2,
                         int subdivisions = 8);

  // Optional, for speed: the components and options of the WaveField that Force will be given
  // (waves::WaveField::Create's arguments; the same validation). Force uses the fast sampler
  // for a field whose a, k, omega_e and eps equal these to the bit, WaveField::Evaluate
  // otherwise (same values to round-off; to ~2e-6 of the shortest component's amplitude for
  // long-crested seas, which are tabulated: wave_point_sampler.h). threads: OpenMP threads of
  // the per-point sampler; 1 (serial) by default, since a call is only ~0.1-0.5 ms of work and
  // on a shared or loaded machine spinning threads cost far more than they save (measured:
  // 2 threads under a load of 4 made a run 6 times slower). Results do not depend on it.
  absl::Status AttachWave(const std::vector<waves::WaveComponent>& components,
                          const waves::WaveFieldOptions& options, int threads = 1);

  // Force (N) and moment (N m) at displacement x (m, rad) and time t (s) under `wave` scaled by
  // wave_scale (the ramp, in [0, 1]; wave may be null = calm water).
  Vector6d Force(const Vector6d& x, const waves::WaveField* wave, double wave_scale, double t_s,
                 HullPressureSummary* summary = nullptr) const;

 private:
  struct PanelData {
    std::array<int, 4> corner{};     // vertex indices (a triangle repeats corner 2)
    Eigen::Vector3d centroid;        // body frame, m
    Eigen::Vector3d area;            // n dA, body frame, m^2 (n out of the body)
    Eigen::Vector3d moment;          // centroid x area, m^3
    // Sums over the s x s sub-panels (points q_i, area vectors a_i, body frame): the hydrostatic
    // part of a wet panel is their rule in closed form, sum_i z_i (a_i, q_i x a_i) with
    // z_i = e . q_i + o_z: (sum a_i q_i^T) e + o_z sum a_i, and likewise for the moment.
    Eigen::Matrix3d area_point;      // sum a_i q_i^T, m^3
    Eigen::Matrix3d moment_point;    // sum (q_i x a_i) q_i^T, m^4
    Eigen::Vector3d area_sum;        // sum a_i, m^2
    Eigen::Vector3d moment_sum;      // sum q_i x a_i, m^3
    int sub_begin = 0, sub_end = 0;  // range in sub_
  };
  struct SubPiece {
    std::array<double, 4> weight{};  // bilinear weights of the corners at its centroid
    Eigen::Vector3d area;            // body frame, m^2
    Eigen::Vector3d moment;          // point x area, body frame, m^3
  };
  double rho_ = 0.0, g_ = 0.0;
  std::vector<Eigen::Vector3d> vertices_;  // body frame, m
  std::vector<PanelData> panels_;
  std::vector<SubPiece> sub_;
  std::shared_ptr<const WavePointSampler> sampler_;  // null until AttachWave
  int threads_ = 1;
};

}  // namespace seaway::motion
