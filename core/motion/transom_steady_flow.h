#pragma once
// The steady disturbance of a hull with a DRY transom at forward speed (issue 6): the
// source-doublet solver of core/lifting/unsteady_lifting.h on the hull without its transom
// face, the wake shed at the transom edge and atmospheric pressure at the last panel row
// (core/lifting/transom_lifting_surface.h), in its steady state (one solve; the memory's lag
// sums tapered as the source route's record, bem::kDefaultTaperFraction) with the waterline line
// term (TransomSteadyOptions::waterline_term), and the dynamic pressure rho U dphi/dx -
// (rho / 2) |grad phi|^2 (TransomSteadyOptions::quadratic_pressure; the linear part alone when
// off) integrated over the hull (lifting_pressure.h).
// Used by the calm-water iteration (calm_water.h, CalmWaterOptions::transom_model).
//
// Frame: as calm_water.h: the wetted mesh at the attitude (earth-aligned axes), forces about
// the body origin's current position (0, 0, heave).

#include <vector>

#include <Eigen/Core>

#include "absl/status/statusor.h"
#include "core/bem/influence_tables.h"
#include "core/lifting/rectangular_foil.h"
#include "core/mesh/panel_mesh.h"

namespace seaway::motion {

struct TransomSteadyOptions {
  double time_step_s = 0.05;  // of the tables and the wake rows (U dt long), (0, 100] s
  int memory_steps = 100;     // K: lags and wake rows
  double gravity_m_s2 = 9.81;
  double density_kg_m3 = 1025.0;
  int threads = 0;
  const bem::CancelFlag* cancel = nullptr;  // set: the table builds stop, Cancelled
  // The Morino formulation's forward-speed waterline line term (lifting/morino_waterline_term.h)
  // in the steady solve. Without it the hull's steady pitch moment is biased bow down
  // (docs/theory.md 9.2: the classic Wigley at Fn 0.4, -0.25 N m against the source route's
  // -2.93 N m; with it -2.56 N m).
  bool waterline_term = true;
  // The steady dynamic pressure from the full Bernoulli equation, rho U dphi/dx - (rho / 2)
  // |grad phi|^2 (lifting::QuadraticBernoulliPressure), not its linear part alone. The quadratic
  // term is 13-15 % of the heave force of the classic Wigley at Fn 0.3-0.5 (docs/theory.md
  // 9.2.2). Off: the linear pressure (the body-linear radiation and diffraction keep it).
  bool quadratic_pressure = true;
  // false: a transom sheds no wake (the whole wetted hull; for a hull with foils and the
  // transom model off).
  bool transom_flow = true;
};

// The table options of a steady solve at speed u (m/s): U, dt, K, g, rho and threads of `o`
// (the rest default). Shared by the source route's steady force (calm_water.cc).
bem::InfluenceTableOptions SteadyTableOptions(double u, const TransomSteadyOptions& o);

struct TransomSteadyFlow {
  double heave_force_n = 0.0;    // dynamic, full hull, N (positive up)
  double pitch_moment_nm = 0.0;  // about (0, 0, heave), N m (positive bow down)
  Eigen::VectorXd pressure_pa;   // dynamic pressure per panel of the dry-transom body (Pa)
  Eigen::VectorXd wake_strength; // per strip, m^2/s
  // Per foil given: its lift (N, up) and pitch moment (N m, bow down, about (0, 0, heave)),
  // part of heave_force_n and pitch_moment_nm. Not the foil panels' pressure integral: the
  // steady Kutta-Joukowski load of lifting/thin_wing_lift.h from the foil's doublets and wake
  // (linear; measured on a 6 x 4 panel NACA 0012 wing the linear pressure integral carries 23 %
  // less lift than that, since the surface gradient is first order and one-sided at the
  // trailing edge; tests/verification/hydrofoil_on_hull_test.cc). The hull's panels keep their
  // pressure, which carries the foil's influence on the hull.
  std::vector<Eigen::Vector2d> foil_force;
  int body_panels = 0;
  int strips = 0;
  int waterline_segments = 0;  // of the line term (0 without it)
};

// Heave force (N, up) and pitch moment (N m, positive bow down, about (0, 0, heave_m)) of a
// pressure (Pa, one value per panel of `wetted`) acting as -p n dS, over the full hull (a
// y-symmetric half counted twice). Shared with the source route's steady force (calm_water.cc).
Eigen::Vector2d HeaveForceAndPitchMoment(const mesh::PanelMesh& wetted,
                                         const Eigen::VectorXd& pressure_pa, double heave_m);

// wetted: the wetted hull at the attitude, with its transom (tags and edge). speed_m_s > 0.
// A hull without a transom (no tagged face or no edge) is solved whole with no wake: the
// source-doublet counterpart of the source route's steady disturbance (strips = 0; used to
// check one against the other, tests/verification/morino_source_agreement_test.cc).
// foils: panelled foils placed at the attitude (appendages/hydrofoil.h), solved with the hull
// (lifting/foil_on_body.h): their lift and moment are in the totals and in foil_force.
// Errors: those of MakeTransomLiftingSurface (a malformed transom), of AppendFoil, of the table
// builds and of the solver.
absl::StatusOr<TransomSteadyFlow> SolveTransomSteadyFlow(const mesh::PanelMesh& wetted,
                                                         double heave_m, double speed_m_s,
                                                         const TransomSteadyOptions& options,
                                                         const std::vector<lifting::RectangularFoil>& foils = {});

}  // namespace seaway::motion
