#pragma once
// A panelled foil added to a lifting body (issue 8: foils, fins and the like on a hull): its
// closed surface joins the body's panels and its trailing-edge strips join the body's strips,
// so one source-doublet problem (unsteady_lifting.h) carries hull, transom wake and foil wakes,
// and the foil's influence enters the same memory tables, responses and steady flow.
//
// The foil is a RectangularFoil already placed in the body's frame (appendages/hydrofoil.h).
// Its strips keep their own closing condition, zero pressure JUMP at the trailing edge
// (trailing_edge_condition.h; no hydrostatic or incident-wave term: both are continuous across
// the wake), while the transom's strips keep atmospheric pressure (TransomLiftingSurface).
// Its panels are not part of the wetted hull (wetted_panel -1): hydrostatics and the nonlinear
// Froude-Krylov pressure of a run stay on the hull; the foil's buoyancy and Froude-Krylov force
// (of the order of rho times its volume times the wave's acceleration) are left out.
//
// Symmetry: on a y-symmetric half body the foil must lie in y >= 0: a centreline foil as its
// half (half_span, flagged about_y0, its root on y = 0), or one fin of a symmetric pair (the
// mirror fin is implied). On a full body the foil must carry no symmetry flag.
// Not checked here: that the foil does not cut the hull (appendages/hydrofoil.h
// CheckHydrofoilClearsHull, at the hull's registration).

#include "absl/status/status.h"
#include "core/lifting/rectangular_foil.h"
#include "core/lifting/transom_lifting_surface.h"

namespace seaway::lifting {

// Appends `foil` to `body` (vertices, panels tagged kHull, stencils and strips, indices shifted;
// body->foils gets its range). InvalidArgument, body unchanged, when the symmetries disagree as
// above, a foil vertex lies at y < 0 on a half body, or a vertex is above z = 0 (the image of
// the Rankine part needs z <= 0).
absl::Status AppendFoil(const RectangularFoil& foil, TransomLiftingSurface* body);

}  // namespace seaway::lifting
