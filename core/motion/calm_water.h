#pragma once
// Calm-water running attitude (dynamic sinkage and trim) at forward speed U: the paper's
// iteration (formulation section 6): at the current attitude, clip the hull, build its influence
// tables, compute the steady disturbance of the uniform stream and its pressure force, and move
// the hull to where that force, the hydrostatic force and the weight balance in heave and pitch;
// repeat with the new wetted mesh until the change is below a tolerance. The Newton step uses the
// hydrostatic stiffness only, so it is relaxed by the signs of successive steps: the factor
// halves (down to 1/64) when the step reverses while still more than 0.3 of the last or more
// than doubles, and doubles back (up to 1) when the step has kept its direction over three
// iterations; each step is capped (1.1 deg of trim and 1% of the hull's length of heave).
//
// With CalmWaterOptions::transom_model and a transom (or source_doublet_for_every_hull), see
// those options. Otherwise:
// the steady disturbance is the large-time step response of the surge velocity problem (body
// condition d phi/dn = U n_1 from t = 0, bem/radiation_impulse.h): the linear pressure
//   p_i = -rho (d/dt - U d/dx) phi_i = -rho U [ -U (V sigma_inf)_i + int_0^T taper b_i dt ]
// per panel (V the Rankine x-velocity, b the memory part's pressure rate of the surge impulse
// response, regular part only; the record's P s term decays), plus, with
// CalmWaterOptions::quadratic_pressure (on), the quadratic Bernoulli term -(1/2) rho
// |grad phi|^2, grad phi from the surface gradient of the step response's potential and the
// body condition (lifting::QuadraticBernoulliPressure; docs/theory.md 9.2.2).
// The record's taper (bem::kDefaultTaperFraction over K dt) averages the oscillating 1/t tail of
// the forward-speed memory.
//
// Frames: the hull surface in the body frame (ship axes, origin on the calm waterplane at rest,
// x forward, z up); attitudes as mesh/attitude.h (heave of the origin up, trim positive bow
// down); forces and moments about the body origin's current position, earth-aligned axes.
// Reported as the issue asks: trim in degrees positive BOW DOWN, rise of the centre of gravity
// (m, positive up) relative to the equilibrium at rest (U = 0, same mass properties).

#include <functional>
#include <vector>

#include <Eigen/Core>

#include "absl/status/statusor.h"
#include "core/appendages/appendage_set.h"
#include "core/bem/cancel_flag.h"
#include "core/mesh/attitude.h"
#include "core/mesh/hydrostatics.h"
#include "core/mesh/panel_mesh.h"

namespace seaway::motion {

struct CalmWaterOptions {
  double time_step_s = 0.05;        // of the tables, (0, 100] s
  int memory_steps = 100;           // K, [1, 100000]
  double gravity_m_s2 = 9.81;
  double density_kg_m3 = 1025.0;
  int max_iterations = 20;          // [1, 100]
  double heave_tolerance_m = 0.0;   // 0 = 1e-4 of the hull's length
  double trim_tolerance_rad = 1e-4;
  int threads = 0;                  // table build threads, 0 = all
  // When set (bem/cancel_flag.h), the table builds of the steady flow stop within a row and
  // the solve returns Cancelled.
  const bem::CancelFlag* cancel = nullptr;
  // Trim flaps and interceptors at the transom (appendages/appendage_set.h, body frame of
  // `surface`): their semi-empirical lift, drag and moment at each attitude join the imbalance.
  // Its panelled hydrofoils (appendages.foils, appendages/hydrofoil.h) are solved with the hull
  // in its source-doublet steady flow (transom_steady_flow.h), which they therefore select for
  // every hull (with or without a transom).
  appendages::AppendageSet appendages;
  // The transom model (issue 6): when the wetted hull at an attitude carries a transom (tagged
  // face and edge), its steady disturbance comes from the source-doublet solver with the dry
  // transom and the shed wake (lifting/unsteady_lifting.h, steady state in one solve, lag sums
  // tapered as the source route's record) instead of the source route. Off: unchanged.
  bool transom_model = false;
  // With the transom model, the flow's mesh is clipped with this waterline snap
  // (mesh::ClipOptions::waterline_snap_fraction; the hydrostatics keep the exact clip): the
  // source-doublet solution is ruined by the slivers an exact clip leaves at the waterline
  // (measured on the PHF at 50 kn: a 2 mm deep sliver carried -1.6 MPa and the heave force
  // jumped by 900 kN between clips 1 cm apart; with 0.3 it changed smoothly, -442 to -458 kN).
  // In [1e-6, 0.4].
  double transom_waterline_snap = 0.3;
  // The source-doublet steady flow's waterline line term (TransomSteadyOptions::waterline_term).
  bool transom_waterline_term = true;
  // The steady dynamic pressure of both routes from the full Bernoulli equation, rho U dphi/dx
  // - (rho / 2) |grad phi|^2 (TransomSteadyOptions::quadratic_pressure); off: the linear part.
  bool quadratic_pressure = true;
  // Studies and tests: hulls WITHOUT a transom also take the source-doublet steady flow (the
  // whole wetted hull, no wake, on the hydrodynamic mesh) instead of the source route, so the
  // two can be compared (tests/verification/wigley_calm_water_test.cc).
  bool source_doublet_for_every_hull = false;
  absl::Status Validate() const;
};

struct CalmWaterIteration {
  mesh::Attitude attitude;                                       // where the tables were built
  Eigen::Vector2d steady_force = Eigen::Vector2d::Zero();        // heave N, pitch N m (dynamic)
  Eigen::Vector2d appendage_force = Eigen::Vector2d::Zero();     // heave N, pitch N m
  // Per hydrofoil (options.appendages.foils order): its lift N and pitch moment N m, part of steady_force.
  std::vector<Eigen::Vector2d> foil_force;
  Eigen::Vector2d imbalance = Eigen::Vector2d::Zero();           // total heave N, pitch N m
};

struct CalmWaterResult {
  double speed_m_s = 0.0;
  mesh::Attitude rest;       // hydrostatic equilibrium at U = 0
  mesh::Attitude running;    // at U
  double trim_deg = 0.0;     // running trim minus trim at rest, degrees, positive bow down
  double rise_of_cog_m = 0.0;  // z of G running minus at rest, m, positive up
  bool converged = false;
  // Converged because the attitude stopped moving, not because the Newton step fell below the
  // tolerances: with the relaxation at 1/8 or less, three applied steps in a row within the
  // tolerances, and per component the last three full steps either within the tolerance or
  // not all of one sign (noise, not a slow drift; the steady force's discretisation noise keeps
  // the full step above the tolerances, e.g. the transom model on the PHF at 35 kn).
  // residual_step then says how far the remaining imbalance would move the attitude.
  bool settled_within_noise = false;
  // The last full Newton step (heave m, trim rad): the remaining imbalance over the
  // hydrostatic stiffness (below the tolerances unless settled_within_noise).
  Eigen::Vector2d residual_step = Eigen::Vector2d::Zero();
  std::vector<CalmWaterIteration> iterations;
  // The appendages' loads at the running attitude (options.appendages order; empty without).
  std::vector<appendages::AppendageLoad> appendage_loads;
  // The hydrofoils' loads (options.appendages.foils order; empty without): lift N (up) and pitch moment
  // N m (bow down, about the body origin) from the last evaluation of the running iteration,
  // whose attitude is the running one to within the tolerances.
  std::vector<Eigen::Vector2d> foil_loads;
  double seconds = 0.0;
};

// The steady dynamic heave force (N, up) and pitch moment (N m, positive bow down, about the
// body origin at (0, 0, heave)) on `wetted` (the wetted hull at `attitude`, earth-aligned) at
// speed u (m/s, >= 0; 0 gives zero): the source route's pressure above or, with
// options.transom_model and a transom on `wetted` (or options.source_doublet_for_every_hull),
// the source-doublet solver's (transom_steady_flow.h), with options.appendages.foils placed at
// `attitude` (their loads, per foil, in *foil_force when given). One evaluation of the
// iteration. InvalidArgument for bad options or u outside [0, 100] m/s; errors of the table
// builds and of the foils' placement.
absl::StatusOr<Eigen::Vector2d> CalmWaterSteadyForce(const mesh::PanelMesh& wetted,
                                                     const mesh::Attitude& attitude, double u,
                                                     const CalmWaterOptions& options,
                                                     std::vector<Eigen::Vector2d>* foil_force = nullptr);

using CalmWaterProgress = std::function<void(int iteration, const CalmWaterIteration&)>;

// surface: the whole hull up to the deck (body frame; a y-symmetric half allowed). mass: the
// hull's mass and centre of gravity (radii of gyration unused). InvalidArgument for bad
// options or speed (finite, in [0, 100] m/s); the clip, table and radiation errors otherwise;
// FailedPrecondition when the iteration does not converge within max_iterations (the last
// attitude and its imbalance named), and as soon as the steady dynamic heave force exceeds 3
// times the weight (outside the linear steady flow's range; the force and attitude named).
absl::StatusOr<CalmWaterResult> SolveCalmWaterAttitude(const mesh::PanelMesh& surface,
                                                       const mesh::MassProperties& mass,
                                                       double speed_m_s,
                                                       const CalmWaterOptions& options,
                                                       const CalmWaterProgress& progress = nullptr);

}  // namespace seaway::motion
