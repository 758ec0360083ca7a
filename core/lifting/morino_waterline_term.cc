#include "core/lifting/morino_waterline_term.h"

#include <algorithm>
#include <cmath>
#include <thread>

#include "absl/strings/str_format.h"
#include "core/lifting/wake_geometry.h"

namespace seaway::lifting {
namespace {

constexpr double kFourPi = 4.0 * 3.14159265358979323846;

}  // namespace

absl::StatusOr<MorinoWaterlineTerm> MorinoWaterlineTerm::Build(const mesh::PanelMesh& body,
                                                               const MorinoWaterlineOptions& o) {
  if (!(o.speed_m_s > 0.0 && o.speed_m_s <= 100.0) ||
      !(o.time_step_s > 0.0 && o.time_step_s <= 100.0) || o.lags < 1 || o.lags > 100000 ||
      !(o.gravity_m_s2 > 0.0 && o.gravity_m_s2 <= 100.0) || o.threads < 0 || o.threads > 1024 ||
      !(o.tolerance >= 1e-12 && o.tolerance <= 0.1)) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "Morino waterline term: U = %g m/s (0, 100], dt = %g s (0, 100], K = %d [1, 100000], g = "
        "%g (0, 100], tolerance %g [1e-12, 0.1], threads %d [0, 1024]: out of range",
        o.speed_m_s, o.time_step_s, o.lags, o.gravity_m_s2, o.tolerance, o.threads));
  }
  absl::StatusOr<std::vector<bem::WaterlineSegment>> found =
      bem::FindWaterlineSegments(body, o.speed_m_s, o.gravity_m_s2);
  if (!found.ok()) return found.status();
  MorinoWaterlineTerm t;
  t.n_ = body.panel_count();
  t.lags_ = o.lags;
  t.speed_ = o.speed_m_s;
  t.dt_ = o.time_step_s;
  t.gravity_ = o.gravity_m_s2;
  t.segments_ = std::move(*found);
  const int n = t.n_, w_count = t.segments();
  const SurfaceGradient gradient(body, 1.0);
  for (const bem::WaterlineSegment& s : t.segments_) {
    t.gradient_.push_back(gradient.terms(s.source_panel));
    // The waterline's normal from the panel's (the surface normal's horizontal part is normal to
    // the waterline of the smooth surface; both point into the fluid), the tangent's x-component
    // signed along the segment's direction; the segment's own normal is a polyline's and
    // zig-zags where a clip moved vertices onto z = 0.
    const Eigen::Vector3d& pn = body.geometry()[static_cast<std::size_t>(s.source_panel)].normal;
    Eigen::Vector2d normal(pn.x(), pn.y());
    normal = normal.norm() > 1e-3 ? Eigen::Vector2d(normal.normalized()) : s.normal;
    t.normal_.push_back(normal);
    t.tangent_x_.push_back(normal.dot(s.normal) >= 0.0 ? normal.y() : -normal.y());
  }
  // The chain: b follows a when a's end is b's start (panels are oriented alike).
  t.next_.assign(static_cast<std::size_t>(w_count), -1);
  t.previous_.assign(static_cast<std::size_t>(w_count), -1);
  double size = 0.0;
  for (const Eigen::Vector3d& v : body.vertices()) size = std::max(size, v.cwiseAbs().maxCoeff());
  for (int a = 0; a < w_count; ++a) {
    for (int b = 0; b < w_count; ++b) {
      const auto& sa = t.segments_[static_cast<std::size_t>(a)];
      const auto& sb = t.segments_[static_cast<std::size_t>(b)];
      if (a != b && (sa.end - sb.start).norm() <= 1e-9 * size) {
        t.next_[static_cast<std::size_t>(a)] = b;
        t.previous_[static_cast<std::size_t>(b)] = a;
      }
    }
  }
  t.potential_.assign(static_cast<std::size_t>(o.lags) + 1, Eigen::MatrixXd());
  t.normal_gradient_.assign(static_cast<std::size_t>(o.lags) + 1, Eigen::MatrixXd());
  for (int m = 1; m <= o.lags; ++m) {
    t.potential_[static_cast<std::size_t>(m)] = Eigen::MatrixXd::Zero(n, w_count);
    t.normal_gradient_[static_cast<std::size_t>(m)] = Eigen::MatrixXd::Zero(n, w_count);
  }
  if (w_count == 0) return t;
  const bool mirror = body.symmetry().about_y0;
  green::TransientSegmentOptions so;
  so.tolerance = o.tolerance;
  const int threads = o.threads > 0 ? o.threads
                                    : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  ParallelFor(n, threads, [&](int i) {
    const Eigen::Vector3d p = body.geometry()[static_cast<std::size_t>(i)].centroid;
    for (int m = 1; m <= o.lags; ++m) {
      const double lag = m * o.time_step_s;
      const Eigen::Vector2d offset(o.speed_m_s * lag, 0.0);
      for (int w = 0; w < w_count; ++w) {
        const bem::WaterlineSegment& s = t.segments_[static_cast<std::size_t>(w)];
        const Eigen::Vector2d& nh = t.normal_[static_cast<std::size_t>(w)];
        const Eigen::Vector3d normal(nh.x(), nh.y(), 0.0);
        const green::TransientSegmentIntegrals r =
            green::IntegrateTransientSegment(s.start, s.end, p, offset, lag, o.gravity_m_s2, so);
        double potential = r.potential, normal_gradient = normal.dot(r.gradient);
        if (mirror) {
          const green::TransientSegmentIntegrals q = green::IntegrateTransientSegment(
              MirrorY(s.start), MirrorY(s.end), p, offset, lag, o.gravity_m_s2, so);
          potential += q.potential;
          normal_gradient += MirrorY(normal).dot(q.gradient);
        }
        t.potential_[static_cast<std::size_t>(m)](i, w) = potential;
        t.normal_gradient_[static_cast<std::size_t>(m)](i, w) = normal_gradient;
      }
    }
  });
  return t;
}

int MorinoWaterlineTerm::chain_ends() const {
  int ends = 0;
  for (int w = 0; w < segments(); ++w) {
    ends += (next_[static_cast<std::size_t>(w)] < 0 ? 1 : 0) + (previous_[static_cast<std::size_t>(w)] < 0 ? 1 : 0);
  }
  return ends;
}

absl::Status MorinoWaterlineTerm::CheckWeights(const std::vector<double>& c) const {
  if (static_cast<int>(c.size()) != lags_ + 1) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "Morino waterline term: %d lag weights, expected K + 1 = %d", static_cast<int>(c.size()), lags_ + 1));
  }
  for (double v : c) {
    if (!std::isfinite(v)) return absl::InvalidArgumentError("Morino waterline term: a lag weight is not finite");
  }
  return absl::OkStatus();
}

Eigen::MatrixXd MorinoWaterlineTerm::LagSum(const std::vector<Eigen::MatrixXd>& x,
                                            const std::vector<double>& c) const {
  Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(n_, segments());
  for (int m = 1; m <= lags_; ++m) sum += c[static_cast<std::size_t>(m)] * x[static_cast<std::size_t>(m)];
  return dt_ * sum;
}

absl::StatusOr<Eigen::MatrixXd> MorinoWaterlineTerm::SteadyDoubletMatrix(const std::vector<double>& c) const {
  if (absl::Status st = CheckWeights(c); !st.ok()) return st;
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(n_, n_);
  if (segments() == 0) return out;
  const Eigen::MatrixXd g = LagSum(potential_, c), gn = LagSum(normal_gradient_, c);
  const double scale = speed_ * speed_ / gravity_ / kFourPi;
  // f_w / mu_j(w) = scale N_1 t_x.
  auto f_weight = [&](int w) {
    return scale * normal_[static_cast<std::size_t>(w)].x() * tangent_x_[static_cast<std::size_t>(w)];
  };
  for (int a = 0; a < segments(); ++a) {
    const bem::WaterlineSegment& s = segments_[static_cast<std::size_t>(a)];
    const double n1 = scale * normal_[static_cast<std::size_t>(a)].x();
    // G phi_x (the n_1 sigma part of phi_x is SteadySourceTerm's) and phi N_1 dG/dnu_p.
    for (const GradientTerm& term : gradient_[static_cast<std::size_t>(a)]) {
      out.col(term.panel) += n1 * term.weight.x() * g.col(a);
    }
    out.col(s.source_panel) += n1 * normal_[static_cast<std::size_t>(a)].x() * gn.col(a);
    // phi N_1 t_x dG/ds_p by parts: -(f_a - f_b) G(node) at a's end, -f G(end) / +f G(start)
    // at the chain's ends.
    const int b = next_[static_cast<std::size_t>(a)];
    if (b >= 0) {
      const bem::WaterlineSegment& sb = segments_[static_cast<std::size_t>(b)];
      const Eigen::VectorXd node = (g.col(a) + g.col(b)) / (s.length_m + sb.length_m);
      out.col(s.source_panel) -= f_weight(a) * node;
      out.col(sb.source_panel) += f_weight(b) * node;
    } else {
      out.col(s.source_panel) -= f_weight(a) * g.col(a) / s.length_m;
    }
    if (previous_[static_cast<std::size_t>(a)] < 0) {
      out.col(s.source_panel) += f_weight(a) * g.col(a) / s.length_m;
    }
  }
  return out;
}

absl::StatusOr<Eigen::VectorXd> MorinoWaterlineTerm::SteadySourceTerm(const std::vector<double>& c,
                                                                      const Eigen::VectorXd& sigma) const {
  if (absl::Status st = CheckWeights(c); !st.ok()) return st;
  if (sigma.size() != n_ || !sigma.allFinite()) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "Morino waterline term: sigma has %d values (finite ones expected, one per body panel: %d)",
        static_cast<int>(sigma.size()), n_));
  }
  if (segments() == 0) return Eigen::VectorXd::Zero(n_);
  Eigen::VectorXd line(segments());
  for (int w = 0; w < segments(); ++w) {
    const bem::WaterlineSegment& s = segments_[static_cast<std::size_t>(w)];
    line[w] = normal_[static_cast<std::size_t>(w)].x() * s.n1 * sigma[s.source_panel];
  }
  return Eigen::VectorXd(speed_ * speed_ / gravity_ / kFourPi * (LagSum(potential_, c) * line));
}

}  // namespace seaway::lifting
