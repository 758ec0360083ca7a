#include "core/waves/spreading.h"

#include <cmath>

#include "absl/strings/str_format.h"
#include "core/waves/quadrature.h"

namespace seaway::waves {
namespace {

constexpr double kPi = 3.14159265358979323846;
// cos^(2s) has a power-law zero of order 2s at +-pi/2; 8 panels of the 16-point rule per bin
// still integrate the edge bins of s = 1/2 to about 1e-6 of their (tiny) weight.
constexpr int kPanelsPerBin = 8;

}  // namespace

CosineSpreading::CosineSpreading(double s)
    : s_(s),
      normalisation_(std::exp(std::lgamma(s + 1.0) - std::lgamma(s + 0.5)) / std::sqrt(kPi)) {}

absl::StatusOr<CosineSpreading> CosineSpreading::Create(double s) {
  if (!(s > 0.0 && s <= kMaxSpreadingExponent)) {
    return absl::InvalidArgumentError(
        absl::StrFormat("cos^2s spreading: s = %g must be in (0, %g]", s, kMaxSpreadingExponent));
  }
  return CosineSpreading(s);
}

double CosineSpreading::Density(double offset_rad) const {
  if (!(std::abs(offset_rad) < 0.5 * kPi)) return 0.0;
  return normalisation_ * std::pow(std::cos(offset_rad), 2.0 * s_);
}

absl::StatusOr<std::vector<DirectionBin>> CosineSpreading::Discretise(int directions) const {
  if (directions < 1 || directions > kMaxDirections) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "cos^2s spreading: directions = %d must be in [1, %d]", directions, kMaxDirections));
  }
  std::vector<DirectionBin> bins(static_cast<std::size_t>(directions));
  const double width = kPi / directions;
  double total = 0.0;
  for (int j = 0; j < directions; ++j) {
    const double lo = -0.5 * kPi + j * width;
    DirectionBin& bin = bins[static_cast<std::size_t>(j)];
    bin.offset_deg = (lo + 0.5 * width) * 180.0 / kPi;
    bin.weight = internal::IntegrateComposite([this](double t) { return Density(t); }, lo,
                                              lo + width, kPanelsPerBin);
    total += bin.weight;
  }
  for (DirectionBin& bin : bins) bin.weight /= total;
  return bins;
}

}  // namespace seaway::waves
