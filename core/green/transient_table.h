#pragma once
// Piecewise Chebyshev table of the nondimensional transient kernel F(mu, beta) on
// mu in [0, 1] x beta in [0, kTableBetaMax] (core/green/transient_green_function.h).
//
// Variables: the table holds f(mu, u) = F(mu, beta) / beta with u = beta^2. F is beta times an
// entire function of beta^2 (its Legendre series), so f is smooth down to u = 0, and the phase of
// the kernel's wave part, s beta^2 / 4 = s u / 4, advances uniformly in u: uniform patches in u
// resolve the oscillation equally well at every beta (uniform patches in beta would waste
// resolution at small beta; measured: 4x the memory for the same accuracy at beta = 13).
//
// Layout: kMuPatches uniform patches in mu times kBetaPatches uniform patches in u; on each, a
// tensor Chebyshev interpolant of degree kTableNodes - 1 in both variables through f at the
// tensor Chebyshev points of the first kind. Coefficients are stored patch by patch, mu order
// outer and u order inner, so one patch is kTableNodes^2 contiguous doubles (1152 bytes) and the
// inner sums run over contiguous memory. Sizes were chosen by measured error (docs/theory.md):
// 12 nodes, 40 x 52 patches, 2.4 MB.
//
// Node values come from the double-precision Legendre series for beta <= kOdeStartBeta (error
// about 1e-15 there) and from Taylor steps of Clement's ODE in long double beyond (at most 2.2e-16
// scaled against the reference table, core/green/transient_ode.h). The derivatives returned
// (f_u, f_uu, f_mu, f_mu_u, hence F_beta, F_betabeta, F_mu, F_mu_beta by the chain rule) are
// derivatives of the interpolant; their measured errors are in docs/theory.md.
//
// Built once, on first use, under a function-local static (thread-safe); read-only afterwards.

#include <cstddef>
#include <vector>

#include "core/green/transient_green_function.h"

namespace seaway::green {

inline constexpr int kTableNodes = 12;  // nodes per direction (degree 11)
inline constexpr int kMuPatches = 40;  // uniform patches in mu, width 1/40         // patch width 1/40 in mu
inline constexpr double kTableBetaLimit = 13.0;  // = kTableBetaMax
inline constexpr int kBetaPatches = 52;  // uniform patches in u = beta^2, width 169/52
inline constexpr double kUPatchWidth = kTableBetaLimit * kTableBetaLimit / kBetaPatches;

class TransientTable {
 public:
  // The process-wide table, built on first call.
  static const TransientTable& Instance();

  // Kernel at mu in [0, 1], s = R/r', beta in [0, kTableBetaLimit] (clamped into the table).
  TransientKernel Evaluate(double mu, double s, double beta) const;

  // Hints the cache to load the patch that Evaluate(mu, ., beta) will read (batch evaluation
  // issues these ahead of the arithmetic so that the loads of several points overlap).
  void Prefetch(double mu, double beta) const;

  TransientTableInfo info() const { return info_; }

 private:
  TransientTable();
  // First coefficient of the patch containing (mu, beta), with the local coordinates in [-1, 1].
  const double* Patch(double mu, double beta, double& y_mu, double& x_u) const;
  std::vector<double> coefficients_;  // kMuPatches x kBetaPatches x kTableNodes x kTableNodes
  TransientTableInfo info_;
};

}  // namespace seaway::green
