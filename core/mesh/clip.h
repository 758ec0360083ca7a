#pragma once
// Clipping a hull surface at the calm waterplane: positions the surface at an attitude (heave,
// heel, trim; see attitude.h) and keeps the part below z = 0, the wetted mesh whose
// hydrostatics and hydrodynamics the rest of the code computes.
//
// Input: a panel mesh in the body frame (ship axes, metres), normals into the fluid, which
// normally extends above the waterline (up to a deck edge, or closed by a deck). Output: the
// wetted mesh in the EARTH-ALIGNED frame (axes earth-aligned, z = 0 the calm free surface, the
// body origin at (0, 0, heave)), waterline exactly at z = 0.
//
// Method: every vertex is mapped by BodyToEarth; a vertex closer to z = 0 than round-off (1e-10
// of the mesh size) or than ClipOptions::waterline_snap_fraction of its shortest edge is moved
// onto z = 0 (see ClipOptions); a panel then lying in z = 0 is dropped. Each panel is clipped as a polygon against z <= 0
// (Sutherland-Hodgman). A panel entirely at z <= 0 is copied unchanged (same corners, same
// order); a panel entirely at z >= 0 is dropped. A crossed panel gives a triangle, a quad or,
// for a quad with one corner above the water, a pentagon, which is split into a quad and a
// triangle along the diagonal that gives the better-shaped pieces (a strongly warped quad with
// two opposite corners above gives a hexagon: two quads). The cut point of an edge is computed
// once per edge from its two end vertices (in a fixed order), gets z = 0.0 exactly, and is
// shared by both panels of the edge, so the result is as closed as the input. Pieces of no
// area (below 1e-14 of their panel's area: collinear corners of a degenerate input panel) are
// dropped; after the snap every honest piece is far larger, so no hole is left.
// Panel tags are kept; transom edge segments are clipped to their wetted part (direction kept).
// Vertex order: the input's used vertices in their input order, then the cut vertices.
//
// Symmetry: a mesh symmetric about y = 0 (about_y0, the half y >= 0) stays a half mesh when
// heel_rad == 0 exactly (trim and heave keep the plane y = 0). For heel_rad != 0 the image is
// made explicit first (PanelMesh::Mirrored; vertices within 1e-10 of the mesh size of y = 0 are
// put on the plane so that the two halves share them) and the result has no y symmetry.
// Likewise about_x0 is kept only when trim_rad == 0.
//
// Wetted-only meshes (no surface above z = 0, as the primitives of parametric/primitives.h):
// clipping at zero attitude returns the same panels and vertices; heave_m > 0 cuts them; but a
// body cannot be sunk deeper or heeled, since there is no surface to add above the old
// waterline. This is detected (an open edge of the result that lies below z = 0 and not on a
// kept symmetry plane) and reported as an error naming the input panel.

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "core/mesh/attitude.h"
#include "core/mesh/panel_mesh.h"

namespace seaway::mesh {

// Largest |heel_rad| and |trim_rad| accepted: 60 degrees.
inline constexpr double kMaxClipAngleRad = 60.0 * 3.14159265358979323846 / 180.0;

// InvalidArgument unless every field is finite and |heel|, |trim| <= kMaxClipAngleRad.
absl::Status ValidateAttitude(const Attitude& attitude);

struct ClipOptions {
  // A vertex closer to z = 0 (after positioning) than this fraction of its shortest panel edge
  // is moved onto z = 0 before clipping. Cut exactly, the panels at a vertex that grazes the
  // waterline keep corner pieces of area ~ (d / edge)^2 edge^2 / 2 for a depth d, which
  // CheckMeshQuality rejects as degenerate (below 1e-8 of the mean panel area) when
  // d < ~1e-4 edge; with 1e-3 the smallest such piece is ~5e-7 of the edge squared. The move
  // changes the wetted volume by at most ~fraction * edge * (area of the vertex's panels),
  // e.g. 1e-6 of the volume for a 600-panel box, far below the discretisation error.
  // In [1e-6, 0.4]. The smallest value is the exact clip for all practical purposes (volume
  // changes below ~1e-9); it is not 0 because a piece cut off 1e-7 of an edge from a corner
  // has an area at the level of round-off and must be dropped, which would leave a crack.
  // Large values (0.1-0.4) make a HYDRODYNAMIC mesh: no wetted piece thinner than that fraction
  // of its edges, at the price of moving the waterline rows by up to it (the wetted volume is
  // then not the exact one: use the default for hydrostatics). A panel whose corners all end
  // on z = 0 is dropped (it lies in the waterplane).
  double waterline_snap_fraction = 1e-3;
  absl::Status Validate() const;
};

// The wetted part of `surface` (body frame) at `attitude`, in the earth-aligned frame.
// Errors:
//   InvalidArgument     the attitude or the options are not valid (ValidateAttitude,
//                       ClipOptions::Validate), the surface has no panels or non-finite vertex
//                       coordinates;
//   FailedPrecondition  nothing is wetted (the body is out of the water), or the surface ends
//                       below the new waterline (an open edge of the wetted part below z = 0;
//                       the message names the input panel, 1-based).
absl::StatusOr<PanelMesh> ClipAtWaterplane(const PanelMesh& surface, const Attitude& attitude,
                                           const ClipOptions& options);
// With the default ClipOptions.
absl::StatusOr<PanelMesh> ClipAtWaterplane(const PanelMesh& surface, const Attitude& attitude);

}  // namespace seaway::mesh
