#pragma once
// A hydrofoil appendage (issue 8: a T-foil, a pair of fins, a foil under the transom): a
// rectangular wing of NACA 00xx section, panelled as a source-doublet lifting surface with its
// own shed wake (lifting/rectangular_foil.h) and added to the hull's source-doublet problem
// (lifting/foil_on_body.h). Its lift and its unsteady (radiation and diffraction) forces then
// come from the same solve as the hull's: the calm-water steady flow (transom_steady_flow.h)
// and the radiation and diffraction of surge, heave and pitch (transom_radiation.h,
// transom_hydrodynamics.h). Verified against the isolated wing's steady lift and the
// quasi-steady damping it adds (tests/verification/hydrofoil_on_hull_test.cc) and, for the
// solver, against Theodorsen's function (theodorsen_heaving_wing_test.cc).
//
// Frame: the hull's body frame (x forward, y to port, z up, origin on the calm waterplane at
// rest). The quarter-chord line is horizontal and spanwise, at (x_m, y, z_m); the foil is
// pitched nose UP by setting_deg about it (its angle of attack at zero trim). y_m = 0: one
// foil across the centreline, span span_m; y_m > 0: a symmetric pair of fins centred at
// y = +-y_m, each of span span_m (they must not reach y = 0).
// Deflection: fixed (setting_deg) in calm water and runs; a harmonic deflection about the
// quarter chord gives the force on the hull per radian (lifting/foil_deflection.h,
// TransomHydrodynamics::DeflectionForce); runs do not drive a deflection.
// The foil's viscous drag and its strut are not modelled.

#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "core/lifting/rectangular_foil.h"
#include "core/mesh/attitude.h"
#include "core/mesh/panel_mesh.h"

namespace seaway::appendages {

struct HydrofoilGeometry {
  double span_m = 0.0;            // (0, 100]
  double chord_m = 0.0;           // (0, 20], span / chord in [0.5, 30]
  double thickness_ratio = 0.12;  // t / c of the NACA 00xx section, [0.02, 0.3]
  double x_m = 0.0;               // quarter chord, finite
  double y_m = 0.0;               // 0 or > span_m / 2 (a fin pair)
  double z_m = 0.0;               // quarter chord, below the waterplane: <= -(0.5 chord)
  double setting_deg = 0.0;       // nose up, [-15, 15]
  int chordwise_panels = 8;       // per side, [4, 40]
  int spanwise_panels = 6;        // per half span (centreline foil) or per half fin, [2, 40]
};

// Panels of the foil on the full hull (both halves, both fins), the count the tables pay for.
int HydrofoilPanelCount(const HydrofoilGeometry& foil);
// At most this many foil panels on a hull (all foils, full hull): the dense tables grow as the
// square of the body's panels.
inline constexpr int kMaxHydrofoilPanels = 4000;

struct Hydrofoil {
  std::string name;  // [A-Za-z0-9_]{1,32} (checked with the other appendages)
  HydrofoilGeometry geometry;
};

// InvalidArgument naming `owner`.field and the allowed range (bounds above).
absl::Status ValidateHydrofoil(const char* owner, const HydrofoilGeometry& foil);

// The panelled foil(s) at `attitude` (p_earth = BodyToEarth(attitude, p_body): the frame of a
// wetted mesh clipped at that attitude), for a body mesh that is a y-symmetric half
// (`symmetric_half`) or full: a centreline foil gives one wing (its half on a half body); a fin
// pair gives its port fin on a half body and both fins on a full body. Errors (InvalidArgument,
// naming the foil): invalid geometry (as ValidateHydrofoil); a heel with symmetric_half; a
// vertex above z = 0 at the attitude; the mesher's.
absl::StatusOr<std::vector<lifting::RectangularFoil>> PlaceHydrofoil(const Hydrofoil& foil,
                                                                    const mesh::Attitude& attitude,
                                                                    bool symmetric_half);

// Every foil of `foils` placed as PlaceHydrofoil does, in order: wings[k] belongs to
// foils[owner[k]] (one wing per foil, two for a fin pair on a full body).
struct PlacedHydrofoils {
  std::vector<lifting::RectangularFoil> wings;
  std::vector<int> owner;
};
absl::StatusOr<PlacedHydrofoils> PlaceHydrofoils(const std::vector<Hydrofoil>& foils,
                                                const mesh::Attitude& attitude, bool symmetric_half);

// InvalidArgument naming the foil and the point when a vertex of the foil, placed at attitude
// zero (PlaceHydrofoil), lies inside the hull: a vertical ray from it downward crosses
// hull_surface (the whole hull in the body frame, a y-symmetric half mirrored first; open at the
// deck allowed, closed below the waterline) an odd number of times. A foil that cuts the hull
// would otherwise give a silently wrong solution (panels inside the body). Not checked: the
// gap between a foil outside the hull and the hull.
absl::Status CheckHydrofoilClearsHull(const Hydrofoil& foil, const mesh::PanelMesh& hull_surface);

}  // namespace seaway::appendages
