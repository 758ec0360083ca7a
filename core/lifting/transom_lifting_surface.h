#pragma once
// A wetted hull with a dry transom as a lifting body (issue 6; docs/transom.md): the input of
// the time-domain source-doublet solver (unsteady_lifting.h).
//
// Model. The transom face (panels tagged PanelTag::kTransom) runs dry and is removed: the
// hull surface is open there. The flow leaves the transom edge (PanelMesh::transom_edge(), the
// face's boundary with the shell) along a wake sheet swept aft from each edge segment (the
// segment translated in -x: flat in the body-linear sense, its normal taken with z >= 0). With
// Morino's internal potential zero, the region inside the hull and behind the transom above the
// sheet (the hollow) carries zero perturbation potential, so the hull doublet sheet continues
// into the wake sheet: the wake strength at the edge equals the last-row panel's mu, with the
// sign that makes the two sheets' normals agree (weight = sign(n_panel . n_wake), i.e. -1 for a
// bottom panel under a wake of normal +z). The closing condition at each last-row panel is
// atmospheric pressure, p = 0 (the paper's Eq. 9; trailing_edge_condition.h with the
// hydrostatic -g z / U and the incident wave added by the caller).
//
// Strips: one per transom-edge segment whose shell panel is found and has a panel ahead (the
// neighbour across the side opposite the edge); segments lying on the waterline, and slivers
// shorter than a quarter of the longest segment (left by the clip where the edge meets the
// waterline), are skipped.
// Not handled: a segment whose shell panel is a triangle (no opposite side; refused), several
// transoms, wake sheets leaving vertical chines above the edge.

#include <Eigen/Core>
#include <vector>

#include "absl/status/statusor.h"
#include "core/lifting/lifting_surface.h"
#include "core/mesh/panel_mesh.h"

namespace seaway::lifting {

// Where an appended foil (foil_on_body.h) sits in the surface: its panels and strips.
struct FoilRange {
  int first_panel = 0, panels = 0;
  int first_strip = 0, strips = 0;
};

struct TransomLiftingSurface {
  LiftingSurface surface;             // the hull without its transom face, and the strips
  // Per surface panel: its index in the wetted mesh; -1 for the panels of appended foils.
  std::vector<int> wetted_panel;
  // The strips 0 .. transom_strips - 1 are the transom's (atmospheric pressure at the last
  // row); the ones after are the trailing edges of appended foils (zero pressure JUMP there).
  int transom_strips = 0;
  std::vector<double> last_row_z_m;   // per transom strip: z of the last-row panel's centroid
  std::vector<double> last_row_weight;  // per transom strip: the station weight (+1 or -1)
  std::vector<FoilRange> foils;       // appended foils, in order
  bool IsTransomStrip(int strip) const { return strip < transom_strips; }

  // The closing rows' hydrostatic term for atmospheric pressure at the last row: with the
  // station weight w, p / (rho U) = w row - g z / U, so extra_k = -w g z_k / U (m/s; U > 0).
  // One value per strip; zero on foil strips (the hydrostatic pressure has no jump).
  Eigen::VectorXd HydrostaticClosingTerm(double speed_m_s, double gravity_m_s2) const;
};

// Errors: FailedPrecondition when the mesh has no transom (no tagged panels or no edge) or a
// segment's shell panel is a triangle or has no panel ahead (the message names the 1-based
// segment and panel); InvalidArgument for about_x0 symmetry.
absl::StatusOr<TransomLiftingSurface> MakeTransomLiftingSurface(const mesh::PanelMesh& wetted);

// The whole wetted hull as a body without strips (no wake; wetted_panel the identity).
TransomLiftingSurface WholeBodyWithoutStrips(const mesh::PanelMesh& wetted);

// The body of a forward-speed Morino solution: MakeTransomLiftingSurface when the mesh has a
// transom (tagged panels and an edge), otherwise WholeBodyWithoutStrips (the non-lifting
// problem). Errors: MakeTransomLiftingSurface's.
absl::StatusOr<TransomLiftingSurface> MakeTransomOrWholeBody(const mesh::PanelMesh& wetted);

}  // namespace seaway::lifting
