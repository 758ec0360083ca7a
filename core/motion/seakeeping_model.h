#pragma once
// Everything a seakeeping run needs that does not depend on the sea: the influence tables of the
// hull at its speed (bem/influence_tables.h), the radiation impulse responses computed from
// them, the rigid-body mass matrix, the hydrostatic restoring of the mean hull, the full hull
// surface (above the waterline too) for the nonlinear hydrostatic and Froude-Krylov pressure,
// and the strips of the viscous cross-flow damping. Built once per (hull, speed, tables) and
// shared read-only by any number of runs.
//
// Frame and modes: those of the tables (seakeeping_run.h). The mass properties are the hull's
// (radii of gyration about G); rotations without a radius of gyration cannot be free.

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "absl/status/statusor.h"
#include "core/bem/hydrodynamic_coefficients.h"
#include "core/bem/influence_tables.h"
#include "core/bem/radiation_impulse.h"
#include "core/mesh/hydrostatics.h"
#include "core/mesh/panel_mesh.h"
#include "core/motion/cross_flow_drag.h"
#include "core/lifting/rectangular_foil.h"
#include "core/motion/transom_hydrodynamics.h"

namespace seaway::motion {

struct SeakeepingModelOptions {
  // Raised-cosine taper of the radiation record over its last fraction (bem::kDefaultTaperFraction,
  // the same as the frequency-domain coefficients, so a linear run reproduces their RAOs).
  double taper_fraction = bem::kDefaultTaperFraction;
  // Length of the radiation record in time steps (bem::RadiationImpulseOptions::steps; 0 = the
  // tables' K). Beyond K the march continues with the memory truncated at K lags; a longer,
  // untapered record makes the response route the direct route's discrete convolution.
  int radiation_record_steps = 0;
  int cross_flow_strips = 20;  // strips of the viscous cross-flow damping over the length, [1, 1000]
  // The transom model (issue 6): when the wetted hull carries a transom and U > 0, the
  // radiation and the diffraction of the symmetric modes come from the source-doublet problem
  // with the transom wake (transom_radiation.h, transom_hydrodynamics.h) on a hydrodynamic clip
  // of hull_surface (waterline snap transom_waterline_snap, as calm_water.h), the
  // antisymmetric ones from the tables. Keeps that problem's tables in memory (about 460 MB for
  // the 378-panel PHF at K 100).
  bool transom_model = false;
  double transom_waterline_snap = 0.3;
  // Panelled hydrofoils placed in the tables' frame (appendages/hydrofoil.h PlaceHydrofoil at
  // the tables' attitude; one wing per entry): the radiation and the diffraction of surge,
  // heave and pitch then come from the source-doublet problem of the hull with the foils (and
  // its transom wake when transom_model is on), as with transom_model.
  std::vector<lifting::RectangularFoil> foils;
  // When set (bem/cancel_flag.h), Create stops within the transom flow's table builds and
  // returns Cancelled (the source route's march, 1-2 s, is not interrupted).
  const bem::CancelFlag* cancel = nullptr;
};

class SeakeepingModel {
 public:
  // tables: of the wetted mean hull at speed U (kept by reference: must outlive the model).
  // hull_surface: the whole hull (y-symmetric half allowed), up to the deck or at least well
  // above the waterline, in the same frame. hydrostatics: of the wetted mesh with the hull's
  // mass properties (mesh/hydrostatics.h). InvalidArgument for a mismatch (frame, density,
  // gravity) or bad options; the radiation march's errors otherwise.
  static absl::StatusOr<std::shared_ptr<const SeakeepingModel>> Create(
      const bem::InfluenceTables& tables, const mesh::PanelMesh& hull_surface,
      const mesh::Hydrostatics& hydrostatics, const SeakeepingModelOptions& options = {});

  const bem::InfluenceTables& tables() const { return *tables_; }
  double speed_m_s() const { return tables_->options().speed_m_s; }
  double time_step_s() const { return tables_->options().time_step_s; }
  double gravity_m_s2() const { return tables_->options().gravity_m_s2; }
  double density_kg_m3() const { return tables_->options().water_density_kg_m3; }
  const mesh::Hydrostatics& hydrostatics() const { return hydrostatics_; }
  const mesh::PanelMesh& hull_surface() const { return hull_surface_; }
  // The surface of the actual-hull hydrostatic and Froude-Krylov pressure of the runs
  // (hull_pressure.h): hull_surface, without its transom face (panels tagged kTransom) when the
  // transom flow has a transom: that face runs dry at speed (the flow leaves the transom edge,
  // atmospheric pressure behind it), so neither the hydrostatic nor the wave pressure acts on
  // it (the radiation, diffraction and calm water of the transom flow treat it so too). Its
  // hydrostatic force at rest then stands in the run's static residual, balanced as a constant
  // (measured on `phf:panels=120` at 25 kn: the residual's surge part moved from -86 N to
  // -103 kN); in 1.5 m head waves (T 7 s) the pitch RMS changed by 0.1 %, the surge force RMS
  // rose from 96 to 128 kN (the face's varying immersion no longer balances the shell's).
  const mesh::PanelMesh& pressure_surface() const { return pressure_surface_; }
  const bem::RadiationImpulseResponse& radiation() const { return radiation_; }
  // f_kj(t_n) times the taper, (steps + 1) x 36 (column 6 k + j), as used by the runs.
  const Eigen::MatrixXd& tapered_response() const { return tapered_f_; }
  // The transom line kernel times the taper, (steps + 1) x 36; empty without the transom flow.
  const Eigen::MatrixXd& tapered_line_kernel() const { return tapered_line_; }
  // Whether the radiation and the diffraction carry the transom flow (transom_radiation.h).
  bool transom_flow() const { return transom_ != nullptr; }
  // The transom flow's problem, for the diffraction of the runs; null without it.
  const TransomHydrodynamics* transom_hydrodynamics() const { return transom_.get(); }
  const bem::Matrix6d& mass_matrix() const { return mass_; }        // about the mesh origin
  const bem::Matrix6d& restoring() const { return hydrostatics_.restoring; }
  // Strips of the viscous cross-flow damping with their section shape and C_D (cross_flow_drag.h).
  const std::vector<CrossFlowStrip>& strips() const { return strips_.strips; }
  const std::vector<std::string>& cross_flow_notes() const { return strips_.notes; }
  const SeakeepingModelOptions& options() const { return options_; }

 private:
  SeakeepingModel() = default;
  const bem::InfluenceTables* tables_ = nullptr;
  mesh::PanelMesh hull_surface_;
  mesh::PanelMesh pressure_surface_;
  mesh::Hydrostatics hydrostatics_;
  bem::RadiationImpulseResponse radiation_;
  std::shared_ptr<const TransomHydrodynamics> transom_;
  Eigen::MatrixXd tapered_f_;
  Eigen::MatrixXd tapered_line_;
  bem::Matrix6d mass_ = bem::Matrix6d::Zero();
  CrossFlowStrips strips_;
  SeakeepingModelOptions options_;
};

}  // namespace seaway::motion
