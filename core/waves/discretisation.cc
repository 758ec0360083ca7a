#include "core/waves/discretisation.h"

#include <algorithm>
#include <cmath>

#include "absl/strings/str_format.h"
#include "core/waves/spreading.h"
#include "core/waves/uniform_stream.h"

namespace seaway::waves {
namespace {

constexpr double kTwoPi = 6.28318530717958647692;
constexpr double kMinOmegaRadS = kTwoPi / kMaxPeriodS;
constexpr double kMaxOmegaRadS = 1e3;
constexpr double kMinTail = 1e-9;
constexpr double kMaxTail = 0.2;

absl::Status CheckOmegaOption(const char* field, double value) {
  if (value == 0.0 || (value >= kMinOmegaRadS && value <= kMaxOmegaRadS)) {
    return absl::OkStatus();
  }
  return absl::InvalidArgumentError(
      absl::StrFormat("discretisation: %s = %g must be 0 (automatic) or in [%g, %g] rad/s", field,
                      value, kMinOmegaRadS, kMaxOmegaRadS));
}

// Edges e_0 = lo < e_1 < ... < e_n = hi of n bins of equal energy of `spectrum` over [lo, hi]:
// the cumulative energy tabulated on a uniform grid of max(1024, 8 n) intervals, then each edge
// by bisection inside its grid interval to 1e-13 relative.
std::vector<double> EqualEnergyEdges(const Spectrum& spectrum, double lo, double hi, int n,
                                     double energy) {
  const int grid = std::max(1024, 8 * n);
  std::vector<double> node(static_cast<std::size_t>(grid) + 1);
  std::vector<double> cumulative(static_cast<std::size_t>(grid) + 1, 0.0);
  for (int j = 0; j <= grid; ++j) node[static_cast<std::size_t>(j)] = lo + (hi - lo) * j / grid;
  node.back() = hi;
  for (std::size_t j = 1; j < node.size(); ++j) {
    cumulative[j] = cumulative[j - 1] + spectrum.Integral(node[j - 1], node[j]);
  }
  std::vector<double> edges(static_cast<std::size_t>(n) + 1);
  edges.front() = lo;
  edges.back() = hi;
  for (int i = 1; i < n; ++i) {
    const double target = energy * i / n;
    std::size_t j = static_cast<std::size_t>(
        std::upper_bound(cumulative.begin(), cumulative.end(), target) - cumulative.begin());
    j = std::min(std::max<std::size_t>(j, 1), node.size() - 1);  // node[j-1] .. node[j]
    double a = node[j - 1];
    double b = node[j];
    for (int it = 0; it < 200 && b - a > 1e-13 * b; ++it) {
      const double mid = 0.5 * (a + b);
      (cumulative[j - 1] + spectrum.Integral(node[j - 1], mid) < target ? a : b) = mid;
    }
    edges[static_cast<std::size_t>(i)] =
        std::max(0.5 * (a + b), edges[static_cast<std::size_t>(i) - 1]);
  }
  return edges;
}

}  // namespace

absl::Status DiscretisationOptions::Validate() const {
  if (components < 1 || components > kMaxFrequencyComponents) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "discretisation: components = %d must be in [1, %d]", components, kMaxFrequencyComponents));
  }
  if (absl::Status s = CheckOmegaOption("omega_min_rad_s", omega_min_rad_s); !s.ok()) return s;
  if (absl::Status s = CheckOmegaOption("omega_max_rad_s", omega_max_rad_s); !s.ok()) return s;
  if (omega_min_rad_s > 0.0 && omega_max_rad_s > 0.0 && !(omega_min_rad_s < omega_max_rad_s)) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "discretisation: empty frequency range: omega_min_rad_s = %g must be < omega_max_rad_s "
        "= %g",
        omega_min_rad_s, omega_max_rad_s));
  }
  if (!(tail_fraction >= kMinTail && tail_fraction <= kMaxTail)) {
    return absl::InvalidArgumentError(
        absl::StrFormat("discretisation: tail_fraction = %g must be in [%g, %g]", tail_fraction,
                        kMinTail, kMaxTail));
  }
  if (!(spreading_s == 0.0 || (spreading_s > 0.0 && spreading_s <= kMaxSpreadingExponent))) {
    return absl::InvalidArgumentError(
        absl::StrFormat("discretisation: spreading_s = %g must be 0 (long-crested) or in (0, %g]",
                        spreading_s, kMaxSpreadingExponent));
  }
  if (directions < 1 || directions > kMaxDirections) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "discretisation: directions = %d must be in [1, %d]", directions, kMaxDirections));
  }
  if (spreading_s == 0.0 && directions != 1) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "discretisation: directions = %d needs spreading (spreading_s > 0); a long-crested sea "
        "has directions = 1",
        directions));
  }
  if (static_cast<long long>(components) * directions > kMaxWaveComponents) {
    return absl::InvalidArgumentError(
        absl::StrFormat("discretisation: components x directions = %d x %d = %d must be <= %d",
                        components, directions, components * directions, kMaxWaveComponents));
  }
  return absl::OkStatus();
}

absl::StatusOr<DiscreteSea> DiscretiseSpectrum(const Spectrum& spectrum, double mean_heading_deg,
                                               const DiscretisationOptions& options) {
  if (absl::Status s = options.Validate(); !s.ok()) return s;
  if (!(std::abs(mean_heading_deg) <= kMaxAbsHeadingDeg)) {
    return absl::InvalidArgumentError(
        absl::StrFormat("discretisation: mean_heading_deg = %g must be finite in [-360, 360] deg",
                        mean_heading_deg));
  }
  std::vector<DirectionBin> directions = {DirectionBin{0.0, 1.0}};
  if (options.spreading_s > 0.0) {
    absl::StatusOr<CosineSpreading> spreading = CosineSpreading::Create(options.spreading_s);
    if (!spreading.ok()) return spreading.status();
    absl::StatusOr<std::vector<DirectionBin>> bins = spreading->Discretise(options.directions);
    if (!bins.ok()) return bins.status();
    directions = *std::move(bins);
  }

  const double half_tail = 0.5 * options.tail_fraction;
  double lo =
      options.omega_min_rad_s > 0.0 ? options.omega_min_rad_s : spectrum.FrequencyBelow(half_tail);
  double hi =
      options.omega_max_rad_s > 0.0 ? options.omega_max_rad_s : spectrum.FrequencyAbove(half_tail);
  lo = std::max(lo, kMinOmegaRadS);
  hi = std::min(hi, kMaxOmegaRadS);
  const double energy = lo < hi ? spectrum.Integral(lo, hi) : 0.0;
  if (!(lo < hi) || !(energy > 0.0)) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "discretisation: empty frequency range [%g, %g] rad/s (omega_min_rad_s = %g, "
        "omega_max_rad_s = %g; 0 = automatic): it must hold some of the spectrum's energy "
        "(m0 = %g m^2)",
        lo, hi, options.omega_min_rad_s, options.omega_max_rad_s, spectrum.Variance()));
  }

  const int n = options.components;
  std::vector<double> edges;
  if (options.bins == FrequencyBins::kEqualEnergy) {
    edges = EqualEnergyEdges(spectrum, lo, hi, n, energy);
  } else {
    edges.resize(static_cast<std::size_t>(n) + 1);
    for (int i = 0; i <= n; ++i) edges[static_cast<std::size_t>(i)] = lo + (hi - lo) * i / n;
    edges.back() = hi;
  }
  std::vector<double> bin_energy(static_cast<std::size_t>(n));
  DiscreteSea sea;
  for (int i = 0; i < n; ++i) {
    const double a = edges[static_cast<std::size_t>(i)];
    const double b = edges[static_cast<std::size_t>(i) + 1];
    bin_energy[static_cast<std::size_t>(i)] =
        options.bins == FrequencyBins::kEqualEnergy ? energy / n : spectrum.Integral(a, b);
    sea.max_bin_width_rad_s = std::max(sea.max_bin_width_rad_s, b - a);
  }

  UniformStream random(options.seed);
  sea.components.reserve(directions.size() * static_cast<std::size_t>(n));
  for (const DirectionBin& direction : directions) {
    for (int i = 0; i < n; ++i) {
      const double a = edges[static_cast<std::size_t>(i)];
      const double b = edges[static_cast<std::size_t>(i) + 1];
      const double u_frequency = random.Next();
      const double u_phase = random.Next();
      WaveComponent c;
      c.omega_rad_s = a + u_frequency * (b - a);
      c.phase_rad = kTwoPi * u_phase;
      c.amplitude_m = std::sqrt(2.0 * direction.weight * bin_energy[static_cast<std::size_t>(i)]);
      c.heading_deg = mean_heading_deg + direction.offset_deg;
      if (std::abs(c.heading_deg) > kMaxAbsHeadingDeg) {
        c.heading_deg = std::remainder(c.heading_deg, 360.0);
      }
      sea.discrete_variance_m2 += 0.5 * c.amplitude_m * c.amplitude_m;
      sea.components.push_back(c);
    }
  }
  sea.components_per_direction = n;
  sea.directions = static_cast<int>(directions.size());
  sea.omega_min_rad_s = lo;
  sea.omega_max_rad_s = hi;
  sea.target_variance_m2 = spectrum.Variance();
  return sea;
}

}  // namespace seaway::waves
