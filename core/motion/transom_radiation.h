#pragma once
// Radiation impulse responses of a hull with a DRY transom (issue 6): the velocity problems of
// bem/radiation_impulse.h solved with the source-doublet (Morino) time stepper of
// core/lifting/unsteady_lifting.h on the hull without its transom face, a wake shed at the
// transom edge and zero dynamic pressure at the last panel row (transom_lifting_surface.h), so
// that the transom flow and its lift enter the added mass, the damping and the runs.
//
// Velocity problem of mode j, marched as a velocity STEP (the body condition d phi/dn = n_j from
// t = 0+, the extra closing term 0): phi^n = mu^n, n = 1 .. steps + 1. Its split
//   phi(t) = phi_inf H(t) + psi(t),   psi(0) = 0,
// gives the impulse problem (x_j' = delta) as phi_inf delta(t) + chi(t), chi = psi'. phi_inf is
// the quadratic extrapolation of mu^1, mu^2, mu^3 to t = 0 (exact when psi^n is quadratic in n;
// the non-lifting march has psi^1 = 0, its first step seeing no memory yet, and psi^n close to
// c n (n - 1)); chi^n by central differences (mu^0 := phi_inf), chi^0 the same quadratic's slope
// at 0 (not zero: the run adds the trapezoid's lag-0 share (dt/2) f(0) to A_inf). Forces: the Ogilvie-Tuck form of the source route
// (radiation_impulse.h), F_k = rho int (dphi/dt n_k - m_k phi) dS, on the open hull, plus the
// line integral that Tuck's theorem leaves at the transom edge C_T (Stokes on the open surface,
// the n_1 terms and the waterline integral dropped as in the source route):
//   U int n_3 dphi/dx dS = U oint_CT phi dy,   U int n_5 dphi/dx dS = U int n_3 phi dS - U oint_CT (x - x_r) phi dy
// (dy along the edge towards +y, i.e. positive orientation for normals into the fluid), phi on
// the edge from its last-row panels. The last-row panels themselves are left out of the
// surface integrals (their pressure is zero by the closing condition). So
//   A_inf,kj = -rho int phi_inf n_k dS,   f_kj = -rho int chi n_k dS       (as the source route)
//   B_line,kj = rho U L_k(phi_inf),       K_line,kj = rho U L_k(chi)       (heave and pitch rows)
// with L_3(phi) = oint phi dy, L_5(phi) = -oint (x - x_r) phi dy. These are the 3D counterparts of
// the transom terms of strip theory (Salvesen, Tuck & Faltinsen 1970: B_33 += U a_33^A, ...).
// Verified (tests/verification/transom_radiation_test.cc): on a hull without transom the march
// reproduces the source route's A and B.
// Why not the direct form (-rho U int n_k dphi/dx dS with the surface gradient of mu): measured
// on the classic Wigley at Fn 0.4 it differs from the source route's direct form by a factor
// up to 10 in B_55 at omega_e = 0.5 rad/s (first-order gradient at the waterline and the ends),
// while the potentials agree within a few per cent.
// Which pairs: surge, heave, pitch (TransomHydrodynamics::modes(); the symmetric class of a half
// mesh); the pairs with sway, roll or yaw are taken from the source route (`source_route`, no
// transom flow).
// The m-terms of the body condition act through the effective velocities as in the source route
// (RadiationCoefficientsFromImpulse, seakeeping_run.h).
//
// Not included: the hydrostatic term of the transom condition for the moving edge (-g dz/U with
// dz the edge's displacement: a displacement-proportional input, not a velocity one); the
// panel-level responses (sigma_inf, panel_chi, panel_b stay empty: the direct disturbance
// route of a run cannot use this response). The diffraction with the transom flow is
// TransomHydrodynamics::Diffraction (transom_hydrodynamics.h).
//
// Units: SI; modes about the tables' reference point; frame of the wetted mesh.

#include <memory>
#include <optional>
#include <vector>

#include "absl/status/statusor.h"
#include "core/bem/influence_tables.h"
#include "core/bem/radiation_impulse.h"
#include "core/lifting/rectangular_foil.h"
#include "core/mesh/panel_mesh.h"
#include "core/motion/transom_hydrodynamics.h"

namespace seaway::motion {

// flow: the set-up problem (transom_hydrodynamics.h) with the tables' U, dt, K;
// source_route: the tables' bem::ComputeRadiationImpulseResponse with the record length
// `steps` (0 = K). Errors: InvalidArgument for a source_route of another record or steps out
// of range; the stepper's.
absl::StatusOr<bem::RadiationImpulseResponse> ComputeTransomRadiationImpulse(
    const TransomHydrodynamics& flow, const bem::RadiationImpulseResponse& source_route, int steps = 0);

// What the service and the runs use: the problem and its radiation.
struct TransomModel {
  std::shared_ptr<const TransomHydrodynamics> flow;  // for the diffraction
  bem::RadiationImpulseResponse radiation;
};

// With U > 0 and a transom on the tables' wetted hull, or foils: the model above on the clip of
// `hull_surface` (the whole hull in the tables' frame) at attitude zero with the waterline snap
// `waterline_snap` (calm_water.h transom_waterline_snap, [0.001, 0.4]), with `foils` (placed in
// the same frame, appendages/hydrofoil.h) added to its body; otherwise nullopt (the source
// route stands). transom_flow = false: a transom sheds no wake (the whole wetted hull, the
// model then built for the foils only). Errors: as above and the clip's; Cancelled when
// `cancel` is set during the flow's table builds.
absl::StatusOr<std::optional<TransomModel>> TransomModelIfAny(
    const bem::InfluenceTables& tables, const mesh::PanelMesh& hull_surface,
    const bem::RadiationImpulseResponse& source_route, double waterline_snap, int steps = 0,
    const bem::CancelFlag* cancel = nullptr, const std::vector<lifting::RectangularFoil>& foils = {},
    bool transom_flow = true);

}  // namespace seaway::motion
