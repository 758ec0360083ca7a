#include "core/motion/wave_point_sampler.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace seaway::motion {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kBlock = 64;  // points per block (x, y, z, zeta, head in L1; ~20 blocks for 2 threads)

// cos and sin of an angle in degrees, exact at multiples of 90 deg: the same values as
// WaveField's (so that kx, ky agree to the bit).
void CosSinDeg(double deg, double* c, double* s) {
  const double quarter = deg / 90.0;
  if (quarter == std::round(quarter)) {
    const long long q = static_cast<long long>(std::round(quarter));
    const int m = static_cast<int>(((q % 4) + 4) % 4);
    const double cs[4][2] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
    *c = cs[m][0];
    *s = cs[m][1];
    return;
  }
  *c = std::cos(deg * kPi / 180.0);
  *s = std::sin(deg * kPi / 180.0);
}

inline std::int64_t Bits(double d) {
  std::int64_t i;
  std::memcpy(&i, &d, sizeof i);
  return i;
}
inline double FromBits(std::int64_t i) {
  double d;
  std::memcpy(&d, &i, sizeof d);
  return d;
}

constexpr double kRoundMagic = 6755399441055744.0;  // 1.5 * 2^52: x + magic rounds x to an integer

// cos x for |x| < 2^40 or so (here |x| < ~1e3), absolute error ~2e-16. x = q pi + r, |r| <= pi/2,
// cos x = (-1)^q cos r. pi in three parts (Cephes' DP1..3 times 4): q * kPi1 exact for |q| < 2^27.
inline double FastCos(double x) {
  constexpr double kInvPi = 0.318309886183790671538;
  constexpr double kPi1 = 3.14159250259399414062;
  constexpr double kPi2 = 1.509957883172319270672e-7;
  constexpr double kPi3 = 1.0780605716316238105800e-14;
  const double qm = x * kInvPi + kRoundMagic;
  const std::int64_t parity = Bits(qm) << 63;  // low mantissa bit = parity of q (2^51 is even)
  const double q = qm - kRoundMagic;
  double r = x - q * kPi1;
  r = r - q * kPi2;
  r = r - q * kPi3;
  const double r2 = r * r;
  // Taylor coefficients (-1)^n / (2n)!, n = 0..10; truncation (pi/2)^22 / 22! < 2e-17.
  double c = 1.0 / 2432902008176640000.0;          // 1/20!
  c = c * r2 - 1.0 / 6402373705728000.0;           // 1/18!
  c = c * r2 + 1.0 / 20922789888000.0;             // 1/16!
  c = c * r2 - 1.0 / 87178291200.0;                // 1/14!
  c = c * r2 + 1.0 / 479001600.0;                  // 1/12!
  c = c * r2 - 1.0 / 3628800.0;                    // 1/10!
  c = c * r2 + 1.0 / 40320.0;                      // 1/8!
  c = c * r2 - 1.0 / 720.0;                        // 1/6!
  c = c * r2 + 1.0 / 24.0;                         // 1/4!
  c = c * r2 - 0.5;                                // 1/2!
  c = c * r2 + 1.0;
  return FromBits(Bits(c) ^ parity);
}

// e^x for x in [-700, 700] (clamped), relative error ~2e-16. x = n ln2 + r, |r| <= ln2 / 2.
inline double FastExp(double x) {
  constexpr double kLog2e = 1.44269504088896340736;
  constexpr double kLn2Hi = 6.93147180369123816490e-01;  // fdlibm: n * kLn2Hi exact
  constexpr double kLn2Lo = 1.90821492927058770002e-10;
  x = std::min(std::max(x, -700.0), 700.0);
  const double nm = x * kLog2e + kRoundMagic;
  const std::int64_t n = Bits(nm) - Bits(kRoundMagic);
  const double q = nm - kRoundMagic;
  double r = x - q * kLn2Hi;
  r = r - q * kLn2Lo;
  // Taylor to r^13: truncation 0.347^14 / 14! < 5e-18.
  double p = 1.0 / 6227020800.0;  // 1/13!
  p = p * r + 1.0 / 479001600.0;
  p = p * r + 1.0 / 39916800.0;
  p = p * r + 1.0 / 3628800.0;
  p = p * r + 1.0 / 362880.0;
  p = p * r + 1.0 / 40320.0;
  p = p * r + 1.0 / 5040.0;
  p = p * r + 1.0 / 720.0;
  p = p * r + 1.0 / 120.0;
  p = p * r + 1.0 / 24.0;
  p = p * r + 1.0 / 6.0;
  p = p * r + 0.5;
  p = p * r + 1.0;
  p = p * r + 1.0;
  return p * FromBits((n + 1023) << 52);
}

}  // namespace

absl::StatusOr<WavePointSampler> WavePointSampler::Create(
    const std::vector<waves::WaveComponent>& components, const waves::WaveFieldOptions& options) {
  // Same validation (and error messages) as the field itself.
  absl::StatusOr<waves::WaveField> field = waves::WaveField::Create(components, options);
  if (!field.ok()) return field.status();
  WavePointSampler s;
  const std::size_t n = components.size();
  for (std::vector<double>* v : {&s.a_, &s.k_, &s.kx_, &s.ky_, &s.omega_e_, &s.eps_}) v->resize(n);
  const double g = options.gravity_m_s2;
  for (std::size_t m = 0; m < n; ++m) {
    const waves::WaveComponent& c = components[m];
    double cb = 0.0, sb = 0.0;
    CosSinDeg(c.heading_deg, &cb, &sb);
    const double k = c.omega_rad_s * c.omega_rad_s / g;  // as WaveField::Create
    s.a_[m] = c.amplitude_m;
    s.k_[m] = k;
    s.kx_[m] = k * cb;
    s.ky_[m] = k * sb;
    s.omega_e_[m] = c.omega_rad_s - k * options.speed_m_s * cb;
    s.eps_[m] = c.phase_rad;
    s.amplitude_sum_ += c.amplitude_m;
    s.curvature_sum_ += c.amplitude_m * k * k;
    s.quartic_sum_ += c.amplitude_m * k * k * k * k;
    s.k_max_ = std::max(s.k_max_, k);
    if (m == 0) s.cos_b_ = cb, s.sin_b_ = sb;
  }
  s.long_crested_ = true;
  for (std::size_t m = 0; m < n; ++m) {
    double cb = 0.0, sb = 0.0;
    CosSinDeg(components[m].heading_deg, &cb, &sb);
    if (cb != s.cos_b_ || sb != s.sin_b_) s.long_crested_ = false;
  }
  if (!s.Matches(*field)) {
    return absl::InternalError("wave point sampler: component data differ from WaveField's");
  }
  return s;
}

bool WavePointSampler::Matches(const waves::WaveField& field) const {
  if (field.size() != size()) return false;
  for (int m = 0; m < size(); ++m) {
    const std::size_t i = static_cast<std::size_t>(m);
    if (field.amplitude_m()(m) != a_[i] || field.wavenumber_rad_m()(m) != k_[i] ||
        field.encounter_omega_rad_s()(m) != omega_e_[i] || field.phase_rad()(m) != eps_[i]) {
      return false;
    }
  }
  return true;
}

void WavePointSampler::SampleBlock(const double* phi, int n, const double* x, const double* y,
                                   const double* z, double* zeta, double* head) const {
  for (int p = 0; p < n; ++p) {
    if (zeta) zeta[p] = 0.0;
    if (head) head[p] = 0.0;
  }
  const int mc = size();
  if (zeta && head) {
    for (int m = 0; m < mc; ++m) {
      const double am = a_[m], km = k_[m], kxm = kx_[m], kym = ky_[m], phm = phi[m];
#pragma omp simd
      for (int p = 0; p < n; ++p) {
        const double c = am * FastCos(kxm * x[p] + kym * y[p] + phm);
        zeta[p] += c;
        head[p] += c * FastExp(km * z[p]);
      }
    }
  } else if (head) {
    for (int m = 0; m < mc; ++m) {
      const double am = a_[m], km = k_[m], kxm = kx_[m], kym = ky_[m], phm = phi[m];
#pragma omp simd
      for (int p = 0; p < n; ++p) {
        head[p] += am * FastCos(kxm * x[p] + kym * y[p] + phm) * FastExp(km * z[p]);
      }
    }
  } else if (zeta) {
    for (int m = 0; m < mc; ++m) {
      const double am = a_[m], kxm = kx_[m], kym = ky_[m], phm = phi[m];
#pragma omp simd
      for (int p = 0; p < n; ++p) zeta[p] += am * FastCos(kxm * x[p] + kym * y[p] + phm);
    }
  }
}

namespace {

// I_0(x) .. I_N(x) (x >= 0) times e^{-x}, by Miller's backward recurrence normalised with
// e^x = I_0 + 2 sum_{n>=1} I_n (rescaled against overflow).
void ScaledBesselI(double x, int nmax, double* out) {
  for (int i = 0; i <= nmax; ++i) out[i] = 0.0;
  if (x <= 0.0) {
    out[0] = 1.0;
    return;
  }
  const int start = nmax + 20 + static_cast<int>(2.0 * x);
  double next = 0.0, cur = 1e-280, sum = 0.0;
  for (int k = start; k >= 1; --k) {
    const double prev = next + (2.0 * k / x) * cur;  // I_{k-1}
    next = cur;
    cur = prev;
    if (k - 1 <= nmax) out[k - 1] = cur;
    sum += 2.0 * next;  // 2 I_k
    if (std::abs(cur) > 1e250) {
      cur *= 1e-250, next *= 1e-250, sum *= 1e-250;
      for (int i = 0; i <= nmax; ++i) out[i] *= 1e-250;
    }
  }
  sum += cur;  // + I_0
  for (int i = 0; i <= nmax; ++i) out[i] /= sum;
}

}  // namespace

double WavePointSampler::NodeSpacing() const {
  return std::min(0.25, 2.0 * kPi / (32.0 * std::max(k_max_, 1e-12)));
}

bool WavePointSampler::BuildTable(const std::vector<double>& phi, double time, bool head,
                                  double smin, double smax, double zlo, double zhi,
                                  Table* out) const {
  constexpr int kMaxTerms = 40;
  const int mc = size();
  int terms = 0;  // Chebyshev terms in z
  double zh = 1.0;  // half-width of the z interval (its centre is recomputed by the sampler)
  if (head) {
    zlo = std::floor(zlo * 4.0) / 4.0, zhi = std::ceil(zhi * 4.0) / 4.0 + 0.25;
    zh = 0.5 * (zhi - zlo);
    // Tail of e^{x t} = sum eps_n I_n(x) T_n(t), x <= k_max h: 2 I_{N}(x) ~ 2 (x/2)^N / N!.
    const double xm = k_max_ * zh;
    double term = 2.0;
    for (terms = 1; terms <= kMaxTerms; ++terms) {
      term *= 0.5 * xm / terms;
      if (term < 1e-13) break;
    }
    if (terms > kMaxTerms) return false;
  }
  const double ds = NodeSpacing();
  const double s0 = smin - ds;
  const int nodes = static_cast<int>(std::ceil((smax - smin) / ds)) + 4;
  // Chebyshev coefficients per component: c_mn = eps_n e^{k zhi} [e^{-kh} I_n(kh)].
  const int width = terms;  // c_0 .. c_{terms-1}
  std::vector<double> coef(static_cast<std::size_t>(std::max(width, 1)) * mc);
  if (head) {
    std::vector<double> bi(static_cast<std::size_t>(width));
    for (int m = 0; m < mc; ++m) {
      ScaledBesselI(k_[m] * zh, width - 1, bi.data());
      const double f = std::exp(k_[m] * zhi);  // (a_m enters with the cosines)
      for (int nn = 0; nn < width; ++nn) {
        coef[static_cast<std::size_t>(nn) * mc + m] = (nn == 0 ? 1.0 : 2.0) * f * bi[static_cast<std::size_t>(nn)];
      }
    }
  }
  // Table over the nodes: row 0 zeta, rows 1.. the C_n (node-major within a row).
  const int rows = 1 + (head ? width : 0);
  out->values.assign(static_cast<std::size_t>(rows) * nodes, 0.0);
  // Blocks of 8 nodes: the block's rows stay in L1 (at most 41 x 8 doubles) while the
  // components stream past (a row-at-a-time sweep is bound by stores to L2).
  constexpr int kLanes = 8;
  for (int j0 = 0; j0 < nodes; j0 += kLanes) {
    double acc[kMaxTerms + 1][kLanes] = {};
    double sv[kLanes];
    for (int l = 0; l < kLanes; ++l) sv[l] = s0 + (j0 + l) * ds;
    for (int m = 0; m < mc; ++m) {
      const double km = k_[m], am = a_[m], phm = phi[static_cast<std::size_t>(m)];
      double c[kLanes];
#pragma omp simd
      for (int l = 0; l < kLanes; ++l) c[l] = am * FastCos(km * sv[l] + phm);
      for (int r = 0; r < rows; ++r) {
        const double cf = r == 0 ? 1.0 : coef[static_cast<std::size_t>(r - 1) * mc + m];
#pragma omp simd
        for (int l = 0; l < kLanes; ++l) acc[r][l] += cf * c[l];
      }
    }
    for (int r = 0; r < rows; ++r) {
      for (int l = 0; l < kLanes && j0 + l < nodes; ++l) {
        out->values[static_cast<std::size_t>(r) * nodes + j0 + l] = acc[r][l];
      }
    }
  }
  out->t = time;
  out->head = head;
  out->s0 = s0, out->ds = ds, out->slo = smin, out->shi = smax, out->zlo = zlo, out->zhi = zhi;
  out->nodes = nodes, out->width = width;
  return true;
}

bool WavePointSampler::SampleTabulated(const std::vector<double>& phi, double time, double scale,
                                       int n, const double* x, const double* y, const double* z,
                                       double* zeta, double* head, double* error_bound) const {
  // s of every point, the s-range and (for p_d) the z window.
  std::vector<double> sp(static_cast<std::size_t>(n));
  double smin = 1e300, smax = -1e300, zlo = 1e300, zhi = -1e300;
  for (int p = 0; p < n; ++p) {
    sp[static_cast<std::size_t>(p)] = x[p] * cos_b_ + y[p] * sin_b_;
    smin = std::min(smin, sp[static_cast<std::size_t>(p)]);
    smax = std::max(smax, sp[static_cast<std::size_t>(p)]);
    zlo = std::min(zlo, z[p]), zhi = std::max(zhi, z[p]);
  }
  const bool want_head = head != nullptr;
  ++calls_;
  // A table of this time (to the bit) whose window holds the points, else a new padded one.
  const Table* table = nullptr;
  for (Table& c : tables_) {
    if (c.t == time && c.head == want_head && smin >= c.slo && smax <= c.shi &&
        (!want_head || (zlo >= c.zlo && zhi <= c.zhi))) {
      c.used = calls_;
      table = &c;
      break;
    }
  }
  if (!table) {
    const double ds = NodeSpacing();
    const double pad = kWindowPadNodes * ds;
    if (static_cast<double>(std::ceil((smax - smin + 2.0 * pad) / ds)) + 4.0 > 4.0 * n + 64) {
      return false;  // sparse points: per-point is cheaper
    }
    Table fresh;
    if (!BuildTable(phi, time, want_head, smin - pad, smax + pad, zlo - kWindowPadZ,
                    zhi + kWindowPadZ, &fresh)) {
      return false;
    }
    fresh.used = calls_;
    if (static_cast<int>(tables_.size()) < kCachedTables) {
      tables_.push_back(std::move(fresh));
      table = &tables_.back();
    } else {
      Table* oldest = &tables_[0];
      for (Table& c : tables_) {
        if (c.used < oldest->used) oldest = &c;
      }
      *oldest = std::move(fresh);
      table = oldest;
    }
  }
  const int nodes = table->nodes, width = table->width;
  const double s0 = table->s0, ds = table->ds;
  const double zc = 0.5 * (table->zlo + table->zhi), zh = 0.5 * (table->zhi - table->zlo);
  // Per point: cubic Lagrange in s, Clenshaw in z.
  for (int p = 0; p < n; ++p) {
    const double u = (sp[static_cast<std::size_t>(p)] - s0) / ds;
    int i = static_cast<int>(std::floor(u)) - 1;
    i = std::clamp(i, 0, nodes - 4);
    const double t = u - (i + 1);
    const double w0 = -t * (t - 1) * (t - 2) / 6.0, w1 = (t + 1) * (t - 1) * (t - 2) / 2.0;
    const double w2 = -(t + 1) * t * (t - 2) / 2.0, w3 = (t + 1) * t * (t - 1) / 6.0;
    const auto interp = [&](int row) {
      const double* tr = table->values.data() + static_cast<std::size_t>(row) * nodes + i;
      return w0 * tr[0] + w1 * tr[1] + w2 * tr[2] + w3 * tr[3];
    };
    if (zeta) zeta[p] = scale * interp(0);
    if (head) {
      const double zt = (z[p] - zc) / zh;
      double b1 = 0.0, b2 = 0.0;
      for (int nn = width - 1; nn >= 1; --nn) {
        const double b0 = interp(1 + nn) + 2.0 * zt * b1 - b2;
        b2 = b1, b1 = b0;
      }
      head[p] = scale * (interp(1) + zt * b1 - b2);
    }
  }
  *error_bound = std::abs(scale) * (9.0 / 384.0) * ds * ds * ds * ds * quartic_sum_;
  return true;
}

double WavePointSampler::Sample(double t, double scale, int n, const double* x, const double* y,
                                const double* z, double* zeta, double* head, int threads) const {
  if (n <= 0 || (!zeta && !head)) return 0.0;
  // Time phases eps - omega_e t reduced to [-pi, pi]: q = round(phi / 2 pi), 2 pi in two parts.
  constexpr double kTwoPiHi = 6.28318530717958623200;
  constexpr double kTwoPiLo = 2.44929359829470635445e-16;
  std::vector<double> phi(a_.size());
  for (std::size_t m = 0; m < a_.size(); ++m) {
    const double full = -omega_e_[m] * t + eps_[m];  // as WaveField's phase (kx x + ky y added later)
    const double q = std::nearbyint(full / kTwoPiHi);
    phi[m] = std::fma(-q, kTwoPiHi, full) - q * kTwoPiLo;
  }
  if (long_crested_) {
    double bound = 0.0;
    if (SampleTabulated(phi, t, scale, n, x, y, z, zeta, head, &bound)) return bound;
  }
  const int blocks = (n + kBlock - 1) / kBlock;
#pragma omp parallel for schedule(static) num_threads(std::max(threads, 1)) if (threads > 1 && blocks > 1)
  for (int b = 0; b < blocks; ++b) {
    const int p0 = b * kBlock, len = std::min(kBlock, n - p0);
    SampleBlock(phi.data(), len, x + p0, y + p0, z + p0, zeta ? zeta + p0 : nullptr,
                head ? head + p0 : nullptr);
    for (int p = p0; p < p0 + len; ++p) {
      if (zeta) zeta[p] *= scale;
      if (head) head[p] *= scale;
    }
  }
  return 0.0;
}

}  // namespace seaway::motion
