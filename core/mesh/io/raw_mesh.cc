#include "core/mesh/io/raw_mesh.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "core/mesh/io/text_scanner.h"

namespace seaway::mesh::io_internal {
namespace {

// Weld tolerance relative to the bounding-box diagonal, and its floor in metres: coincident
// corners written with 17 significant digits (or 7 in float STL) differ by far less than this,
// distinct corners of any sensible panel mesh by far more.
constexpr double kWeldRelativeTolerance = 1e-9;
constexpr double kWeldMinimumToleranceM = 1e-12;

}  // namespace

absl::Status LineError(std::string_view source_name, std::int64_t line, std::string_view message) {
  return absl::InvalidArgumentError(absl::StrFormat("%s:%d: %s", source_name, line, message));
}

absl::Status ValidateLengthScale(std::string_view source_name, double length_scale) {
  if (!std::isfinite(length_scale) || !(length_scale > 0.0)) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "%s: length_scale = %g: must be finite and > 0 (metres per file length unit)", source_name,
        length_scale));
  }
  return absl::OkStatus();
}

bool ScaleCoordinate(double value, double length_scale, double* scaled) {
  *scaled = value * length_scale;
  return std::isfinite(value) && std::abs(*scaled) <= kMaxCoordinateM;
}

std::string CoordinateProblem(char axis, std::string_view token, double value,
                              double length_scale) {
  if (!std::isfinite(value)) {
    return absl::StrCat("non-finite ", std::string(1, axis), " coordinate ", Quote(token));
  }
  return absl::StrFormat(
      "%c coordinate %s is %g m after scaling by length_scale %g, beyond the supported +-%g m "
      "(wrong units?)",
      axis, Quote(token), value * length_scale, length_scale, kMaxCoordinateM);
}

bool ParseCoordinate(std::string_view token, int axis, double length_scale, double* scaled,
                     std::string* problem) {
  const char axis_name = "xyz"[axis];
  double value = 0.0;
  if (!ParseDouble(token, &value)) {
    *problem = absl::StrFormat("expected a number for %c, got %s", axis_name, Quote(token));
    return false;
  }
  if (!ScaleCoordinate(value, length_scale, scaled)) {
    *problem = CoordinateProblem(axis_name, token, value, length_scale);
    return false;
  }
  return true;
}

absl::StatusOr<PanelMesh> FinishMesh(RawMesh raw, std::string_view source_name) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(kMaxCoordinateM);
  Eigen::Vector3d hi = Eigen::Vector3d::Constant(-kMaxCoordinateM);
  for (const Eigen::Vector3d& v : raw.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const double diagonal = raw.vertices.empty() ? 0.0 : (hi - lo).norm();

  // A half (or quarter) mesh must hold the side x >= 0 / y >= 0 of its symmetry planes.
  const double slack = kSymmetryPlaneSlack * diagonal;
  for (int axis = 0; axis < 2; ++axis) {
    const bool active = axis == 0 ? raw.symmetry.about_x0 : raw.symmetry.about_y0;
    if (!active) continue;
    for (std::size_t v = 0; v < raw.vertices.size(); ++v) {
      const double c = raw.vertices[v][axis];
      if (c >= -slack) continue;
      const char name = axis == 0 ? 'x' : 'y';
      const std::string message = absl::StrFormat(
          "vertex at %c = %g m, but the mesh is flagged symmetric about %c = 0 (%s = 1), so it "
          "must hold only the half %c >= 0",
          name, c, name, axis == 0 ? "ISX" : "ISY", name);
      if (v < raw.vertex_lines.size()) {
        return LineError(source_name, raw.vertex_lines[v], message);
      }
      return absl::InvalidArgumentError(absl::StrFormat("%s: %s", source_name, message));
    }
  }

  const double tolerance = std::max(kWeldRelativeTolerance * diagonal, kWeldMinimumToleranceM);
  PanelMesh unwelded(std::move(raw.vertices), std::move(raw.panels), raw.symmetry);
  return unwelded.Welded(tolerance);
}

}  // namespace seaway::mesh::io_internal
