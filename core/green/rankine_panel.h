#pragma once
// Integrals of the Rankine kernel 1/|p - q| over one flat constant-strength panel: near it the
// exact edge sums (Hess & Smith 1964; Newman 1986, J. Eng. Math. 20, "Distributions of sources
// and normal dipoles over a quadrilateral panel"), written edge by edge so that no internal
// diagonal of a quad ever appears; far from it a Gauss rule (rankine_far_field.h). The image
// panel for the -1/r' of a free-surface Green function: rankine_image_panel.h.
//
// Units: lengths in metres, any consistent frame (the mesh frame in practice). The panel has 3
// or 4 corners, counter-clockwise seen from the side its unit normal n points to (the fluid,
// see core/mesh/panel_mesh.h), so n = normalize((c2 - c0) x (c3 - c1)) for a quad and
// normalize((c1 - c0) x (c2 - c0)) for a triangle. A slightly warped quad is replaced by the
// projection of its corners onto the plane through the mean of its corners with normal n.
//
// Quantities for a field point p (metres), with r = |p - q|, q on the panel, z = n . (p - c):
//   source           S   = int 1/r dS_q                           [m]      S > 0
//   source_gradient  dS  = grad_p S = -int (p - q)/r^3 dS_q        [1]      3-vector
//   dipole           D   = int d/dn_q (1/r) dS_q = int n.(p - q)/r^3 dS_q   [1]
//                    D is the solid angle the panel subtends at p, POSITIVE on the side n
//                    points to and negative behind; a closed surface with normals out of the
//                    body gives sum D = -4 pi inside, 0 outside.
//   dipole_gradient  dD  = grad_p D                                [1/m]    3-vector
//                    (the velocity of a unit vortex ring along the edges: dD = -sum over
//                    edges of int dl x (p - q)/r^3.)
// The induced potentials of unit densities follow by the caller's factor (e.g. -1/(4 pi)).
//
// Limits when p lies in the panel's plane (|z| <= 1e-13 x panel diameter is treated as z = 0):
//   - strictly inside the panel: D = +2 pi, the limit from the side n points to (from behind
//     it would be -2 pi); S, dS and dD are continuous there and returned exactly;
//   - outside the panel: D = 0;
//   - on an edge (not a corner): D = +pi, on a corner: D = the interior angle at that corner
//     (the limits approaching along +n). S is finite and exact. dS has a log-singular in-plane
//     part and dD a 1/distance singularity there: the returned values omit the singular
//     edge's term (a finite part, never NaN or inf), and are not meaningful physically.
// Off the plane the edge sums are exact up to round-off, but far away they cancel and lose
// about log10(distance / panel size) digits (2e-10 relative at 1e4 diameters). So
// IntegrateRankinePanel uses them only within kRankineFarFieldRatio = 2 diameters of the centre
// (the mean of the corners) and a Gauss rule beyond (rankine_far_field.h, with the measured
// errors of both paths); both integrate the same projected polygon.
// Accuracy of IntegrateRankinePanel at every point off the panel: relative error below 1e-10,
// measured worst 3.8e-11 (each quantity relative to max(|value|, A / rho^k), rho = max(distance
// to the centre, diameter), k = 1, 2, 2, 3 for S, dS, D, dD), against adaptive quadrature in
// tests/verification/rankine_panel_verification_test.cc; the switch is continuous to 3e-11.
//
// Closed surfaces. For a closed surface of flat panels with normals out of the body (into the
// fluid), sum_j D_j(p) = -4 pi for p inside the body and 0 outside (Gauss). For p at a point
// strictly inside panel i, the panel's own D_i = +2 pi (the limit from the fluid side) and the
// total is the outside value 0; the principal value (the surface integral itself, taken over
// the surface with p on it, the panel's own flat part contributing 0) is sum_{j != i} D_j =
// -2 pi. A caller wanting the limit from inside the body uses D_i = -2 pi (total -4 pi).
//
// Allocation-free, thread-safe, no state.

#include <Eigen/Core>
#include <array>

#include "core/green/rankine_panel_frame.h"
#include "core/mesh/panel_mesh.h"

namespace seaway::green {

struct RankinePanelIntegrals {
  double source = 0.0;                                        // S, metres
  Eigen::Vector3d source_gradient = Eigen::Vector3d::Zero();  // grad_p S, dimensionless
  double dipole = 0.0;                                        // D, dimensionless (steradian)
  Eigen::Vector3d dipole_gradient = Eigen::Vector3d::Zero();  // grad_p D, 1/m
};

// corners: the first corner_count (3 or 4; anything but 3 means 4) entries are used, metres,
// ordered as above.
// field_point: metres, same frame. A panel of zero area returns all zeros. About 230 ns per
// call near a quad (185 ns near a triangle), 105 to 135 ns in the far field (one core, -O3
// -march=native with AVX-512; bench/rankine_panel_bench.cc).
RankinePanelIntegrals IntegrateRankinePanel(const std::array<Eigen::Vector3d, 4>& corners,
                                            int corner_count, const Eigen::Vector3d& field_point);

// The same for a panel prepared once by MakeRankinePanelFrame (which must have returned true),
// for many field points: 200 ns near a quad, 65 ns in the far field (4 x 4 Gauss).
RankinePanelIntegrals IntegrateRankinePanel(const RankinePanelFrame& frame,
                                            const Eigen::Vector3d& field_point);

// The exact edge sums at any distance (no far-field switch): the plane limits above hold, and
// far away the cancellation described above applies. For tests and benchmarks.
RankinePanelIntegrals IntegrateRankinePanelExact(const std::array<Eigen::Vector3d, 4>& corners,
                                                 int corner_count,
                                                 const Eigen::Vector3d& field_point);

// Panel `panel` of `mesh` (its stored corners; symmetry images are not included).
RankinePanelIntegrals IntegrateRankinePanel(const mesh::PanelMesh& mesh, int panel,
                                            const Eigen::Vector3d& field_point);

}  // namespace seaway::green
