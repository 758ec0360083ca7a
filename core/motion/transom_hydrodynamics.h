#pragma once
// The source-doublet (Morino) problem of a hull with a DRY transom, set up once per wetted hull
// and speed for the radiation (transom_radiation.h) and the diffraction (below) of the
// symmetric modes (issue 6; docs/theory.md 9.3): the hull without its transom face, the wake
// shed at the transom edge, zero total pressure at the last panel row
// (lifting/transom_lifting_surface.h), its source and doublet memory tables and the stepper
// (lifting/unsteady_lifting.h), and the force weights of the Ogilvie-Tuck form with the
// transom-edge line term.
//
// Force of a disturbance potential phi (complex amplitude of exp(i w_e t), or a record):
//   F_k = rho int (phi_t n_k - m_k phi) dS - rho U L_k(phi),
// the surface integral over the body panels except the last rows (weights()), L_3(phi) =
// int_CT phi dy, L_5(phi) = -int_CT (x - x_r) phi dy along the transom edge (line()).
// Held by shared pointer: the stepper points into the tables it owns.

#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "absl/status/statusor.h"
#include "core/bem/hydrodynamic_coefficients.h"
#include "core/bem/influence_tables.h"
#include "core/bem/memory_table.h"
#include "core/lifting/rectangular_foil.h"
#include "core/lifting/transom_lifting_surface.h"
#include "core/lifting/unsteady_lifting.h"
#include "core/mesh/panel_mesh.h"

namespace seaway::motion {

class TransomHydrodynamics {
 public:
  // wetted: the wetted hull (transom tagged; a hydrodynamic clip is advised, calm_water.h
  // transom_waterline_snap) in the frame of `options` (U > 0, dt, K, g, rho, reference point,
  // threads). transom_flow = false, or a hull without a transom: the whole wetted hull without
  // a wake (the non-lifting Morino problem; for tests). Errors: InvalidArgument for U <= 0 or
  // about_x0 symmetry; those of MakeTransomLiftingSurface, the table builds and the stepper;
  // Cancelled when options.cancel is set during the build (not kept in options()).
  // foils: panelled foils placed in the frame of `wetted` (appendages/hydrofoil.h), added to the
  // body (lifting/foil_on_body.h); their forces are in every force of this problem. With foils
  // the edge line term of the force (line()) also runs along each foil's trailing edge, where
  // the potential jumps from the lower to the upper side: L_3 = -int Delta dy,
  // L_5 = int (x - x_r) Delta dy, Delta = mu_upper - mu_lower of the last row (the transom's
  // terms below with its hull-side potential phi = -Delta); the foil's last rows stay in the
  // surface integrals (zero pressure jump, not zero pressure).
  static absl::StatusOr<std::shared_ptr<const TransomHydrodynamics>> Create(
      const mesh::PanelMesh& wetted, const bem::InfluenceTableOptions& options,
      bool transom_flow = true, const std::vector<lifting::RectangularFoil>& foils = {});

  TransomHydrodynamics(const TransomHydrodynamics&) = delete;
  TransomHydrodynamics& operator=(const TransomHydrodynamics&) = delete;

  const bem::InfluenceTableOptions& options() const { return options_; }
  const lifting::TransomLiftingSurface& lifting_body() const { return body_; }
  // A fresh stepper at rest (a copy of the prototype).
  lifting::UnsteadyLiftingStepper Stepper() const { return *stepper_; }
  // The prototype itself, for its const solves (SolveSteady, SolveHarmonic).
  const lifting::UnsteadyLiftingStepper& stepper() const { return *stepper_; }
  // The modes the transom flow gives: surge, heave, pitch (the symmetric class of a half mesh;
  // on a full mesh too, since the edge's line term is derived for heave and pitch only).
  const std::vector<int>& modes() const { return modes_; }
  // Per body panel: generalised normals (n, (c - r) x n), N x 6; the force weights hf n_k dS,
  // zero on the last rows, N x 6; the line weights, N x 6 (columns 2 and 4), 1/m.. x m.
  const Eigen::MatrixXd& normals() const { return normals_; }
  const Eigen::MatrixXd& weights() const { return weights_; }
  const Eigen::MatrixXd& line() const { return line_; }
  bool has_transom() const { return body_.transom_strips > 0; }
  bool has_foils() const { return !body_.foils.empty(); }
  double build_seconds() const { return build_seconds_; }

  // The diffraction of the incident wave of wave frequency omega (rad/s, > 0) and heading
  // (deg) on the restrained hull, per metre of amplitude, as bem::ComputeWaveExcitation's
  // `diffraction` (complex amplitude of exp(i w_e t), phase of the crest at the origin), for
  // modes() (others zero): body condition -d phi_W/dn (symmetric part on a half mesh), the
  // incident pressure in the transom condition (total pressure zero at the last rows), force as
  // above; plus the Froude-Krylov corrections of a dry transom: + int_last p_W n_k dS (the last
  // rows carry no total pressure) and + int_face p_W n_k dS over the transom face of `wetted`
  // (dry, but in the mean hull's Froude-Krylov). These corrections are linear, on the mean
  // hull, also when a run integrates the Froude-Krylov pressure on the actual hull.
  // InvalidArgument for omega <= 0 or non-finite values; FailedPrecondition for a singular
  // system. Const and thread-safe (no mutable state).
  absl::StatusOr<bem::Vector6cd> Diffraction(double omega_rad_s, double heading_deg) const;

  // The force on the hull (N, N m about the reference point; modes() only, others zero) of
  // foil `foil` (Create's order) deflecting harmonically, per radian of deflection amplitude
  // (nose up, about `pivot_m`: its quarter chord for a hydrofoil), as the complex amplitude of
  // exp(i w_e t): the body condition of lifting/foil_deflection.h on the foil's panels, no
  // closing extra, the force of the disturbance potential as in Diffraction (no incident
  // part). w_e >= 0 (0: the steady force per radian). InvalidArgument for a foil index out of
  // range or a non-finite or negative w_e. Const and thread-safe.
  absl::StatusOr<bem::Vector6cd> DeflectionForce(int foil, const Eigen::Vector3d& pivot_m, double omega_e_rad_s) const;

 private:
  TransomHydrodynamics() = default;
  // The Ogilvie-Tuck force of a disturbance potential (amplitudes per body panel) at w_e.
  bem::Vector6cd ForceOfPotential(const Eigen::VectorXcd& phi, double omega_e_rad_s) const;
  bem::InfluenceTableOptions options_;
  lifting::TransomLiftingSurface body_;
  bem::MemoryTables sources_, doublets_;
  bem::MemoryTableView source_view_, doublet_view_;
  std::optional<lifting::UnsteadyLiftingStepper> stepper_;
  std::vector<int> modes_;
  Eigen::MatrixXd normals_, weights_, line_;
  Eigen::VectorXi last_row_;  // per body panel: 1 on a last row
  // The transom face of the wetted mesh: centroid, normal, area per panel.
  std::vector<mesh::PanelGeometry> face_;
  double build_seconds_ = 0.0;
};

}  // namespace seaway::motion
