#include "core/motion/hull_pressure.h"

#include <algorithm>
#include <cmath>

namespace seaway::motion {
namespace {

Eigen::Matrix3d BodyToEarth(const Vector6d& x) {
  const double c4 = std::cos(x(3)), s4 = std::sin(x(3));
  const double c5 = std::cos(x(4)), s5 = std::sin(x(4));
  const double c6 = std::cos(x(5)), s6 = std::sin(x(5));
  Eigen::Matrix3d rx, ry, rz;
  rx << 1, 0, 0, 0, c4, -s4, 0, s4, c4;
  ry << c5, 0, s5, 0, 1, 0, -s5, 0, c5;
  rz << c6, -s6, 0, s6, c6, 0, 0, 0, 1;
  return rz * ry * rx;
}

}  // namespace

HullPressureIntegrator::HullPressureIntegrator(const mesh::PanelMesh& surface, double density_kg_m3,
                                               double gravity_m_s2, int subdivisions)
    : rho_(density_kg_m3), g_(gravity_m_s2) {
  const int s = std::clamp(subdivisions, 1, 32);
  const int n = surface.panel_count();
  whole_.resize(static_cast<std::size_t>(n));
  sub_.resize(static_cast<std::size_t>(n));
  corners_.resize(static_cast<std::size_t>(n));
  for (int p = 0; p < n; ++p) {
    const mesh::PanelGeometry& g = surface.geometry()[static_cast<std::size_t>(p)];
    whole_[static_cast<std::size_t>(p)] = {g.centroid, g.normal * g.area};
    const int cc = surface.panels()[static_cast<std::size_t>(p)].corner_count();
    std::array<Eigen::Vector3d, 4> c;
    for (int k = 0; k < 4; ++k) c[static_cast<std::size_t>(k)] = surface.Corner(p, std::min(k, cc - 1));
    corners_[static_cast<std::size_t>(p)].assign(c.begin(), c.begin() + cc);
    // Bilinear map q(u, v) = (1-u)(1-v) c0 + u (1-v) c1 + u v c2 + (1-u) v c3 (a triangle has
    // c3 = c2); sub-panel area vector from its diagonals, oriented like the panel's normal.
    const auto q = [&](double u, double v) {
      return ((1 - u) * (1 - v)) * c[0] + (u * (1 - v)) * c[1] + (u * v) * c[2] + ((1 - u) * v) * c[3];
    };
    std::vector<Piece>& pieces = sub_[static_cast<std::size_t>(p)];
    for (int i = 0; i < s; ++i) {
      for (int j = 0; j < s; ++j) {
        const double u0 = double(i) / s, u1 = double(i + 1) / s;
        const double v0 = double(j) / s, v1 = double(j + 1) / s;
        const Eigen::Vector3d a = q(u0, v0), b = q(u1, v0), cc2 = q(u1, v1), d = q(u0, v1);
        Eigen::Vector3d area = 0.5 * (cc2 - a).cross(d - b);
        if (area.dot(g.normal) < 0) area = -area;
        if (area.squaredNorm() == 0.0) continue;
        pieces.push_back({q(0.5 * (u0 + u1), 0.5 * (v0 + v1)), area});
      }
    }
  }
}

Vector6d HullPressureIntegrator::Force(const Vector6d& x, const waves::WaveField* wave,
                                       double wave_scale, double t_s) const {
  const Eigen::Matrix3d r = BodyToEarth(x);
  const Eigen::Vector3d origin = x.head<3>();
  const double amax = wave != nullptr ? wave_scale * wave->amplitude_m().sum() : 0.0;
  // Gather the pieces that need the wave: wholly submerged panels (centroid) and straddling
  // panels (sub-pieces), in earth coordinates relative to the displaced origin.
  std::vector<Eigen::Vector3d> points, areas;
  points.reserve(whole_.size() * 2);
  areas.reserve(whole_.size() * 2);
  for (std::size_t p = 0; p < whole_.size(); ++p) {
    double zmin = 1e300, zmax = -1e300;
    for (const Eigen::Vector3d& c : corners_[p]) {
      const double z = r.row(2).dot(c) + origin.z();
      zmin = std::min(zmin, z), zmax = std::max(zmax, z);
    }
    if (zmin > amax) continue;  // dry
    if (zmax < -amax) {
      points.push_back(r * whole_[p].point);
      areas.push_back(r * whole_[p].area);
    } else {
      for (const Piece& s : sub_[p]) {
        points.push_back(r * s.point);
        areas.push_back(r * s.area);
      }
    }
  }
  const Eigen::Index m = static_cast<Eigen::Index>(points.size());
  Eigen::MatrixX3d pts(m, 3);
  for (Eigen::Index i = 0; i < m; ++i) pts.row(i) = (points[static_cast<std::size_t>(i)] + origin).transpose();
  Eigen::VectorXd zeta = Eigen::VectorXd::Zero(m), pd = Eigen::VectorXd::Zero(m);
  if (wave != nullptr && wave_scale != 0.0 && m > 0) {
    waves::WaveKinematicsAtPoints k;
    wave->Evaluate(pts, t_s, &k);
    zeta = wave_scale * k.elevation_m;
    pd = wave_scale * k.dynamic_pressure_pa;
  }
  Vector6d f = Vector6d::Zero();
  for (Eigen::Index i = 0; i < m; ++i) {
    const double z = pts(i, 2);
    double p = 0.0;
    if (z <= 0.0) {
      if (z <= zeta(i)) p = -rho_ * g_ * z + pd(i);  // else: above a trough, dry
    } else if (z < zeta(i)) {
      p = rho_ * g_ * (zeta(i) - z);  // in a crest
    }
    if (p == 0.0) continue;
    const Eigen::Vector3d df = -p * areas[static_cast<std::size_t>(i)];
    f.head<3>() += df;
    f.tail<3>() += points[static_cast<std::size_t>(i)].cross(df);
  }
  return f;
}

}  // namespace seaway::motion
