#include "core/lifting/transom_lifting_surface.h"

#include "core/mesh/transom_detection.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <utility>

#include "absl/strings/str_format.h"
#include "core/mesh/panel_sides.h"

namespace seaway::lifting {
namespace {

// Edge segments shorter than this fraction of the longest shed no strip.
constexpr double kMinSegmentFraction = 0.25;

}  // namespace

absl::StatusOr<TransomLiftingSurface> MakeTransomLiftingSurface(const mesh::PanelMesh& wetted) {
  if (wetted.symmetry().about_x0) {
    return absl::InvalidArgumentError("transom lifting surface: about_x0 symmetry is not supported");
  }
  std::vector<mesh::Panel> kept;
  TransomLiftingSurface out;
  for (int j = 0; j < wetted.panel_count(); ++j) {
    const mesh::Panel& p = wetted.panels()[static_cast<std::size_t>(j)];
    if (p.tag == mesh::PanelTag::kTransom) continue;
    kept.push_back(p);
    out.wetted_panel.push_back(j);
  }
  if (kept.size() == static_cast<std::size_t>(wetted.panel_count()) || wetted.transom_edge().empty()) {
    return absl::FailedPreconditionError(
        "transom lifting surface: the mesh has no transom (no panels tagged transom or no transom "
        "edge); see `seaway hull add --transom`");
  }
  mesh::PanelMesh body(wetted.vertices(), kept, wetted.symmetry(), wetted.transom_edge());
  // Panels per undirected side of the dry-transom body.
  auto sides = mesh::PanelsBySide(body);
  double size = 0.0;
  for (const Eigen::Vector3d& v : wetted.vertices()) size = std::max(size, v.cwiseAbs().maxCoeff());
  double longest = 0.0;
  for (const mesh::Edge& e : wetted.transom_edge()) {
    longest = std::max(longest, (wetted.vertices()[static_cast<std::size_t>(e[1])] -
                                 wetted.vertices()[static_cast<std::size_t>(e[0])]).norm());
  }
  const auto& geometry = body.geometry();
  for (std::size_t s = 0; s < wetted.transom_edge().size(); ++s) {
    const mesh::Edge& e = wetted.transom_edge()[s];
    Eigen::Vector3d a = wetted.vertices()[static_cast<std::size_t>(e[0])];
    Eigen::Vector3d b = wetted.vertices()[static_cast<std::size_t>(e[1])];
    if (std::abs(a.z()) <= 1e-9 * size && std::abs(b.z()) <= 1e-9 * size) continue;  // waterline
    // A sliver left by the clip where the edge meets the waterline: its panel's closing
    // condition would sit at a point of no extent (measured: such a seventh strip on the PHF
    // made the steady force jump by tens of kN between clips millimetres apart).
    if ((b - a).norm() < kMinSegmentFraction * longest) continue;
    auto it = sides.find({std::min(e[0], e[1]), std::max(e[0], e[1])});
    if (it == sides.end() || it->second.empty()) {
      return absl::FailedPreconditionError(absl::StrFormat(
          "transom lifting surface: transom edge segment %d has no shell panel", s + 1));
    }
    const auto [panel, corner] = it->second.front();  // mesh::PanelSide
    const mesh::Panel& p = body.panels()[static_cast<std::size_t>(panel)];
    if (p.corner_count() != 4) {
      return absl::FailedPreconditionError(absl::StrFormat(
          "transom lifting surface: the shell panel %d at transom edge segment %d is a triangle "
          "(no panel ahead along the flow)",
          out.wetted_panel[static_cast<std::size_t>(panel)] + 1, s + 1));
    }
    const int oa = p.vertices[static_cast<std::size_t>((corner + 2) % 4)];
    const int ob = p.vertices[static_cast<std::size_t>((corner + 3) % 4)];
    int ahead = -1;
    for (const mesh::PanelSide& side : sides[{std::min(oa, ob), std::max(oa, ob)}]) {
      if (side.panel != panel) ahead = side.panel;
    }
    if (ahead < 0) {
      return absl::FailedPreconditionError(absl::StrFormat(
          "transom lifting surface: the shell panel %d at transom edge segment %d has no panel "
          "ahead",
          out.wetted_panel[static_cast<std::size_t>(panel)] + 1, s + 1));
    }
    TrailingEdgeStrip strip;
    if (a.y() > b.y() || (a.y() == b.y() && a.z() > b.z())) std::swap(a, b);
    strip.edge = {a, b};
    strip.edge_vertices = {e[0], e[1]};
    // The wake panel's normal (z >= 0, as unsteady_lifting.cc builds it) against the panel's.
    Eigen::Vector3d wake_normal = (b - a).cross(Eigen::Vector3d::UnitX());
    if (wake_normal.z() < 0.0) wake_normal = -wake_normal;  // as unsteady_lifting.cc's wake panels
    const double weight = geometry[static_cast<std::size_t>(panel)].normal.dot(wake_normal) >= 0.0 ? 1.0 : -1.0;
    strip.last_row.push_back({panel, weight});
    strip.row_ahead.push_back({ahead, weight});
    out.surface.strips.push_back(strip);
    out.last_row_z_m.push_back(geometry[static_cast<std::size_t>(panel)].centroid.z());
  }
  out.transom_strips = static_cast<int>(out.surface.strips.size());
  out.last_row_weight.reserve(out.surface.strips.size());
  for (const TrailingEdgeStrip& strip : out.surface.strips) out.last_row_weight.push_back(strip.last_row[0].weight);
  out.surface.stencil.assign(static_cast<std::size_t>(body.panel_count()), SurfaceStencil{});
  out.surface.body = std::move(body);
  return out;
}

Eigen::VectorXd TransomLiftingSurface::HydrostaticClosingTerm(double speed_m_s,
                                                             double gravity_m_s2) const {
  Eigen::VectorXd extra = Eigen::VectorXd::Zero(static_cast<int>(surface.strips.size()));
  for (std::size_t k = 0; k < last_row_z_m.size(); ++k) {
    extra[static_cast<int>(k)] = -last_row_weight[k] * gravity_m_s2 * last_row_z_m[k] / speed_m_s;
  }
  return extra;
}

TransomLiftingSurface WholeBodyWithoutStrips(const mesh::PanelMesh& wetted) {
  TransomLiftingSurface tl;
  tl.surface = WithoutStrips(wetted);
  for (int j = 0; j < wetted.panel_count(); ++j) tl.wetted_panel.push_back(j);
  return tl;
}

absl::StatusOr<TransomLiftingSurface> MakeTransomOrWholeBody(const mesh::PanelMesh& wetted) {
  if (mesh::DescribeTransom(wetted).has_transom()) return MakeTransomLiftingSurface(wetted);
  return WholeBodyWithoutStrips(wetted);
}

}  // namespace seaway::lifting
