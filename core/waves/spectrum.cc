#include "core/waves/spectrum.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "absl/strings/str_format.h"
#include "core/waves/quadrature.h"
#include "core/waves/wave_component.h"

namespace seaway::waves {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kSigmaBelow = 0.07;  // JONSWAP peak width for omega <= omega_p
constexpr double kSigmaAbove = 0.09;  // and above
// The peak enhancement gamma^r - 1 is dropped beyond |x - 1| = kSpan sigma: r = exp(-98) there,
// so gamma^r - 1 <= r ln 10 < 1e-42, far below rounding of the 1/5 it is added to.
constexpr double kSpan = 14.0;
// Gauss-Legendre panels over each full side of the peak (0.98 and 1.26 in x, so panels of
// 0.04-0.05, about 0.6 sigma). Measured: the enhancement integral is converged to rounding
// (1e-16 relative) from 12 panels on for gamma 1.5, 3.3 and 10; 24 leaves a factor 2 of margin.
// m0 agrees with an independent quadrature to 2e-14 (tests/verification/
// wave_spectrum_moments_test.cc).
constexpr int kPanelsPerSide = 24;
// Below x = 0.2, 5/4 x^-4 > 781 and exp(-5/4 x^-4) underflows to 0.
constexpr double kShapeCutoffX = 0.2;

// x^-5 exp(-5/4 x^-4), the Pierson-Moskowitz shape.
double PmShape(double x) {
  if (x < kShapeCutoffX) return 0.0;
  const double x4 = x * x * x * x;
  return std::exp(-1.25 / x4) / (x4 * x);
}

double PeakExponent(double x) {
  const double sigma = x <= 1.0 ? kSigmaBelow : kSigmaAbove;
  const double d = (x - 1.0) / sigma;
  return std::exp(-0.5 * d * d);
}

// int_{x_lo}^{x_hi} PmShape dx = (1/5) (exp(-5/4 x_hi^-4) - exp(-5/4 x_lo^-4)), written so that
// both tails keep their relative accuracy.
double PmShapeIntegral(double x_lo, double x_hi) {
  const double u_lo = x_lo > 0.0 ? 1.25 / std::pow(x_lo, 4) : kInf;
  const double u_hi = std::isinf(x_hi) ? 0.0 : 1.25 / std::pow(x_hi, 4);
  // e^{-u_hi} - e^{-u_lo} = -e^{-u_hi} expm1(u_hi - u_lo), u_hi <= u_lo.
  return -0.2 * std::exp(-u_hi) * std::expm1(u_hi - u_lo);
}

absl::Status CheckRange(const char* spectrum, const char* field, double value, double lo_open,
                        double hi, const char* unit) {
  if (value > lo_open && value <= hi) return absl::OkStatus();
  return absl::InvalidArgumentError(absl::StrFormat("%s spectrum: %s = %g must be in (%g, %g]%s",
                                                    spectrum, field, value, lo_open, hi, unit));
}

// The point in [lo, hi] where below(x) turns from true to false (below is monotone), by
// bisection to 1e-13 relative.
template <typename Below>
double Bisect(double lo, double hi, const Below& below) {
  for (int i = 0; i < 200 && hi - lo > 1e-13 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (below(mid) ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

absl::StatusOr<Spectrum> Spectrum::Parametric(SpectrumKind kind, const char* name, double hs_m,
                                              double omega_p, double gamma) {
  Spectrum s;
  s.kind_ = kind;
  s.m0_ = hs_m * hs_m / 16.0;
  s.omega_p_ = omega_p;
  s.gamma_ = gamma;
  s.shape_integral_ = s.ShapeIntegralBetween(0.0, kInf);
  if (!(s.shape_integral_ > 0.0) || !std::isfinite(s.shape_integral_)) {
    return absl::InternalError(absl::StrFormat("%s spectrum: shape integral %g for gamma = %g",
                                               name, s.shape_integral_, gamma));
  }
  return s;
}

absl::StatusOr<Spectrum> Spectrum::Jonswap(double hs_m, double tp_s, double gamma) {
  if (absl::Status st = CheckRange("JONSWAP", "hs_m", hs_m, 0.0, kMaxSignificantHeightM, " m");
      !st.ok()) {
    return st;
  }
  if (absl::Status st = CheckRange("JONSWAP", "tp_s", tp_s, 0.0, kMaxPeriodS, " s"); !st.ok()) {
    return st;
  }
  if (!(gamma >= kMinGamma && gamma <= kMaxGamma)) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "JONSWAP spectrum: gamma = %g must be in [%g, %g]", gamma, kMinGamma, kMaxGamma));
  }
  return Parametric(SpectrumKind::kJonswap, "JONSWAP", hs_m, 2.0 * kPi / tp_s, gamma);
}

absl::StatusOr<Spectrum> Spectrum::PiersonMoskowitz(double hs_m, double tp_s) {
  const char* name = "Pierson-Moskowitz";
  if (absl::Status st = CheckRange(name, "hs_m", hs_m, 0.0, kMaxSignificantHeightM, " m");
      !st.ok()) {
    return st;
  }
  if (absl::Status st = CheckRange(name, "tp_s", tp_s, 0.0, kMaxPeriodS, " s"); !st.ok()) {
    return st;
  }
  return Parametric(SpectrumKind::kPiersonMoskowitz, name, hs_m, 2.0 * kPi / tp_s, 1.0);
}

absl::StatusOr<Spectrum> Spectrum::Bretschneider(double hs_m, double period_s,
                                                 SpectrumPeriod period) {
  const char* name = "Bretschneider";
  if (absl::Status st = CheckRange(name, "hs_m", hs_m, 0.0, kMaxSignificantHeightM, " m");
      !st.ok()) {
    return st;
  }
  if (absl::Status st = CheckRange(name, "period_s", period_s, 0.0, kMaxPeriodS, " s"); !st.ok()) {
    return st;
  }
  // B^(1/4) of S = A omega^-5 exp(-B omega^-4); omega_p = (B / (5/4))^(1/4).
  double b_quarter = 0.0;
  switch (period) {
    case SpectrumPeriod::kPeak:
      b_quarter = std::pow(1.25, 0.25) * 2.0 * kPi / period_s;
      break;
    case SpectrumPeriod::kMean:
      b_quarter = 2.0 * kPi / (period_s * std::tgamma(0.75));
      break;
    case SpectrumPeriod::kZeroCrossing:
      b_quarter = 2.0 * std::pow(kPi, 0.75) / period_s;
      break;
  }
  return Parametric(SpectrumKind::kBretschneider, name, hs_m, b_quarter / std::pow(1.25, 0.25),
                    1.0);
}

absl::StatusOr<Spectrum> Spectrum::FromTable(std::vector<double> omega, std::vector<double> density,
                                             const std::string& source) {
  const int rows = static_cast<int>(omega.size());
  if (omega.size() != density.size()) {
    return absl::InvalidArgumentError(
        absl::StrFormat("%s: %d omega values but %d densities", source, rows, density.size()));
  }
  if (rows < kMinTableRows || rows > kMaxTableRows) {
    return absl::InvalidArgumentError(
        absl::StrFormat("%s: %d rows; a spectrum table needs %d..%d rows", source, rows,
                        kMinTableRows, kMaxTableRows));
  }
  Spectrum s;
  s.kind_ = SpectrumKind::kTable;
  double peak = -1.0;
  for (int i = 0; i < rows; ++i) {
    const double w = omega[static_cast<std::size_t>(i)];
    const double d = density[static_cast<std::size_t>(i)];
    if (!std::isfinite(w) || w < 0.0) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "%s: row %d: omega = %g rad/s must be finite and >= 0", source, i + 1, w));
    }
    if (i > 0 && !(w > omega[static_cast<std::size_t>(i - 1)])) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "%s: row %d: omega = %g rad/s is not greater than the previous row's %g (omega must "
          "increase strictly)",
          source, i + 1, w, omega[static_cast<std::size_t>(i - 1)]));
    }
    if (!std::isfinite(d) || d < 0.0) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "%s: row %d: S = %g m^2 s/rad must be finite and >= 0", source, i + 1, d));
    }
    if (i > 0) {
      s.m0_ += 0.5 * (d + density[static_cast<std::size_t>(i - 1)]) *
               (w - omega[static_cast<std::size_t>(i - 1)]);
    }
    if (d > peak) {
      peak = d;
      s.omega_p_ = w;
    }
  }
  if (!(s.m0_ > 0.0)) {
    return absl::InvalidArgumentError(
        absl::StrFormat("%s: every S is 0 (the table has no energy)", source));
  }
  s.table_omega_ = std::move(omega);
  s.table_density_ = std::move(density);
  return s;
}

double Spectrum::ShapeIntegralBetween(double x_lo, double x_hi) const {
  double sum = PmShapeIntegral(x_lo, x_hi);
  if (gamma_ == 1.0) return sum;
  const double log_gamma = std::log(gamma_);
  const auto enhancement = [log_gamma](double x) {
    return PmShape(x) * std::expm1(log_gamma * PeakExponent(x));
  };
  const double sides[2][2] = {{1.0 - kSpan * kSigmaBelow, 1.0}, {1.0, 1.0 + kSpan * kSigmaAbove}};
  for (const auto& side : sides) {
    const double a = std::max(x_lo, side[0]);
    const double b = std::min(x_hi, side[1]);
    if (!(b > a)) continue;
    const int panels = std::max(
        1, static_cast<int>(std::ceil(kPanelsPerSide * (b - a) / (side[1] - side[0]) - 1e-9)));
    sum += internal::IntegrateComposite(enhancement, a, b, panels);
  }
  return sum;
}

double Spectrum::Density(double omega) const {
  if (!(omega > 0.0)) return 0.0;
  if (kind_ != SpectrumKind::kTable) {
    const double x = omega / omega_p_;
    double shape = PmShape(x);
    if (gamma_ != 1.0) shape *= std::pow(gamma_, PeakExponent(x));
    return m0_ / (omega_p_ * shape_integral_) * shape;
  }
  const std::vector<double>& w = table_omega_;
  if (omega < w.front() || omega > w.back()) return 0.0;
  const auto upper = std::upper_bound(w.begin(), w.end(), omega);
  if (upper == w.end()) return table_density_.back();
  const std::size_t i = static_cast<std::size_t>(upper - w.begin());  // w[i-1] <= omega < w[i]
  const double t = (omega - w[i - 1]) / (w[i] - w[i - 1]);
  return (1.0 - t) * table_density_[i - 1] + t * table_density_[i];
}

Eigen::ArrayXd Spectrum::Density(const Eigen::ArrayXd& omega) const {
  Eigen::ArrayXd out(omega.size());
  for (Eigen::Index i = 0; i < omega.size(); ++i) out(i) = Density(omega(i));
  return out;
}

double Spectrum::Integral(double lo, double hi) const {
  lo = std::max(lo, 0.0);
  if (!(hi > lo)) return 0.0;
  if (kind_ != SpectrumKind::kTable) {
    return m0_ / shape_integral_ * ShapeIntegralBetween(lo / omega_p_, hi / omega_p_);
  }
  // Exact integral of the piecewise-linear interpolant over [lo, hi].
  const std::vector<double>& w = table_omega_;
  double sum = 0.0;
  for (std::size_t i = 1; i < w.size(); ++i) {
    const double a = std::max(lo, w[i - 1]);
    const double b = std::min(hi, w[i]);
    if (!(b > a)) continue;
    sum += 0.5 * (Density(a) + Density(b)) * (b - a);
  }
  return sum;
}

double Spectrum::SignificantWaveHeight() const { return 4.0 * std::sqrt(m0_); }

double Spectrum::FrequencyBelow(double fraction) const {
  const double target = fraction * m0_;
  double lo = kind_ == SpectrumKind::kTable ? table_omega_.front() : 0.0;
  double hi = kind_ == SpectrumKind::kTable ? table_omega_.back() : omega_p_;
  while (kind_ != SpectrumKind::kTable && Integral(0.0, hi) < target && hi < 1e6) hi *= 2.0;
  return Bisect(lo, hi, [&](double w) { return Integral(0.0, w) < target; });
}

double Spectrum::FrequencyAbove(double fraction) const {
  const double target = fraction * m0_;
  double lo = kind_ == SpectrumKind::kTable ? table_omega_.front() : 0.0;
  double hi = kind_ == SpectrumKind::kTable ? table_omega_.back() : omega_p_;
  while (kind_ != SpectrumKind::kTable && Integral(hi, kInf) > target && hi < 1e6) hi *= 2.0;
  return Bisect(lo, hi, [&](double w) { return Integral(w, kInf) > target; });
}

}  // namespace seaway::waves
