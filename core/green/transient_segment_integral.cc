#include "core/green/transient_segment_integral.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "absl/strings/str_format.h"
#include "core/green/transient_green_function.h"

namespace seaway::green {
namespace {

bool InRange(double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; }

// Gauss-Kronrod 15-point rule on [-1, 1] (abscissae of the 7-point Gauss-Legendre rule at the
// odd positions 1, 3, 5 and the centre 7). Standard constants (Kronrod 1965; Piessens et al.,
// QUADPACK 1983); checked when written: K15 integrates x^k exactly (to 1e-16) up to k = 22 and
// G7 up to k = 13.
constexpr std::array<double, 8> kXgk = {
    0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
    0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
    0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
    0.207784955007898467600689403773245, 0.000000000000000000000000000000000};
constexpr std::array<double, 8> kWgk = {
    0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
    0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
    0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
    0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
// Gauss weights of the nodes kXgk[1], kXgk[3], kXgk[5], kXgk[7].
constexpr std::array<double, 4> kWg = {
    0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
    0.381830050505118944950369775488975, 0.417959183673469387755102040816327};

// The eight integrated scalars: potential, gradient (3), potential_t, gradient_t (3); and the
// four envelope scales.
struct Values {
  std::array<double, 8> f{};
  std::array<double, 4> e{};
};

struct Geometry {
  double ax, ay, az, bx, by, bz;  // segment ends, m (z <= 0)
  double length;                  // m (3D)
  double px, py, pz;              // field point shifted by the offset: (x_p + dx, y_p + dy, z_p)
  double t, g;
};

// The integrand at parameter s in [0, 1] (q = a + s (b - a)), times nothing (dl = length ds is
// applied by the caller).
void Integrand(const Geometry& geo, double s, Values* out) {
  const double qx = geo.ax + s * (geo.bx - geo.ax);
  const double qy = geo.ay + s * (geo.by - geo.ay);
  const double zz = geo.pz + geo.az + s * (geo.bz - geo.az);  // Z = z_p + z_q
  const double dx = geo.px - qx;
  const double dy = geo.py - qy;
  const double r = std::hypot(dx, dy);
  const TransientGreen k = EvaluateTransientGreenFunction(r, zz, geo.t, geo.g);
  const double cx = r > 0.0 ? dx / r : 0.0;
  const double cy = r > 0.0 ? dy / r : 0.0;
  std::array<double, 8>& f = out->f;
  f[0] = k.G;
  f[1] = k.G_R * cx;
  f[2] = k.G_R * cy;
  f[3] = k.G_Z;
  f[4] = k.G_t;
  f[5] = k.G_Rt * cx;
  f[6] = k.G_Rt * cy;
  f[7] = k.G_Zt;
  const double grad2 = k.G_R * k.G_R + k.G_Z * k.G_Z;
  const double gradt2 = k.G_Rt * k.G_Rt + k.G_Zt * k.G_Zt;
  std::array<double, 4>& e = out->e;
  if (geo.t > 0.0) {
    // Envelope of the oscillation in t (transient_panel_integral.h): omega = the local angular
    // frequency g t R / (2 r'^2), floored at 1/t.
    const double rp2 = r * r + zz * zz;
    const double omega = std::max(geo.g * geo.t * r / (2.0 * rp2), 1.0 / geo.t);
    e[0] = std::sqrt(k.G * k.G + (k.G_t / omega) * (k.G_t / omega));
    e[1] = std::sqrt(grad2 + gradt2 / (omega * omega));
    e[2] = std::sqrt(k.G_t * k.G_t + (k.G_tt / omega) * (k.G_tt / omega));
    e[3] = std::sqrt(gradt2 + omega * omega * grad2);
  } else {
    e[0] = std::abs(k.G);
    e[1] = std::sqrt(grad2);
    e[2] = std::abs(k.G_t);
    e[3] = std::sqrt(gradt2);
  }
}

struct Interval {
  double s0 = 0.0, s1 = 0.0;
  Values k15;                   // K15 integral over the interval (times length)
  std::array<double, 4> err{};  // |K15 - G7| per output group
};

// Error norms per output group from the difference of the two rules.
std::array<double, 4> GroupErrors(const std::array<double, 8>& d) {
  return {std::abs(d[0]), std::sqrt(d[1] * d[1] + d[2] * d[2] + d[3] * d[3]), std::abs(d[4]),
          std::sqrt(d[5] * d[5] + d[6] * d[6] + d[7] * d[7])};
}

void RuleOnInterval(const Geometry& geo, Interval* iv, int* evaluations) {
  const double c = 0.5 * (iv->s0 + iv->s1);
  const double h = 0.5 * (iv->s1 - iv->s0);
  const double scale = h * geo.length;  // ds -> dl
  Values k15, g7, v;
  for (int n = 0; n < 8; ++n) {
    const int count = n == 7 ? 1 : 2;
    for (int side = 0; side < count; ++side) {
      const double x = side == 0 ? c + h * kXgk[n] : c - h * kXgk[n];
      Integrand(geo, x, &v);
      ++*evaluations;
      for (int q = 0; q < 8; ++q) k15.f[q] += kWgk[n] * v.f[q];
      for (int q = 0; q < 4; ++q) k15.e[q] += kWgk[n] * v.e[q];
      if (n % 2 == 1) {
        const double w = kWg[n / 2];
        for (int q = 0; q < 8; ++q) g7.f[q] += w * v.f[q];
      }
    }
  }
  std::array<double, 8> diff;
  for (int q = 0; q < 8; ++q) {
    k15.f[q] *= scale;
    diff[q] = k15.f[q] - g7.f[q] * scale;
  }
  for (int q = 0; q < 4; ++q) k15.e[q] *= scale;
  iv->k15 = k15;
  iv->err = GroupErrors(diff);
}

}  // namespace

absl::Status TransientSegmentOptions::Validate() const {
  if (!InRange(tolerance, 1e-12, 0.1)) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "TransientSegmentOptions.tolerance = %g: must be finite and in [1e-12, 0.1]", tolerance));
  }
  if (max_intervals < 1 || max_intervals > 4096) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "TransientSegmentOptions.max_intervals = %d: must be in [1, 4096]", max_intervals));
  }
  return absl::OkStatus();
}

TransientSegmentIntegrals IntegrateTransientSegment(const Eigen::Vector3d& start,
                                                    const Eigen::Vector3d& end,
                                                    const Eigen::Vector3d& field_point,
                                                    const Eigen::Vector2d& offset, double t,
                                                    double g,
                                                    const TransientSegmentOptions& options,
                                                    TransientSegmentSummary* summary) {
  TransientSegmentIntegrals result;
  TransientSegmentSummary local;
  TransientSegmentSummary& sum = summary ? *summary : local;
  sum = TransientSegmentSummary{};
  const double length = (end - start).norm();
  // Ends above z = 0 by round-off (a panel's top edge on the surface after projection onto
  // its mean plane) count as on it; further up is outside the fluid.
  const double on_surface = 1e-9 * length;
  if (!(t >= 0.0) || !(length > 0.0) || !(field_point.z() < 0.0) || !(g > 0.0) ||
      !(start.z() <= on_surface) || !(end.z() <= on_surface)) {
    return result;
  }

  Geometry geo{start.x(), start.y(), std::min(start.z(), 0.0), end.x(), end.y(),
               std::min(end.z(), 0.0), length,
               field_point.x() + offset.x(), field_point.y() + offset.y(), field_point.z(), t, g};

  // A-priori split (transient_panel_integral.h): the kernel's phase g t^2 R / (4 r'^2) changes
  // at most at the rate kappa = g t^2 / (4 r'^2) per metre; its prefactors vary on the length r'.
  // r' is the distance from the shifted field point to the image segment (x_q, y_q, -z_q).
  const Eigen::Vector3d p(geo.px, geo.py, geo.pz);
  const Eigen::Vector3d ia(geo.ax, geo.ay, -geo.az), ib(geo.bx, geo.by, -geo.bz);
  const Eigen::Vector3d u = (ib - ia) / length;
  const double along = std::clamp((p - ia).dot(u), 0.0, length);
  const double rmin2 = (p - (ia + along * u)).squaredNorm();
  const double rmax2 = std::max((p - ia).squaredNorm(), (p - ib).squaredNorm());
  const double z_min = std::abs(geo.pz + std::max(geo.az, geo.bz));  // |Z| at its smallest
  double theta = length * g * t * t / (4.0 * rmin2);
  // The wave part is below e^-50 of its undamped size everywhere on the segment: only the
  // smooth algebraic part remains.
  if (z_min * g * t * t / (4.0 * rmax2) > 50.0) theta = 0.0;
  const double rho = length / std::sqrt(rmin2);
  const int cap = options.max_intervals;
  int initial = static_cast<int>(std::ceil(std::max(theta / 6.0, rho / 1.5)));
  initial = std::clamp(initial, 1, std::max(1, cap / 2));

  // Work list (on the heap: up to 4096 intervals).
  std::vector<Interval> ivs(static_cast<std::size_t>(initial));
  for (int n = 0; n < initial; ++n) {
    ivs[n].s0 = static_cast<double>(n) / initial;
    ivs[n].s1 = static_cast<double>(n + 1) / initial;
    RuleOnInterval(geo, &ivs[n], &sum.kernel_evaluations);
  }
  const double tol = options.tolerance;
  for (;;) {
    std::array<double, 4> total_err{}, total_scale{};
    for (const Interval& iv : ivs) {
      for (int q = 0; q < 4; ++q) {
        total_err[q] += iv.err[q];
        total_scale[q] += iv.k15.e[q];
      }
    }
    bool done = true;
    for (int q = 0; q < 4; ++q) {
      if (total_err[q] > tol * total_scale[q]) done = false;
    }
    if (done) break;
    if (static_cast<int>(ivs.size()) >= cap) {
      sum.capped = true;
      break;
    }
    // Split the interval with the largest error relative to the scales.
    std::size_t worst = 0;
    double worst_rate = -1.0;
    for (std::size_t n = 0; n < ivs.size(); ++n) {
      double rate = 0.0;
      for (int q = 0; q < 4; ++q) {
        if (total_scale[q] > 0.0) rate = std::max(rate, ivs[n].err[q] / total_scale[q]);
      }
      if (rate > worst_rate) {
        worst_rate = rate;
        worst = n;
      }
    }
    Interval right;
    const double mid = 0.5 * (ivs[worst].s0 + ivs[worst].s1);
    right.s0 = mid;
    right.s1 = ivs[worst].s1;
    ivs[worst].s1 = mid;
    RuleOnInterval(geo, &ivs[worst], &sum.kernel_evaluations);
    RuleOnInterval(geo, &right, &sum.kernel_evaluations);
    ivs.push_back(right);
  }
  sum.intervals = static_cast<int>(ivs.size());
  // Sum in parameter order (deterministic).
  std::sort(ivs.begin(), ivs.end(),
            [](const Interval& a, const Interval& b) { return a.s0 < b.s0; });
  std::array<double, 8> total{};
  for (const Interval& iv : ivs) {
    for (int q = 0; q < 8; ++q) total[q] += iv.k15.f[q];
  }
  result.potential = total[0];
  result.gradient = Eigen::Vector3d(total[1], total[2], total[3]);
  result.potential_t = total[4];
  result.gradient_t = Eigen::Vector3d(total[5], total[6], total[7]);
  return result;
}

}  // namespace seaway::green
