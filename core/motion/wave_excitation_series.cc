#include "core/motion/wave_excitation_series.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <map>

#include "core/bem/harmonic_response.h"
#include "core/bem/wave_excitation.h"

namespace seaway::motion {
namespace {

using cd = std::complex<double>;
using Vector6cd = Eigen::Matrix<cd, 6, 1>;

absl::StatusOr<Vector6cd> Transfer(const bem::InfluenceTables& t, const TransomHydrodynamics* transom,
                                   double omega, double heading, ExcitationParts parts) {
  if (!parts.diffraction) {
    return parts.froude_krylov ? bem::ComputeFroudeKrylov(t, omega, heading) : Vector6cd::Zero();
  }
  const double we = bem::EncounterFrequency(omega, heading, t.options().speed_m_s, t.options().gravity_m_s2);
  const bem::HarmonicSolver solver(t, we);
  bem::WaveExcitation x = bem::ComputeWaveExcitation(t, solver, omega, heading);
  if (transom != nullptr) {
    absl::StatusOr<Vector6cd> d = transom->Diffraction(omega, heading);
    if (!d.ok()) return d.status();
    for (const int q : transom->modes()) x.diffraction(q) = (*d)(q);
  }
  return parts.froude_krylov ? Vector6cd(x.diffraction + x.froude_krylov) : x.diffraction;
}

}  // namespace

absl::StatusOr<WaveExcitationSeries> WaveExcitationSeries::Create(
    const bem::InfluenceTables& tables, const std::vector<waves::WaveComponent>& components,
    ExcitationParts parts, const TransomHydrodynamics* transom) {
  const int n = static_cast<int>(components.size());
  for (int m = 0; m < n; ++m) {
    const absl::Status s = waves::ValidateWaveComponent(components[static_cast<std::size_t>(m)],
                                                        ("component " + std::to_string(m + 1)).c_str());
    if (!s.ok()) return s;
  }
  WaveExcitationSeries out;
  out.x_.resize(6, n);
  out.c_.resize(6, n);
  out.omega_e_.resize(n);
  const double u = tables.options().speed_m_s, g = tables.options().gravity_m_s2;
  if (n <= kExactComponents || !parts.diffraction) {  // Froude-Krylov alone is cheap: exact
    for (int m = 0; m < n; ++m) {
      const waves::WaveComponent& w = components[static_cast<std::size_t>(m)];
      absl::StatusOr<Vector6cd> x = Transfer(tables, transom, w.omega_rad_s, w.heading_deg, parts);
      if (!x.ok()) return x.status();
      out.x_.col(m) = *x;
    }
  } else {
    std::map<double, std::vector<int>> by_heading;
    for (int m = 0; m < n; ++m) by_heading[components[static_cast<std::size_t>(m)].heading_deg].push_back(m);
    for (const auto& [heading, members] : by_heading) {
      double lo = 1e300, hi = -1e300;
      for (int m : members) {
        lo = std::min(lo, components[static_cast<std::size_t>(m)].omega_rad_s);
        hi = std::max(hi, components[static_cast<std::size_t>(m)].omega_rad_s);
      }
      const int grid = hi > lo ? kGridFrequencies : 1;
      std::vector<Vector6cd> xg(static_cast<std::size_t>(grid));
      for (int i = 0; i < grid; ++i) {
        const double w = grid == 1 ? lo : lo + (hi - lo) * i / (grid - 1);
        absl::StatusOr<Vector6cd> x = Transfer(tables, transom, w, heading, parts);
        if (!x.ok()) return x.status();
        xg[static_cast<std::size_t>(i)] = *x;
      }
      for (int m : members) {
        const double w = components[static_cast<std::size_t>(m)].omega_rad_s;
        if (grid == 1) {
          out.x_.col(m) = xg[0];
          continue;
        }
        const double s = (w - lo) / (hi - lo) * (grid - 1);
        const int i = std::clamp(static_cast<int>(s), 0, grid - 2);
        const double f = s - i;
        out.x_.col(m) = (1.0 - f) * xg[static_cast<std::size_t>(i)] + f * xg[static_cast<std::size_t>(i + 1)];
      }
    }
  }
  for (int m = 0; m < n; ++m) {
    const waves::WaveComponent& w = components[static_cast<std::size_t>(m)];
    out.omega_e_(m) = bem::EncounterFrequency(w.omega_rad_s, w.heading_deg, u, g);
    out.c_.col(m) = out.x_.col(m) * (w.amplitude_m * std::exp(cd(0.0, -w.phase_rad)));
  }
  return out;
}

Vector6d WaveExcitationSeries::Force(double t_s, double scale) const {
  Vector6d f = Vector6d::Zero();
  if (scale == 0.0) return f;
  for (Eigen::Index m = 0; m < c_.cols(); ++m) {
    const cd e = std::polar(1.0, omega_e_(m) * t_s);
    for (int k = 0; k < 6; ++k) f(k) += (c_(k, m) * e).real();
  }
  return scale * f;
}

}  // namespace seaway::motion
