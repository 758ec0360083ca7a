#pragma once
// Hydrostatics of a wetted panel mesh (the hull below z = 0, closed except along the
// waterline, normals into the fluid). All surface integrals are exact for the flat-triangle
// polyhedron (each panel split along its 0-2 diagonal, symmetry images included), so the three
// divergence-theorem volume estimates agree to round-off on a closed mesh; a disagreement
// means the mesh is open or its waterline is not at z = 0.
//
// Frame: the mesh frame (ship axes, metres, origin on the calm waterplane). The restoring
// matrix is about that origin, modes 1..6 = surge, sway, heave, roll, pitch, yaw, rotations
// right-handed (positive pitch = bow down), as WAMIT's C(i,j).

#include <Eigen/Core>
#include <optional>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "core/mesh/panel_mesh.h"

namespace seaway::mesh {

struct HydrostaticsOptions {
  double water_density_kg_m3 = 1025.0;
  double gravity_m_s2 = 9.81;
  // Error if the three volume estimates differ by more than this fraction of their mean.
  double volume_estimate_tolerance = 1e-6;
  absl::Status Validate() const;
};

// Rigid-body mass properties, mesh frame.
struct MassProperties {
  double mass_kg = 0.0;
  Eigen::Vector3d centre_of_gravity_m = Eigen::Vector3d::Zero();
  // Radii of gyration about axes through the centre of gravity parallel to x, y, z; metres.
  // Zero means "not given".
  Eigen::Vector3d radii_of_gyration_m = Eigen::Vector3d::Zero();
  absl::Status Validate() const;
};

struct Hydrostatics {
  double volume_m3 = 0.0;                // mean of the three estimates
  Eigen::Vector3d volume_estimates_m3;   // int x n_x dS, int y n_y dS, int z n_z dS
  double displacement_kg = 0.0;          // rho * volume
  Eigen::Vector3d centre_of_buoyancy_m;  // (LCB, TCB, VCB), mesh frame
  double wetted_area_m2 = 0.0;           // all wetted panels, transom face included
  double transom_area_m2 = 0.0;          // wetted panels tagged kTransom
  double waterplane_area_m2 = 0.0;
  Eigen::Vector2d waterplane_centroid_m;  // (LCF, TCF)
  // Waterplane second moments about the origin (for the restoring matrix), m^4.
  double waterplane_x2_m4 = 0.0;  // int x^2 dA
  double waterplane_y2_m4 = 0.0;  // int y^2 dA
  double waterplane_xy_m4 = 0.0;  // int x y dA
  // About axes through the waterplane centroid, m^4: I_T about the x-parallel axis, I_L about y.
  double waterplane_it_m4 = 0.0;
  double waterplane_il_m4 = 0.0;
  double keel_z_m = 0.0;      // lowest vertex, mesh frame
  double kb_m = 0.0;          // VCB above the keel
  double bm_t_m = 0.0;        // I_T / V
  double bm_l_m = 0.0;        // I_L / V
  MassProperties mass;        // the properties used below
  bool mass_assumed = false;  // true when mass = rho V and G = (LCB, TCB, 0) were assumed
  double kg_m = 0.0;          // VCG above the keel
  double gm_t_m = 0.0;        // VCB + BM_T - VCG
  double gm_l_m = 0.0;        // VCB + BM_L - VCG
  Eigen::Matrix<double, 6, 6> restoring;  // SI (N/m, N, N m/rad), about the origin
};

// Computes the hydrostatics of `wetted`. Without `mass`, the hull floats freely at its
// displacement with G above B on the waterplane (reported as mass_assumed). Errors: invalid
// options, an empty mesh, a non-positive volume (normals pointing into the body), volume
// estimates that disagree (an open mesh).
absl::StatusOr<Hydrostatics> ComputeHydrostatics(const PanelMesh& wetted,
                                                 const HydrostaticsOptions& options,
                                                 const std::optional<MassProperties>& mass);

// Replaces the mass properties of `h` (computed with the same `options`) by `mass`, a valid
// MassProperties, and recomputes what depends on them: KG, GM_T, GM_L and the restoring matrix.
// Sets mass_assumed = false. The geometry-only quantities are unchanged.
void ApplyMassProperties(const MassProperties& mass, const HydrostaticsOptions& options,
                         Hydrostatics& h);

}  // namespace seaway::mesh
