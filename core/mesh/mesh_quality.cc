#include "core/mesh/mesh_quality.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <tuple>
#include <vector>

#include "absl/strings/str_format.h"

namespace seaway::mesh {
namespace {

// One panel's traversal of an edge. key = (lower vertex << 32) | higher vertex.
struct HalfEdge {
  std::uint64_t key;
  std::int32_t panel;
  std::int32_t from;  // the vertex the panel leaves the edge from
  bool operator<(const HalfEdge& o) const {
    return std::tie(key, panel) < std::tie(o.key, o.panel);
  }
};

// All half edges sorted by edge, then panel: the panels of an edge are a contiguous run.
std::vector<HalfEdge> SortedHalfEdges(const PanelMesh& mesh) {
  std::vector<HalfEdge> half_edges;
  half_edges.reserve(4 * mesh.panels().size());
  for (int p = 0; p < mesh.panel_count(); ++p) {
    const Panel& panel = mesh.panels()[static_cast<std::size_t>(p)];
    const int n = panel.corner_count();
    for (int c = 0; c < n; ++c) {
      const std::int32_t a = panel.vertices[c];
      const std::int32_t b = panel.vertices[(c + 1) % n];
      const auto lo = static_cast<std::uint32_t>(std::min(a, b));
      const auto hi = static_cast<std::uint32_t>(std::max(a, b));
      half_edges.push_back({(static_cast<std::uint64_t>(lo) << 32) | hi, p, a});
    }
  }
  std::sort(half_edges.begin(), half_edges.end());
  return half_edges;
}

// Calls fn(first, last) for each run [first, last) of half edges of one edge.
template <typename Fn>
void ForEachEdge(const std::vector<HalfEdge>& half_edges, Fn&& fn) {
  for (std::size_t i = 0; i < half_edges.size();) {
    std::size_t j = i + 1;
    while (j < half_edges.size() && half_edges[j].key == half_edges[i].key) ++j;
    fn(i, j);
    i = j;
  }
}

std::int32_t Lower(std::uint64_t key) { return static_cast<std::int32_t>(key >> 32); }
std::int32_t Upper(std::uint64_t key) { return static_cast<std::int32_t>(key & 0xffffffffu); }

std::string Point(const Eigen::Vector3d& p) {
  return absl::StrFormat("(%.6g, %.6g, %.6g)", p.x(), p.y(), p.z());
}

double LongestSide2(const PanelMesh& mesh, int p) {
  const int n = mesh.panels()[static_cast<std::size_t>(p)].corner_count();
  double longest2 = 0.0;
  for (int c = 0; c < n; ++c) {
    longest2 = std::max(longest2, (mesh.Corner(p, (c + 1) % n) - mesh.Corner(p, c)).squaredNorm());
  }
  return longest2;
}

constexpr int kNone = std::numeric_limits<int>::max();

}  // namespace

absl::Status MeshQualityOptions::Validate() const {
  if (max_panels < 1) {
    return absl::InvalidArgumentError(
        absl::StrFormat("mesh quality: max_panels = %d must be >= 1", max_panels));
  }
  if (!std::isfinite(min_panel_area_fraction) || min_panel_area_fraction < 0.0 ||
      min_panel_area_fraction >= 1.0) {
    return absl::InvalidArgumentError(
        absl::StrFormat("mesh quality: min_panel_area_fraction = %g must be finite and in [0, 1)",
                        min_panel_area_fraction));
  }
  if (!std::isfinite(max_warp) || !(max_warp > 0.0)) {
    return absl::InvalidArgumentError(
        absl::StrFormat("mesh quality: max_warp = %g must be finite and > 0", max_warp));
  }
  if (!std::isfinite(waterline_tolerance_m) || !(waterline_tolerance_m >= 0.0)) {
    return absl::InvalidArgumentError(
        absl::StrFormat("mesh quality: waterline_tolerance_m = %g m must be finite and >= 0",
                        waterline_tolerance_m));
  }
  return absl::OkStatus();
}

absl::Status CheckMeshQuality(const PanelMesh& mesh, const MeshQualityOptions& options) {
  if (absl::Status s = options.Validate(); !s.ok()) return s;
  if (mesh.empty()) return absl::InvalidArgumentError("mesh quality: the mesh has no panels");
  const int n_panels = mesh.panel_count();
  if (n_panels > options.max_panels) {
    return absl::ResourceExhaustedError(
        absl::StrFormat("mesh quality: the mesh has %d panels, more than max_panels = %d", n_panels,
                        options.max_panels));
  }

  for (int p = 0; p < n_panels; ++p) {
    const Panel& panel = mesh.panels()[static_cast<std::size_t>(p)];
    for (int c = 0; c < panel.corner_count(); ++c) {
      if (!mesh.Corner(p, c).allFinite()) {
        return absl::InvalidArgumentError(absl::StrFormat(
            "mesh quality: panel %d, corner %d (vertex v%d) has non-finite coordinates %s", p + 1,
            c + 1, panel.vertices[c] + 1, Point(mesh.Corner(p, c))));
      }
    }
  }

  double mean_area = 0.0;
  for (const PanelGeometry& g : mesh.geometry()) mean_area += g.area;
  mean_area /= n_panels;
  const double min_area = options.min_panel_area_fraction * mean_area;
  for (int p = 0; p < n_panels; ++p) {
    const Panel& panel = mesh.panels()[static_cast<std::size_t>(p)];
    const int n = panel.corner_count();
    for (int a = 0; a < n; ++a) {
      for (int b = a + 1; b < n; ++b) {
        const bool same_vertex = panel.vertices[a] == panel.vertices[b];
        if (same_vertex || mesh.Corner(p, a) == mesh.Corner(p, b)) {
          return absl::InvalidArgumentError(absl::StrFormat(
              "mesh quality: panel %d is degenerate: corners %d and %d (v%d, v%d) %s at %s", p + 1,
              a + 1, b + 1, panel.vertices[a] + 1, panel.vertices[b] + 1,
              same_vertex ? "are the same vertex" : "coincide", Point(mesh.Corner(p, a))));
        }
      }
    }
    const double area = mesh.geometry()[static_cast<std::size_t>(p)].area;
    if (!(area > 0.0) || area < min_area) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "mesh quality: panel %d is degenerate: area %.3g m^2 is below min_panel_area_fraction "
          "= %g of the mean panel area %.3g m^2",
          p + 1, area, options.min_panel_area_fraction, mean_area));
    }
  }

  for (int p = 0; p < n_panels; ++p) {
    if (mesh.panels()[static_cast<std::size_t>(p)].is_triangle()) continue;
    const Eigen::Vector3d& v0 = mesh.Corner(p, 0);
    const Eigen::Vector3d& v1 = mesh.Corner(p, 1);
    const Eigen::Vector3d& v2 = mesh.Corner(p, 2);
    const Eigen::Vector3d& v3 = mesh.Corner(p, 3);
    const Eigen::Vector3d normal = (v2 - v0).cross(v3 - v1).normalized();
    const Eigen::Vector3d mean = 0.25 * (v0 + v1 + v2 + v3);
    double distance = 0.0;
    for (const Eigen::Vector3d* v : {&v0, &v1, &v2, &v3}) {
      distance = std::max(distance, std::abs(normal.dot(*v - mean)));
    }
    const double warp = distance / std::sqrt(mesh.geometry()[static_cast<std::size_t>(p)].area);
    if (warp > options.max_warp) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "mesh quality: panel %d is warped: its corners lie %.3g m from its mean plane, %.3g "
          "of sqrt(area), more than max_warp = %g",
          p + 1, distance, warp, options.max_warp));
    }
  }

  const double tol = options.waterline_tolerance_m;
  for (int p = 0; p < n_panels; ++p) {
    const Panel& panel = mesh.panels()[static_cast<std::size_t>(p)];
    for (int c = 0; c < panel.corner_count(); ++c) {
      if (mesh.Corner(p, c).z() > tol) {
        return absl::InvalidArgumentError(absl::StrFormat(
            "mesh quality: panel %d is above the waterline: corner %d (v%d) at z = %.6g m > "
            "waterline_tolerance_m = %g; clip the surface at the waterplane first",
            p + 1, c + 1, panel.vertices[c] + 1, mesh.Corner(p, c).z(), tol));
      }
    }
  }

  // Orientation: the two panels of an edge must traverse it in opposite directions.
  const std::vector<HalfEdge> half_edges = SortedHalfEdges(mesh);
  std::size_t flipped = half_edges.size();
  ForEachEdge(half_edges, [&](std::size_t i, std::size_t j) {
    if (j - i != 2 || half_edges[i].from != half_edges[i + 1].from) return;
    if (flipped == half_edges.size() ||
        std::tie(half_edges[i].panel, half_edges[i + 1].panel) <
            std::tie(half_edges[flipped].panel, half_edges[flipped + 1].panel)) {
      flipped = i;
    }
  });
  if (flipped != half_edges.size()) {
    const HalfEdge& e = half_edges[flipped];
    const std::int32_t to = e.from == Lower(e.key) ? Upper(e.key) : Lower(e.key);
    return absl::InvalidArgumentError(absl::StrFormat(
        "mesh quality: panels %d and %d have opposite orientations across edge (v%d, v%d): both "
        "run from v%d to v%d; corners must run counter-clockwise seen from the fluid",
        e.panel + 1, half_edges[flipped + 1].panel + 1, e.from + 1, to + 1, e.from + 1, to + 1));
  }
  double volume = 0.0;  // int z n_z dS over the full surface (the lid z = 0 adds nothing)
  ForEachImageTriangle(mesh, [&volume](const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                       const Eigen::Vector3d& c, PanelTag) {
    volume += (a.z() + b.z() + c.z()) / 3.0 * 0.5 * (b - a).cross(c - a).z();
  });
  if (!(volume > 0.0)) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "mesh quality: the normals point into the body: the enclosed volume int z n_z dS = "
        "%.6g m^3 is not positive; reverse the corner order of every panel",
        volume));
  }

  // Closure: open edges only along the waterline or a symmetry plane; no non-manifold edges.
  const MeshSymmetry& symmetry = mesh.symmetry();
  auto vertex = [&](std::int32_t v) -> const Eigen::Vector3d& {
    return mesh.vertices()[static_cast<std::size_t>(v)];
  };
  int open_panel = kNone, shared_panel = kNone;
  std::size_t open = 0, shared = 0;
  ForEachEdge(half_edges, [&](std::size_t i, std::size_t j) {
    const Eigen::Vector3d& a = vertex(Lower(half_edges[i].key));
    const Eigen::Vector3d& b = vertex(Upper(half_edges[i].key));
    if (j - i == 1 && options.require_closed && half_edges[i].panel < open_panel) {
      const bool on_waterline = std::abs(a.z()) <= tol && std::abs(b.z()) <= tol;
      const bool on_y0 = symmetry.about_y0 && std::abs(a.y()) <= tol && std::abs(b.y()) <= tol;
      const bool on_x0 = symmetry.about_x0 && std::abs(a.x()) <= tol && std::abs(b.x()) <= tol;
      if (!on_waterline && !on_y0 && !on_x0) {
        open_panel = half_edges[i].panel;
        open = i;
      }
    } else if (j - i >= 3 && half_edges[i].panel < shared_panel) {
      shared_panel = half_edges[i].panel;
      shared = i;
    }
  });
  if (open_panel != kNone) {
    const HalfEdge& e = half_edges[open];
    const std::int32_t to = e.from == Lower(e.key) ? Upper(e.key) : Lower(e.key);
    return absl::InvalidArgumentError(absl::StrFormat(
        "mesh quality: open edge (v%d, v%d) at %s used by panel %d only: the wetted surface "
        "must be closed except along the waterline z = 0%s",
        e.from + 1, to + 1, Point(0.5 * (vertex(e.from) + vertex(to))), e.panel + 1,
        symmetry.about_y0 ? " and the symmetry plane y = 0"
                          : (symmetry.about_x0 ? " and the symmetry plane x = 0" : "")));
  }
  if (shared_panel != kNone) {
    std::size_t j = shared;
    std::string users;
    while (j < half_edges.size() && half_edges[j].key == half_edges[shared].key) {
      absl::StrAppendFormat(&users, "%s%d", users.empty() ? "" : ", ", half_edges[j].panel + 1);
      ++j;
    }
    const std::uint64_t key = half_edges[shared].key;
    return absl::InvalidArgumentError(absl::StrFormat(
        "mesh quality: non-manifold edge (v%d, v%d) at %s is shared by %d panels (%s); an "
        "edge may join at most two panels",
        Lower(key) + 1, Upper(key) + 1, Point(0.5 * (vertex(Lower(key)) + vertex(Upper(key)))),
        static_cast<int>(j - shared), users));
  }
  return absl::OkStatus();
}

std::vector<std::string> MeshQualityWarnings(const PanelMesh& mesh) {
  std::vector<std::string> warnings;
  int stretched = 0, worst_stretched = kNone;
  double worst_aspect = 0.0;
  for (int p = 0; p < mesh.panel_count(); ++p) {
    const double area = mesh.geometry()[static_cast<std::size_t>(p)].area;
    if (!(area > 0.0)) continue;  // degenerate: CheckMeshQuality's business
    const double width_factor =
        mesh.panels()[static_cast<std::size_t>(p)].is_triangle() ? 2.0 : 1.0;
    const double aspect = LongestSide2(mesh, p) / (width_factor * area);
    if (aspect > kWarnAspectRatio) {
      ++stretched;
      if (aspect > worst_aspect) {
        worst_aspect = aspect;
        worst_stretched = p;
      }
    }
  }
  if (stretched > 0) {
    warnings.push_back(absl::StrFormat(
        "%d panel%s an aspect ratio above %g (worst: panel %d, %.3g)", stretched,
        stretched == 1 ? " has" : "s have", kWarnAspectRatio, worst_stretched + 1, worst_aspect));
  }

  const std::vector<HalfEdge> half_edges = SortedHalfEdges(mesh);
  int jumps = 0;
  int worst_a = kNone, worst_b = kNone;
  double worst_ratio = 0.0;
  ForEachEdge(half_edges, [&](std::size_t i, std::size_t j) {
    if (j - i != 2) return;
    const int a = half_edges[i].panel, b = half_edges[i + 1].panel;
    const double area_a = mesh.geometry()[static_cast<std::size_t>(a)].area;
    const double area_b = mesh.geometry()[static_cast<std::size_t>(b)].area;
    if (!(area_a > 0.0) || !(area_b > 0.0)) return;
    const double ratio = std::max(area_a, area_b) / std::min(area_a, area_b);
    if (ratio > kWarnAreaRatio) {
      ++jumps;
      if (ratio > worst_ratio) {
        worst_ratio = ratio;
        worst_a = a;
        worst_b = b;
      }
    }
  });
  if (jumps > 0) {
    warnings.push_back(absl::StrFormat(
        "%d pair%s of neighbouring panels differ in area by more than %gx (worst: panels %d and "
        "%d, %.3gx)",
        jumps, jumps == 1 ? "" : "s", kWarnAreaRatio, worst_a + 1, worst_b + 1, worst_ratio));
  }
  return warnings;
}

}  // namespace seaway::mesh
