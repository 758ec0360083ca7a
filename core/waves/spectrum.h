#pragma once
// Wave energy spectra S(omega): one-sided, in m^2 s/rad, of the wave frequency omega (rad/s),
// with variance m0 = int_0^inf S d omega (m^2) and significant height Hs = 4 sqrt(m0).
//
// Parametric shapes (x = omega / omega_p, omega_p = 2 pi / Tp):
//   S(omega) = m0 / (omega_p I(gamma)) * x^-5 exp(-5/4 x^-4) gamma^r(x),
//   r(x) = exp(-(x - 1)^2 / (2 sigma^2)),  sigma = 0.07 for x <= 1, 0.09 for x > 1,
//   I(gamma) = int_0^inf x^-5 exp(-5/4 x^-4) gamma^r(x) dx,   m0 = Hs^2 / 16.
// I(gamma) = 1/5 + int x^-5 exp(-5/4 x^-4) (gamma^r - 1) dx: the first term is exact, the second
// is computed by composite 16-point Gauss-Legendre on each side of x = 1 (where sigma jumps)
// out to |x - 1| = 14 sigma (gamma^r - 1 < 1e-42 beyond), so m0 = Hs^2 / 16 to rounding; no
// Goda-type approximate factor is used.
// - JONSWAP(Hs, Tp, gamma), gamma in [1, 10]. The maximum is at omega_p exactly (both factors are
//   stationary there).
// - Pierson-Moskowitz(Hs, Tp) = JONSWAP with gamma = 1:
//   S = (5/16) Hs^2 omega_p^4 omega^-5 exp(-5/4 (omega_p / omega)^4).
// - Bretschneider / ITTC two-parameter (Hs, T): the same shape as Pierson-Moskowitz, written as
//   S = A omega^-5 exp(-B omega^-4), A = B Hs^2 / 4, with B from the period given:
//     peak period Tp:                  B = (5/4) (2 pi / Tp)^4
//     mean period T1 = 2 pi m0 / m1:   B = (2 pi / (T1 Gamma(3/4)))^4   (~ 691 / T1^4)
//     zero-crossing Tz = 2 pi sqrt(m0 / m2):  B = 16 pi^3 / Tz^4        (~ 496 / Tz^4)
//   so Tp = 1.2957 T1 = 1.4077 Tz; the ITTC 1978 A = 173 Hs^2 / T1^4 is the rounded A of T1.
// Tabulated (user) spectra: S linear in omega between the rows, 0 outside the table's range;
// m0 is the trapezoid sum of the rows (the exact integral of that interpolant). Not rescaled.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "absl/status/statusor.h"

namespace seaway::waves {

inline constexpr double kMaxSignificantHeightM = 50.0;  // Hs in (0, 50] m
inline constexpr double kMinGamma = 1.0;                // JONSWAP gamma in [1, 10]
inline constexpr double kMaxGamma = 10.0;
inline constexpr int kMinTableRows = 2;
inline constexpr int kMaxTableRows = 100000;

enum class SpectrumKind { kJonswap, kPiersonMoskowitz, kBretschneider, kTable };

// Which characteristic period a Bretschneider / ITTC spectrum is given by.
enum class SpectrumPeriod {
  kPeak,          // Tp = 2 pi / omega_p
  kMean,          // T1 = 2 pi m0 / m1
  kZeroCrossing,  // Tz = 2 pi sqrt(m0 / m2)
};

class Spectrum {
 public:
  // InvalidArgumentError naming the field, its value and the range: hs_m in (0, 50] m,
  // tp_s / period_s in (0, 1000] s, gamma in [1, 10]; NaN is out of every range.
  static absl::StatusOr<Spectrum> Jonswap(double hs_m, double tp_s, double gamma);
  static absl::StatusOr<Spectrum> PiersonMoskowitz(double hs_m, double tp_s);
  static absl::StatusOr<Spectrum> Bretschneider(double hs_m, double period_s,
                                                SpectrumPeriod period);
  // Rows (omega_rad_s[i], density[i]): omega finite, >= 0 and strictly increasing; density
  // finite and >= 0, not all zero; kMinTableRows..kMaxTableRows rows. InvalidArgumentError
  // naming `source` and the 1-based row. (spectrum_csv.h reads a file with line numbers.)
  static absl::StatusOr<Spectrum> FromTable(std::vector<double> omega_rad_s,
                                            std::vector<double> density, const std::string& source);

  SpectrumKind kind() const { return kind_; }
  // S(omega), m^2 s/rad; 0 for omega <= 0 and outside a table.
  double Density(double omega_rad_s) const;
  Eigen::ArrayXd Density(const Eigen::ArrayXd& omega_rad_s) const;
  // int_lo^hi S d omega, m^2, for 0 <= lo <= hi <= +inf (else 0). Parametric: the Pierson-
  // Moskowitz part in closed form, the peak enhancement by the rule above; table: exact.
  double Integral(double omega_lo_rad_s, double omega_hi_rad_s) const;
  double Variance() const { return m0_; }            // m0, m^2
  double SignificantWaveHeight() const;              // 4 sqrt(m0), m
  double PeakFrequency() const { return omega_p_; }  // rad/s (table: the largest row)
  double gamma() const { return gamma_; }            // 1 unless JONSWAP; 0 for a table
  // The normalisation I(gamma) of the parametric shape (1/5 for gamma = 1); 0 for a table.
  double ShapeIntegral() const { return shape_integral_; }
  // The frequency with `fraction` (in (0, 1)) of m0 below it, and the one with `fraction` of m0
  // above it; by bisection to 1e-13 relative, each accurate in its own tail.
  double FrequencyBelow(double fraction) const;
  double FrequencyAbove(double fraction) const;
  // Table rows (empty for parametric spectra).
  const std::vector<double>& table_omega() const { return table_omega_; }
  const std::vector<double>& table_density() const { return table_density_; }

 private:
  Spectrum() = default;
  static absl::StatusOr<Spectrum> Parametric(SpectrumKind kind, const char* name, double hs_m,
                                             double omega_p, double gamma);
  // int_{x_lo}^{x_hi} x^-5 exp(-5/4 x^-4) gamma^r(x) dx, 0 <= x_lo <= x_hi <= inf.
  double ShapeIntegralBetween(double x_lo, double x_hi) const;

  SpectrumKind kind_ = SpectrumKind::kTable;
  double m0_ = 0.0;
  double omega_p_ = 0.0;
  double gamma_ = 0.0;
  double shape_integral_ = 0.0;
  std::vector<double> table_omega_;
  std::vector<double> table_density_;
};

}  // namespace seaway::waves
