#pragma once
// Internal to the mesh readers: the panels a reader has parsed, before welding, and the checks
// and the final assembly into a PanelMesh that every reader shares.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "core/mesh/panel_mesh.h"

namespace seaway::mesh::io_internal {

// Largest coordinate magnitude a reader accepts, metres after scaling. A 1000 km bound keeps
// every real hull and keeps the weld grid's cell indices (coordinate / 1e-12 m) inside 64 bits.
inline constexpr double kMaxCoordinateM = 1e6;

// Largest panel or vertex count a reader accepts: vertex indices are 32-bit.
inline constexpr std::int64_t kMaxVertices = 2147483647;

// Symmetry-plane slack: a half mesh flagged symmetric about y = 0 may have vertices at
// y >= -kSymmetryPlaneSlack * (bounding-box diagonal), to absorb writers' round-off.
inline constexpr double kSymmetryPlaneSlack = 1e-6;

struct RawMesh {
  std::vector<Eigen::Vector3d> vertices;  // metres, mesh frame, already scaled
  // Source line of each vertex, for messages; may be empty (binary formats).
  std::vector<std::int64_t> vertex_lines;
  std::vector<Panel> panels;  // indices into vertices; triangles may repeat a corner
  MeshSymmetry symmetry;
};

// "<source>:<line>: <message>" as InvalidArgument.
absl::Status LineError(std::string_view source_name, std::int64_t line, std::string_view message);

// InvalidArgument unless length_scale is finite and > 0.
absl::Status ValidateLengthScale(std::string_view source_name, double length_scale);

// Scales one coordinate as read (`value`, file units) to metres. False if `value` is not finite
// or the result exceeds kMaxCoordinateM; CoordinateProblem() then says which.
bool ScaleCoordinate(double value, double length_scale, double* scaled);
std::string CoordinateProblem(char axis, std::string_view token, double value, double length_scale);

// Parses `token`, the coordinate along `axis` (0, 1, 2 for x, y, z) of a vertex as written in a
// text file, and scales it to metres (ParseDouble, then ScaleCoordinate). False if it is not a
// number, not finite or out of range; *problem then says which, for the caller to prefix with
// the file, line and vertex: "expected a number for y, got 'abc'" or a CoordinateProblem().
bool ParseCoordinate(std::string_view token, int axis, double length_scale, double* scaled,
                     std::string* problem);

// Checks the symmetry flags against the vertices (a half mesh must lie on the kept side of its
// plane), then welds with tolerance max(1e-9 * bounding-box diagonal, 1e-12) m, which also turns
// quadrilaterals with a repeated corner into triangles.
absl::StatusOr<PanelMesh> FinishMesh(RawMesh raw, std::string_view source_name);

}  // namespace seaway::mesh::io_internal
