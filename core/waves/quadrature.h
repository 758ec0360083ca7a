#pragma once
// Internal to core/waves: composite Gauss-Legendre quadrature of smooth integrands, used for the
// spectra's normalisation and bin energies and for the spreading function's direction weights.
// A fixed rule (no adaptivity), so every machine does the same arithmetic in the same order.

#include <cmath>

namespace seaway::waves::internal {

// Nodes x_i and weights w_i of the 16-point Gauss-Legendre rule on [-1, 1] (exact for
// polynomials of degree <= 31), computed once by Newton iteration on P_16.
struct GaussLegendre16 {
  static constexpr int kPoints = 16;
  double x[kPoints];
  double w[kPoints];
};
const GaussLegendre16& GaussLegendreRule();

// int_a^b f(x) dx with `panels` equal sub-intervals of the 16-point rule; 0 when b <= a.
// Contract: panels >= 1, a and b finite.
template <typename F>
double IntegrateComposite(const F& f, double a, double b, int panels) {
  if (!(b > a)) return 0.0;
  const GaussLegendre16& rule = GaussLegendreRule();
  const double h = (b - a) / panels;
  double sum = 0.0;
  for (int p = 0; p < panels; ++p) {
    const double mid = a + (p + 0.5) * h;
    double panel = 0.0;
    for (int i = 0; i < GaussLegendre16::kPoints; ++i) {
      panel += rule.w[i] * f(mid + 0.5 * h * rule.x[i]);
    }
    sum += 0.5 * h * panel;
  }
  return sum;
}

}  // namespace seaway::waves::internal
