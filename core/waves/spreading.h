#pragma once
// Directional spreading of a short-crested sea about its mean heading beta_0:
//   D(theta) = C(s) cos^(2s)(theta),  |theta| <= pi/2,  0 beyond,  theta = beta - beta_0 (rad),
//   C(s) = Gamma(s + 1) / (sqrt(pi) Gamma(s + 1/2)),  so that int D d theta = 1.
// s = 1 is the ITTC cos^2 spreading (C = 2 / pi); large s tends to a long-crested sea.
// (This is the "cos-2s" form of the seakeeping literature, DNV-RP-C205 with n = 2s; not the
// Longuet-Higgins cos^(2s)(theta / 2) over the full circle.)
//
// Discretised into K equal-width direction bins over [-pi/2, pi/2]: bin j has its centre
// theta_j = -pi/2 + (j + 1/2) pi / K and the weight W_j = int_bin D d theta (composite
// Gauss-Legendre, 8 panels per bin), the W_j then divided by their sum so that they add up to
// 1 to rounding. An odd K puts a direction on the mean heading.

#include <vector>

#include "absl/status/statusor.h"

namespace seaway::waves {

inline constexpr double kMaxSpreadingExponent = 100.0;  // s in (0, 100]
inline constexpr int kMaxDirections = 65;               // K in [1, 65]

struct DirectionBin {
  double offset_deg = 0.0;  // theta_j, deg from the mean heading
  double weight = 0.0;      // W_j, fraction of the energy, sum 1
};

class CosineSpreading {
 public:
  // InvalidArgumentError when s is NaN or not in (0, kMaxSpreadingExponent].
  static absl::StatusOr<CosineSpreading> Create(double s);

  double s() const { return s_; }
  // D(theta), 1/rad, theta in rad from the mean heading.
  double Density(double offset_rad) const;
  // InvalidArgumentError when directions is not in [1, kMaxDirections].
  absl::StatusOr<std::vector<DirectionBin>> Discretise(int directions) const;

 private:
  explicit CosineSpreading(double s);
  double s_;
  double normalisation_;  // C(s)
};

}  // namespace seaway::waves
