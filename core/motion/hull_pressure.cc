#include "core/motion/hull_pressure.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/motion/rigid_motion.h"

namespace seaway::motion {
namespace {


enum class PanelState : unsigned char { kDry, kWet, kCut, kUndecided };

}  // namespace

HullPressureIntegrator::HullPressureIntegrator(const mesh::PanelMesh& surface, double density_kg_m3,
                                               double gravity_m_s2, int subdivisions)
    : rho_(density_kg_m3), g_(gravity_m_s2), vertices_(surface.vertices()) {
  const int s = std::clamp(subdivisions, 1, 32);
  const int n = surface.panel_count();
  panels_.resize(static_cast<std::size_t>(n));
  for (int p = 0; p < n; ++p) {
    const mesh::PanelGeometry& g = surface.geometry()[static_cast<std::size_t>(p)];
    const mesh::Panel& panel = surface.panels()[static_cast<std::size_t>(p)];
    PanelData& d = panels_[static_cast<std::size_t>(p)];
    const int cc = panel.corner_count();
    std::array<Eigen::Vector3d, 4> c;
    for (int k = 0; k < 4; ++k) {
      d.corner[static_cast<std::size_t>(k)] = panel.vertices[static_cast<std::size_t>(std::min(k, cc - 1))];
      c[static_cast<std::size_t>(k)] = surface.Corner(p, std::min(k, cc - 1));
    }
    d.centroid = g.centroid;
    d.area = g.normal * g.area;
    d.moment = d.centroid.cross(d.area);
    // Bilinear map q(u, v) = (1-u)(1-v) c0 + u (1-v) c1 + u v c2 + (1-u) v c3 (a triangle has
    // c3 = c2); sub-panel area vector from its diagonals, oriented like the panel's normal.
    const auto weights = [](double u, double v) {
      return std::array<double, 4>{(1 - u) * (1 - v), u * (1 - v), u * v, (1 - u) * v};
    };
    const auto q = [&](double u, double v) {
      const std::array<double, 4> w = weights(u, v);
      return (w[0] * c[0] + w[1] * c[1] + w[2] * c[2] + w[3] * c[3]).eval();
    };
    d.sub_begin = static_cast<int>(sub_.size());
    d.area_point.setZero();
    d.moment_point.setZero();
    d.area_sum.setZero();
    d.moment_sum.setZero();
    for (int i = 0; i < s; ++i) {
      for (int j = 0; j < s; ++j) {
        const double u0 = double(i) / s, u1 = double(i + 1) / s;
        const double v0 = double(j) / s, v1 = double(j + 1) / s;
        const Eigen::Vector3d a = q(u0, v0), b = q(u1, v0), cc2 = q(u1, v1), dd = q(u0, v1);
        Eigen::Vector3d area = 0.5 * (cc2 - a).cross(dd - b);
        if (area.dot(g.normal) < 0) area = -area;
        if (area.squaredNorm() == 0.0) continue;
        const double uc = 0.5 * (u0 + u1), vc = 0.5 * (v0 + v1);
        const Eigen::Vector3d point = q(uc, vc), moment = point.cross(area);
        sub_.push_back({weights(uc, vc), area, moment});
        d.area_point += area * point.transpose();
        d.moment_point += moment * point.transpose();
        d.area_sum += area;
        d.moment_sum += moment;
      }
    }
    d.sub_end = static_cast<int>(sub_.size());
  }
}

absl::Status HullPressureIntegrator::AttachWave(const std::vector<waves::WaveComponent>& components,
                                                const waves::WaveFieldOptions& options, int threads) {
  threads_ = std::max(threads, 1);
  absl::StatusOr<WavePointSampler> s = WavePointSampler::Create(components, options);
  if (!s.ok()) return s.status();
  sampler_ = std::make_shared<const WavePointSampler>(*std::move(s));
  return absl::OkStatus();
}

Vector6d HullPressureIntegrator::Force(const Vector6d& x, const waves::WaveField* wave,
                                       double wave_scale, double t_s,
                                       HullPressureSummary* summary) const {
  const Eigen::Matrix3d r = BodyToEarthRotation(x);
  const Eigen::Vector3d origin = x.head<3>();
  const bool waves_on = wave != nullptr && wave_scale != 0.0;
  const bool fast = waves_on && sampler_ != nullptr && sampler_->Matches(*wave);
  double amax = 0.0, curvature = 0.0;  // m, 1/m (times the ramp)
  if (waves_on) {
    amax = std::abs(wave_scale) * wave->amplitude_m().sum();
    curvature = std::abs(wave_scale) *
                (wave->amplitude_m() * wave->wavenumber_rad_m().square()).sum();
  }
  const double rho_w = waves_on ? wave->options().density_kg_m3 : 0.0;
  const double g_w = waves_on ? wave->options().gravity_m_s2 : 0.0;

  // Samples zeta (m) and/or p_d / (rho g) (m) at the points (earth coordinates) of the lists.
  // Returns the bound on the sampler's tabulation error in zeta (m; 0 when exact).
  const auto sample = [&](const std::vector<double>& px, const std::vector<double>& py,
                          const std::vector<double>& pz, std::vector<double>* zeta,
                          std::vector<double>* head) -> double {
    const int n = static_cast<int>(px.size());
    if (zeta) zeta->assign(px.size(), 0.0);
    if (head) head->assign(px.size(), 0.0);
    if (n == 0 || !waves_on) return 0.0;
    if (fast) {
      return sampler_->Sample(t_s, wave_scale, n, px.data(), py.data(), pz.data(),
                              zeta ? zeta->data() : nullptr, head ? head->data() : nullptr,
                              threads_);
    }
    Eigen::MatrixX3d pts(n, 3);
    for (int i = 0; i < n; ++i) pts.row(i) << px[static_cast<std::size_t>(i)], py[static_cast<std::size_t>(i)], pz[static_cast<std::size_t>(i)];
    waves::WaveKinematicsAtPoints k;
    wave->Evaluate(pts, t_s, &k);
    for (int i = 0; i < n; ++i) {
      const std::size_t j = static_cast<std::size_t>(i);
      if (zeta) (*zeta)[j] = wave_scale * k.elevation_m(i);
      if (head) (*head)[j] = wave_scale * k.dynamic_pressure_pa(i) / (rho_w * g_w);
    }
    return 0.0;
  };

  // Displaced vertices (earth, relative to the earth origin).
  const std::size_t nv = vertices_.size();
  std::vector<double> vx(nv), vy(nv), vz(nv);
  for (std::size_t v = 0; v < nv; ++v) {
    const Eigen::Vector3d e = r * vertices_[v] + origin;
    vx[v] = e.x(), vy[v] = e.y(), vz[v] = e.z();
  }
  // Margin of panel p: curvature * (max edge_u^2 + max edge_v^2) / 8 with the edges' horizontal
  // lengths (displaced): zeta depends on the horizontal position only, so only those bend it.
  const auto margin_of = [&](const PanelData& d) {
    if (curvature == 0.0) return 0.0;
    const auto e2 = [&](int a, int b) {
      const std::size_t i = static_cast<std::size_t>(d.corner[static_cast<std::size_t>(a)]);
      const std::size_t j = static_cast<std::size_t>(d.corner[static_cast<std::size_t>(b)]);
      const double dx = vx[j] - vx[i], dy = vy[j] - vy[i];
      return dx * dx + dy * dy;
    };
    return curvature * (std::max(e2(0, 1), e2(3, 2)) + std::max(e2(0, 3), e2(1, 2))) / 8.0;
  };
  // Pass 1: panels decided by z alone; the corners of the others need zeta.
  const std::size_t np = panels_.size();
  std::vector<PanelState> state(np, PanelState::kUndecided);
  std::vector<int> slot(nv, -1);  // vertex -> index in the zeta list
  std::vector<double> qx, qy, qz;
  for (std::size_t p = 0; p < np; ++p) {
    const PanelData& d = panels_[p];
    double zmin = 1e300, zmax = -1e300;
    for (int c : d.corner) zmin = std::min(zmin, vz[static_cast<std::size_t>(c)]), zmax = std::max(zmax, vz[static_cast<std::size_t>(c)]);
    const double margin = margin_of(d);
    if (zmin > amax) {
      state[p] = PanelState::kDry;
    } else if (zmax <= 0.0 && zmax <= -amax - margin) {
      state[p] = PanelState::kWet;  // (calm water: every panel with zmax <= 0)
    } else if (!waves_on) {
      state[p] = PanelState::kCut;  // calm water: corners on both sides of z = 0
    } else {
      for (int c : d.corner) {
        const std::size_t v = static_cast<std::size_t>(c);
        if (slot[v] >= 0) continue;
        slot[v] = static_cast<int>(qx.size());
        qx.push_back(vx[v]), qy.push_back(vy[v]), qz.push_back(vz[v]);
      }
    }
  }
  std::vector<double> zeta_q;
  const double zeta_error = sample(qx, qy, qz, &zeta_q, nullptr);
  // Pass 2: classify by the local wave; gather the wet centroids and the cut panels' corners.
  std::vector<double> hx, hy, hz;  // p_d points: wet centroids, then cut corners
  std::vector<int> head_slot(nv, -1);
  std::vector<int> centroid_slot(np, -1);
  for (std::size_t p = 0; p < np; ++p) {
    const PanelData& d = panels_[p];
    if (state[p] == PanelState::kUndecided) {
      const double margin = margin_of(d) + zeta_error;
      double fmin = 1e300, fmax = -1e300, zmax = -1e300;
      for (int c : d.corner) {
        const std::size_t v = static_cast<std::size_t>(c);
        const double f = vz[v] - zeta_q[static_cast<std::size_t>(slot[v])];
        fmin = std::min(fmin, f), fmax = std::max(fmax, f), zmax = std::max(zmax, vz[v]);
      }
      state[p] = fmin > margin                    ? PanelState::kDry
                 : (zmax <= 0.0 && fmax <= -margin) ? PanelState::kWet
                                                    : PanelState::kCut;
    }
    if (state[p] == PanelState::kWet && waves_on) {
      const Eigen::Vector3d e = r * d.centroid + origin;
      centroid_slot[p] = static_cast<int>(hx.size());
      hx.push_back(e.x()), hy.push_back(e.y()), hz.push_back(e.z());
    }
  }
  for (std::size_t p = 0; p < np; ++p) {
    if (state[p] != PanelState::kCut || !waves_on) continue;
    for (int c : panels_[p].corner) {
      const std::size_t v = static_cast<std::size_t>(c);
      if (head_slot[v] >= 0) continue;
      head_slot[v] = static_cast<int>(hx.size());
      hx.push_back(vx[v]), hy.push_back(vy[v]), hz.push_back(vz[v]);
    }
  }
  std::vector<double> head_h;
  sample(hx, hy, hz, nullptr, &head_h);

  // Pass 3: accumulate -p (area, moment) in the body frame, in panel order.
  const double rho_g = rho_ * g_;
  // p_d = rho_w g_w head (the field's density, as WaveField's dynamic pressure).
  const double rho_g_w = rho_w * g_w;
  Eigen::Vector3d fb = Eigen::Vector3d::Zero(), mb = Eigen::Vector3d::Zero();
  const Eigen::Vector3d e = r.row(2).transpose();  // z_earth = e . q_body + o_z
  HullPressureSummary sum;
  sum.zeta_points = static_cast<int>(qx.size());
  sum.pressure_points = static_cast<int>(hx.size());
  sum.fast_sampler = fast;
  for (std::size_t p = 0; p < np; ++p) {
    const PanelData& d = panels_[p];
    if (state[p] == PanelState::kDry) {
      ++sum.dry_panels;
      continue;
    }
    if (state[p] == PanelState::kWet) {
      ++sum.wet_panels;
      // Hydrostatic: sum_i rho g z_i (a_i, m_i), z_i = e . q_i + o_z (e = R^T e_z).
      fb += rho_g * (d.area_point * e + origin.z() * d.area_sum);
      mb += rho_g * (d.moment_point * e + origin.z() * d.moment_sum);
      if (waves_on) {
        const double pd = rho_g_w * head_h[static_cast<std::size_t>(centroid_slot[p])];
        fb -= pd * d.area;
        mb -= pd * d.moment;
      }
      continue;
    }
    ++sum.cut_panels;
    std::array<double, 4> cz{}, czeta{}, chead{};
    for (std::size_t k = 0; k < 4; ++k) {
      const std::size_t v = static_cast<std::size_t>(d.corner[k]);
      cz[k] = vz[v];
      if (waves_on) {
        czeta[k] = zeta_q[static_cast<std::size_t>(slot[v])];
        chead[k] = head_h[static_cast<std::size_t>(head_slot[v])];
      }
    }
    for (int i = d.sub_begin; i < d.sub_end; ++i) {
      const SubPiece& s = sub_[static_cast<std::size_t>(i)];
      const std::array<double, 4>& w = s.weight;
      const double z = w[0] * cz[0] + w[1] * cz[1] + w[2] * cz[2] + w[3] * cz[3];
      const double zeta = w[0] * czeta[0] + w[1] * czeta[1] + w[2] * czeta[2] + w[3] * czeta[3];
      double pr = 0.0;
      if (z <= 0.0) {
        if (z <= zeta) {  // else: above a trough, dry
          const double head = w[0] * chead[0] + w[1] * chead[1] + w[2] * chead[2] + w[3] * chead[3];
          pr = -rho_g * z + rho_g_w * head;
        }
      } else if (z < zeta) {
        pr = rho_g * (zeta - z);  // in a crest
      }
      if (pr == 0.0) continue;
      fb -= pr * s.area;
      mb -= pr * s.moment;
    }
  }
  if (summary) *summary = sum;
  Vector6d f;
  f.head<3>() = r * fb;
  f.tail<3>() = r * mb;
  return f;
}

}  // namespace seaway::motion
