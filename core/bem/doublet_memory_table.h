#pragma once
// Memory influence tables of DOUBLET panels on a wetted hull (issue 6: the combined
// source-doublet hull panels of the paper, section 2.1 and 2.4): for every (collocation point,
// doublet panel) pair and lag t_m = m dt, m = 1..K, the memory part of a unit-strength flat
// doublet panel (core/green/transient_doublet_panel.h), in the layout, frame, symmetry and
// forward-speed offset of the source tables (memory_table.h), so the same views, convolution
// and checks apply. The layout carries doublet = true.
//
// Entries, for field panel i (centroid p_i, unit normal n_i into the fluid), doublet panel j
// (unit normal n_j, unit doublet density, no 1/(4 pi) or sign) and lag m:
//   kPotential        DP^m_ij   = int_Sj dG^F/dn_q (p_i, q, t_m) dS_q                [1/s]
//   kNormalVelocity   DN^m_ij   = n_i . grad_p of that                               [1/(m s)]
//   kPotentialDt      DP_t^m_ij = the same with d/dt G^F (fixed offset)              [1/s^2]
//   kNormalVelocityDt DN_t^m_ij                                                      [1/(m s^2)]
// The potential kinds come from the panel's integral of grad_p G^F with the image normal, the
// velocity kinds from the vortex-ring sums over the panel's edges (transient_doublet_panel.h).
// Edges are the MESH edges between vertices (not the panels' projections on their mean
// planes), each integrated once per field point, lag and image and added with opposite signs to
// the two panels that share it: so a closed surface of equal doublets induces no velocity to
// round-off, as it must, and the edge work is about half the panels' 4 edges each. For a
// warped quad the potential (flat projected panel) and the velocity (the true edges) then
// differ at the order of the warp.
//
// Image (about_y0): the image panel of j has the mirrored corners in reversed order
// (PanelMesh::Mirrored), its normal mirrored; a class with doublet density s mu_j on the image
// gets direct + s image, as for sources.
//
// Options: MemoryTableOptions (panel_tolerance for the surface integrals; the edge integrals
// use TransientSegmentOptions with the same tolerance; doublet_velocities = false skips the
// velocity kinds, which then hold zeros, layout.normal_velocity_kinds = false). Errors as
// BuildMemoryTables.
// Parallel over field panels; deterministic.

#include "absl/status/statusor.h"
#include "core/bem/memory_table.h"
#include "core/mesh/panel_mesh.h"

namespace seaway::bem {

absl::StatusOr<MemoryTables> BuildDoubletMemoryTables(const mesh::PanelMesh& wetted,
                                                      const MemoryTableOptions& options,
                                                      const MemoryProgressCallback& progress = {});

}  // namespace seaway::bem
