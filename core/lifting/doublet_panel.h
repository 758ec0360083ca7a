#pragma once
// Induced potential and velocity of one flat constant-strength doublet panel (a normal dipole
// sheet), which is the same field as a vortex ring along the panel's edges, and of its image in
// the calm free surface z = 0. The lifting pieces of issue 6 (body doublets, shed wake) use it;
// the Rankine integrals themselves are those of core/green/rankine_panel.h (exact edge sums near
// the panel, Gauss far away) and core/green/rankine_image_panel.h, not copied here.
//
// Frame: the mesh frame (metres, x forward, y to port, z up, z = 0 the calm free surface;
// core/mesh/panel_mesh.h). The panel has 3 or 4 corners counter-clockwise seen from the side its
// unit normal n points to (for a body panel: the fluid).
//
// Convention (docs/formulation.md section 4, with the source convention of
// core/bem/rankine_influence.h, phi = -(1/4 pi) int sigma G dS):
//   phi(p) = (1/4 pi) int_P mu d/dn_q G(p, q) dS_q,   G = 1/r + c/r'
// so that with D = int n.(p - q)/r^3 dS_q (the solid angle, rankine_panel.h) a unit-strength
// panel (mu = 1 m^2/s) induces
//   potential  = (D + c D') / (4 pi)                [m^2/s per unit mu, i.e. dimensionless]
//   velocity   = (dD + c dD') / (4 pi)              [1/m per unit mu]
// D' and dD' being the image integrals of rankine_image_panel.h. Jump: phi on the side n points
// to minus phi behind = mu (D -> +2 pi in front, -2 pi behind, inside the panel). With mu > 0 the
// equivalent vortex ring carries circulation Gamma = mu clockwise seen from the side n points to,
// i.e. against the corner order: velocity = (mu / 4 pi) sum_edges int dl x (q - p) / |p - q|^3
// along the corner order (checked against an independent Biot-Savart sum in
// tests/unit/doublet_panel_test.cc).
//
// Image constant c (the same as core/bem/rankine_influence.h, FreeSurfaceImage):
//   kInfiniteFrequency  c = -1   phi = 0 on z = 0 (high-frequency / impulsive limit)
//   kRigidWall          c = +1   dphi/dz = 0 on z = 0 (zero-frequency / double-body limit)
//   kNone               c =  0   unbounded fluid
// The image of a doublet uses the derivative at the SOURCE point along the real panel's normal
// (rankine_image_panel.h), so the combination satisfies the stated condition on z = 0 exactly
// for panels below z = 0.
//
// Limits (from rankine_panel.h): a field point strictly inside the panel gets the limit from
// the side n points to (D = +2 pi, potential +1/2); a caller wanting the limit from behind
// subtracts 1 (potential -1/2). The velocity is continuous through the panel's interior; on an
// edge it is singular (a vortex filament) and the returned finite part is not physical.
// Allocation-free, thread-safe.

#include <Eigen/Core>
#include <array>

#include "core/bem/rankine_influence.h"
#include "core/mesh/panel_mesh.h"

namespace seaway::lifting {

// Field of a unit-strength doublet panel at one point.
struct DoubletPanelInfluence {
  double potential = 0.0;                              // per unit mu, dimensionless
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // grad_p of the potential, 1/m
};

// Field of a unit-strength source panel at one point, phi = -(1/4 pi) int (1/r + c/r') dS.
struct SourcePanelInfluence {
  double potential = 0.0;                              // per unit sigma, metres
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // dimensionless
};

// The image constant c of G = 1/r + c/r' (see the table above).
double ImageCoefficient(bem::FreeSurfaceImage image);

// Direct panel plus c times its image in z = 0. corners: the first corner_count (3 or 4)
// entries, metres. field_point: metres. A zero-area panel gives zeros.
DoubletPanelInfluence IntegrateDoubletPanel(const std::array<Eigen::Vector3d, 4>& corners,
                                            int corner_count, const Eigen::Vector3d& field_point,
                                            bem::FreeSurfaceImage image);
SourcePanelInfluence IntegrateSourcePanel(const std::array<Eigen::Vector3d, 4>& corners,
                                          int corner_count, const Eigen::Vector3d& field_point,
                                          bem::FreeSurfaceImage image);

// Both at once (one pair of Rankine integrals), for influence matrices.
struct SourceDoubletPanelInfluence {
  SourcePanelInfluence source;
  DoubletPanelInfluence doublet;
};
SourceDoubletPanelInfluence IntegrateSourceDoubletPanel(
    const std::array<Eigen::Vector3d, 4>& corners, int corner_count,
    const Eigen::Vector3d& field_point, bem::FreeSurfaceImage image);

// A panel's influence at its own collocation point (its centroid) taken from BEHIND (inside a
// body): the direct doublet potential is the limit -1/2 exactly, the rest (source potential,
// image parts) as IntegrateSourceDoubletPanel. Why not "IntegrateSourceDoubletPanel - 1": the
// centroid of a WARPED quad is off the panel the edge sums integrate (on a convex hull it lies
// inside the body), so the direct solid angle there is -2 pi, not +2 pi, and subtracting 1
// gives -3/2: measured on 396 of 396 panels of the classic Wigley mesh (warp 0.8 % of the
// diameter) and 320 of 398 of the PHF; the Morino potential of the Wigley was 0.35-0.48 of the
// source method's until this was used.
SourceDoubletPanelInfluence IntegrateOwnSourceDoubletPanel(
    const std::array<Eigen::Vector3d, 4>& corners, int corner_count,
    const Eigen::Vector3d& centroid, bem::FreeSurfaceImage image);

// Panel `panel` of `mesh` (its stored corners; no symmetry images).
SourceDoubletPanelInfluence IntegrateSourceDoubletPanel(const mesh::PanelMesh& mesh, int panel,
                                                        const Eigen::Vector3d& field_point,
                                                        bem::FreeSurfaceImage image);

// Corners of panel `panel` of `mesh` in the array form above (corner 3 = corner 2 for a triangle).
std::array<Eigen::Vector3d, 4> PanelCorners(const mesh::PanelMesh& mesh, int panel);

}  // namespace seaway::lifting
