#include "core/lifting/surface_gradient.h"

#include "core/mesh/panel_sides.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace seaway::lifting {
namespace {

constexpr double kMinNormalCosine = 0.5;

}  // namespace

SurfaceGradient::SurfaceGradient(const mesh::PanelMesh& mesh, double class_sign) {
  const int n = mesh.panel_count();
  terms_.resize(static_cast<std::size_t>(n));
  const auto sides = mesh::PanelsBySide(mesh);
  const bool half = mesh.symmetry().about_y0;
  const auto& geometry = mesh.geometry();
  double size = 0.0;
  for (const Eigen::Vector3d& v : mesh.vertices()) size = std::max(size, v.cwiseAbs().maxCoeff());
  for (int i = 0; i < n; ++i) {
    const mesh::Panel& p = mesh.panels()[static_cast<std::size_t>(i)];
    const Eigen::Vector3d ci = geometry[static_cast<std::size_t>(i)].centroid;
    const Eigen::Vector3d ni = geometry[static_cast<std::size_t>(i)].normal;
    // Neighbours: (panel, sign, centroid).
    struct Neighbour {
      int panel;
      double sign;
      Eigen::Vector3d centre;
    };
    std::vector<Neighbour> nb;
    const int count = p.corner_count();
    for (int c = 0; c < count; ++c) {
      const int a = p.vertices[static_cast<std::size_t>(c)];
      const int b = p.vertices[static_cast<std::size_t>((c + 1) % count)];
      if (a == b) continue;
      const auto& on_side = sides.at({std::min(a, b), std::max(a, b)});
      bool found = false;
      for (const mesh::PanelSide& side : on_side) {
        const int j = side.panel;
        // Across a knuckle (chine, transom edge) the neighbour's value belongs to another
        // face: leave it out (normals more than 60 deg apart).
        if (j != i && geometry[static_cast<std::size_t>(j)].normal.dot(ni) >= kMinNormalCosine) {
          nb.push_back({j, 1.0, geometry[static_cast<std::size_t>(j)].centroid});
          found = true;
        }
      }
      const double ya = mesh.vertices()[static_cast<std::size_t>(a)].y();
      const double yb = mesh.vertices()[static_cast<std::size_t>(b)].y();
      if (!found && half && std::abs(ya) <= 1e-9 * size && std::abs(yb) <= 1e-9 * size) {
        nb.push_back({i, class_sign, Eigen::Vector3d(ci.x(), -ci.y(), ci.z())});
      }
    }
    // Tangent basis.
    const Eigen::Vector3d e1 = ni.unitOrthogonal(), e2 = ni.cross(e1);
    Eigen::MatrixXd a(static_cast<int>(nb.size()), 2);
    for (std::size_t k = 0; k < nb.size(); ++k) {
      const Eigen::Vector3d d = nb[k].centre - ci;
      const double w = 1.0 / std::max(d.norm(), 1e-300);
      a(static_cast<int>(k), 0) = w * d.dot(e1);
      a(static_cast<int>(k), 1) = w * d.dot(e2);
    }
    std::vector<GradientTerm>& out = terms_[static_cast<std::size_t>(i)];
    // Row k of the fit: w_k (f_k - f_i) = w_k g . d_k.
    Eigen::MatrixXd pinv;  // 2 x m: g_plane = pinv * (w (f_k - f_i))
    bool ok = nb.size() >= 2;
    if (ok) {
      const Eigen::Matrix2d ata = a.transpose() * a;
      ok = std::abs(ata.determinant()) > 1e-12 * ata.squaredNorm();
      if (ok) pinv = ata.inverse() * a.transpose();
    }
    if (!ok) {
      ++reduced_;
      if (nb.empty()) continue;
      const Eigen::Vector3d d = nb[0].centre - ci;
      const double l2 = d.squaredNorm();
      const Eigen::Vector3d w = d / l2;  // gradient along the one neighbour
      out.push_back({nb[0].panel, nb[0].sign * w});
      out.push_back({i, -w});
      continue;
    }
    Eigen::Vector3d self = Eigen::Vector3d::Zero();
    for (std::size_t k = 0; k < nb.size(); ++k) {
      const double w = 1.0 / std::max((nb[k].centre - ci).norm(), 1e-300);
      const Eigen::Vector3d g = w * (pinv(0, static_cast<int>(k)) * e1 + pinv(1, static_cast<int>(k)) * e2);
      out.push_back({nb[k].panel, nb[k].sign * g});
      self -= g;
    }
    out.push_back({i, self});
  }
}

Eigen::Vector3d SurfaceGradient::Apply(int panel, const Eigen::VectorXd& f) const {
  Eigen::Vector3d g = Eigen::Vector3d::Zero();
  for (const GradientTerm& t : terms_[static_cast<std::size_t>(panel)]) g += t.weight * f[t.panel];
  return g;
}

}  // namespace seaway::lifting
