#include "core/mesh/clip.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <utility>
#include <vector>

#include "absl/strings/str_format.h"

namespace seaway::mesh {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegPerRad = 180.0 / kPi;
// Coordinates closer than this fraction of the mesh size to z = 0 (after positioning) or to a
// symmetry plane are put on it: the rotation leaves round-off of ~1e-16 of the size.
constexpr double kSnapRelative = 1e-10;
// Range of ClipOptions::waterline_snap_fraction: above the largest the move is no longer
// negligible; below the smallest, pieces at round-off level would be dropped (see clip.h).
constexpr double kMinWaterlineSnapFraction = 1e-6;
constexpr double kMaxWaterlineSnapFraction = 0.4;
// A clipped piece with less than this fraction of its panel's area has no area: Newell's sum
// has a round-off of ~1e-16 of the panel's area. The waterline snap (>= 1e-6 of an edge)
// keeps every honest piece above ~5e-13 of its panel, so dropping these leaves no hole.
constexpr double kSliverAreaRelative = 1e-14;

using Id = std::int32_t;

std::uint64_t EdgeKey(Id a, Id b) {
  const auto lo = static_cast<std::uint32_t>(std::min(a, b));
  const auto hi = static_cast<std::uint32_t>(std::max(a, b));
  return (static_cast<std::uint64_t>(lo) << 32) | hi;
}

// Diagonal of the bounding box; 1 for a mesh of one point (the snaps are then absolute).
double MeshSize(const std::vector<Eigen::Vector3d>& vertices) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (const Eigen::Vector3d& v : vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const double size = vertices.empty() ? 0.0 : (hi - lo).norm();
  return size > 0.0 ? size : 1.0;
}

// Twice the vector area of a closed polygon (Newell), for any number of corners.
Eigen::Vector3d PolygonAreaVector2(const std::vector<Eigen::Vector3d>& points,
                                   const std::vector<Id>& ids) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  const std::size_t n = ids.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d& a = points[static_cast<std::size_t>(ids[i])];
    const Eigen::Vector3d& b = points[static_cast<std::size_t>(ids[(i + 1) % n])];
    sum += a.cross(b);
  }
  return sum;
}

// Shape score of a piece (3 or 4 corners) of a polygon with vector area `reference`: area over
// longest side squared (1 for a square, 0.43 for an equilateral triangle), or -1 if the piece
// (either triangle of a quad) is not oriented as the polygon, i.e. would fold over.
double PieceScore(const std::vector<Eigen::Vector3d>& points, const std::array<Id, 4>& c, int n,
                  const Eigen::Vector3d& reference) {
  auto at = [&](int i) -> const Eigen::Vector3d& { return points[static_cast<std::size_t>(c[i])]; };
  const Eigen::Vector3d t1 = (at(1) - at(0)).cross(at(2) - at(0));
  if (!(t1.dot(reference) > 0.0)) return -1.0;
  Eigen::Vector3d area2 = t1;
  if (n == 4) {
    const Eigen::Vector3d t2 = (at(2) - at(0)).cross(at(3) - at(0));
    if (!(t2.dot(reference) > 0.0)) return -1.0;
    area2 = (at(2) - at(0)).cross(at(3) - at(1));
  }
  double longest2 = 0.0;
  for (int i = 0; i < n; ++i)
    longest2 = std::max(longest2, (at((i + 1) % n) - at(i)).squaredNorm());
  return longest2 > 0.0 ? 0.5 * area2.norm() / longest2 : -1.0;
}

// Splits a polygon of 5 or more corners into a fan of quads from one corner (and a last
// triangle when needed), choosing the start corner whose worst piece is best shaped.
std::vector<std::array<Id, 4>> SplitPolygon(const std::vector<Eigen::Vector3d>& points,
                                            const std::vector<Id>& ids) {
  const int n = static_cast<int>(ids.size());
  const Eigen::Vector3d reference = PolygonAreaVector2(points, ids);
  std::vector<std::array<Id, 4>> best;
  double best_score = -std::numeric_limits<double>::infinity();
  for (int s = 0; s < n; ++s) {
    auto corner = [&](int k) { return ids[static_cast<std::size_t>((s + k) % n)]; };
    std::vector<std::array<Id, 4>> pieces;
    double worst = std::numeric_limits<double>::infinity();
    for (int k = 1; k + 1 < n; k += 2) {
      std::array<Id, 4> piece{corner(0), corner(k), corner(k + 1), kNoVertex};
      int m = 3;
      if (k + 2 < n) {
        piece[3] = corner(k + 2);
        m = 4;
      }
      worst = std::min(worst, PieceScore(points, piece, m, reference));
      pieces.push_back(piece);
    }
    if (worst > best_score) {
      best_score = worst;
      best = std::move(pieces);
    }
  }
  return best;
}

// Makes the images about the planes in `to_mirror` explicit (and only those). Mirrored() puts
// vertices within round-off of a plane on it, so the halves share their seam.
PanelMesh MirroredAbout(const PanelMesh& surface, MeshSymmetry to_mirror) {
  return PanelMesh(surface.vertices(), surface.panels(), to_mirror, surface.transom_edge())
      .Mirrored();
}

// The length of the shortest panel edge at each vertex (0 for a vertex of no panel).
std::vector<double> ShortestEdges(const PanelMesh& mesh) {
  std::vector<double> shortest(mesh.vertices().size(), std::numeric_limits<double>::infinity());
  for (const Panel& panel : mesh.panels()) {
    const int n = panel.corner_count();
    for (int c = 0; c < n; ++c) {
      const auto a = static_cast<std::size_t>(panel.vertices[c]);
      const auto b = static_cast<std::size_t>(panel.vertices[(c + 1) % n]);
      const double length = (mesh.vertices()[a] - mesh.vertices()[b]).norm();
      shortest[a] = std::min(shortest[a], length);
      shortest[b] = std::min(shortest[b], length);
    }
  }
  for (double& s : shortest) {
    if (!std::isfinite(s)) s = 0.0;
  }
  return shortest;
}

constexpr int kNoPanel = std::numeric_limits<int>::max();

// The lowest-numbered panel with an edge used by it alone that is neither on the waterline
// (both ends at z = 0.0 exactly, as snapped or cut) nor on a kept symmetry plane (within
// `plane_tolerance` metres), and that edge's key; kNoPanel if none. O(P log P).
std::pair<int, std::uint64_t> FirstOpenEdgeBelowWaterline(
    const std::vector<Eigen::Vector3d>& points, const std::vector<Panel>& panels, MeshSymmetry kept,
    double plane_tolerance) {
  std::vector<std::pair<std::uint64_t, int>> half_edges;  // (edge key, panel)
  half_edges.reserve(4 * panels.size());
  for (std::size_t p = 0; p < panels.size(); ++p) {
    const int n = panels[p].corner_count();
    for (int c = 0; c < n; ++c) {
      half_edges.emplace_back(EdgeKey(panels[p].vertices[c], panels[p].vertices[(c + 1) % n]),
                              static_cast<int>(p));
    }
  }
  std::sort(half_edges.begin(), half_edges.end());
  std::pair<int, std::uint64_t> first{kNoPanel, 0};
  for (std::size_t i = 0; i < half_edges.size();) {
    std::size_t j = i + 1;
    while (j < half_edges.size() && half_edges[j].first == half_edges[i].first) ++j;
    if (j - i == 1 && half_edges[i].second < first.first) {
      const Eigen::Vector3d& a = points[static_cast<std::size_t>(half_edges[i].first >> 32)];
      const Eigen::Vector3d& b =
          points[static_cast<std::size_t>(half_edges[i].first & 0xffffffffu)];
      const double tol = plane_tolerance;
      const bool on_waterline = a.z() == 0.0 && b.z() == 0.0;
      const bool on_y0 = kept.about_y0 && std::abs(a.y()) <= tol && std::abs(b.y()) <= tol;
      const bool on_x0 = kept.about_x0 && std::abs(a.x()) <= tol && std::abs(b.x()) <= tol;
      if (!on_waterline && !on_y0 && !on_x0) first = {half_edges[i].second, half_edges[i].first};
    }
    i = j;
  }
  return first;
}

// The mesh of `panels` and `transom` over the points they use: input vertices in input order,
// then the cut vertices.
PanelMesh Compacted(const std::vector<Eigen::Vector3d>& points, std::vector<Panel> panels,
                    MeshSymmetry symmetry, std::vector<Edge> transom) {
  std::vector<Id> remap(points.size(), kNoVertex);
  for (const Panel& panel : panels) {
    for (int c = 0; c < panel.corner_count(); ++c) {
      remap[static_cast<std::size_t>(panel.vertices[c])] = 0;
    }
  }
  for (const Edge& e : transom) {
    remap[static_cast<std::size_t>(e[0])] = 0;
    remap[static_cast<std::size_t>(e[1])] = 0;
  }
  std::vector<Eigen::Vector3d> vertices;
  vertices.reserve(points.size());
  for (std::size_t v = 0; v < points.size(); ++v) {
    if (remap[v] == kNoVertex) continue;
    remap[v] = static_cast<Id>(vertices.size());
    vertices.push_back(points[v]);
  }
  for (Panel& panel : panels) {
    for (int c = 0; c < panel.corner_count(); ++c) {
      panel.vertices[c] = remap[static_cast<std::size_t>(panel.vertices[c])];
    }
  }
  for (Edge& e : transom) {
    e = {remap[static_cast<std::size_t>(e[0])], remap[static_cast<std::size_t>(e[1])]};
  }
  return PanelMesh(std::move(vertices), std::move(panels), symmetry, std::move(transom));
}

std::string DescribeAttitude(const Attitude& a) {
  return absl::StrFormat("heave %g m, heel %g deg, trim %g deg", a.heave_m, a.heel_rad * kDegPerRad,
                         a.trim_rad * kDegPerRad);
}

}  // namespace

absl::Status ValidateAttitude(const Attitude& attitude) {
  const std::pair<const char*, double> fields[] = {{"heave_m", attitude.heave_m},
                                                   {"heel_rad", attitude.heel_rad},
                                                   {"trim_rad", attitude.trim_rad}};
  for (const auto& [name, value] : fields) {
    if (!std::isfinite(value)) {
      return absl::InvalidArgumentError(
          absl::StrFormat("attitude: %s = %g must be finite", name, value));
    }
  }
  for (const auto& [name, value] : {fields[1], fields[2]}) {
    if (std::abs(value) > kMaxClipAngleRad) {
      return absl::InvalidArgumentError(
          absl::StrFormat("attitude: |%s| = %g rad (%g deg) exceeds 60 deg (%g rad)", name,
                          std::abs(value), std::abs(value) * kDegPerRad, kMaxClipAngleRad));
    }
  }
  return absl::OkStatus();
}

absl::Status ClipOptions::Validate() const {
  if (!std::isfinite(waterline_snap_fraction) ||
      !(waterline_snap_fraction >= kMinWaterlineSnapFraction) ||
      waterline_snap_fraction > kMaxWaterlineSnapFraction) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "clip options: waterline_snap_fraction = %g must be finite and in [%g, %g]",
        waterline_snap_fraction, kMinWaterlineSnapFraction, kMaxWaterlineSnapFraction));
  }
  return absl::OkStatus();
}

absl::StatusOr<PanelMesh> ClipAtWaterplane(const PanelMesh& surface, const Attitude& attitude) {
  return ClipAtWaterplane(surface, attitude, ClipOptions{});
}

absl::StatusOr<PanelMesh> ClipAtWaterplane(const PanelMesh& surface, const Attitude& attitude,
                                           const ClipOptions& options) {
  if (absl::Status s = ValidateAttitude(attitude); !s.ok()) return s;
  if (absl::Status s = options.Validate(); !s.ok()) return s;
  if (surface.empty()) {
    return absl::InvalidArgumentError("ClipAtWaterplane: the mesh has no panels");
  }
  for (int v = 0; v < surface.vertex_count(); ++v) {
    if (!surface.vertices()[static_cast<std::size_t>(v)].allFinite()) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "ClipAtWaterplane: vertex %d (1-based) has non-finite coordinates", v + 1));
    }
  }
  const double snap = kSnapRelative * MeshSize(surface.vertices());

  // Symmetry planes that the attitude keeps stay flags; the others are made explicit.
  const MeshSymmetry& in = surface.symmetry();
  const MeshSymmetry kept{in.about_x0 && attitude.trim_rad == 0.0,
                          in.about_y0 && attitude.heel_rad == 0.0};
  const MeshSymmetry to_mirror{in.about_x0 && !kept.about_x0, in.about_y0 && !kept.about_y0};
  PanelMesh mirrored;
  const bool mirror = to_mirror.about_x0 || to_mirror.about_y0;
  if (mirror) mirrored = MirroredAbout(surface, to_mirror);
  const PanelMesh& body = mirror ? mirrored : surface;

  // Position the vertices; side = -1 below, 0 on, +1 above the waterplane.
  const Eigen::Matrix3d rotation = BodyToEarthRotation(attitude);
  const Eigen::Vector3d translation(0.0, 0.0, attitude.heave_m);
  std::vector<Eigen::Vector3d> points;  // earth-aligned; input vertices, then cut vertices
  points.reserve(body.vertices().size() + body.vertices().size() / 8);
  std::vector<signed char> side;
  side.reserve(body.vertices().size());
  const std::vector<double> shortest = ShortestEdges(body);
  for (std::size_t v = 0; v < body.vertices().size(); ++v) {
    Eigen::Vector3d p = rotation * body.vertices()[v] + translation;
    if (std::abs(p.z()) <= std::max(snap, options.waterline_snap_fraction * shortest[v])) {
      p.z() = 0.0;
    }
    side.push_back(p.z() < 0.0 ? -1 : (p.z() > 0.0 ? 1 : 0));
    points.push_back(p);
  }

  // The cut vertex of a crossing edge, made once per edge from its end vertices in index order.
  std::unordered_map<std::uint64_t, Id> cuts;
  auto cut = [&](Id a, Id b) {
    auto [it, inserted] = cuts.try_emplace(EdgeKey(a, b), kNoVertex);
    if (inserted) {
      const Eigen::Vector3d& p = points[static_cast<std::size_t>(std::min(a, b))];
      const Eigen::Vector3d& q = points[static_cast<std::size_t>(std::max(a, b))];
      const double t = p.z() / (p.z() - q.z());  // in (0, 1): the ends are on opposite sides
      Eigen::Vector3d c = p + t * (q - p);
      c.z() = 0.0;
      it->second = static_cast<Id>(points.size());
      points.push_back(c);
    }
    return it->second;
  };

  std::vector<Panel> panels;
  std::vector<int> origin;  // body panel of each output panel
  panels.reserve(body.panels().size());
  origin.reserve(body.panels().size());
  std::vector<Id> polygon;
  for (int p = 0; p < body.panel_count(); ++p) {
    const Panel& panel = body.panels()[static_cast<std::size_t>(p)];
    const int n = panel.corner_count();
    bool any_below = false, any_above = false;
    for (int c = 0; c < n; ++c) {
      const signed char s = side[static_cast<std::size_t>(panel.vertices[c])];
      any_below |= s < 0;
      any_above |= s > 0;
    }
    // Dry, touching the waterplane from above, or lying in it (every corner snapped onto z = 0:
    // no wetted area, and its sides are waterline edges of its neighbours).
    if (!any_below) continue;
    if (!any_above) {  // wholly wetted: copied as it is
      panels.push_back(panel);
      origin.push_back(p);
      continue;
    }
    polygon.clear();
    for (int c = 0; c < n; ++c) {
      const Id a = panel.vertices[c];
      const Id b = panel.vertices[(c + 1) % n];
      const signed char sa = side[static_cast<std::size_t>(a)];
      const signed char sb = side[static_cast<std::size_t>(b)];
      if (sa <= 0) polygon.push_back(a);
      if (sa * sb < 0) polygon.push_back(cut(a, b));
    }
    polygon.erase(std::unique(polygon.begin(), polygon.end()), polygon.end());
    while (polygon.size() > 1 && polygon.back() == polygon.front()) polygon.pop_back();
    if (polygon.size() < 3) continue;
    const double piece_area = 0.5 * PolygonAreaVector2(points, polygon).norm();
    if (piece_area <= kSliverAreaRelative * body.geometry()[static_cast<std::size_t>(p)].area) {
      continue;
    }
    std::vector<std::array<Id, 4>> pieces;
    if (polygon.size() <= 4) {
      pieces.push_back(
          {polygon[0], polygon[1], polygon[2], polygon.size() == 4 ? polygon[3] : kNoVertex});
    } else {
      pieces = SplitPolygon(points, polygon);
    }
    for (const std::array<Id, 4>& corners : pieces) {
      Panel piece;
      piece.vertices = corners;
      piece.tag = panel.tag;
      panels.push_back(piece);
      origin.push_back(p);
    }
  }
  if (panels.empty()) {
    double lowest = std::numeric_limits<double>::infinity();
    for (const Eigen::Vector3d& q : points) lowest = std::min(lowest, q.z());
    return absl::FailedPreconditionError(absl::StrFormat(
        "ClipAtWaterplane: nothing is wetted at %s: the body is out of the water (its lowest "
        "point is at z = %g m in the earth-aligned frame)",
        DescribeAttitude(attitude), lowest));
  }

  // Transom edge: the wetted part of each segment, direction kept.
  std::vector<Edge> transom;
  for (const Edge& e : body.transom_edge()) {
    const signed char sa = side[static_cast<std::size_t>(e[0])];
    const signed char sb = side[static_cast<std::size_t>(e[1])];
    if (sa <= 0 && sb <= 0) {
      if (e[0] != e[1]) transom.push_back(e);
    } else if (sa < 0 && sb > 0) {
      transom.push_back({e[0], cut(e[0], e[1])});
    } else if (sa > 0 && sb < 0) {
      transom.push_back({cut(e[0], e[1]), e[1]});
    }  // else dry, or a single point on the waterplane
  }

  // An open edge below the waterline means the surface ends there (see the header).
  const auto [first_open, open_key] = FirstOpenEdgeBelowWaterline(points, panels, kept, snap);
  if (first_open != kNoPanel) {
    const int source = origin[static_cast<std::size_t>(first_open)];
    const int n_input = surface.panel_count();
    const auto& a = points[static_cast<std::size_t>(open_key >> 32)];
    const auto& b = points[static_cast<std::size_t>(open_key & 0xffffffffu)];
    return absl::FailedPreconditionError(absl::StrFormat(
        "ClipAtWaterplane: the hull surface ends below the new waterline at panel %d "
        "(1-based%s): its edge from (%g, %g, %g) to (%g, %g, %g) m (earth-aligned) is open "
        "below z = 0 at %s; the surface must extend above the waterline (a wetted-only mesh "
        "can be lifted, not sunk or heeled)",
        source % n_input + 1, source >= n_input ? ", mirror image" : "", a.x(), a.y(), a.z(), b.x(),
        b.y(), b.z(), DescribeAttitude(attitude)));
  }

  return Compacted(points, std::move(panels), kept, std::move(transom));
}

}  // namespace seaway::mesh
