#pragma once
// Reader of Nemoh mesh files (.dat, the format of Nemoh's mesh/L12.dat and of Capytaine's
// "nemoh" loader):
//
//   2 ISYM            "2" marks the format; ISYM = 1: symmetric about y = 0 (the xOz plane),
//                     only the half y >= 0 is described (-> MeshSymmetry::about_y0); 0: not
//   id x y z          one line per node, ids 1, 2, 3, ... in file order
//   0 0. 0. 0.        end of the nodes (a node line with id 0)
//   n1 n2 n3 n4       one line per panel, 1-based node ids; a triangle repeats a node
//   0 0 0 0           end of the panels
//
// Orientation: Nemoh computes the panel normal as (P3 - P1) x (P4 - P2) and wants it pointing
// out of the body into the fluid (checked on Nemoh's own test meshes, e.g. the bottom panels of
// Tests/Cylinder_test/mesh/L12.dat give n_z < 0), i.e. nodes counter-clockwise seen from the
// fluid: our convention, so the node order is kept as is.
//
// Tokens after the expected ones on a line are ignored, as Nemoh's Fortran reads ignore them;
// blank lines are skipped; content after the end-of-panels line is ignored. Node ids out of
// sequence are an error rather than silently renumbered. Nodes repeated at the same position
// (Nemoh's mesher writes them) are welded.

#include <string_view>

#include "absl/status/statusor.h"
#include "core/mesh/panel_mesh.h"

namespace seaway::mesh {

// bytes: the whole file. source_name: file name for messages ("<source_name>:<line>: ...").
// length_scale: metres per file length unit. The vertices are welded (tolerance 1e-9 x
// bounding-box diagonal, at least 1e-12 m).
absl::StatusOr<PanelMesh> ReadNemoh(std::string_view bytes, std::string_view source_name,
                                    double length_scale = 1.0);

}  // namespace seaway::mesh
